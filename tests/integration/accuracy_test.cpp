// The integer core against the float reference on every shipped body, all three modes, 240x240
// and 320x240, each over 16 eyes orbiting the body (fxr compare --grid 16): the accuracy bounds.
//
// Per pixel the bounds are on what the core controls: coverage; the shading of pixels that show
// the same face in both renderers, left aside faces thinner than half a pixel (whose interpolated
// levels change by their whole range within a fraction of a pixel); and, by count, the pixels that
// show another face because an edge or a depth order fell the other way by less than the rounding.
// docs/accuracy.md (docs/make_accuracy.sh) tabulates every figure, the all-pixel ones included.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "accuracy_bounds.hpp"
#include "compare_command.hpp"
#include "reference_bodies.hpp"
#include "test_bodies.hpp"

namespace fxr::host {
namespace {

constexpr const char* kModels[] = {"fer/all.obj",      "fer/bird.obj",    "fer/bull.obj",        "fer/dragon.obj",
                                   "fer/frog.obj",     "fer/kocka.obj",   "fer/porsche.obj",     "fer/skull.obj",
                                   "fer/teapot.obj",   "fer/teddy.obj",   "fer/tetrahedron.obj", "fer/tsd00.obj",
                                   "real/bunny.obj",   "real/cow.obj",    "real/cube.obj",       "real/icosahedron.obj",
                                   "real/snowden.obj", "real/spider.obj", "real/teapot.obj"};

using Case = std::tuple<const char*, std::pair<int, int>>;

class Accuracy : public testing::TestWithParam<Case> {};

TEST_P(Accuracy, WithinBoundsOverSixteenEyes) {
    const auto& [name, size] = GetParam();
    LoadedBody core;
    ReferenceBody reference;
    ASSERT_NO_FATAL_FAILURE(test::load_both(name, core, reference));
    for (const ShadeMode mode : {ShadeMode::flat, ShadeMode::gouraud, ShadeMode::wire}) {
        CompareOptions options;
        options.render.width = size.first;
        options.render.height = size.second;
        options.render.scene.mode = mode;
        // The view these bounds and docs/accuracy.md's figures were measured in: the eye at (1,1,3)
        // and the lab exercise's square [-1.5, 1.5]^2 (nearer, and the bodies larger than the
        // default view's: finer depth steps, more pixels).
        options.render.scene.camera.eye = {1_q16, 1_q16, 3_q16};
        options.render.scene.camera.projection = Projection::lab();
        options.grid = 16;
        CompareSummary s;
        ASSERT_TRUE(run_comparison(core, reference, options, s));
        const std::string what = std::string(name) + " " + std::to_string(size.first) + "x" +
                                 std::to_string(size.second) +
                                 (mode == ShadeMode::flat      ? " flat"
                                  : mode == ShadeMode::gouraud ? " gouraud"
                                                               : " wire");
        const double covered = static_cast<double>(s.covered_int);
        EXPECT_GT(s.covered_int, 100u) << what;
        EXPECT_LE(s.vertex_err_px, 1.0 / 64) << what;
        EXPECT_EQ(s.vertex_drawable_mismatch, 0u) << what;
        test::expect_within_pixel_bounds(s, mode, covered, what);
        if (mode != ShadeMode::wire) {
            EXPECT_GE(s.within_565, test::kMinWithinRgb565) << what;
        }
    }
}

// The core's vertex normals (Q1.14, from Q2.30 sums) against the reference's in double.
class VertexNormals : public testing::TestWithParam<const char*> {};

TEST_P(VertexNormals, WithinTwoToTheMinusTwelvePerComponent) {
    LoadedBody core;
    ReferenceBody reference;
    ASSERT_NO_FATAL_FAILURE(test::load_both(GetParam(), core, reference));
    const auto normals = core.body().vertex_normals;
    ASSERT_EQ(normals.size(), reference.vertex_normals.size());
    double worst = 0;
    for (std::size_t v = 0; v < normals.size(); ++v) {
        const glm::dvec3 n{normals[v].x / 16384.0, normals[v].y / 16384.0, normals[v].z / 16384.0};
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(n[c] - reference.vertex_normals[v][c]));
    }
    RecordProperty("worst_component_error", std::to_string(worst));
    EXPECT_LE(worst, 1.0 / 4096) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Shipped, VertexNormals, testing::ValuesIn(kModels), test::model_test_name);

INSTANTIATE_TEST_SUITE_P(Shipped, Accuracy,
                         testing::Combine(testing::ValuesIn(kModels),
                                          testing::Values(std::pair{240, 240}, std::pair{320, 240})),
                         [](const testing::TestParamInfo<Case>& param_info) {
                             return test::test_name_of(std::get<0>(param_info.param)) + "_" +
                                    std::to_string(std::get<1>(param_info.param).first) + "x" +
                                    std::to_string(std::get<1>(param_info.param).second);
                         });

}  // namespace
}  // namespace fxr::host
