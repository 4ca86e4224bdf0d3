// `fxr bake`'s header compiled in: the baked teddy (baked_teddy.hpp, written by the host's fxr at
// build time) holds the same arrays as teddy.obj loaded at run time and renders the same bits.
#include <gtest/gtest.h>

#include <algorithm>
#include <string_view>
#include <vector>

#include "bake_command.hpp"
#include "baked_teddy.hpp"
#include "render_command.hpp"
#include "target.hpp"
#include "test_bodies.hpp"

namespace fxr {
namespace {

template <typename T>
bool same(std::span<const T> a, std::span<const T> b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end());
}

// The default scene of `fxr render` in `mode`, rendered from `body` with scratch of its own.
std::vector<std::uint16_t> frame_of(const Body& body, ShadeMode mode) {
    host::RenderOptions options;
    options.scene.mode = mode;
    const std::size_t pixels = static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height);
    std::vector<std::uint16_t> frame(pixels), depth(pixels);
    const Palette palette = make_palette(options.color);
    Rgb565Target target{frame, {depth}, options.width, options.height, &palette};
    target.clear(pack_rgb565(options.background));
    std::vector<ScreenVertex> screen(body.positions.size());
    std::vector<std::uint16_t> intensities(body.positions.size());
    RenderStats stats{};
    EXPECT_EQ(render(body, options.scene, {screen, intensities}, target, stats), Status::ok);
    EXPECT_GT(stats.drawn, 0u);
    return frame;
}

TEST(BakedBody, HoldsTheArraysOfTheLoadedObj) {
    host::LoadedBody loaded;
    test::load_body("fer/teddy.obj", loaded);
    const Body& baked = baked::teddy::body;
    EXPECT_EQ(baked::teddy::vertex_count, loaded.vertex_count());
    EXPECT_EQ(baked::teddy::triangle_count, loaded.body().triangles.size());
    EXPECT_TRUE(same(baked.positions, loaded.body().positions));
    EXPECT_TRUE(same(baked.triangles, loaded.body().triangles));
    EXPECT_TRUE(same(baked.face_normals, loaded.body().face_normals));
    EXPECT_TRUE(same(baked.vertex_normals, loaded.body().vertex_normals));
    EXPECT_TRUE(same(baked.neighbours, loaded.body().neighbours));
}

TEST(BakedBody, RendersBitIdenticalToTheLoadedObj) {
    host::LoadedBody loaded;
    test::load_body("fer/teddy.obj", loaded);
    for (const ShadeMode mode : {ShadeMode::wire, ShadeMode::flat, ShadeMode::gouraud}) {
        EXPECT_EQ(frame_of(baked::teddy::body, mode), frame_of(loaded.body(), mode))
            << host::kModeNames[static_cast<std::size_t>(mode)];
    }
}

TEST(BakeNames, IdentifierFromPath) {
    EXPECT_EQ(host::identifier_from_path("tests/data/models/fer/tsd00.obj"), "tsd00");
    EXPECT_EQ(host::identifier_from_path("my-body.v2.obj"), "my_body");
    EXPECT_EQ(host::identifier_from_path("dir.d/3d.obj"), "_3d");
    EXPECT_EQ(host::identifier_from_path(".obj"), "_");
    for (const std::string_view path : {"a/b-c.obj", "9.obj", "x y.obj", ""}) {
        EXPECT_TRUE(host::is_identifier(host::identifier_from_path(path))) << path;
    }
}

TEST(BakeNames, IsIdentifier) {
    EXPECT_TRUE(host::is_identifier("bunny"));
    EXPECT_TRUE(host::is_identifier("_b2_"));
    EXPECT_FALSE(host::is_identifier(""));
    EXPECT_FALSE(host::is_identifier("2b"));
    EXPECT_FALSE(host::is_identifier("a-b"));
    EXPECT_FALSE(host::is_identifier("a::b"));
}

TEST(BakeOptions, NeedsAnOutputAndTakesTheNameFromTheModel) {
    host::BakeOptions options;
    const std::string_view no_output[] = {"teddy.obj"};
    EXPECT_TRUE(host::parse_bake_options(no_output, options).has_value());

    host::BakeOptions named;
    const std::string_view args[] = {"x/teddy.obj", "-o", "t.h"};
    ASSERT_FALSE(host::parse_bake_options(args, named).has_value());
    EXPECT_EQ(named.name, "teddy");
    EXPECT_EQ(named.output, "t.h");

    host::BakeOptions builtin;
    const std::string_view builtin_args[] = {"--output", "cow.h"};
    ASSERT_FALSE(host::parse_bake_options(builtin_args, builtin).has_value());
    EXPECT_FALSE(builtin.model_path.has_value());
    EXPECT_EQ(builtin.name, "cow");
}

TEST(BakedHeader, StatesTheFormatsAndTheNamespace) {
    const std::string header = host::baked_header(baked::teddy::body, "teddy", "fer/teddy.obj");
    EXPECT_NE(header.find("Q16.16"), std::string::npos);
    EXPECT_NE(header.find("Q1.14"), std::string::npos);
    EXPECT_NE(header.find("namespace fxr::baked::teddy {"), std::string::npos);
    EXPECT_NE(header.find("inline constexpr std::size_t vertex_count = 1598;"), std::string::npos);
}

} // namespace
} // namespace fxr
