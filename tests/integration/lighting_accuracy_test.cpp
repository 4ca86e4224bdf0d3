// The integer core against the float reference for the lighting beyond the lab's minimum (issue 5):
// the specular term (6.8/6.9) over the range of n, the distance term (6.10), four RGB lights under
// both range policies, Phong shading (6.5) under point and directional lights, perspective-correct
// interpolation on and off, and Phong with the eye inside the body (near-plane clipping), on bunny and teddy at 240x240, each over 16
// eyes orbiting the body (fxr compare --grid 16; the clipped case from one eye).
//
// The bounds are accuracy_test.cpp's (coverage, pixels that show another face, the shading of the
// pixels that show the same face without faces thinner than half a pixel and pixels lit at a
// terminator, RGB565) plus a mean of that shading error, except where a case states its own, with
// the measured figures beside it.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "accuracy_bounds.hpp"
#include "compare_command.hpp"
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include "reference_bodies.hpp"
#include "test_bodies.hpp"
#include "test_scenes.hpp"

namespace fxr::host {
namespace {

using test::k15;
using test::q16;

// The default light (-2, 4, 5), white, with a highlight: Ia ka 255 * 0.12, kd 0.5, ks 0.4, so that
// the three terms reach 260 together. (Not ka = 0.1: Ia ka = 25.502 is 25.500 in Q8.8, a tie of
// the rounding to levels, which the slightest error of either side turns into a level.)
Lighting specular(int n) {
    Lighting lighting = Scene{}.lighting;
    lighting.ambient_k = k15(0.12, 0.12, 0.12);
    lighting.diffuse_k = k15(0.5, 0.5, 0.5);
    lighting.specular_k = k15(0.4, 0.4, 0.4);
    lighting.shininess = n;
    return lighting;
}

// (6.10) with k in scene units on the default light with a highlight (n = 16).
Lighting distance(double k) {
    Lighting lighting = specular(16);
    lighting.distance_k = Q16{static_cast<std::int32_t>(std::lround(k * kOneQ16))};
    return lighting;
}

// Four coloured lights, two point and two directional, whose sum exceeds 255 on parts of the body.
Lighting four_lights(RangePolicy range) {
    Lighting lighting = Scene{}.lighting;
    lighting.rgb = true;
    lighting.range = range;
    lighting.ambient_level = {255, 255, 255};
    lighting.ambient_k = k15(0.15, 0.12, 0.2);
    lighting.diffuse_k = k15(0.6, 0.5, 0.55);
    lighting.specular_k = k15(0.35, 0.35, 0.35);
    lighting.shininess = 24;
    test::four_coloured_lights(lighting);
    return lighting;
}

// Directional lights with diffuse terms only, the bench scene's kind: Phong's own pixel path
// (directional_phong.hpp). One white sun from (1, 1, 1) (ka 0.12 as above: 0.3, the bench's,
// is 76.496 in Q8.8 against the reference's tie 76.5); or two coloured suns whose sum exceeds 255.
Lighting sun() {
    Lighting lighting = Scene{}.lighting;
    lighting.ambient_k = k15(0.12, 0.12, 0.12);
    lighting.diffuse_k = k15(0.7, 0.7, 0.7);
    lighting.lights[0] = directional_light(q16(1, 1, 1));
    return lighting;
}
Lighting two_suns(RangePolicy range) {
    Lighting lighting = sun();
    lighting.rgb = true;
    lighting.range = range;
    lighting.diffuse_k = k15(0.8, 0.7, 0.75);
    lighting.lights[0] = directional_light(q16(1, 1, 1), {255, 140, 60});
    lighting.lights[1] = directional_light(q16(-1, 0.5, 2), {90, 200, 255});
    lighting.light_count = 2;
    return lighting;
}

// Shading bounds on the pixels that show the same face in both, thin faces and pixels lit at a
// terminator left out (compare_command.hpp). The mean catches a bias of the rounding, which
// within_1 lets through: measured at most 0.03 in every case without a bound of its own.
struct Bounds {
    int max_abs_err_shading = 3;
    double within_1_shading = 0.999;
    double mean_abs_err_shading = 0.05;
};

struct LightingCase {
    std::string name;
    ShadeMode mode;
    Lighting lighting;
    bool perspective_correct = false;
    Bounds bounds{};
    bool inside = false;  // the eye inside the body, looking along +z (one position, cull none)
};

std::vector<LightingCase> cases() {
    std::vector<LightingCase> all;
    // n = 1024: the core's R.V, from unit vectors of Q1.14, is off by up to about d = 1.2e-4, and
    // x^n changes by n x^(n-1) d, so the highlight (ks Ii = 102) by up to 102 * 1024 * d = 12.5
    // levels where R.V is near 1. Measured: at most 8 levels, 99.72 % within one (teddy, Gouraud).
    const Bounds sharpest{12, 0.995, 0.05};
    for (const int n : {1, 8, 32, 128, 1024}) {
        for (const ShadeMode mode : {ShadeMode::gouraud, ShadeMode::phong}) {
            all.push_back({"specular_n" + std::to_string(n) + (mode == ShadeMode::phong ? "_phong" : "_gouraud"), mode,
                           specular(n), false, n == 1024 ? sharpest : Bounds{}});
        }
    }
    all.push_back({"specular_n32_flat", ShadeMode::flat, specular(32)});
    // frame_max scales every level by 255 / peak, the peak a highlight whose value the core has
    // within about 0.1 % (the peak's own error, see n = 1024): levels near ties of the rounding
    // move by one. Measured: mean up to 0.32 (teddy, four lights, flat), within one everywhere.
    const Bounds scaled{3, 0.999, 0.4};
    Lighting frame_max = specular(8);  // kd 0.8: the peak exceeds 255 (0.12 + 0.8 + 0.4)
    frame_max.diffuse_k = k15(0.8, 0.8, 0.8);
    frame_max.range = RangePolicy::frame_max;
    all.push_back({"specular_n8_frame_max_gouraud", ShadeMode::gouraud, frame_max, false, scaled});
    all.push_back({"specular_n8_frame_max_phong", ShadeMode::phong, frame_max, false, scaled});
    for (const auto& [k, name] : {std::pair{0.0, "k0"}, std::pair{1.0, "k1"}}) {
        all.push_back({std::string("distance_") + name + "_flat", ShadeMode::flat, distance(k)});
        all.push_back({std::string("distance_") + name + "_gouraud", ShadeMode::gouraud, distance(k)});
        all.push_back({std::string("distance_") + name + "_phong", ShadeMode::phong, distance(k)});
    }
    for (const RangePolicy range : {RangePolicy::clamp, RangePolicy::frame_max}) {
        const std::string policy = range == RangePolicy::clamp ? "clamp" : "frame_max";
        const Bounds bounds = range == RangePolicy::clamp ? Bounds{} : scaled;
        all.push_back({"rgb4_" + policy + "_flat", ShadeMode::flat, four_lights(range), false, bounds});
        all.push_back({"rgb4_" + policy + "_gouraud", ShadeMode::gouraud, four_lights(range), false, bounds});
        all.push_back({"rgb4_" + policy + "_phong", ShadeMode::phong, four_lights(range), false, bounds});
    }
    all.push_back({"perspective_specular_n32_gouraud", ShadeMode::gouraud, specular(32), true});
    all.push_back({"perspective_specular_n32_phong", ShadeMode::phong, specular(32), true});
    all.push_back({"perspective_rgb4_clamp_gouraud", ShadeMode::gouraud, four_lights(RangePolicy::clamp), true});
    all.push_back({"perspective_rgb4_clamp_phong", ShadeMode::phong, four_lights(RangePolicy::clamp), true});
    all.push_back({"sun_phong", ShadeMode::phong, sun()});
    all.push_back(
        {"rgb_suns_frame_max_phong_perspective", ShadeMode::phong, two_suns(RangePolicy::frame_max), true, scaled});
    all.push_back({"inside_specular_n32_phong", ShadeMode::phong, specular(32), false, {}, true});
    all.push_back(
        {"inside_rgb4_clamp_phong_perspective", ShadeMode::phong, four_lights(RangePolicy::clamp), true, {}, true});
    return all;
}

void PrintTo(const LightingCase& c, std::ostream* os) { *os << c.name; }

using Param = std::tuple<const char*, LightingCase>;

class LightingAccuracy : public testing::TestWithParam<Param> {};

TEST_P(LightingAccuracy, WithinBounds) {
    const auto& [model, c] = GetParam();
    LoadedBody core;
    ReferenceBody reference;
    ASSERT_NO_FATAL_FAILURE(test::load_both(model, core, reference));
    CompareOptions options;
    options.render.scene.mode = c.mode;
    options.render.scene.lighting = c.lighting;
    options.render.scene.perspective_correct = c.perspective_correct;
    options.grid = 16;
    if (c.inside) {
        options.render.scene.camera.eye = q16(0, 0, 0.1);
        options.render.scene.camera.target = q16(0, 0, 1);
        options.render.scene.cull = CullMode::none;
        options.grid = 0;
    }
    CompareSummary s;
    ASSERT_TRUE(run_comparison(core, reference, options, s));
    const std::string what = std::string(model) + " " + c.name;
    const double covered = static_cast<double>(s.covered_int);
    std::cout << what << ": covered " << s.covered_int << ", coverage mismatch " << s.coverage_mismatch
              << ", face mismatch " << s.face_mismatch << " (" << 100 * static_cast<double>(s.face_mismatch) / covered
              << " %), shading max " << s.max_abs_err_shading << " within_1 " << s.within_1_shading << " mean "
              << s.mean_abs_err_shading << ", all pixels max " << s.max_abs_err << " within_1 " << s.within_1
              << " mean " << s.mean_abs_err << ", within_565 " << s.within_565;
    if (s.channels > 1) {
        for (const CompareSummary::Channel& channel : s.channel) {
            std::cout << " | max " << channel.max_abs_err_shading << " within_1 " << channel.within_1_shading
                      << " mean " << channel.mean_abs_err_shading;
        }
    }
    std::cout << "\n";
    EXPECT_EQ(s.channels, c.lighting.rgb ? 3 : 1) << what;
    EXPECT_GT(s.covered_int, 1000u) << what;
    // From inside, a vertex a few 1/64 unit from the eye moves by pixels for 2^-16 of view space,
    // in both renderers alike (as in clip_test.cpp).
    if (!c.inside) {
        EXPECT_LE(s.vertex_err_px, 1.0 / 64) << what;
    }
    EXPECT_LE(static_cast<double>(s.coverage_mismatch), test::kMaxCoverageMismatch * covered) << what;
    EXPECT_LE(static_cast<double>(s.face_mismatch), test::kMaxFaceMismatch * covered) << what;
    EXPECT_LE(s.max_abs_err_shading, c.bounds.max_abs_err_shading) << what;
    EXPECT_GE(s.within_1_shading, c.bounds.within_1_shading) << what;
    EXPECT_LE(s.mean_abs_err_shading, c.bounds.mean_abs_err_shading) << what;
    EXPECT_GE(s.within_565, test::kMinWithinRgb565) << what;
}

INSTANTIATE_TEST_SUITE_P(Lighting, LightingAccuracy,
                         testing::Combine(testing::Values("real/bunny.obj", "fer/teddy.obj"),
                                          testing::ValuesIn(cases())),
                         [](const testing::TestParamInfo<Param>& param_info) {
                             return test::test_name_of(std::get<0>(param_info.param)) + "_" +
                                    std::get<1>(param_info.param).name;
                         });

// Open parts drawn from both sides (Body::two_sided): the course's teapot is 19 open patches, seen
// from behind through the spout, under the lid and from below, lit with the normals turned.
std::vector<LightingCase> two_sided_cases() {
    std::vector<LightingCase> chosen;
    for (const LightingCase& c : cases()) {
        for (const char* name : {"specular_n32_flat", "specular_n32_gouraud", "specular_n32_phong", "rgb4_clamp_phong",
                                 "perspective_specular_n32_phong"}) {
            if (c.name == name) chosen.push_back(c);
        }
    }
    return chosen;
}

INSTANTIATE_TEST_SUITE_P(TwoSided, LightingAccuracy,
                         testing::Combine(testing::Values("fer/teapot.obj"), testing::ValuesIn(two_sided_cases())),
                         [](const testing::TestParamInfo<Param>& param_info) {
                             return "teapot_" + std::get<1>(param_info.param).name;
                         });

}  // namespace
}  // namespace fxr::host
