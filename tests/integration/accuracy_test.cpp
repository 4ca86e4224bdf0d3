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
#include "file_io.hpp"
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
    test::load_body(name, core);
    const auto text = read_file(test::model_path(name));
    ASSERT_TRUE(text) << text.error();
    ReferenceBody reference;
    const auto loaded = load_reference_body(*text, name, reference);
    ASSERT_TRUE(loaded) << loaded.error();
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
        if (mode == ShadeMode::wire) {
            // A line one pixel over (an end point on the other side of a pixel border) is no error
            // of the line. Further off are only the lines of faces seen edge-on, which the two cull
            // decisions may take either way (snowden: 1 pixel).
            EXPECT_LE(static_cast<double>(s.coverage_mismatch_1px), 0.001 * covered) << what;
            continue;
        }
        EXPECT_LE(static_cast<double>(s.coverage_mismatch), test::kMaxCoverageMismatch * covered) << what;
        EXPECT_LE(s.max_abs_err_shading, 3) << what;
        EXPECT_GE(s.within_1_shading, test::kMinShadingWithinOne) << what;
        EXPECT_LE(static_cast<double>(s.face_mismatch), test::kMaxFaceMismatch * covered) << what;
        EXPECT_GE(s.within_565, test::kMinWithinRgb565) << what;
    }
}

// The core's vertex normals (Q1.14, from Q2.30 sums) against the reference's in double.
class VertexNormals : public testing::TestWithParam<const char*> {};

TEST_P(VertexNormals, WithinTwoToTheMinusTwelvePerComponent) {
    LoadedBody core;
    test::load_body(GetParam(), core);
    const auto text = read_file(test::model_path(GetParam()));
    ASSERT_TRUE(text) << text.error();
    ReferenceBody reference;
    const auto loaded = load_reference_body(*text, GetParam(), reference);
    ASSERT_TRUE(loaded) << loaded.error();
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

INSTANTIATE_TEST_SUITE_P(Shipped, VertexNormals, testing::ValuesIn(kModels),
                         [](const testing::TestParamInfo<const char*>& param_info) {
                             std::string name = param_info.param;
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

INSTANTIATE_TEST_SUITE_P(Shipped, Accuracy,
                         testing::Combine(testing::ValuesIn(kModels),
                                          testing::Values(std::pair{240, 240}, std::pair{320, 240})),
                         [](const testing::TestParamInfo<Case>& param_info) {
                             std::string name = std::get<0>(param_info.param);
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name + "_" + std::to_string(std::get<1>(param_info.param).first) + "x" +
                                    std::to_string(std::get<1>(param_info.param).second);
                         });

}  // namespace
}  // namespace fxr::host
