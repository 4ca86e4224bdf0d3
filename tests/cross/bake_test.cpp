// `fxr bake`'s headers compiled in (written by this build's fxr, tests/cross/CMakeLists.txt): the
// baked teddy (one closed part), teapot (open patches) and tsd00 (the course's temple: inward
// closed parts and open sheets) hold the same arrays as the OBJ files loaded at run time, two-sided
// flags and shared edges included, and render the same bits in every mode, open parts drawn
// two-sided or (the flags cleared) one-sided, as `fxr render --open` draws them.
#include <gtest/gtest.h>

#include <algorithm>
#include <string_view>
#include <vector>

#include <fxr/fxr.hpp>

#include "bake_command.hpp"
#include "baked_teapot.hpp"
#include "baked_teddy.hpp"
#include "baked_tsd00.hpp"
#include "render_command.hpp"
#include "test_bodies.hpp"

namespace fxr {
namespace {

template <typename T>
bool same(std::span<const T> a, std::span<const T> b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end());
}

// fxr render's default scene in `mode`, rendered from `body` with scratch of its own.
std::vector<std::uint16_t> frame_of(const Body& body, ShadeMode mode) {
    host::RenderOptions options;
    options.scene.mode = mode;
    options.scene.camera.eye = {0.6_q16, 2.2_q16, 1.2_q16};  // from above: the teapot's spout and lid gap show
    const std::size_t pixels = static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height);
    std::vector<std::uint16_t> frame(pixels), depth(pixels);
    const Palette palette = make_palette(options.color);
    Rgb565Target target{frame, depth, options.width, options.height, &palette, kEveryRow, pack_rgb565(options.background)};
    target.clear();
    std::vector<ScreenVertex> screen(body.positions.size());
    std::vector<std::uint16_t> intensities(body.positions.size());
    std::vector<std::uint32_t> drawn(drawn_face_words(body.triangles.size()));
    RenderStats stats{};
    EXPECT_EQ(render(body, options.scene, {screen, intensities, drawn}, target, stats), Status::ok);
    EXPECT_GT(stats.drawn, 0u);
    return frame;
}

struct BakedCase {
    const char* model;
    const Body* baked;
};
void PrintTo(const BakedCase& c, std::ostream* out) { *out << c.model; }

const BakedCase kCases[] = {{"fer/teddy.obj", &baked::teddy::body},
                            {"fer/teapot.obj", &baked::teapot::body},
                            {"fer/tsd00.obj", &baked::tsd00::body}};

class Baked : public testing::TestWithParam<BakedCase> {};

TEST_P(Baked, HoldsTheArraysOfTheLoadedObj) {
    host::LoadedBody loaded;
    test::load_body(GetParam().model, loaded);
    const Body& baked = *GetParam().baked;
    const Body& body = loaded.body();
    EXPECT_TRUE(same(baked.positions, body.positions));
    EXPECT_TRUE(same(baked.triangles, body.triangles));
    EXPECT_TRUE(same(baked.face_normals, body.face_normals));
    EXPECT_TRUE(same(baked.vertex_normals, body.vertex_normals));
    EXPECT_TRUE(same(baked.neighbours, body.neighbours));
    // The two-sided flags where any face is two-sided (the baked header leaves out all-zero ones).
    const bool any_two_sided = std::count(body.two_sided.begin(), body.two_sided.end(), 1) > 0;
    if (any_two_sided) {
        EXPECT_TRUE(same(baked.two_sided, body.two_sided));
    } else {
        EXPECT_TRUE(baked.two_sided.empty());
    }
}

TEST_P(Baked, RendersBitIdenticalToTheLoadedObjInEveryModeBothWaysOpen) {
    host::LoadedBody two_sided, one_sided;
    test::load_body(GetParam().model, two_sided);
    test::load_body(GetParam().model, one_sided, {.open = OpenParts::one_sided});
    Body baked_one_sided = *GetParam().baked;
    baked_one_sided.two_sided = {};
    for (const ShadeMode mode : {ShadeMode::wire, ShadeMode::flat, ShadeMode::gouraud, ShadeMode::phong}) {
        const std::string_view name = host::kModeNames[static_cast<std::size_t>(mode)];
        EXPECT_EQ(frame_of(*GetParam().baked, mode), frame_of(two_sided.body(), mode)) << name << ", two-sided";
        EXPECT_EQ(frame_of(baked_one_sided, mode), frame_of(one_sided.body(), mode)) << name << ", one-sided";
    }
}

INSTANTIATE_TEST_SUITE_P(Models, Baked, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<BakedCase>& param_info) {
                             const std::string model = param_info.param.model;
                             return model.substr(model.find('/') + 1, model.find('.') - model.find('/') - 1);
                         });

// The teapot's open parts make its two-sided and one-sided frames differ: the test above could fail.
TEST(BakedTeapot, ItsOpenPartsShowFromBehind) {
    Body one_sided = baked::teapot::body;
    one_sided.two_sided = {};
    ASSERT_FALSE(baked::teapot::body.two_sided.empty());
    EXPECT_NE(frame_of(baked::teapot::body, ShadeMode::gouraud), frame_of(one_sided, ShadeMode::gouraud));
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

} // namespace
} // namespace fxr
