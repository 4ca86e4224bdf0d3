// directional_phong.hpp: Phong's pixel under directional lights with diffuse terms only, against a
// double evaluation of the model at the exact unit normal and against the general path
// (renormalize_q14 + shade_q8 + the range policy), over random normals of the lengths it takes.
#include <fxr/detail/directional_phong.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include <fxr/fixed.hpp>
#include <fxr/target.hpp>
#include <fxr/detail/normalize.hpp>
#include <fxr/detail/shading.hpp>

namespace fxr {
namespace {
using namespace fxr::detail;  // the core's internals under test

constexpr std::int32_t q16(double units) { return static_cast<std::int32_t>(units * kOneQ16); }
Q15 k15(double k) { return {static_cast<std::int32_t>(std::lround(k * kOneQ15))}; }

// The bench scene's lighting: a sun from (1,1,1), 0.3 + 0.7 max(0, N.L).
Lighting bench_lighting() { return bench_scene(ShadeMode::phong).lighting; }

// Three coloured suns whose sum exceeds 255 where they overlap.
Lighting three_suns() {
    Lighting l = bench_lighting();
    l.rgb = true;
    l.ambient_level = {255, 255, 255};
    l.ambient_k = {k15(0.15), k15(0.1), k15(0.2)};
    l.diffuse_k = {k15(0.9), k15(0.6), k15(0.8)};
    l.lights[0] = directional_light({q16(1), q16(1), q16(1)}, {255, 80, 60});
    l.lights[1] = directional_light({q16(-1), q16(0.5), q16(2)}, {60, 220, 255});
    l.lights[2] = directional_light({q16(0), q16(-1), q16(0.2)}, {200, 200, 200});
    l.light_count = 3;
    return l;
}

// A random direction (uniform on the sphere) of length in [lo, hi), as the raster's Q1.29 words.
struct Normal {
    std::int32_t x, y, z;
};
Normal random_normal(std::mt19937_64& rng, double lo, double hi) {
    std::normal_distribution<double> gauss;
    std::uniform_real_distribution<double> length(lo, hi);
    double x, y, z, n;
    do {
        x = gauss(rng), y = gauss(rng), z = gauss(rng);
        n = std::sqrt(x * x + y * y + z * z);
    } while (n < 1e-3);
    const double scale = length(rng) * std::ldexp(1.0, 29) / n;
    return {static_cast<std::int32_t>(std::lround(x * scale)), static_cast<std::int32_t>(std::lround(y * scale)),
            static_cast<std::int32_t>(std::lround(z * scale))};
}

// The model in double at the exact unit normal, before the rounding to levels, under `scale`.
double exact_level(const Lighting& l, const Normal& n, std::size_t c, double scale) {
    const double nx = n.x, ny = n.y, nz = n.z, length = std::sqrt(nx * nx + ny * ny + nz * nz);
    double sum = l.ambient_level[c] * l.ambient_k[c].raw / 32768.0;
    for (int i = 0; i < l.light_count; ++i) {
        const LightSource& s = l.lights[static_cast<std::size_t>(i)];
        const double lx = s.position.x, ly = s.position.y, lz = s.position.z;
        const double cosine = (lx * nx + ly * ny + lz * nz) / (length * std::sqrt(lx * lx + ly * ly + lz * lz));
        if (cosine > 0) sum += s.level[c] * l.diffuse_k[c].raw / 32768.0 * cosine;
    }
    return std::min(255.0, sum * scale);
}

// Over 200000 normals of lengths [1/2, sqrt 2): every level the rounding of a value within
// 0.05 of the exact one (the header's bound; the Q1.14 unit L's own error, about 1e-4 of a term,
// within it), within one level of the general path's and equal to it but for 1 %, and no bias
// against it.
void expect_close(const Lighting& lighting, std::int32_t scale_q16) {
    const LightTerms terms = light_terms(lighting, {0, 0, q16(3)}, {0, 0, 0});
    const DirectionalTerms d = directional_terms(terms, scale_q16);
    const double scale = scale_q16 / 65536.0;
    std::mt19937_64 rng(16);
    double worst = 0, bias = 0, bias_general = 0;  // the sums of the signed errors
    int equal = 0, total = 0, worst_general = 0;
    for (int k = 0; k < 200000; ++k) {
        const Normal n = random_normal(rng, 0.5001, 1.414);  // above 1/2 after the rounding to 16 bits
        std::array<std::uint8_t, kChannels> level{};
        const bool fast = terms.channels == 1 ? detail::directional_levels<1>(d, n.x, n.y, n.z, level)
                                              : detail::directional_levels<kChannels>(d, n.x, n.y, n.z, level);
        ASSERT_TRUE(fast) << n.x << " " << n.y << " " << n.z;
        const Vec3q14 unit = renormalize_q14(Vec3<std::int64_t, 29>{n.x, n.y, n.z});
        const Shade general = shade_q8(terms, unit, {0, 0, 0});
        for (std::size_t c = 0; c < terms.channels; ++c) {
            const double exact = exact_level(lighting, n, c, scale);
            // A level is off by more than half from the exact value only by the error of the value.
            worst = std::max(worst, std::fabs(level[c] - exact) - 0.5);
            const int other = level_of(ranged_q8(general.q8[c], scale_q16));
            worst_general = std::max(worst_general, std::abs(level[c] - other));
            bias += level[c] - exact;
            bias_general += other - exact;
            equal += level[c] == other;
            ++total;
        }
    }
    // Measured: worst 0.013, 0.026 and 0.017 (the general path's 0.008, 0.015, 0.010), 99.81 %,
    // 99.70 % and 99.75 % equal, the means within 0.002 levels of the general path's.
    EXPECT_LE(worst, 0.05);
    EXPECT_LE(worst_general, 1);
    EXPECT_GE(equal, total - total / 100);
    EXPECT_LE(std::fabs(bias - bias_general) / total, 0.01);
}

TEST(DirectionalPhong, BenchLightingWithinItsBound) { expect_close(bench_lighting(), kOneQ16); }
TEST(DirectionalPhong, ThreeColouredSunsClampedAndScaled) {
    expect_close(three_suns(), kOneQ16);
    expect_close(three_suns(), range_scale_q16(RangePolicy::frame_max, 380 << 8));
}

TEST(DirectionalPhong, UnlitNormalsOfAnyLengthGetTheAmbientLevel) {
    // Lights behind the surface (L.n <= 0), the zero normal included: Ia ka alone, 0.3 * 255 =
    // 76.496 in Q8.8 (ka = 9830 / 2^15).
    const LightTerms terms = light_terms(bench_lighting(), {0, 0, q16(3)}, {0, 0, 0});
    ASSERT_EQ(terms.ambient_q8[0], 19583);
    const DirectionalTerms d = directional_terms(terms, kOneQ16);
    std::array<std::uint8_t, kChannels> level{};
    for (const Normal n : {Normal{0, 0, 0}, Normal{-1, -1, -1}, Normal{-(1 << 29), 0, 0}, Normal{-300, 0, 0}}) {
        level = {};
        EXPECT_TRUE(detail::directional_levels<1>(d, n.x, n.y, n.z, level));
        EXPECT_EQ(level[0], 76) << n.x;
    }
    // Halved by frame_max's scale: 38.248.
    level = {};
    EXPECT_TRUE(detail::directional_levels<1>(directional_terms(terms, kOneQ16 / 2), 0, 0, 0, level));
    EXPECT_EQ(level[0], 38);
}

TEST(DirectionalPhong, RefusesLitNormalsOutsideItsLengths) {
    const DirectionalTerms d = directional_terms(light_terms(bench_lighting(), {0, 0, q16(3)}, {0, 0, 0}), kOneQ16);
    std::array<std::uint8_t, kChannels> level{};
    // Along x, |n| = 1/2 is the shortest: with the rounding to Q1.15, n.x = 2^28 - 2^13 passes
    // (its top bits 2^14: |n|^2 = 2^28 in Q2.30), one less does not.
    EXPECT_FALSE(detail::directional_levels<1>(d, (1 << 28) - (1 << 13) - 1, 0, 0, level));
    EXPECT_TRUE(detail::directional_levels<1>(d, (1 << 28) - (1 << 13), 0, 0, level));
    EXPECT_EQ(level[0], 180);  // 76.496 + 178.50 / sqrt 3 = 179.56
    EXPECT_FALSE(detail::directional_levels<1>(d, 1 << 29, 1 << 29, 1 << 29, level));  // |n| = sqrt 3
    EXPECT_FALSE(detail::directional_levels<1>(d, 1 << 20, 1 << 20, 1 << 20, level));  // |n| = 2^-9 sqrt 3
}

// The shader as the rasteriser calls it: normals with kDirectionalNormalBias, a pixel written with
// directional_levels' level of the unbiased normal where its length is in range, else with the
// general model's (renormalize_q14, shade_q8, the range policy); the same through bind()'s painter
// and through shade(). Over two lights, so that light 1 comes from the terms and light 0 from the
// painter's copy.
TEST(DirectionalPhong, ShaderTakesBiasedNormalsAndFallsBackToTheGeneralModel) {
    Lighting lighting = bench_lighting();
    lighting.lights[1] = directional_light({q16(-1), q16(0.5), q16(2)});
    lighting.light_count = 2;
    const LightTerms terms = light_terms(lighting, {0, 0, q16(3)}, {0, 0, 0});
    const std::int32_t scale_q16 = range_scale_q16(RangePolicy::frame_max, 300 << 8);
    const DirectionalTerms d = directional_terms(terms, scale_q16);
    const DirectionalPhongShader<false> shader{{&terms, scale_q16}, &d};
    std::uint8_t levels[2] = {0, 0};
    std::uint16_t depth[2] = {0, 0};
    Gray8Target::Writer out{levels, depth};
    std::mt19937_64 rng(7);
    int general = 0;
    for (int k = 0; k < 20000; ++k) {
        const Normal n = random_normal(rng, k % 4 == 0 ? 0.2 : 0.51, k % 4 == 0 ? 0.49 : 1.41);
        constexpr std::int32_t kBias = kDirectionalNormalBias;
        const std::array<std::int32_t, 3> biased{n.x + kBias, n.y + kBias, n.z + kBias};
        std::array<std::uint8_t, kChannels> want{};
        if (!detail::directional_levels<1>(d, n.x, n.y, n.z, want)) {
            want[0] = level_of(ranged_q8(
                shade_q8(terms, renormalize_q14(Vec3<std::int64_t, 29>{n.x, n.y, n.z}), {0, 0, 0}).q8[0], scale_q16));
            ++general;
        }
        shader.bind(out).shade(0, biased);
        shader.shade(out, 1, biased);
        ASSERT_EQ(levels[0], want[0]) << n.x << " " << n.y << " " << n.z;
        ASSERT_EQ(levels[1], want[0]) << n.x << " " << n.y << " " << n.z;
    }
    EXPECT_GT(general, 1000);  // the short normals that some light reaches
}

// 1/|n| over the table's whole domain, every 2^8th s: within 4e-4 (its first cell) and 1e-4 from
// |n| = 0.9 up, never above the exact value by more than the truncations': 2^-14 from
// |n| = 1/sqrt 2 up, 2^-13 below (where s >> 15 keeps 13 bits).
TEST(DirectionalPhong, InverseLengthOverItsDomain) {
    double worst = 0, worst_near_one = 0;
    for (std::uint64_t s = detail::kDirectionalMinLengthSq; s < detail::kDirectionalMaxLengthSq; s += 256) {
        const double got = detail::directional_inverse_length_q30(static_cast<std::uint32_t>(s)) / std::ldexp(1.0, 30);
        const double exact = 1 / std::sqrt(static_cast<double>(s) / std::ldexp(1.0, 30));
        const double relative = got / exact - 1;
        EXPECT_LE(relative, std::ldexp(1.0, s < (std::uint64_t{1} << 29) ? -13 : -14)) << s;
        worst = std::max(worst, std::fabs(relative));
        if (s >= static_cast<std::uint64_t>(0.81 * std::ldexp(1.0, 30)))
            worst_near_one = std::max(worst_near_one, std::fabs(relative));
    }
    EXPECT_LE(worst, 4e-4);
    EXPECT_LE(worst_near_one, 1e-4);
}

}  // namespace
}  // namespace fxr
