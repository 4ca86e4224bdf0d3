// The float twin (bench/float_renderer.hpp) against the integer core: on the bench's reference scene
// and on the default scene (the lab's camera, a point light), in every mode at both sizes, its frame
// covers the core's pixels but for under 0.5 % and shades the pixels where both show the same face
// within two levels, so that the bench compares the speed of like with like. And its errors.
#include <gtest/gtest.h>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "bench_body.hpp"
#include "compare_command.hpp"
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include "float_target.hpp"

namespace fxr::bench {
namespace {

struct TwinLevels {
    std::vector<std::uint8_t> levels, covered;
    std::vector<std::uint32_t> faces;
    RenderStats stats{};
};

// The twin's levels, with coverage as the core's LevelFrame defines it (compare_command.hpp).
Status render_twin_levels(const BenchBody& body, const host::RenderOptions& options, TwinLevels& out) {
    const std::size_t pixels = static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height);
    out.levels.assign(pixels, 0);
    out.faces.assign(pixels, 0);
    std::vector<std::uint16_t> depth(pixels);
    FloatLevelTarget target{out.levels, out.faces, depth, options.width, options.height};
    target.clear();
    std::vector<FloatScreenVertex> screen(body.vertices());
    std::vector<float> intensity(body.vertices());
    const Status status = render_float(body.twin.view(), options.scene, {screen, intensity}, target, out.stats);
    out.covered.assign(pixels, 0);
    const bool wire = options.scene.mode == ShadeMode::wire;
    for (std::size_t i = 0; i < pixels; ++i) {
        out.covered[i] = (wire ? out.levels[i] != 0 : depth[i] != kFloatDepthFar) ? 1 : 0;
    }
    return status;
}

const BenchBody& body_of(const std::string& name) {
    static std::vector<std::unique_ptr<BenchBody>> cache;
    for (const auto& body : cache) {
        if (body->name == name) return *body;
    }
    auto body = std::make_unique<BenchBody>();
    const auto loaded = load_bench_body(name, FXR_MODELS, *body);
    EXPECT_TRUE(loaded) << loaded.error();
    cache.push_back(std::move(body));
    return *cache.back();
}

struct Scenario {
    const char* body;
    bool bench_scene;  // otherwise the default scene of `fxr render`
};

void PrintTo(const Scenario& scenario, std::ostream* out) {
    *out << scenario.body << (scenario.bench_scene ? ", bench scene" : ", default scene");
}

class TwinAgreement : public testing::TestWithParam<Scenario> {};

TEST_P(TwinAgreement, SameFacesNearlySamePixels) {
    const BenchBody& body = body_of(GetParam().body);
    for (const FrameSize size : kBenchSizes) {
        for (const ShadeMode mode : {ShadeMode::wire, ShadeMode::flat, ShadeMode::gouraud}) {
            host::RenderOptions options;
            if (GetParam().bench_scene) options.apply_bench_preset();
            options.width = size.width;
            options.height = size.height;
            options.scene.mode = mode;
            SCOPED_TRACE(body.name + " " + std::to_string(size.width) + "x" + std::to_string(size.height) + " " +
                         std::string(host::kModeNames[static_cast<int>(mode)]));
            host::LevelFrame core;
            ASSERT_TRUE(host::render_levels(body.core, options, core));
            TwinLevels twin;
            ASSERT_EQ(render_twin_levels(body, options, twin), Status::ok);

            EXPECT_EQ(twin.stats.triangles, core.stats.triangles);
            // The scene test in float and in Q1.14 can differ only on faces seen nearly edge-on.
            const auto drawn_gap = twin.stats.drawn > core.stats.drawn ? twin.stats.drawn - core.stats.drawn
                                                                       : core.stats.drawn - twin.stats.drawn;
            EXPECT_LE(drawn_gap * 200, core.stats.triangles)
                << "drawn " << core.stats.drawn << " vs " << twin.stats.drawn;

            const host::LevelMetrics m = host::compare_levels(options.width, options.height,
                                                              {core.levels, core.covered, core.faces},
                                                              {twin.levels, twin.covered, twin.faces});
            ASSERT_GT(m.covered_int, 0u);
            // In wire a line whose end lies within the rounding of a pixel border runs one pixel
            // over along its length: no error of the line, so there only mismatches with no pixel
            // of the other frame next to them count (as in tests/integration/accuracy_test.cpp).
            const std::size_t mismatch = mode == ShadeMode::wire ? m.coverage_mismatch_1px : m.coverage_mismatch;
            EXPECT_LT(static_cast<double>(mismatch), 0.005 * static_cast<double>(m.covered_int))
                << mismatch << " of " << m.covered_int;
            EXPECT_LE(m.max_abs_err_same_face, 2);
            EXPECT_GE(m.within_1_same_face, 0.999);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Bodies, TwinAgreement,
                         testing::Values(Scenario{"fer/kocka", true}, Scenario{"fer/teddy", true},
                                         Scenario{"real/bunny", true}, Scenario{"fer/frog", true},
                                         Scenario{"sphere1k", true}, Scenario{"fer/teddy", false},
                                         Scenario{"real/cow", false}),
                         [](const testing::TestParamInfo<Scenario>& param) {
                             std::string name = std::string(param.param.body) +
                                                (param.param.bench_scene ? "_bench" : "_default");
                             for (char& c : name) c = (c == '/') ? '_' : c;
                             return name;
                         });

TEST(TwinErrors, AsTheCoreReportsThem) {
    const BenchBody& body = body_of("fer/kocka");
    host::RenderOptions options;
    TwinLevels twin;
    options.width = 0;
    EXPECT_EQ(render_twin_levels(body, options, twin), Status::bad_frame_size);
    options.width = 16;
    options.scene.camera.target = options.scene.camera.eye;
    EXPECT_EQ(render_twin_levels(body, options, twin), Status::bad_camera);
    options = {};
    options.scene.camera.projection = Projection::field_of_view(180_q16);
    EXPECT_EQ(render_twin_levels(body, options, twin), Status::out_of_range);

    options = {};

    std::vector<std::uint8_t> levels(16);
    std::vector<std::uint32_t> faces(16);
    std::vector<std::uint16_t> depth(16);
    FloatLevelTarget target{levels, faces, depth, 4, 4};
    std::vector<FloatScreenVertex> screen(body.vertices() - 1);
    std::vector<float> intensity(body.vertices());
    RenderStats stats{};
    EXPECT_EQ(render_float(body.twin.view(), options.scene, {screen, intensity}, target, stats),
              Status::storage_too_small);
    FloatLevelTarget short_depth{levels, faces, std::span<std::uint16_t>(depth).first(15), 4, 4};
    screen.resize(body.vertices());
    EXPECT_EQ(render_float(body.twin.view(), options.scene, {screen, intensity}, short_depth, stats),
              Status::storage_too_small);
}

}  // namespace
}  // namespace fxr::bench
