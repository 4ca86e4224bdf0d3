// The public surface (include/fxr/): formats in the types, the literals, the scene's defaults and
// named constructors, the configuration's constants.
#include <gtest/gtest.h>

#include <string_view>
#include <type_traits>
#include <vector>

#include <fxr/fxr.hpp>
#include <fxr/detail/arithmetic.hpp>
#include <fxr/detail/view.hpp>

#include "mesh/decimal.hpp"
#include "render_command.hpp"
#include "test_bodies.hpp"

namespace fxr {
namespace {

// Vectors of two formats are two types: one is never passed where the other is meant.
static_assert(!std::is_same_v<Vec3q16, Vec3q30>);
static_assert(!std::is_convertible_v<Vec3q30, Vec3q16> && !std::is_convertible_v<Vec3q16, Vec3q30>);
static_assert(!std::is_convertible_v<Vec3q14, Vec3<std::int16_t>>);
// A vector of numbers takes numbers of its own format only.
static_assert(std::is_constructible_v<Vec3q16, Q16, Q16, Q16>);
static_assert(!std::is_constructible_v<Vec3q16, Q15, Q15, Q15>);
static_assert(!std::is_convertible_v<Q15, Q16> && !std::is_convertible_v<Q16, std::int32_t>);

TEST(Literals, AreExactRoundedDecimals) {
    EXPECT_EQ((1.5_q16).raw, 98304);
    EXPECT_EQ((3_q16).raw, 3 * 65536);
    EXPECT_EQ((0_q16).raw, 0);
    EXPECT_EQ((-2.25_q16).raw, -147456);
    EXPECT_EQ((2.5e-3_q16).raw, 164);  // 163.84 -> 164
    EXPECT_EQ((1'000.125_q16).raw, 65544192);
    EXPECT_EQ((0.2_q15).raw, 6554);   // 6553.6 -> 6554
    EXPECT_EQ((0.7_q15).raw, 22938);  // 22937.6 -> 22938
    EXPECT_EQ((1_q15).raw, 32768);
    EXPECT_EQ((7.62939453125e-6_q16).raw, 1);  // 2^-17 exactly: half a unit, away from zero
    EXPECT_EQ((41.70892333984375_q16).raw, 2733436);
}

// The same numbers as the CLI's decimal reader (the core's exact parser, then rounded to Q16.16).
TEST(Literals, AgreeWithTheDecimalReader) {
    const struct {
        std::string_view text;
        std::int32_t literal;
    } cases[] = {{"1.5", (1.5_q16).raw},
                 {"0.1", (0.1_q16).raw},
                 {"1024", (1024_q16).raw},
                 {"0.333333", (0.333333_q16).raw},
                 {"3.14159265358979", (3.14159265358979_q16).raw},
                 {"1e-5", (1e-5_q16).raw},
                 {"12.5e2", (12.5e2_q16).raw},
                 {"0.00001525878", (0.00001525878_q16).raw}};
    for (const auto& c : cases) {
        const DecimalResult d = parse_decimal_q32(c.text);
        ASSERT_EQ(d.status, Status::ok) << c.text;
        EXPECT_EQ(static_cast<std::int32_t>(detail::shift_round(d.value_q32, kQ32 - kQ16)), c.literal) << c.text;
    }
}

TEST(Scene, DefaultsAreFxrRendersScene) {
    const Scene scene;
    EXPECT_EQ(scene.camera.eye, (Vec3q16{2_q16, 1.5_q16, 3_q16}));
    EXPECT_EQ(scene.camera.target, (Vec3q16{}));
    EXPECT_EQ(scene.camera.up, (Vec3q16{0_q16, 1_q16, 0_q16}));
    EXPECT_EQ(scene.camera.projection, Projection::lab_fitted());
    EXPECT_EQ(scene.lighting.light_count, 1);
    EXPECT_EQ(scene.lighting.lights[0].position, (Vec3q16{-2_q16, 4_q16, 5_q16}));
    EXPECT_EQ(scene.lighting.lights[0].kind, LightSource::Kind::point);
    EXPECT_FALSE(scene.lighting.distance_k.has_value());
    EXPECT_EQ(scene.mode, ShadeMode::gouraud);
    EXPECT_EQ(scene.cull, CullMode::scene);
    // And `fxr render` with no options renders exactly it.
    host::RenderOptions options;
    ASSERT_TRUE(host::parse_render_options({}, options));
    host::LoadedBody body;
    test::load_body("fer/teddy.obj", body);
    host::Frame cli, plain;
    ASSERT_TRUE(host::render_frame(body, options, cli));
    host::RenderOptions defaults;
    defaults.scene = Scene{};
    ASSERT_TRUE(host::render_frame(body, defaults, plain));
    EXPECT_EQ(cli.pixels, plain.pixels);
    EXPECT_GT(cli.stats.drawn, 1000u);
}

TEST(Scene, TheTwoProjectionsAreNamedAndAZeroFieldOfViewIsRefused) {
    EXPECT_EQ(Projection::lab().kind, Projection::Kind::lab);
    EXPECT_EQ(Projection::field_of_view(45_q16).vertical_degrees, 45_q16);
    detail::View view{};
    Camera camera;
    camera.projection = Projection::field_of_view(0_q16);  // once the magic value of the lab's projection
    EXPECT_EQ(detail::make_view(camera, {240, 240}, kWorkSpaceBounds, view), Status::out_of_range);
    camera.projection = Projection::lab();
    EXPECT_EQ(detail::make_view(camera, {240, 240}, kWorkSpaceBounds, view), Status::ok);
}

TEST(Scene, BenchSceneIsThePresetOfTheCli) {
    const Scene bench = bench_scene(ShadeMode::flat);
    EXPECT_EQ(bench.camera.projection.vertical_degrees.raw, 2733436);  // 2 atan(8/21) in degrees
    EXPECT_EQ(bench.lighting.lights[0].kind, LightSource::Kind::directional);
    EXPECT_EQ(bench.mode, ShadeMode::flat);
    host::RenderOptions options;
    ASSERT_TRUE(
        host::parse_render_options(std::vector<std::string_view>{"--preset", "bench", "--mode", "flat"}, options));
    EXPECT_EQ(options.scene.camera.eye, bench.camera.eye);
    EXPECT_EQ(options.scene.camera.projection, bench.camera.projection);
    EXPECT_EQ(options.scene.lighting.ambient_k[0], bench.lighting.ambient_k[0]);
    EXPECT_EQ(options.scene.lighting.diffuse_k[0], bench.lighting.diffuse_k[0]);
    EXPECT_EQ(options.color, kBenchSurface);
    EXPECT_EQ(options.body.open, OpenParts::one_sided);
}

// The CLI's coefficients are the literals: rounded once from the decimal, not through Q16.16 first
// (0.3 went to 19661 in Q16.16 and 9831 in Q1.15, where 0.3_q15 is 9830).
TEST(Scene, CliCoefficientsAreTheLiterals) {
    host::RenderOptions options;
    ASSERT_TRUE(host::parse_render_options(
        std::vector<std::string_view>{"--ambient", "255,0.3", "--diffuse", "255,0.7", "--specular", "0.3,8"}, options));
    EXPECT_EQ(options.scene.lighting.ambient_k[0], 0.3_q15);
    EXPECT_EQ(options.scene.lighting.diffuse_k[1], 0.7_q15);
    EXPECT_EQ(options.scene.lighting.specular_k[2], 0.3_q15);
    EXPECT_EQ(options.scene.lighting.shininess, 8);
}

TEST(Scene, LabLightingIsTheLabsSingleLight) {
    const Lighting l = lab_lighting({.light = directional_light({1_q16, 1_q16, 1_q16}, same_level(200)),
                                     .ambient_level = 100,
                                     .ambient_k = 0.25_q15,
                                     .diffuse_k = 0.5_q15});
    EXPECT_EQ(l.light_count, 1);
    EXPECT_EQ(l.lights[0].level, same_level(200));
    EXPECT_EQ(l.ambient_level, same_level(100));
    EXPECT_EQ(l.ambient_k[2], 0.25_q15);
    EXPECT_EQ(l.diffuse_k[1], 0.5_q15);
    EXPECT_EQ(l.specular_k[0], Q15{});
    EXPECT_FALSE(l.rgb);
}

TEST(Config, EverythingIsBuiltHere) {
    // This build compiles every switch on; tests/consumers/ build a Gouraud-only core.
    EXPECT_TRUE(kWithWire && kWithFlat && kWithGouraud && kWithPhong && kWithPerspective && kWithRgb && kWithSpecular &&
                kWithDistance);
    EXPECT_EQ(kMaxLights, 8);
}

TEST(Targets, AShortColourPlaneIsRefusedBeforeAnyWrite) {
    host::LoadedBody body;
    test::load_body("fer/kocka.obj", body);
    std::vector<std::uint16_t> pixels(64 * 64 - 1, 0x1234), depth(64 * 64);
    Rgb565Target target{pixels, depth, 64, 64};
    std::vector<ScreenVertex> screen(body.vertex_count());
    std::vector<std::uint16_t> intensities(body.vertex_count());
    EXPECT_EQ(render(body.body(), Scene{}, {screen, intensities}, target), Status::storage_too_small);
    for (const std::uint16_t p : pixels) ASSERT_EQ(p, 0x1234);
}

TEST(Targets, Gray8IsTheLevelOrTheLuma) {
    EXPECT_EQ(luma({255, 255, 255}), 255);
    EXPECT_EQ(luma({0, 0, 0}), 0);
    EXPECT_EQ(luma({255, 0, 0}), 77);   // (77 * 255 + 128) >> 8 = 77.2
    EXPECT_EQ(luma({0, 255, 0}), 149);  // (150 * 255 + 128) >> 8 = 149.9
}

}  // namespace
}  // namespace fxr
