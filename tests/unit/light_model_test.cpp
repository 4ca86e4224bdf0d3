// light.hpp's full model: specular (6.8/6.9), the distance term (6.10), several lights, RGB and the
// range policies. Cases by hand, and random cases against a double evaluation of the same formulas
// with exact unit vectors.
//
// Tolerance of the random cases: L and V are Q1.14 (error below 2^-14 + 2^-28 per component), R
// is formed from L and N, so L.N is off by at most e = sqrt(3) 2^-13 and R.V by at most 4e. A
// term Ii kd L.N is then off by Ii kd e, a term Ii ks (R.V)^n by Ii ks n x^(n-1) 4e with x the
// larger end of R.V's interval, plus power_q30's 2^-20; each term is rounded once (half a raw unit)
// and the distance factor is Q16.16 from a Q16.16 distance (relative 2^-15).

#include <fxr/detail/shade.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include <fxr/detail/normalize.hpp>
#include "light/power.hpp"

namespace fxr {
namespace {
using namespace fxr::detail;  // the core's internals under test

constexpr std::int32_t q16(double units) { return static_cast<std::int32_t>(units * kOneQ16); }
constexpr Vec3q14 kUp{0, 0, 16384};
constexpr std::int32_t kOneK = 32768;

// One point light of level ii at `light`, ambient ia * ka and diffuse kd (raw Q1.15): the lab's model (6.7).
Lighting one_light(Vec3q16 light, std::int32_t ia, std::int32_t ka, std::int32_t ii, std::int32_t kd) {
    return lab_lighting(
        {.light = point_light(light, same_level(ii)), .ambient_level = ia, .ambient_k = Q15{ka}, .diffuse_k = Q15{kd}});
}

// White light at level ii from `light`, ka = 0, kd, ks, n.
Lighting single(Vec3q16 light, std::int32_t ii, std::int32_t kd, std::int32_t ks, std::int32_t n) {
    Lighting l = one_light(light, 0, 0, ii, kd);
    l.specular_k = same_k(Q15{ks});
    l.shininess = n;
    return l;
}

TEST(LightModel, HeadOnHighlightIsKsTimesIi) {
    // N = L = V = +z: R = N, R.V = 1, so I = Ii (kd + ks) for every n.
    const Vec3q16 eye{0, 0, q16(3)};
    for (const std::int32_t n : {0, 1, 8, 128, 1024}) {
        const LightTerms t = light_terms(single({0, 0, q16(10)}, 200, kOneK / 4, kOneK / 2, n), eye, {0, 0, 0});
        EXPECT_EQ(shade_q8(t, kUp, {0, 0, 0}).q8[0], 150 * 256) << "n = " << n;
    }
}

TEST(LightModel, HighlightFallsOffWithTheAngleToTheEye) {
    // L = +z, N = +z: R = +z. The eye 60 degrees off R: R.V = 1/2, so the highlight is ks Ii 2^-n.
    const Vec3q16 eye{q16(2 * std::sqrt(3.0)), 0, q16(2)};
    for (const std::int32_t n : {1, 2, 4, 8}) {
        const LightTerms t = light_terms(single({0, 0, q16(10)}, 256 - 1, 0, kOneK, n), eye, {0, 0, 0});
        EXPECT_NEAR(shade_q8(t, kUp, {0, 0, 0}).q8[0], 255 * 256 / std::pow(2.0, n), 2.0 + 255 * 256 * n * 4e-4) << n;
    }
}

TEST(LightModel, NoHighlightFromALightBehindTheSurface) {
    const LightTerms t = light_terms(single({0, 0, -q16(10)}, 255, kOneK, kOneK, 1), {0, 0, q16(3)}, {0, 0, 0});
    EXPECT_EQ(shade_q8(t, kUp, {0, 0, 0}).q8[0], 0);
}

TEST(LightModel, DistanceFactorIsOneAtTheViewPointAndHalvesAtTwiceTheDistancePlusK) {
    // r0 = |O - G| = 3, k = 1: f(r) = 4 / (r + 1). At G f = 1; at r = 7 f = 1/2.
    Lighting l = single({0, 0, q16(100)}, 200, kOneK, 0, 1);
    const LightTerms without = light_terms(l, {0, 0, q16(3)}, {0, 0, 0});
    l.distance_k = Q16{q16(1)};
    const LightTerms with = light_terms(l, {0, 0, q16(3)}, {0, 0, 0});
    EXPECT_EQ(shade_q8(with, kUp, {0, 0, 0}).q8[0], shade_q8(without, kUp, {0, 0, 0}).q8[0]);
    EXPECT_NEAR(shade_q8(with, kUp, {0, 0, -q16(4)}).q8[0], 100 * 256, 1);
    // Nearer than G: brighter, up to kMaxDistanceFactor.
    EXPECT_NEAR(shade_q8(with, kUp, {0, 0, q16(2)}).q8[0], 400 * 256, 1);  // r = 1: f = 2
    l.distance_k = Q16{0};
    const LightTerms no_k = light_terms(l, {0, 0, q16(3)}, {0, 0, 0});
    EXPECT_EQ(shade_q8(no_k, kUp, {0, 0, q16(3)}).q8[0], 200 * 256 * kMaxDistanceFactor);  // r = 0: saturated factor
}

TEST(LightModel, LightsAddAndChannelsAreIndependent) {
    Lighting l = one_light({0, 0, q16(10)}, 10, kOneK, 0, kOneK);
    l.rgb = true;
    l.ambient_level = {10, 20, 30};
    l.light_count = kMaxLights;
    for (int i = 0; i < kMaxLights; ++i) {
        l.lights[static_cast<std::size_t>(i)] = {i % 2 == 1 ? LightSource::Kind::directional : LightSource::Kind::point,
                                                 {0, 0, q16(10 + i)},
                                                 {i, 2 * i, 3 * i}};
    }
    const LightTerms t = light_terms(l, {0, 0, q16(3)}, {0, 0, 0});
    const Shade s = shade_q8(t, kUp, {0, 0, 0});
    // Every light head-on: ambient + sum of i = 28, times 1, 2, 3.
    EXPECT_EQ(s.q8[0], (10 + 28) * 256);
    EXPECT_EQ(s.q8[1], (20 + 56) * 256);
    EXPECT_EQ(s.q8[2], (30 + 84) * 256);
    // One channel: channel 0 only, the others untouched.
    l.rgb = false;
    const Shade mono = shade_q8(light_terms(l, {0, 0, q16(3)}, {0, 0, 0}), kUp, {0, 0, 0});
    EXPECT_EQ(mono.q8[0], (10 + 28) * 256);
    // No lights: ambient alone.
    l.light_count = 0;
    EXPECT_EQ(shade_q8(light_terms(l, {0, 0, q16(3)}, {0, 0, 0}), kUp, {0, 0, 0}).q8[0], 10 * 256);
}

TEST(LightModel, RangePolicies) {
    EXPECT_EQ(range_scale_q16(RangePolicy::clamp, 4 * 0xFFFF), kOneQ16);
    EXPECT_EQ(range_scale_q16(RangePolicy::frame_max, 255 * 256), kOneQ16);  // within range: unchanged
    EXPECT_EQ(range_scale_q16(RangePolicy::frame_max, 2 * 255 * 256), kOneQ16 / 2);
    // The peak maps to level 255, half the peak to half of it.
    const std::int32_t scale = range_scale_q16(RangePolicy::frame_max, 3 * 0xFFFF + 7);
    EXPECT_NEAR(ranged_q8(3 * 0xFFFF + 7, scale), 255 * 256, 2);  // both roundings down
    EXPECT_EQ(level_of(ranged_q8(3 * 0xFFFF + 7, scale)), 255);
    EXPECT_NEAR(ranged_q8((3 * 0xFFFF + 7) / 2, scale), 255 * 128, 1);
    // Clamp saturates.
    EXPECT_EQ(ranged_q8(0x10000, kOneQ16), 0xFF00);  // level 255 exactly
    EXPECT_EQ(ranged_q8(0xFF01, kOneQ16), 0xFF00);
    EXPECT_EQ(ranged_q8(0x1234, kOneQ16), 0x1234);
}

TEST(LightModel, OutOfRangeValuesAreRejected) {
    const Lighting good = single({0, 0, q16(10)}, 255, kOneK, kOneK, 1024);
    EXPECT_TRUE(lighting_in_range(good));
    Lighting l = good;
    l.shininess = kMaxShininess + 1;
    EXPECT_FALSE(lighting_in_range(l));
    l = good;
    l.light_count = kMaxLights + 1;
    EXPECT_FALSE(lighting_in_range(l));
    l = good;
    l.specular_k[2] = Q15{kOneK + 1};
    EXPECT_FALSE(lighting_in_range(l));
    l = good;
    l.lights[0].level[1] = 256;
    EXPECT_FALSE(lighting_in_range(l));
    l = good;
    l.distance_k = Q16{-2};
    EXPECT_FALSE(lighting_in_range(l));
    l = good;
    l.lights[0].position.x = kMaxSceneQ16 + 1;
    EXPECT_FALSE(lighting_in_range(l));
    l.light_count = 0;  // an unused light's values do not matter
    EXPECT_TRUE(lighting_in_range(l));
}

struct D3 {
    double x, y, z;
};
double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 unit(D3 v) {
    const double l = std::sqrt(dot(v, v));
    return l == 0 ? D3{0, 0, 0} : D3{v.x / l, v.y / l, v.z / l};
}
D3 of(const Vec3q16& v) { return {v.x / 65536.0, v.y / 65536.0, v.z / 65536.0}; }

TEST(LightModel, RandomCasesAgainstDoubleFormula) {
    std::mt19937_64 rng(6809);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    const auto q16_of = [&](double scale) {
        return static_cast<std::int32_t>(std::lround(uniform(rng) * scale * 65536));
    };
    const auto point_of = [&](double scale) { return Vec3q16{q16_of(scale), q16_of(scale), q16_of(scale)}; };
    int failures = 0;
    for (int i = 0; i < 40000; ++i) {
        const D3 nd = unit({uniform(rng), uniform(rng), uniform(rng)});
        const Vec3q14 n{static_cast<std::int16_t>(std::lround(nd.x * 16384)),
                        static_cast<std::int16_t>(std::lround(nd.y * 16384)),
                        static_cast<std::int16_t>(std::lround(nd.z * 16384))};
        Lighting l = single({0, 0, 0}, 0, static_cast<std::int32_t>(rng() % 32769),
                            static_cast<std::int32_t>(rng() % 32769),
                            static_cast<std::int32_t>(rng() % (kMaxShininess + 1)));
        l.rgb = i % 2 == 0;
        l.light_count = 1 + static_cast<std::int32_t>(rng() % 4);
        for (int k = 0; k < l.light_count; ++k) {
            LightSource& s = l.lights[static_cast<std::size_t>(k)];
            s.kind = rng() % 3 == 0 ? LightSource::Kind::directional : LightSource::Kind::point;
            s.position = point_of(s.kind == LightSource::Kind::directional ? 1.0 : 6.0);
            s.level = {static_cast<std::int32_t>(rng() % 256), static_cast<std::int32_t>(rng() % 256),
                       static_cast<std::int32_t>(rng() % 256)};
        }
        if (i % 3 == 0) l.distance_k = Q16{static_cast<std::int32_t>(rng() % (4 * 65536))};
        const Vec3q16 eye = point_of(5.0), target = point_of(0.5), point = point_of(1.0);
        const LightTerms terms = light_terms(l, eye, target);
        const Shade got = shade_q8(terms, n, point);

        const D3 nn = of({n.x * 4, n.y * 4, n.z * 4});  // Q1.14 -> Q16.16 scale
        const D3 p = of(point), o = of(eye);
        const D3 v = unit({o.x - p.x, o.y - p.y, o.z - p.z});
        const double r = std::sqrt(dot({o.x - p.x, o.y - p.y, o.z - p.z}, {o.x - p.x, o.y - p.y, o.z - p.z}));
        const D3 og{o.x - of(target).x, o.y - of(target).y, o.z - of(target).z};
        const double k = (l.distance_k ? l.distance_k->raw : 0) / 65536.0;
        const double f = !l.distance_k ? 1.0
                                       : std::min<double>(kMaxDistanceFactor, (std::sqrt(dot(og, og)) + k) / (r + k));
        const double e = std::sqrt(3.0) * std::ldexp(1.0, -13);
        for (std::size_t c = 0; c < (l.rgb ? 3u : 1u); ++c) {
            double expected = 0, tolerance = 0.5;
            for (int m = 0; m < l.light_count; ++m) {
                const LightSource& s = l.lights[static_cast<std::size_t>(m)];
                const D3 to = of(s.position);
                const D3 ld = s.kind == LightSource::Kind::directional ? unit(to)
                                                                       : unit({to.x - p.x, to.y - p.y, to.z - p.z});
                const double ln = dot(ld, nn);
                const double ii_kd = std::round(s.level[c] * l.diffuse_k[c].raw / 128.0);
                const double ii_ks = std::round(s.level[c] * l.specular_k[c].raw / 128.0);
                const double step = (ii_kd + ii_ks) * f * 2 * e + 2;  // a light near the edge L.N = 0 may be in or out
                tolerance += std::fabs(ln) < 2 * e ? step : 1.5;
                if (ln <= 0) continue;
                const D3 rd{2 * ln * nn.x - ld.x, 2 * ln * nn.y - ld.y, 2 * ln * nn.z - ld.z};
                const double rv = std::max(0.0, dot(rd, v));
                const double high = std::min(1.0, rv + 4 * e);
                const double sensitivity = l.shininess == 0 ? 0 : l.shininess * std::pow(high, l.shininess - 1);
                expected += f * (ii_kd * ln + ii_ks * std::pow(rv, l.shininess));
                tolerance += f * (ii_kd * e + ii_ks * (sensitivity * 4 * e + std::ldexp(1.0, -20))) +
                             (ii_kd + ii_ks) * f * std::ldexp(1.0, -14);
            }
            const double error = std::fabs(got.q8[c] - expected);
            if (error > tolerance && ++failures <= 5) {
                ADD_FAILURE() << "case " << i << " channel " << c << ": got " << got.q8[c] << ", expected " << expected
                              << " +- " << tolerance << " (n = " << l.shininess << ")";
            }
        }
    }
    EXPECT_EQ(failures, 0);
}

// shade_q8's inline path (directional lights, one channel, diffuse only) against the general
// model: the same values for unit normals of every direction, normals off unit length (up to the
// whole Q1.14 range, where L.N leaves the 32-bit split) and zero ones, one to kMaxLights lights.
TEST(LightModel, DirectionalDiffusePathMatchesGeneralModel) {
    std::mt19937_64 rng(2718);
    std::uniform_int_distribution<int> component(-16384, 16384), any(-32768, 32767), level(0, 255), k(0, kOneK);
    const auto random_unit = [&] {
        for (;;) {
            const Vec3q16 v{component(rng), component(rng), component(rng)};
            if (v.x != 0 || v.y != 0 || v.z != 0) return normalize_q14(widen(v));
        }
    };
    int fast_cases = 0;
    for (int i = 0; i < 20000; ++i) {
        Lighting l = lab_lighting({.light = directional_light({0, 0, 65536}, same_level(level(rng))),
                                   .ambient_level = level(rng),
                                   .ambient_k = Q15{k(rng)},
                                   .diffuse_k = Q15{k(rng)}});
        l.light_count = 1 + static_cast<std::int32_t>(rng() % kMaxLights);
        for (int m = 0; m < l.light_count; ++m) {
            LightSource& s = l.lights[static_cast<std::size_t>(m)];
            s.kind = LightSource::Kind::directional;
            s.level = same_level(level(rng));
            const Vec3q14 towards = random_unit();
            s.position = {towards.x * 4, towards.y * 4, towards.z * 4};
        }
        ASSERT_TRUE(lighting_in_range(l));
        const LightTerms terms = light_terms(l, {0, 0, q16(3)}, {0, 0, 0});
        ASSERT_TRUE(terms.directional_diffuse) << i;
        for (int j = 0; j < 10; ++j) {
            const Vec3q14 n = j == 0 ? Vec3q14{0, 0, 0}
                              : j == 1
                                  ? Vec3q14{static_cast<std::int16_t>(any(rng)), static_cast<std::int16_t>(any(rng)),
                                            static_cast<std::int16_t>(any(rng))}
                                  : random_unit();
            const Vec3q16 point{component(rng) * 64, component(rng) * 64, component(rng) * 64};
            const Shade fast = shade_q8(terms, n, point), general = shade_q8_general(terms, n, point);
            ASSERT_EQ(fast.q8, general.q8) << "case " << i << " normal " << n.x << " " << n.y << " " << n.z;
            ++fast_cases;
        }
    }
    EXPECT_EQ(fast_cases, 200000);
    // Any point light, a second channel or a specular or distance term: the general model.
    Lighting point = one_light({0, 0, q16(5)}, 10, kOneK, 200, kOneK);
    EXPECT_FALSE(light_terms(point, {0, 0, q16(3)}, {0, 0, 0}).directional_diffuse);
    Lighting rgb = lab_lighting({.light = directional_light({0, 0, 65536})});
    rgb.rgb = true;
    EXPECT_FALSE(light_terms(rgb, {0, 0, q16(3)}, {0, 0, 0}).directional_diffuse);
    Lighting shiny = lab_lighting({.light = directional_light({0, 0, 65536})});
    shiny.specular_k = same_k(Q15{100});
    EXPECT_FALSE(light_terms(shiny, {0, 0, q16(3)}, {0, 0, 0}).directional_diffuse);
    Lighting far = lab_lighting({.light = directional_light({0, 0, 65536})});
    far.distance_k = Q16{65536};
    EXPECT_FALSE(light_terms(far, {0, 0, q16(3)}, {0, 0, 0}).directional_diffuse);
}

}  // namespace
}  // namespace fxr
