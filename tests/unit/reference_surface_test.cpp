// The float reference's surface (host/reference/texture.*, surface.*, material_lighting, the split
// body of reference_body_of): texels and samples by hand, a material's lighting by hand, the
// channels as the core counts them, the split body's vertices on their positions, and a textured
// floor whose texels follow the surface point through each pixel (perspective-correct) or not
// (linear on the screen).
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <fxr/color.hpp>
#include <fxr/render.hpp>

#include "file_io.hpp"
#include "loaded_body.hpp"
#include "reference.hpp"
#include "reference/surface.hpp"
#include "reference/texture.hpp"
#include "test_bodies.hpp"
#include "test_scenes.hpp"

namespace fxr::host {
namespace {

Vec3q16 q16(double x, double y, double z) {
    return {static_cast<std::int32_t>(std::lround(x * 65536)), static_cast<std::int32_t>(std::lround(y * 65536)),
            static_cast<std::int32_t>(std::lround(z * 65536))};
}
Q15 k15(double k) { return {static_cast<std::int32_t>(std::lround(k * kOneQ15))}; }

// A 2x2 texture: A B on the top row, C D below.
constexpr std::uint16_t kA = 0xF800, kB = 0x07E0, kC = 0x001F, kD = 0xFFFF;
ReferenceTexture two_by_two(Sampling sampling, Wrap wrap) { return {{kA, kB, kC, kD}, 2, 2, sampling, wrap}; }

TEST(ReferenceTexture, TexelPointsRunAcrossAndDownTheImage) {
    const ReferenceTexture t = two_by_two(Sampling::nearest, Wrap::repeat);
    EXPECT_EQ(texel_point(t, {0, 1}), glm::dvec2(0, 0));  // (0, 1): the image's top-left corner
    EXPECT_EQ(texel_point(t, {1, 0}), glm::dvec2(2, 2));
    EXPECT_EQ(texel_point(t, {0.25, 0.25}), glm::dvec2(0.5, 1.5));
}

TEST(ReferenceTexture, NearestTexelRepeatsOrClamps) {
    const ReferenceTexture repeat = two_by_two(Sampling::nearest, Wrap::repeat),
                           clamp = two_by_two(Sampling::nearest, Wrap::clamp);
    EXPECT_EQ(nearest_texel(repeat, {0.5, 0.5}), glm::ivec2(0, 0));
    EXPECT_EQ(nearest_texel(repeat, {1.0, 1.999}), glm::ivec2(1, 1));  // texel x covers [x, x + 1)
    EXPECT_EQ(nearest_texel(repeat, {2.5, -0.5}), glm::ivec2(0, 1));   // the euclidean remainder
    EXPECT_EQ(nearest_texel(repeat, {-4.5, 7.25}), glm::ivec2(1, 1));
    EXPECT_EQ(nearest_texel(clamp, {2.5, -0.5}), glm::ivec2(1, 0));
    EXPECT_EQ(nearest_texel(clamp, {-40, 40}), glm::ivec2(0, 1));
    EXPECT_EQ(sample_fields(repeat, {1.5, 0.5}), fields_of(kB));
    EXPECT_EQ(sample_fields(repeat, {0.5, 1.5}), fields_of(kC));
    EXPECT_EQ(wrapped(-1, 3, Wrap::repeat), 2);
    EXPECT_EQ(wrapped(-3, 3, Wrap::repeat), 0);
    EXPECT_EQ(wrapped(5, 3, Wrap::clamp), 2);
}

TEST(ReferenceTexture, BilinearWeighsTheFourTexelsAroundTheShiftedPoint) {
    const ReferenceTexture repeat = two_by_two(Sampling::bilinear, Wrap::repeat),
                           clamp = two_by_two(Sampling::bilinear, Wrap::clamp);
    const glm::dvec3 a = fields_of(kA), b = fields_of(kB), c = fields_of(kC), d = fields_of(kD);
    EXPECT_EQ(sample_fields(repeat, {0.5, 0.5}), a);  // a texel's centre: the texel
    EXPECT_EQ(sample_fields(repeat, {1.0, 0.5}), (a + b) / 2.0);
    EXPECT_EQ(sample_fields(repeat, {1.0, 1.0}), (a + b + c + d) / 4.0);
    const glm::dvec3 quarter = sample_fields(repeat, {0.75, 0.5});  // a quarter of the way to B
    EXPECT_NEAR(quarter.x, 0.75 * a.x + 0.25 * b.x, 1e-12);
    EXPECT_NEAR(quarter.y, 0.75 * a.y + 0.25 * b.y, 1e-12);
    // At the texture's left edge: repeat takes B (texel -1) half, clamp takes A again.
    EXPECT_EQ(sample_fields(repeat, {0.0, 0.5}), (a + b) / 2.0);
    EXPECT_EQ(sample_fields(clamp, {0.0, 0.5}), a);
}

TEST(ReferenceTexture, FieldsAndTheirEightBitLevels) {
    for (std::uint32_t c = 0; c < 0x10000; c += 7) {
        const auto colour = static_cast<std::uint16_t>(c);
        const Rgb888 expanded = expand_rgb565(colour);
        const glm::dvec3 levels = expanded_levels(fields_of(colour));
        ASSERT_EQ(levels, glm::dvec3(expanded.r, expanded.g, expanded.b)) << c;  // whole fields: expand_rgb565
        ASSERT_EQ(packed_fields(fields_of(colour)), colour) << c;
    }
    // Between whole fields, linear: red 10.5 between expand(10) = 82 and expand(11) = 90.
    EXPECT_DOUBLE_EQ(expanded_levels({10.5, 0, 0}).x, 86);
    EXPECT_DOUBLE_EQ(expanded_levels({31, 63, 31}).y, 255);
    EXPECT_EQ(packed_fields({10.49, 20.5, 40}), static_cast<std::uint16_t>((10 << 11) | (21 << 5) | 31));
    // Modulation: level / 255 per channel, 255 the texel itself.
    EXPECT_EQ(modulated({31, 63, 31}, glm::dvec3(255)), glm::dvec3(31, 63, 31));
    EXPECT_EQ(modulated({31, 62, 30}, {127.5, 255, 0}), glm::dvec3(15.5, 62, 0));
}

TEST(ReferenceMaterial, LightingByHand) {
    // One white light, Ia ka 255 * 0.2, Ii kd 200 * 0.8, ks 0.4 with n 8; a material of Ka
    // (0.5, 1, 0), Kd (1, 0.25, 0.5) and, later, its own Ks 0.5 and Ns 32. The coefficients as the
    // core holds them (Q1.15): q(k).
    const auto q = [](double k) { return from_q15(k15(k).raw); };
    Lighting lighting = test::lab_light(q16(-2, 4, 5), false, 255, k15(0.2).raw, 200, k15(0.8).raw);
    lighting.specular_k = same_k(k15(0.4));
    lighting.shininess = 8;
    Material m;
    m.ambient_k = {k15(0.5), k15(1), k15(0)};
    m.diffuse_k = {k15(1), k15(0.25), k15(0.5)};
    const glm::dvec3 eye(2, 1.5, 3), target(0);
    const ReferenceLighting scene_ks = material_lighting(lighting, eye, target, m, glm::dvec3(255), false);
    EXPECT_DOUBLE_EQ(scene_ks.ambient.x, 255 * q(0.2) * 0.5);
    EXPECT_DOUBLE_EQ(scene_ks.ambient.y, 255 * q(0.2));
    EXPECT_EQ(scene_ks.ambient.z, 0);
    ASSERT_EQ(scene_ks.lights.size(), 1u);
    EXPECT_DOUBLE_EQ(scene_ks.lights[0].diffuse.y, 200 * q(0.8) * 0.25);
    EXPECT_DOUBLE_EQ(scene_ks.lights[0].specular.z, 200 * q(0.4));  // the scene's ks
    EXPECT_EQ(scene_ks.shininess, 8);
    m.own_specular = true;
    m.specular_k = same_k(k15(0.5));
    m.shininess = 32;
    const ReferenceLighting own = material_lighting(lighting, eye, target, m, {255, 127.5, 0}, false);
    EXPECT_DOUBLE_EQ(own.lights[0].specular.x, 200 * 0.5);
    EXPECT_DOUBLE_EQ(own.lights[0].specular.y, 200 * 0.5 / 2);  // tinted by half
    EXPECT_EQ(own.lights[0].diffuse.z, 0);
    EXPECT_EQ(own.shininess, 32);
    // Unlit: 255 Kd tint / 255 as the ambient term, no lights.
    const ReferenceLighting unlit = material_lighting(lighting, eye, target, m, {255, 127.5, 255}, true);
    EXPECT_TRUE(unlit.lights.empty());
    EXPECT_DOUBLE_EQ(unlit.ambient.x, 255);
    EXPECT_DOUBLE_EQ(unlit.ambient.y, 255 * 0.25 / 2);
    EXPECT_DOUBLE_EQ(unlit.ambient.z, 127.5);
    // A one-channel scene lights every channel with its channel 0.
    lighting.lights[0].level = {200, 0, 0};
    const ReferenceLighting mono = material_lighting(lighting, eye, target, kDefaultMaterial, glm::dvec3(255), false);
    EXPECT_DOUBLE_EQ(mono.lights[0].diffuse.z, 200 * q(0.8));
}

// The core's body of tests/data/models/NAME with its surface (test::load_with_surface), and its reference.
void load_surface_body(const std::string& name, LoadedBody& core, ReferenceBody& reference) {
    ASSERT_NO_FATAL_FAILURE(test::load_with_surface(name, core));
    ASSERT_EQ(reference_body_of(core, reference), Status::ok) << name;
}

TEST(ReferenceSurface, SplitBodiesKeepTheCoresVerticesOnTheirPositions) {
    for (const char* name : {"textured/numbered_cube.obj", "textured/uv_sphere.obj", "textured/three_materials.obj",
                             "textured/cornell_box.obj", "textured/cube-vertexcol.obj", "textured/spot.obj"}) {
        LoadedBody core;
        ReferenceBody reference;
        ASSERT_NO_FATAL_FAILURE(load_surface_body(name, core, reference));
        const Body& body = core.body();
        ASSERT_EQ(reference.positions.size(), body.positions.size()) << name;
        ASSERT_EQ(reference.vertex_normals.size(), body.positions.size()) << name;
        ASSERT_EQ(reference.triangles.size(), body.triangles.size()) << name;
        double worst_position = 0, worst_normal = 0;
        for (std::size_t v = 0; v < body.positions.size(); ++v) {
            const glm::dvec3 p = from_q16(body.positions[v]);
            const glm::dvec3 n(body.vertex_normals[v].x / 16384.0, body.vertex_normals[v].y / 16384.0,
                               body.vertex_normals[v].z / 16384.0);
            for (int c = 0; c < 3; ++c) {
                worst_position = std::max(worst_position, std::abs(p[c] - reference.positions[v][c]));
                worst_normal = std::max(worst_normal, std::abs(n[c] - reference.vertex_normals[v][c]));
            }
        }
        EXPECT_LE(worst_position, 1.0 / 65536) << name;  // the core's Q16.16 rounding of the same point
        EXPECT_LE(worst_normal, 1.0 / 4096) << name;     // accuracy_test's bound on 6.4's normals
        EXPECT_EQ(reference.uvs.size(), body.uvs.size()) << name;
        for (std::size_t v = 0; v < body.uvs.size(); ++v) {
            ASSERT_EQ(reference.uvs[v], glm::dvec2(from_q16(body.uvs[v].u.raw), from_q16(body.uvs[v].v.raw))) << name;
        }
        EXPECT_EQ(reference.colors.size(), body.colors.size()) << name;
        EXPECT_EQ(reference.face_materials.size(), body.face_materials.size()) << name;
        EXPECT_EQ(reference.materials.size(), body.materials.size()) << name;
        EXPECT_EQ(reference.textures.size(), body.textures.size()) << name;
    }
    // The numbered cube: 8 positions, split where the faces around one name other texture coordinates.
    LoadedBody cube;
    ReferenceBody reference;
    ASSERT_NO_FATAL_FAILURE(load_surface_body("textured/numbered_cube.obj", cube, reference));
    EXPECT_EQ(cube.report().corners.vertices_before, 8u);
    EXPECT_GT(reference.positions.size(), 8u);
    EXPECT_EQ(reference.textures.at(0).width, 192);
}

TEST(ReferenceSurface, ChannelsAsTheCoreCountsThem) {
    for (const char* name : {"textured/numbered_cube.obj", "textured/three_materials.obj",
                             "textured/cube-vertexcol.obj", "textured/tiny_texture.obj", "fer/kocka.obj"}) {
        LoadedBody core;
        ReferenceBody reference;
        ASSERT_NO_FATAL_FAILURE(load_surface_body(name, core, reference));
        for (const bool rgb : {false, true}) {
            for (const TextureUse use : {TextureUse::lit, TextureUse::unlit, TextureUse::off}) {
                Scene scene;
                scene.lighting.rgb = rgb;
                scene.texturing.use = use;
                EXPECT_EQ(lit_channels(reference, scene), fxr::lit_channels(core.body(), scene))
                    << name << " rgb " << rgb;
            }
        }
    }
    LoadedBody cube;
    ReferenceBody reference;
    ASSERT_NO_FATAL_FAILURE(load_surface_body("textured/numbered_cube.obj", cube, reference));
    EXPECT_EQ(lit_channels(reference, Scene{}), 1);  // grey, textured, one channel: the texels colour one level
}

// The floor y = 0 of side 2 facing +y, textured with u = (x + 1) / 2, v = (z + 1) / 2 by a 64x64
// texture whose texels are their own indices, seen obliquely.
constexpr const char* kFloor = "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nf 1 3 2\nf 1 4 3\n";
const glm::dvec3 kFloorEye{0.3125, 1.25, -2.5};  // exact in Q16.16, as the scene holds it

ReferenceBody textured_floor(Sampling sampling) {
    ReferenceBody floor;
    const auto loaded = load_reference_body(kFloor, "floor", floor);
    EXPECT_TRUE(loaded) << loaded.error();
    for (const glm::dvec3& p : floor.positions) floor.uvs.emplace_back((p.x + 1) / 2, (p.z + 1) / 2);
    Material m;
    m.texture = 0;
    floor.materials = {m};
    ReferenceTexture texture{std::vector<std::uint16_t>(64 * 64), 64, 64, sampling, Wrap::repeat};
    for (std::size_t k = 0; k < texture.texels.size(); ++k) texture.texels[k] = static_cast<std::uint16_t>(k);
    floor.textures = {texture};
    return floor;
}

// The floor point seen through the centre of pixel (x, y) of a 240x240 frame (Projection::lab():
// the square [-1.5, 1.5]^2 of the plane through the view point on the frame's side), or nothing.
std::optional<glm::dvec3> floor_point(int x, int y) {
    const glm::dvec3 forward = glm::normalize(-kFloorEye),
                     right = glm::normalize(glm::cross(forward, glm::dvec3(0, 1, 0)));
    const glm::dvec3 up = glm::cross(right, forward);
    const double focal = glm::length(kFloorEye) * 240 / 3;
    const glm::dvec3 dir = forward + (x + 0.5 - 120) / focal * right - (y + 0.5 - 120) / focal * up;
    const glm::dvec3 p = kFloorEye + (-kFloorEye.y / dir.y) * dir;
    if (std::abs(p.x) > 1 || std::abs(p.z) > 1) return std::nullopt;
    return p;
}

TEST(ReferenceSurface, TexelsFollowTheSurfacePointPerspectiveCorrectly) {
    // A directional light straight down: L.N = 1, level 255 ka + 200 kd (ka 0.1, kd 0.5 in Q1.15)
    // everywhere.
    Scene scene;
    scene.camera = test::camera_of(q16(kFloorEye.x, kFloorEye.y, kFloorEye.z), {}, q16(0, 1, 0), 0);
    scene.lighting = test::lab_light(q16(0, 1, 0), true, 255, kOneQ15 / 10, 200, kOneQ15 / 2);
    const double level = 255 * from_q15(kOneQ15 / 10) + 200 * 0.5;
    scene.mode = ShadeMode::flat;
    const ReferenceBody floor = textured_floor(Sampling::nearest);
    int compared = 0, linear_differs = 0;
    for (const bool perspective : {true, false}) {
        scene.texturing.perspective = perspective;
        ReferenceFrame frame;
        ASSERT_EQ(render_reference(floor, scene, 240, 240, {255, 255, 255}, {0, 0, 0}, frame), Status::ok);
        EXPECT_TRUE(frame.rgb && frame.surface);
        for (int y = 0; y < 240; ++y) {
            for (int x = 0; x < 240; ++x) {
                const std::optional<glm::dvec3> p = floor_point(x, y);
                const std::size_t i = static_cast<std::size_t>(y * 240 + x);
                if (!p || frame.texels[2 * i] < 0) continue;
                const glm::dvec2 st((p->x + 1) / 2 * 64, (1 - (p->z + 1) / 2) * 64);
                const auto near_border = [](double c) { return std::abs(c - std::round(c)) < 1e-6; };
                if (near_border(st.x) || near_border(st.y)) continue;
                const glm::ivec2 expected(static_cast<int>(std::floor(st.x)), static_cast<int>(std::floor(st.y)));
                const glm::ivec2 got(frame.texels[2 * i], frame.texels[2 * i + 1]);
                if (!perspective) {
                    linear_differs += got != expected ? 1 : 0;
                    continue;
                }
                ++compared;
                ASSERT_EQ(got, expected) << x << "," << y;
                // The texel (its index as RGB565 fields) times level / 255.
                const glm::dvec3 fields = fields_of(static_cast<std::uint16_t>(expected.y * 64 + expected.x)) *
                                          (level / 255);
                for (int c = 0; c < 3; ++c)
                    ASSERT_NEAR(frame.fields[3 * i + static_cast<std::size_t>(c)], fields[c], 1e-4) << x << "," << y;
            }
        }
    }
    EXPECT_GT(compared, 10000);
    EXPECT_GT(linear_differs, 1000);  // the mapping matters at this view
}

TEST(ReferenceSurface, UnlitWhiteShowsTheTexelAndOffTheMaterial) {
    Scene scene;
    scene.camera = test::camera_of(q16(kFloorEye.x, kFloorEye.y, kFloorEye.z), {}, q16(0, 1, 0), 0);
    scene.mode = ShadeMode::gouraud;
    ReferenceBody floor = textured_floor(Sampling::bilinear);
    scene.texturing.use = TextureUse::unlit;
    ReferenceFrame frame;
    ASSERT_EQ(render_reference(floor, scene, 240, 240, {255, 255, 255}, {0, 0, 0}, frame), Status::ok);
    const std::size_t centre = 120 * 240 + 120;
    ASSERT_GE(frame.texels[2 * centre], 0);
    // Bilinear samples of the index texture near its middle: its fields' weighted mean, unmodulated.
    const glm::dvec3 f(frame.fields[3 * centre], frame.fields[3 * centre + 1], frame.fields[3 * centre + 2]);
    EXPECT_EQ(frame.rgb565[centre], packed_fields(f));
    // Off: the material's colour (white) lit as untextured, no texels.
    scene.texturing.use = TextureUse::off;
    ASSERT_EQ(render_reference(floor, scene, 240, 240, {255, 255, 255}, {0, 0, 0}, frame), Status::ok);
    EXPECT_LT(frame.texels[2 * centre], 0);
    EXPECT_EQ(frame.channels[3 * centre], frame.channels[3 * centre + 2]);
    // A material naming a texture the body lacks: bad_texture, as the core.
    floor.textures.clear();
    scene.texturing.use = TextureUse::lit;
    EXPECT_EQ(render_reference(floor, scene, 240, 240, {255, 255, 255}, {0, 0, 0}, frame), Status::bad_texture);
}

}  // namespace
}  // namespace fxr::host
