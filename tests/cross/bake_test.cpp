// `fxr bake`'s headers compiled in (written by this build's fxr, tests/cross/CMakeLists.txt): the
// baked teddy (one closed part), teapot (open patches) and tsd00 (the course's temple: inward
// closed parts and open sheets) hold the same arrays as the OBJ files loaded at run time, two-sided
// flags and shared edges included, and render the same bits in every mode, open parts drawn
// two-sided or (the flags cleared) one-sided, as `fxr render --open` draws them. The textured
// models (texture coordinates, materials, textures, vertex colours, smoothing groups) render the
// same bits as loaded in every mode, one-channel and RGB, textures lit, unlit and perspective or
// not, with the scratch the header's lit_channels_one_channel_scene sizes; --texture-size and
// --textures off as the loaded body with its textures resampled, or drawn without them.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fxr/fxr.hpp>

#include "bake_command.hpp"
#include "baked_checker_plane.hpp"
#include "baked_cornell_box.hpp"
#include "baked_cube_vertexcol.hpp"
#include "baked_numbered_cube.hpp"
#include "baked_numbered_cube_bilinear_clamp.hpp"
#include "baked_numbered_cube_off.hpp"
#include "baked_numbered_cube_small.hpp"
#include "baked_ppm_texture.hpp"
#include "baked_smoothing_groups.hpp"
#include "baked_spot.hpp"
#include "baked_spot_grid.hpp"
#include "baked_teapot.hpp"
#include "baked_teddy.hpp"
#include "baked_three_materials.hpp"
#include "baked_tiny_texture.hpp"
#include "baked_tsd00.hpp"
#include "baked_uv_sphere.hpp"
#include "render_command.hpp"
#include "test_bodies.hpp"
#include "texture_image.hpp"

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
    Rgb565Target target{
        frame, depth, options.width, options.height, &palette, kEveryRow, pack_rgb565(options.background)};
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

// ---- textured bodies ----

// A frame of `body` under `scene` with `channels` intensities a vertex of scratch (the header's
// lit_channels_one_channel_scene, or the core's intensity_entries for the loaded body).
std::vector<std::uint16_t> textured_frame(const Body& body, const Scene& scene, std::size_t channels) {
    constexpr int kWidth = 96, kHeight = 80;
    std::vector<std::uint16_t> frame(kWidth * kHeight), depth(kWidth * kHeight);
    const Palette palette = make_palette({0xE8, 0xB0, 0x6A});
    Rgb565Target target{frame, depth, kWidth, kHeight, &palette, kEveryRow, pack_rgb565({0x1C, 0x22, 0x2E})};
    target.clear();
    std::vector<ScreenVertex> screen(body.positions.size());
    std::vector<std::uint16_t> intensities(body.positions.size() * channels);
    std::vector<std::uint32_t> drawn(drawn_face_words(body.triangles.size()));
    RenderStats stats{};
    EXPECT_EQ(render(body, scene, {screen, intensities, drawn}, target, stats), Status::ok);
    EXPECT_GT(stats.drawn, 0u);
    return frame;
}

// The scenes the textured bodies are drawn in: the default (one channel, textures lit,
// perspective-correct), from above, RGB with coloured lights, textures unlit, screen-linear.
struct TexturedScene {
    const char* name;
    Scene scene;
};
std::vector<TexturedScene> textured_scenes(ShadeMode mode) {
    std::vector<TexturedScene> scenes;
    Scene s;
    s.mode = mode;
    scenes.push_back({"default", s});
    Scene above = s;
    above.camera.eye = {0.6_q16, 2.2_q16, 1.2_q16};
    scenes.push_back({"from above", above});
    Scene rgb = s;
    rgb.lighting.rgb = true;
    rgb.lighting.lights[0] = point_light({-2 * kOneQ16, 4 * kOneQ16, 5 * kOneQ16}, {255, 160, 90});
    rgb.lighting.specular_k = same_k(0.4_q15);
    rgb.lighting.shininess = 12;
    scenes.push_back({"rgb", rgb});
    Scene unlit = s;
    unlit.texturing.use = TextureUse::unlit;
    scenes.push_back({"unlit", unlit});
    Scene linear = s;
    linear.texturing.perspective = false;
    linear.camera.eye = {0.5_q16, 0.8_q16, 1.6_q16};  // near: the mappings differ
    scenes.push_back({"linear", linear});
    return scenes;
}

// The scratch's channels for `body` under `scene`: the header's constant in a one-channel scene
// drawing textures, three otherwise (the header's comment).
std::size_t header_channels(int lit_channels_one_channel_scene, const Scene& scene) {
    const bool three = scene.lighting.rgb || scene.texturing.use == TextureUse::off;
    return three ? kChannels : static_cast<std::size_t>(lit_channels_one_channel_scene);
}

struct TexturedCase {
    const char* name;
    const char* model;  // under tests/data/models
    const Body* baked;
    int lit_channels;  // the header's lit_channels_one_channel_scene
    host::TextureOptions textures{};
    std::optional<int> texture_size{};  // bake --texture-size
};
void PrintTo(const TexturedCase& c, std::ostream* out) { *out << c.name; }

// fxr render's --textures, --sampling, --wrap and --texture.
host::TextureOptions texture_options(bool load, std::optional<Sampling> sampling = {}, std::optional<Wrap> wrap = {},
                                     std::optional<std::string> texture = {}) {
    host::TextureOptions t;
    t.load = load;
    t.sampling = sampling;
    t.wrap = wrap;
    t.texture = std::move(texture);
    return t;
}
const TexturedCase kTexturedCases[] = {
    {"numbered_cube", "textured/numbered_cube.obj", &baked::numbered_cube::body,
     baked::numbered_cube::lit_channels_one_channel_scene},
    {"numbered_cube_bilinear_clamp", "textured/numbered_cube.obj", &baked::numbered_cube_bilinear_clamp::body,
     baked::numbered_cube_bilinear_clamp::lit_channels_one_channel_scene,
     texture_options(true, Sampling::bilinear, Wrap::clamp)},
    {"numbered_cube_small",
     "textured/numbered_cube.obj",
     &baked::numbered_cube_small::body,
     baked::numbered_cube_small::lit_channels_one_channel_scene,
     {},
     16},
    {"numbered_cube_off", "textured/numbered_cube.obj", &baked::numbered_cube_off::body,
     baked::numbered_cube_off::lit_channels_one_channel_scene, texture_options(false)},
    {"checker_plane", "textured/checker_plane.obj", &baked::checker_plane::body,
     baked::checker_plane::lit_channels_one_channel_scene, texture_options(true, Sampling::bilinear)},
    {"uv_sphere", "textured/uv_sphere.obj", &baked::uv_sphere::body, baked::uv_sphere::lit_channels_one_channel_scene},
    {"ppm_texture", "textured/ppm_texture.obj", &baked::ppm_texture::body,
     baked::ppm_texture::lit_channels_one_channel_scene},
    {"tiny_texture", "textured/tiny_texture.obj", &baked::tiny_texture::body,
     baked::tiny_texture::lit_channels_one_channel_scene},
    {"three_materials", "textured/three_materials.obj", &baked::three_materials::body,
     baked::three_materials::lit_channels_one_channel_scene},
    {"cornell_box", "textured/cornell_box.obj", &baked::cornell_box::body,
     baked::cornell_box::lit_channels_one_channel_scene},
    {"cube_vertexcol", "textured/cube-vertexcol.obj", &baked::cube_vertexcol::body,
     baked::cube_vertexcol::lit_channels_one_channel_scene},
    {"smoothing_groups", "textured/smoothing-group-two-squares.obj", &baked::smoothing_groups::body,
     baked::smoothing_groups::lit_channels_one_channel_scene},
    {"spot", "textured/spot.obj", &baked::spot::body, baked::spot::lit_channels_one_channel_scene},
    {"spot_grid", "textured/spot.obj", &baked::spot_grid::body, baked::spot_grid::lit_channels_one_channel_scene,
     texture_options(true, {}, {}, test::model_path("textured/spot_grid.png"))},
};

class BakedTextured : public testing::TestWithParam<TexturedCase> {
protected:
    // The model as fxr render loads it with the case's texture options (its libraries beside it).
    void SetUp() override {
        std::string source;
        const auto loaded =
            host::load_model(test::model_path(GetParam().model), {}, loaded_, source, GetParam().textures);
        ASSERT_TRUE(loaded) << loaded.error();
    }
    // The loaded body as the case's frames draw it: with --texture-size, its textures resampled as
    // downsampled() does (texture_image.hpp), independently of bake_body.
    Body reference() {
        Body body = loaded_.body();
        if (!GetParam().texture_size) return body;
        for (const Texture& t : body.textures) {
            host::TextureImage image;
            image.width = t.width;
            image.height = t.height;
            image.texels.assign(t.texels.begin(), t.texels.end());
            host::TextureImage smaller = host::downsampled(image, *GetParam().texture_size);
            small_texels_.push_back(std::move(smaller.texels));
            small_textures_.push_back({{}, smaller.width, smaller.height, t.sampling, t.wrap});
        }
        for (std::size_t k = 0; k < small_textures_.size(); ++k) small_textures_[k].texels = small_texels_[k];
        body.textures = small_textures_;
        return body;
    }
    // The scene the loaded body is drawn in for `scene`: --textures off loads no texture files and
    // draws with Texturing::use off, as fxr render --textures off does (its materials still name
    // textures, which the baked body's do not).
    Scene loaded_scene(Scene scene) const {
        if (!GetParam().textures.load) scene.texturing.use = TextureUse::off;
        return scene;
    }
    host::LoadedBody loaded_;
    std::vector<std::vector<std::uint16_t>> small_texels_;
    std::vector<Texture> small_textures_;
};

TEST_P(BakedTextured, HoldsTheLoadedSurface) {
    const Body& baked = *GetParam().baked;
    const Body reference_body = reference();
    const Body& body = reference_body;
    EXPECT_TRUE(same(baked.positions, body.positions));
    EXPECT_TRUE(same(baked.triangles, body.triangles));
    EXPECT_TRUE(same(baked.vertex_normals, body.vertex_normals));
    EXPECT_TRUE(same(baked.colors, body.colors));
    EXPECT_TRUE(same(baked.face_materials, body.face_materials));
    ASSERT_EQ(baked.materials.size(), body.materials.size());
    const bool textured = !baked.textures.empty();
    for (std::size_t k = 0; k < body.materials.size(); ++k) {
        Material expected = body.materials[k];
        if (!textured) expected.texture = kNoTexture;  // no face samples a texture: none baked
        EXPECT_EQ(baked.materials[k], expected) << k;
    }
    if (textured) {
        EXPECT_TRUE(same(baked.uvs, body.uvs));
        ASSERT_EQ(baked.textures.size(), body.textures.size());
        for (std::size_t k = 0; k < body.textures.size(); ++k) {
            const Texture &a = baked.textures[k], &b = body.textures[k];
            EXPECT_TRUE(same(a.texels, b.texels)) << k;
            EXPECT_EQ(a.width, b.width);
            EXPECT_EQ(a.height, b.height);
            EXPECT_EQ(a.sampling, b.sampling);
            EXPECT_EQ(a.wrap, b.wrap);
            if (GetParam().texture_size) {
                EXPECT_LE(std::max(a.width, a.height), *GetParam().texture_size);
            }
        }
    } else {
        // No texture coordinates where no face samples a texture (spot without one: alone they are
        // no surface, and the frames above show them unused).
        EXPECT_TRUE(baked.uvs.empty());
    }
    EXPECT_EQ(GetParam().lit_channels, lit_channels(baked, Scene{}));
}

TEST_P(BakedTextured, RendersBitIdenticalToTheLoadedObj) {
    const Body reference_body = reference();
    for (const ShadeMode mode : {ShadeMode::wire, ShadeMode::flat, ShadeMode::gouraud, ShadeMode::phong}) {
        for (const TexturedScene& s : textured_scenes(mode)) {
            // --textures off: the baked body in a scene that lights textures is the loaded one drawn
            // with Texturing::use off (unlit draws the untextured materials' colours unlit).
            if (!GetParam().textures.load && s.scene.texturing.use == TextureUse::unlit) continue;
            const Scene loaded_scene_ = loaded_scene(s.scene);
            const std::vector<std::uint16_t> loaded =
                textured_frame(reference_body, loaded_scene_,
                               intensity_entries(reference_body, loaded_scene_) / reference_body.positions.size());
            const std::vector<std::uint16_t> baked =
                textured_frame(*GetParam().baked, s.scene, header_channels(GetParam().lit_channels, s.scene));
            EXPECT_EQ(baked, loaded) << host::kModeNames[static_cast<std::size_t>(mode)] << ", " << s.name;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Models, BakedTextured, testing::ValuesIn(kTexturedCases),
                         [](const testing::TestParamInfo<TexturedCase>& param_info) {
                             return std::string(param_info.param.name);
                         });

// The tests above could fail: the texture shows (the cube's frame differs from its untextured
// bake's), the resampled texture is another frame, and a grey textured body is lit on one channel
// where a coloured one needs three.
TEST(BakedTexturedCube, TheOptionsMakeOtherFrames) {
    const Scene scene{};
    const std::vector<std::uint16_t> full = textured_frame(baked::numbered_cube::body, scene, 1);
    EXPECT_NE(full, textured_frame(baked::numbered_cube_off::body, scene, 3));
    EXPECT_NE(full, textured_frame(baked::numbered_cube_small::body, scene, 1));
    EXPECT_NE(full, textured_frame(baked::numbered_cube_bilinear_clamp::body, scene, 1));
    EXPECT_EQ(baked::numbered_cube::lit_channels_one_channel_scene, 1);
    EXPECT_EQ(baked::three_materials::lit_channels_one_channel_scene, 3);
    EXPECT_EQ(baked::numbered_cube_small::textures[0].width, 16);
    EXPECT_EQ(baked::numbered_cube_small::textures[0].height, 11);  // 192x128, the aspect kept
    EXPECT_TRUE(baked::numbered_cube_off::body.textures.empty());
    EXPECT_TRUE(baked::numbered_cube_off::body.uvs.empty());
}

// Gouraud's scratch sized by the constant: one channel fails where the body needs three.
TEST(BakedTexturedCube, TooFewChannelsOfScratchAreRefused) {
    Scene scene{};
    const Body& body = baked::three_materials::body;
    std::vector<std::uint16_t> frame(16 * 16), depth(16 * 16);
    Rgb565Target target{frame, depth, 16, 16};
    target.clear();
    std::vector<ScreenVertex> screen(body.positions.size());
    std::vector<std::uint16_t> one_channel(body.positions.size());
    EXPECT_EQ(render(body, scene, {screen, one_channel}, target), Status::storage_too_small);
}

// The RAM the header states is FrameScratchArrays' size.
TEST(BakedTexturedCube, StatesTheScratchsBytes) {
    namespace cube = baked::numbered_cube;
    namespace prism = baked::three_materials;
    const auto header = host::read_file(FXR_BAKED_DIR "/baked_numbered_cube.hpp");
    ASSERT_TRUE(header) << header.error();
    const auto prism_header = host::read_file(FXR_BAKED_DIR "/baked_three_materials.hpp");
    ASSERT_TRUE(prism_header) << prism_header.error();
    const std::size_t one = sizeof(FrameScratchArrays<cube::vertex_count, cube::triangle_count, false>);
    const std::size_t three = sizeof(FrameScratchArrays<cube::vertex_count, cube::triangle_count, true>);
    EXPECT_NE(header->find("// " + std::to_string(one) +
                           " bytes (16 a vertex, 2 a vertex and lit channel, 4 per 32 triangles; " +
                           std::to_string(three) + " in an RGB scene),"),
              std::string::npos);
    const std::size_t prism_three = sizeof(FrameScratchArrays<prism::vertex_count, prism::triangle_count, true>);
    EXPECT_NE(prism_header->find("// " + std::to_string(prism_three) +
                                 " bytes (16 a vertex, 2 a vertex and lit channel, 4 per 32 triangles),"),
              std::string::npos);
}

TEST(BakeNames, IdentifierFromPath) {
    EXPECT_EQ(host::identifier_from_path("tests/data/models/fer/tsd00.obj"), "tsd00");
    EXPECT_EQ(host::identifier_from_path("my-body.v2.obj"), "my_body");
    EXPECT_EQ(host::identifier_from_path("dir.d/3d.obj"), "_3d");
    EXPECT_EQ(host::identifier_from_path(".obj"), "_");
    EXPECT_EQ(host::identifier_from_path("new.obj"), "new_");
    EXPECT_EQ(host::identifier_from_path("std.obj"), "std_");
    EXPECT_EQ(host::identifier_from_path("a--b.obj"), "a_b");
    EXPECT_EQ(host::identifier_from_path("_Tmp.obj"), "m_Tmp");
    for (const std::string_view path :
         {"a/b-c.obj", "9.obj", "x y.obj", "", "__init__.obj", "Body.obj", "NULL.obj", "-_X.obj"}) {
        const std::string name = host::identifier_from_path(path);
        EXPECT_TRUE(host::check_namespace_name(name)) << path << " -> " << name;
    }
}

TEST(BakeNames, NamespaceNameProblem) {
    EXPECT_TRUE(host::check_namespace_name("bunny"));
    EXPECT_TRUE(host::check_namespace_name("positions"));  // the array inside is found first
    EXPECT_EQ(host::check_namespace_name("class").error(), "a C++ keyword");
    EXPECT_EQ(host::check_namespace_name("Vec3q16").error(), "a name the header itself uses");
    EXPECT_FALSE(host::check_namespace_name("a__b"));
    EXPECT_FALSE(host::check_namespace_name("_X"));
    EXPECT_FALSE(host::check_namespace_name("UINT_LEAST16_MAX"));
    EXPECT_FALSE(host::check_namespace_name("2b"));
}

TEST(BakeNames, IsIdentifier) {
    EXPECT_TRUE(host::is_identifier("bunny"));
    EXPECT_TRUE(host::is_identifier("_b2_"));
    EXPECT_FALSE(host::is_identifier(""));
    EXPECT_FALSE(host::is_identifier("2b"));
    EXPECT_FALSE(host::is_identifier("a-b"));
    EXPECT_FALSE(host::is_identifier("a::b"));
}

}  // namespace
}  // namespace fxr
