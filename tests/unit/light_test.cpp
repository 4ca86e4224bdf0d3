// light.hpp for the lab's model: light_terms, intensity_q8 (6.7: I = Ia*ka + Ii*kd*max(0, L.N)) and
// level_of. The full model (specular, distance, lights, RGB, range) is in light_model_test.cpp.
//
// Expected values by hand (Q8.8: level * 256; Q1.15: k * 32768), and for random cases from a
// double evaluation of (6.7) with the exact unit vector L. Tolerance of the random cases: L is
// Q1.14 with an error below 2^-14 + 2^-28 per component (normalize.hpp), so |dL . N| <=
// sqrt(3) (2^-14 + 2^-28) |N|; times Ii*kd (at most 255 * 256 raw) that is below 7 raw Q8.8
// units, plus half a unit of rounding.

#include <fxr/detail/shade.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

namespace fxr {
namespace {
using namespace fxr::detail;  // the core's internals under test

constexpr std::int32_t q16(std::int32_t units) { return units * kOneQ16; }

// One point light of level ii at `light`, ambient ia * ka and diffuse kd (raw Q1.15): the lab's model (6.7).
Lighting lighting(Vec3q16 light, std::int32_t ia, std::int32_t ka, std::int32_t ii, std::int32_t kd) {
    return lab_lighting(
        {.light = point_light(light, same_level(ii)), .ambient_level = ia, .ambient_k = Q15{ka}, .diffuse_k = Q15{kd}});
}

// The lab's model needs no eye: no specular, no distance term.
LightTerms terms_of(const Lighting& l) { return light_terms(l, {0, 0, q16(3)}, {0, 0, 0}); }

constexpr std::int32_t kHalfQ15 = 16384;
constexpr std::int32_t kOneK = 32768;  // 1.0 in Q1.15
constexpr Vec3q14 kUp{0, 0, 16384};

// The example of the brief: Ia = 100, ka = 0.5, Ii = 200, kd = 0.5: Ia*ka = 50 -> 12800,
// Ii*kd = 100 -> 25600 in Q8.8.
LightTerms example_terms(Vec3q16 light) { return terms_of(lighting(light, 100, kHalfQ15, 200, kHalfQ15)); }

TEST(LightTerms, ByHand) {
    const LightTerms t = example_terms({q16(1), q16(2), q16(3)});
    EXPECT_EQ(t.ambient_q8[0], 50 * 256);
    EXPECT_EQ(t.lights[0].diffuse_q8[0], 100 * 256);
    EXPECT_EQ(t.lights[0].position, (Vec3q16{q16(1), q16(2), q16(3)}));
    // Full scale: 255 * 1.0 = 255 -> 65280.
    const LightTerms full = terms_of(lighting({0, 0, 0}, 255, kOneK, 255, kOneK));
    EXPECT_EQ(full.ambient_q8[0], 255 * 256);
    EXPECT_EQ(full.lights[0].diffuse_q8[0], 255 * 256);
    // Zero coefficients.
    const LightTerms none = terms_of(lighting({0, 0, 0}, 255, 0, 0, kOneK));
    EXPECT_EQ(none.ambient_q8[0], 0);
    EXPECT_EQ(none.lights[0].diffuse_q8[0], 0);
    // 1 * (1/32768) = 1/32768 of a level = 1/128 raw Q8.8 -> 0; 64/32768 -> 0.5 raw -> 1 (half up).
    EXPECT_EQ(terms_of(lighting({0, 0, 0}, 1, 1, 1, 64)).ambient_q8[0], 0);
    EXPECT_EQ(terms_of(lighting({0, 0, 0}, 1, 1, 1, 64)).lights[0].diffuse_q8[0], 1);
    EXPECT_EQ(terms_of(lighting({0, 0, 0}, 1, 63, 1, 191)).ambient_q8[0], 0);            // 0.49 raw
    EXPECT_EQ(terms_of(lighting({0, 0, 0}, 1, 63, 1, 191)).lights[0].diffuse_q8[0], 1);  // 1.49 raw
    EXPECT_EQ(terms_of(lighting({0, 0, 0}, 1, 63, 1, 192)).lights[0].diffuse_q8[0], 2);  // 1.5 raw
}

TEST(LightTerms, EveryLevelAgainstReference) {
    // level * k / 2^15 levels = level * k / 128 raw Q8.8, rounded to nearest (exact in double:
    // level * k < 2^23).
    int failures = 0;
    for (std::int32_t level = 0; level <= 255; ++level) {
        for (std::int32_t k = 0; k <= kOneK; k += (level % 17 == 0 ? 1 : 61)) {
            const LightTerms t = terms_of(lighting({0, 0, 0}, level, k, 255 - level, kOneK - k));
            const auto expected = [](std::int32_t l, std::int32_t c) {
                return static_cast<std::int32_t>(std::round(static_cast<double>(l) * c / 128.0));
            };
            if (t.ambient_q8[0] != expected(level, k) || t.lights[0].diffuse_q8[0] != expected(255 - level, kOneK - k))
                ++failures;
        }
    }
    EXPECT_EQ(failures, 0);
}

TEST(Intensity, StraightOnGivesAmbientPlusDiffuse) {
    // 50 + 100 = 150 levels -> 150 * 256 = 38400.
    EXPECT_EQ(intensity_q8(example_terms({0, 0, q16(10)}), kUp, {0, 0, 0}), 150 * 256);
    // Any distance, any position of the point.
    const Vec3q16 point{kOneQ16 / 2, -kOneQ16 / 4, 3 * kOneQ16 / 4};
    EXPECT_EQ(intensity_q8(example_terms({point.x, point.y, point.z + 3}), kUp, point), 150 * 256);
    EXPECT_EQ(intensity_q8(example_terms({point.x, point.y, point.z + q16(1000)}), kUp, point), 150 * 256);
    EXPECT_EQ(intensity_q8(example_terms({point.x - q16(7), point.y, point.z}), Vec3q14{-16384, 0, 0}, point),
              150 * 256);
}

TEST(Intensity, Lab67Coefficients) {
    // Ia = Ii = 255, ka = 0.2, kd = 0.8: 51 + 204 = 255 levels -> 65280 (Q1.15 0.2 = 6554 and
    // 0.8 = 26214 after rounding, so within a unit: 13056.8 -> 13057, 52223.2 -> 52223).
    const LightTerms t = terms_of(lighting({0, 0, q16(5)}, 255, 6554, 255, 26214));
    const std::uint16_t i = intensity_q8(t, kUp, {0, 0, 0});
    EXPECT_NEAR(i, 65280, 1);
    EXPECT_EQ(level_of(i), 255);
    // Ambient alone: 51 levels.
    EXPECT_NEAR(intensity_q8(t, Vec3q14{0, 0, -16384}, {0, 0, 0}), 51 * 256, 1);
    EXPECT_EQ(level_of(intensity_q8(t, Vec3q14{0, 0, -16384}, {0, 0, 0})), 51);
}

TEST(Intensity, SaturatesAtFullScale) {
    // 255 * 1.0 + 255 * 1.0 = 510 levels: saturated at level 255 (0xFF00).
    const LightTerms t = terms_of(lighting({0, 0, q16(5)}, 255, kOneK, 255, kOneK));
    EXPECT_EQ(intensity_q8(t, kUp, {0, 0, 0}), 0xFF00);
    EXPECT_EQ(level_of(intensity_q8(t, kUp, {0, 0, 0})), 255);
    // 200 + 100 = 300 levels: also saturated.
    const LightTerms u = terms_of(lighting({0, 0, q16(5)}, 200, kOneK, 100, kOneK));
    EXPECT_EQ(intensity_q8(u, kUp, {0, 0, 0}), 0xFF00);
    // But 200 + 55 = 255 is not: 65280.
    const LightTerms v = terms_of(lighting({0, 0, q16(5)}, 200, kOneK, 55, kOneK));
    EXPECT_EQ(intensity_q8(v, kUp, {0, 0, 0}), 65280);
}

TEST(Intensity, SixtyDegreesGivesHalfTheDiffuse) {
    // N tilted 60 degrees from L = +z: N = (sin 60, 0, cos 60) in Q1.14 = (14188.96 -> 14188 to
    // keep |N| <= 1, 0, 8192): L.N = 8192 / 16384 = 0.5 exactly. 50 + 100 * 0.5 = 100 levels.
    const Vec3q14 tilted{14188, 0, 8192};
    EXPECT_EQ(intensity_q8(example_terms({0, 0, q16(4)}), tilted, {0, 0, 0}), 100 * 256);
    // The light 60 degrees off the normal: (sqrt(3), 0, 1) * 2 units from the point, so L =
    // (0.866, 0, 0.5) with Q1.14 rounding: 100 levels to within 2 raw units (100 * 256 * 2^-14 *
    // 1 unit of L.z error = 1.6).
    const std::int32_t sqrt3_q16 = 113512;  // 1.7320508 * 65536 = 113511.7
    const Vec3q16 point{q16(1), q16(-1), q16(2)};
    const std::uint16_t i =
        intensity_q8(example_terms({point.x + 2 * sqrt3_q16, point.y, point.z + q16(2)}), kUp, point);
    EXPECT_NEAR(i, 100 * 256, 2);
    // Symmetric: the light on the other side.
    const std::uint16_t j =
        intensity_q8(example_terms({point.x, point.y - 2 * sqrt3_q16, point.z + q16(2)}), kUp, point);
    EXPECT_NEAR(j, 100 * 256, 2);
}

TEST(Intensity, BehindOrGrazingGivesAmbientOnly) {
    const LightTerms t = example_terms({0, 0, q16(10)});
    EXPECT_EQ(intensity_q8(t, Vec3q14{0, 0, -16384}, {0, 0, 0}), 50 * 256);     // L.N = -1
    EXPECT_EQ(intensity_q8(t, Vec3q14{16384, 0, 0}, {0, 0, 0}), 50 * 256);      // L.N = 0
    EXPECT_EQ(intensity_q8(t, Vec3q14{0, 14188, -8192}, {0, 0, 0}), 50 * 256);  // L.N = -0.5
    // The light below the surface's plane, seen from a point on it.
    EXPECT_EQ(intensity_q8(example_terms({q16(3), q16(1), -q16(1)}), kUp, {0, 0, 0}), 50 * 256);
}

TEST(Intensity, LightAtThePointGivesAmbientOnly) {
    const Vec3q16 point{q16(2), -q16(3), kOneQ16 / 3};
    EXPECT_EQ(intensity_q8(example_terms(point), kUp, point), 50 * 256);
    EXPECT_EQ(intensity_q8(example_terms(point), Vec3q14{0, 0, -16384}, point), 50 * 256);
}

TEST(Intensity, ZeroNormalGivesAmbientOnly) {
    EXPECT_EQ(intensity_q8(example_terms({0, 0, q16(10)}), Vec3q14{0, 0, 0}, {0, 0, 0}), 50 * 256);
    EXPECT_EQ(intensity_q8(example_terms({q16(1), q16(1), q16(1)}), Vec3q14{0, 0, 0}, {0, 0, 0}), 50 * 256);
}

TEST(Intensity, RandomCasesAgainstDoubleFormula) {
    std::mt19937_64 rng(67);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    int failures = 0;
    double worst = 0;
    for (int i = 0; i < 200000; ++i) {
        // A random unit normal, rounded to Q1.14 (and the rounded vector is the input).
        double nx = uniform(rng), ny = uniform(rng), nz = uniform(rng);
        const double nl = std::sqrt(nx * nx + ny * ny + nz * nz);
        if (nl < 1e-3) continue;
        const Vec3q14 n{static_cast<std::int16_t>(std::lround(nx / nl * 16384)),
                        static_cast<std::int16_t>(std::lround(ny / nl * 16384)),
                        static_cast<std::int16_t>(std::lround(nz / nl * 16384))};
        // A point in the work space, the light anywhere within 1024 units.
        const auto q16_of = [&](double scale) {
            return static_cast<std::int32_t>(std::lround(uniform(rng) * scale * 65536));
        };
        const Vec3q16 point{q16_of(1), q16_of(1), q16_of(1)};
        const double light_scale = (i % 3 == 0) ? 1024.0 : ((i % 3 == 1) ? 4.0 : 0.01);
        const Vec3q16 light{q16_of(light_scale), q16_of(light_scale), q16_of(light_scale)};
        const std::int32_t ia = static_cast<std::int32_t>(rng() % 256), ii = static_cast<std::int32_t>(rng() % 256);
        const std::int32_t ka = static_cast<std::int32_t>(rng() % 32769), kd = static_cast<std::int32_t>(rng() % 32769);
        const LightTerms terms = terms_of(lighting(light, ia, ka, ii, kd));
        const std::uint16_t got = intensity_q8(terms, n, point);

        const double dx = light.x - point.x, dy = light.y - point.y, dz = light.z - point.z;
        const double dl = std::sqrt(dx * dx + dy * dy + dz * dz);
        const double cos_ln = dl == 0 ? 0 : (dx * n.x + dy * n.y + dz * n.z) / dl / 16384.0;
        const double ambient = std::round(ia * static_cast<double>(ka) / 128.0);
        const double diffuse = std::round(ii * static_cast<double>(kd) / 128.0);
        const double expected = std::min(65280.0, ambient + diffuse * std::max(0.0, cos_ln));
        const double tolerance = diffuse * std::sqrt(3.0) * (std::ldexp(1.0, -14) + std::ldexp(1.0, -28)) + 0.5 + 1e-9;
        const double error = std::fabs(got - expected);
        worst = std::max(worst, error);
        if (error > tolerance && ++failures <= 5) {
            ADD_FAILURE() << "case " << i << ": got " << got << ", expected " << expected << " +- " << tolerance;
        }
    }
    EXPECT_EQ(failures, 0);
    ::testing::Test::RecordProperty("worst_error_raw_q8", std::to_string(worst));
}

TEST(LevelOf, ByHand) {
    EXPECT_EQ(level_of(0), 0);
    EXPECT_EQ(level_of(0x7F), 0);   // 0.496
    EXPECT_EQ(level_of(0x80), 1);   // 0.5 -> 1
    EXPECT_EQ(level_of(0x17F), 1);  // 1.496
    EXPECT_EQ(level_of(0x180), 2);  // 1.5
    EXPECT_EQ(level_of(150 * 256), 150);
    EXPECT_EQ(level_of(0xFF00), 255);
    EXPECT_EQ(level_of(0xFF7F), 255);  // 255.496
    EXPECT_EQ(level_of(0xFF80), 255);  // 255.5 would round to 256: clamped to the top level
    EXPECT_EQ(level_of(0xFFFF), 255);
}

TEST(LevelOf, EveryValue) {
    int failures = 0;
    for (std::uint32_t v = 0; v <= 0xFFFF; ++v) {
        const double expected = std::min(255.0, std::floor(v / 256.0 + 0.5));
        if (level_of(static_cast<std::uint16_t>(v)) != static_cast<std::uint8_t>(expected)) ++failures;
    }
    EXPECT_EQ(failures, 0);
}

}  // namespace
}  // namespace fxr

namespace fxr {
namespace {

TEST(PerChannel, OneValueStandsForEveryChannel) {
    Lighting lit;
    lit.specular_k = 0.4_q15;
    EXPECT_EQ(lit.specular_k, same_k(0.4_q15));
    lit.ambient_level = 120;
    EXPECT_EQ(lit.ambient_level, same_level(120));
    EXPECT_EQ(point_light({1_q16, 2_q16, 3_q16}, 120).level, same_level(120));
    EXPECT_EQ(directional_light({0_q16, 1_q16, 0_q16}, 7).level, same_level(7));
    // Each channel its own, indexed as an array; the form `fxr bake` writes.
    constexpr ChannelK baked{{{32768}, {16384}, {0}}};
    EXPECT_EQ(baked[1], 0.5_q15);
    EXPECT_EQ(baked[2].raw, 0);
    const ChannelLevels orange{255, 128, 0};
    std::int32_t sum = 0;
    for (const std::int32_t level : orange) sum += level;
    EXPECT_EQ(sum, 383);
    EXPECT_EQ(ChannelLevels::size(), 3u);
}

}  // namespace
}  // namespace fxr
