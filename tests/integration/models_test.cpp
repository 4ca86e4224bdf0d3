// Every shipped body renders in every mode and both common panel sizes: no error, something drawn,
// nothing outside the body's pixels touched twice over runs, and the same bits every time.
#include <gtest/gtest.h>

#include <string>
#include <tuple>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include "frame_hash.hpp"
#include "render_command.hpp"
#include "test_bodies.hpp"

namespace fxr {
namespace {

constexpr const char* kAllModels[] = {
    "fer/all.obj",          "fer/bird.obj",     "fer/bull.obj",    "fer/dragon.obj", "fer/frog.obj",
    "fer/kocka.obj",        "fer/porsche.obj",  "fer/skull.obj",   "fer/teapot.obj", "fer/teddy.obj",
    "fer/tetrahedron.obj",  "fer/tsd00.obj",    "real/bunny.obj",  "real/cow.obj",   "real/cube.obj",
    "real/icosahedron.obj", "real/snowden.obj", "real/spider.obj", "real/teapot.obj"};

std::size_t covered(const host::Frame& frame, std::uint16_t background) {
    std::size_t n = 0;
    for (const std::uint16_t p : frame.pixels) n += p != background ? 1 : 0;
    return n;
}

class EveryModel : public testing::TestWithParam<const char*> {};

TEST_P(EveryModel, RendersInEveryModeAndSizeDeterministically) {
    host::LoadedBody body;
    test::load_body(GetParam(), body);
    for (const ShadeMode mode : {ShadeMode::wire, ShadeMode::flat, ShadeMode::gouraud}) {
        for (const auto& [w, h] : {std::pair{240, 240}, std::pair{320, 240}}) {
            host::RenderOptions options;
            options.scene.mode = mode;
            options.width = w;
            options.height = h;
            host::Frame first, second;
            ASSERT_TRUE(host::render_frame(body, options, first));
            ASSERT_TRUE(host::render_frame(body, options, second));
            EXPECT_EQ(frame_hash(first.pixels), frame_hash(second.pixels));
            EXPECT_EQ(first.stats.rejected, 0u) << "the default scene sees every body whole";
            EXPECT_GT(first.stats.drawn, 0u);
            // A body fills at least 1% of the frame (wire: its lines at least 0.25%, the
            // tetrahedron's six edges at 320x240 about 0.48%).
            const std::size_t minimum = first.pixels.size() / (mode == ShadeMode::wire ? 400 : 100);
            EXPECT_GT(covered(first, pack_rgb565(options.background)), minimum);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Shipped, EveryModel, testing::ValuesIn(kAllModels), test::model_test_name);

TEST(Scenes, EyeInsideTheBodyDrawsWhatIsInFront) {
    host::LoadedBody body;
    test::load_body("fer/teddy.obj", body);
    host::RenderOptions options;
    options.scene.camera.eye = {0, 0, 0};
    options.scene.camera.target = {0, 0, -kOneQ16};
    host::Frame frame;
    ASSERT_TRUE(host::render_frame(body, options, frame));
    EXPECT_EQ(frame.stats.rejected, 0u);
    EXPECT_GT(frame.stats.clipped, 0u);  // the faces around the eye, cut at the near plane
}

TEST(Scenes, BodyBehindTheEyeDrawsNothing) {
    host::LoadedBody body;
    test::load_body("real/bunny.obj", body);
    host::RenderOptions options;
    options.scene.camera.eye = {0, 0, 3 * kOneQ16};
    options.scene.camera.target = {0, 0, 6 * kOneQ16};
    options.scene.cull = CullMode::none;
    host::Frame frame;
    ASSERT_TRUE(host::render_frame(body, options, frame));
    EXPECT_EQ(frame.stats.drawn, 0u);
    EXPECT_EQ(covered(frame, pack_rgb565(options.background)), 0u);
}

TEST(Scenes, CullingMethodsDrawTheSameClosedBody) {
    // With a depth buffer, faces that only one method keeps (seen edge-on) change at most a few
    // pixels of a closed body's flat-shaded frame.
    host::LoadedBody body;
    test::load_body("fer/teddy.obj", body);
    host::RenderOptions options;
    options.scene.mode = ShadeMode::flat;
    host::Frame by_scene, by_screen, by_none;
    ASSERT_TRUE(host::render_frame(body, options, by_scene));
    options.scene.cull = CullMode::screen;
    ASSERT_TRUE(host::render_frame(body, options, by_screen));
    options.scene.cull = CullMode::none;
    ASSERT_TRUE(host::render_frame(body, options, by_none));
    std::size_t differ_screen = 0, differ_none = 0;
    for (std::size_t i = 0; i < by_scene.pixels.size(); ++i) {
        differ_screen += by_scene.pixels[i] != by_screen.pixels[i] ? 1u : 0u;
        differ_none += by_scene.pixels[i] != by_none.pixels[i] ? 1u : 0u;
    }
    EXPECT_LE(differ_screen, 5u);
    EXPECT_LE(differ_none, 5u);
    EXPECT_GT(by_scene.stats.culled, by_scene.stats.triangles / 3);
    EXPECT_EQ(by_none.stats.culled, 0u);
}

}  // namespace
}  // namespace fxr
