// Rendering bodies with a surface (docs/textures.md): the grey targets take a textured frame's
// colours as their luma, the textured shaders' texels against a direct evaluation, a scene of
// textured bodies, the statuses of a surface the core cannot draw, and the channels a body is lit on.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <fxr/fxr.hpp>

#include "golden_cases.hpp"
#include "test_bodies.hpp"

namespace fxr {
namespace {

struct Frame565 {
    std::vector<std::uint16_t> pixels, depth;
    RenderStats stats;
    Status status;
};

Frame565 render565(const Body& body, const Scene& scene, int width = 96, int height = 96) {
    Frame565 f{std::vector<std::uint16_t>(static_cast<std::size_t>(width * height)),
               std::vector<std::uint16_t>(static_cast<std::size_t>(width * height)),
               {},
               Status::ok};
    std::vector<ScreenVertex> screen(body.positions.size());
    std::vector<std::uint16_t> intensities(intensity_entries(body, scene));
    Rgb565Target target{f.pixels,       f.depth,   width, height,
                        &kWhitePalette, kEveryRow, 0};  // white on black: 0 is no face
    target.clear();
    f.status = render(body, scene, {screen, intensities}, target, f.stats);
    return f;
}

TEST(SurfaceRender, GreyTargetsTakeTheTexturedColoursLuma) {
    host::LoadedBody cube;
    test::load_body("textured/numbered_cube.obj", cube);
    Scene scene;
    const Frame565 colour = render565(cube.body(), scene);
    ASSERT_EQ(colour.status, Status::ok);
    std::vector<std::uint8_t> levels(colour.pixels.size());
    std::vector<std::uint16_t> depth(colour.pixels.size());
    Gray8Target grey{levels, depth, 96, 96, kEveryRow, 0};
    grey.clear();
    std::vector<ScreenVertex> screen(cube.vertex_count());
    std::vector<std::uint16_t> intensities(intensity_entries(cube.body(), scene));
    ASSERT_EQ(render(cube.body(), scene, {screen, intensities}, grey), Status::ok);
    std::size_t covered = 0;
    for (std::size_t i = 0; i < levels.size(); ++i) {
        if (colour.pixels[i] == 0) continue;
        ++covered;
        ASSERT_EQ(levels[i], luma(expand_rgb565(colour.pixels[i]))) << i;
    }
    EXPECT_GT(covered, 2000u);
}

TEST(SurfaceRender, AnUnlitNearestTexelIsTheTextureItself) {
    // A quad facing the eye whose texture coordinates span one texture of 8x8 distinct texels:
    // each pixel shows a texel of the texture, and every texel shows.
    host::LoadedBody quad;
    const auto loaded = quad.load(
        "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n", "quad");
    ASSERT_TRUE(loaded) << loaded.error();
    std::vector<std::uint16_t> texels(64);
    for (std::uint16_t k = 0; k < 64; ++k) texels[k] = static_cast<std::uint16_t>(k * 1021 + 7);
    const Material textured{same_k(Q15{kOneQ15}), same_k(Q15{kOneQ15}), {}, 1, false, 0};
    const Texture texture{texels, 8, 8, Sampling::nearest, Wrap::repeat};
    Body body = quad.body();
    body.materials = {&textured, 1};
    body.textures = {&texture, 1};
    Scene scene;
    scene.camera = look_at({0_q16, 0_q16, 3_q16}, {});
    scene.texturing.use = TextureUse::unlit;
    const Frame565 f = render565(body, scene);
    ASSERT_EQ(f.status, Status::ok);
    std::vector<bool> seen(64, false);
    for (std::size_t i = 0; i < f.pixels.size(); ++i) {
        if (f.depth[i] == kDepthFar) continue;
        const auto at = std::find(texels.begin(), texels.end(), f.pixels[i]);
        ASSERT_NE(at, texels.end()) << "pixel " << i << " is no texel";
        seen[static_cast<std::size_t>(at - texels.begin())] = true;
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), true), 64);
    // Row 0 of the texture is the image's top: the top-left pixel of the quad shows texel 0.
    std::size_t first = 0;
    while (f.depth[first] == kDepthFar) ++first;
    EXPECT_EQ(f.pixels[first], texels[0]);
}

TEST(SurfaceRender, ASceneOfTexturedBodiesInBandsIsTheWholeFrame) {
    host::LoadedBody cube, sphere;
    test::load_body("textured/numbered_cube.obj", cube);
    test::load_body("textured/uv_sphere.obj", sphere, {},
                    {.load = true, .sampling = Sampling::bilinear, .wrap = {}, .texture = {}, .decode = true});
    std::vector<Vec3q16> cube_at(cube.vertex_count()), sphere_at(sphere.vertex_count());
    std::array<SceneBody, 2> bodies{};
    ASSERT_EQ(arrange_body(cube.body(), {0.5_q16, {-0.5_q16, 0_q16, 0_q16}}, cube_at, bodies[0].body), Status::ok);
    ASSERT_EQ(arrange_body(sphere.body(), {0.5_q16, {0.6_q16, 0_q16, 0_q16}}, sphere_at, bodies[1].body), Status::ok);
    for (SceneBody& b : bodies) b.box = bounding_box_of(b.body.positions);
    ASSERT_FALSE(bodies[0].body.uvs.empty()) << "arrange_body keeps the surface";
    Scene scene;
    scene.bounds = scene_bounds(bodies);
    const std::size_t vertices = std::max(cube.vertex_count(), sphere.vertex_count());
    std::vector<ScreenVertex> screen(vertices);
    std::vector<std::uint16_t> intensities(3 * vertices);
    std::vector<SceneBodyState> states(2);
    std::vector<std::uint32_t> order(2);
    const SceneScratch scratch{{screen, intensities}, states, order, {}};
    constexpr int kSide = 80;
    std::vector<std::uint16_t> whole(kSide * kSide), depth(kSide * kSide);
    Rgb565Target target{whole, depth, kSide, kSide};
    target.clear();
    SceneStats stats;
    ASSERT_EQ(render_scene(bodies, scene, DrawOrder::nearest_first, scratch, target, stats), Status::ok);
    std::vector<std::uint16_t> banded(kSide * kSide), band_pixels(kSide * 9), band_depth(kSide * 9);
    Rgb565Target band{band_pixels, band_depth, kSide, kSide};
    const auto copy = [](void* context, const Rgb565Target& b) {
        auto& out = *static_cast<std::vector<std::uint16_t>*>(context);
        std::copy(b.pixels.begin(), b.pixels.begin() + (b.band.end - b.band.begin) * b.width,
                  out.begin() + b.band.begin * b.width);
        return Status::ok;
    };
    ASSERT_EQ(render_scene_bands(bodies, scene, DrawOrder::nearest_first, scratch, band, 9, {&banded, copy}, stats),
              Status::ok);
    EXPECT_EQ(banded, whole);
    EXPECT_GT(std::count_if(whole.begin(), whole.end(), [](std::uint16_t p) { return p != 0; }), 1000);
}

TEST(SurfaceRender, ASurfaceTheCoreCannotDrawIsRefused) {
    host::LoadedBody cube;
    test::load_body("textured/numbered_cube.obj", cube);
    Scene scene;
    Body body = cube.body();
    body.textures = {};  // a material names texture 0, and there is none
    EXPECT_EQ(render565(body, scene).status, Status::bad_texture);
    scene.texturing.use = TextureUse::off;  // not drawn: no texture needed
    EXPECT_EQ(render565(body, scene).status, Status::ok);
    scene.texturing.use = TextureUse::lit;
    const std::vector<std::uint16_t> texels(4);
    const Texture too_wide{texels, 5000, 1}, short_of_texels{texels, 3, 2};
    body.textures = {&too_wide, 1};
    EXPECT_EQ(render565(body, scene).status, Status::bad_texture);
    body.textures = {&short_of_texels, 1};
    EXPECT_EQ(render565(body, scene).status, Status::bad_texture);
    // A face's material past the materials.
    body = cube.body();
    const std::vector<std::uint8_t> past(body.triangles.size(), 5);
    body.face_materials = past;
    EXPECT_EQ(render565(body, scene).status, Status::out_of_range);
    // A material's value beyond its range: Kd above 1, Ka below 0, Ns past kMaxShininess or below 0.
    body = cube.body();
    ASSERT_EQ(body.materials.size(), 1u);
    const auto with = [&](auto change) {
        Material m = body.materials[0];
        change(m);
        Body changed = body;
        changed.materials = {&m, 1};
        return render565(changed, scene).status;
    };
    EXPECT_EQ(with([](Material&) {}), Status::ok);
    EXPECT_EQ(with([](Material& m) { m.diffuse_k[1] = Q15{kOneQ15 + 1}; }), Status::out_of_range);
    EXPECT_EQ(with([](Material& m) { m.ambient_k[2] = Q15{-1}; }), Status::out_of_range);
    EXPECT_EQ(with([](Material& m) { m.specular_k[0] = Q15{kOneQ15 * 2}; }), Status::out_of_range);
    EXPECT_EQ(with([](Material& m) { m.shininess = kMaxShininess + 1; }), Status::out_of_range);
    EXPECT_EQ(with([](Material& m) { m.shininess = -3; }), Status::out_of_range);
    EXPECT_EQ(with([](Material& m) { m.shininess = kMaxShininess; }), Status::ok);
    // The Gouraud scratch of a body lit on three channels holds three intensities a vertex.
    body = cube.body();
    Body coloured = body;
    const std::vector<Rgb888> colours(body.positions.size(), Rgb888{200, 100, 50});
    coloured.colors = colours;
    EXPECT_EQ(lit_channels(body, scene), 1);
    EXPECT_EQ(lit_channels(coloured, scene), 3);
    std::vector<std::uint16_t> pixels(64), depth(64);
    std::vector<ScreenVertex> screen(body.positions.size());
    std::vector<std::uint16_t> one_a_vertex(body.positions.size());
    Rgb565Target target{pixels, depth, 8, 8};
    EXPECT_EQ(render(coloured, scene, {screen, one_a_vertex}, target), Status::storage_too_small);
}

// Texture coordinates at the ends of their range, faces spanning more texels than the format holds,
// textures of 1x1 and 4096x4096, every sampling and wrap: frames come out (UBSan watches the
// arithmetic in the sanitizer build) and bands equal the whole frame.
TEST(SurfaceRender, ExtremeTextureCoordinatesAndSizesRenderAndBandsAgree) {
    const auto uv_quad = [](const char* a, const char* b) {
        return std::string("v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt ") + a + "\nvt " + b + "\nvt 0.5 0.5\nvt 0 0\n" +
               "f 1/1 2/2 3/3 4/4\n";
    };
    const std::vector<std::string> meshes = {uv_quad("-32767 -32767", "32767 32767"),
                                             uv_quad("30000.5 -0.25", "30000.75 0.25"), uv_quad("0 0", "0 0"),
                                             uv_quad("-1e-5 2", "1e-5 2")};
    std::vector<std::uint16_t> big(4096u * 4096u), one{0xF81F}, odd(3 * 5);
    for (std::size_t k = 0; k < big.size(); ++k) big[k] = static_cast<std::uint16_t>(k * 2654435761u >> 16);
    for (std::size_t k = 0; k < odd.size(); ++k) odd[k] = static_cast<std::uint16_t>(k * 4099u);
    const std::array<Texture, 3> textures{Texture{big, 4096, 4096}, Texture{one, 1, 1}, Texture{odd, 3, 5}};
    for (const std::string& mesh : meshes) {
        host::LoadedBody quad;
        const auto loaded = quad.load(mesh, "quad");
        ASSERT_TRUE(loaded) << loaded.error();
        for (const Texture& base : textures) {
            for (const Sampling sampling : {Sampling::nearest, Sampling::bilinear}) {
                for (const Wrap wrap : {Wrap::repeat, Wrap::clamp}) {
                    Texture texture = base;
                    texture.sampling = sampling;
                    texture.wrap = wrap;
                    Material m;
                    m.texture = 0;
                    Body body = quad.body();
                    body.materials = {&m, 1};
                    body.textures = {&texture, 1};
                    for (const ShadeMode mode : {ShadeMode::flat, ShadeMode::gouraud, ShadeMode::phong}) {
                        Scene scene;
                        scene.mode = mode;
                        scene.camera = look_at({0.3_q16, 0.2_q16, 2.5_q16}, {});
                        host::SceneOptions options;
                        options.width = options.height = 40;
                        options.scene = scene;
                        test::CaseFrame whole, banded;
                        ASSERT_TRUE(test::render_frame_of_body(body, options, 0, whole));
                        ASSERT_TRUE(test::render_frame_of_body(body, options, 7, banded));
                        ASSERT_EQ(whole.pixels, banded.pixels);
                        EXPECT_GT(whole.stats.drawn, 0u);
                    }
                }
            }
        }
    }
}

TEST(SurfaceRender, MaterialsColourAOneChannelScene) {
    host::LoadedBody body;
    test::load_body("textured/three_materials.obj", body);
    Scene scene;
    scene.camera = look_at({0_q16, 3_q16, 0.5_q16}, {});  // from above: the red caps
    scene.mode = ShadeMode::flat;
    EXPECT_EQ(lit_channels(body.body(), scene), 3);
    const Frame565 f = render565(body.body(), scene);
    ASSERT_EQ(f.status, Status::ok);
    std::size_t red = 0, covered = 0;
    for (std::size_t i = 0; i < f.pixels.size(); ++i) {
        if (f.depth[i] == kDepthFar) continue;
        ++covered;
        const Rgb888 c = expand_rgb565(f.pixels[i]);
        if (c.r > 4 * c.g && c.r > 4 * c.b) ++red;
    }
    EXPECT_GT(covered, 1000u);
    EXPECT_GT(red, covered * 9 / 10);
    // With the materials' colours off (the body prepared as of one colour) the same view is grey.
    host::LoadedBody plain;
    BodyOptions one_colour;
    one_colour.surface = false;
    test::load_body("textured/three_materials.obj", plain, one_colour);
    EXPECT_FALSE(has_surface(plain.body()));
}

}  // namespace
}  // namespace fxr
