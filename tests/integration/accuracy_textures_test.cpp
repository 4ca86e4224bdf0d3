// The integer core against the float reference on bodies with a surface (docs/textures.md, issue
// 29): the textured test meshes (numbered_cube, checker_plane at grazing views, uv_sphere, spot with
// spot_grid.png) with nearest and bilinear sampling, flat, Gouraud and Phong, texture coordinates
// perspective-correct and linear on the screen; and the meshes of several materials and of vertex
// colours (three_materials, cornell_box, cube-vertexcol) under one channel, four coloured lights with
// a highlight, frame_max and unlit. fxr compare's figures of a surface (compare_command.hpp): the
// texel each renderer's sample point falls in, and the RGB565 fields of the pixels that show the
// same face in both. docs/accuracy.md ("Surfaces") has the measured figures beside these bounds.
//
// What the bounds hold, textured: no pixel's sample point more than one texel step from the
// reference's (it falls in the neighbouring texel at a few per mille of the pixels, where the exact
// point lies within the division's and the planes' error of a texel's edge; at up to 7 % of them
// on a checkerboard seen at a grazing angle, whose far texels are a fraction of a pixel);
// where both take the same texel, nearest sampling within 0.75 of a field step (the core rounds
// once, to half a step), bilinear within a step at a share of pixels and a largest error that the
// same coordinate error times the texture's contrast allows. Materials and vertex colours: the
// levels within one and the fields within 0.75 of a step at every pixel that shows the same face.
#include <gtest/gtest.h>

#include <iostream>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "accuracy_bounds.hpp"
#include "compare_command.hpp"
#include "test_bodies.hpp"
#include "test_scenes.hpp"

namespace fxr::host {
namespace {

using test::k15;
using test::q16;

const char* mode_name(ShadeMode mode) {
    return mode == ShadeMode::flat      ? "flat"
           : mode == ShadeMode::gouraud ? "gouraud"
           : mode == ShadeMode::phong   ? "phong"
                                        : "wire";
}

// The checks every comparison passes (accuracy_test.cpp's): coverage, the faces shown, the vertices.
void expect_geometry(const CompareSummary& s, const std::string& what) {
    const double covered = static_cast<double>(s.covered_int);
    EXPECT_GT(s.covered_int, 500u) << what;
    EXPECT_LE(static_cast<double>(s.coverage_mismatch), test::kMaxCoverageMismatch * covered) << what;
    EXPECT_LE(static_cast<double>(s.face_mismatch), test::kMaxFaceMismatch * covered) << what;
    EXPECT_LE(s.vertex_err_px, 1.0 / 64) << what;
    EXPECT_EQ(s.vertex_drawable_mismatch, 0u) << what;
}

// ---- textures -----------------------------------------------------------------------------------

// A textured body and the eyes it is seen from: 4 orbiting the default eye (fxr compare --grid 4),
// or the given ones. `other_texels`: the largest share of compared pixels whose sample point falls
// in another texel than the reference's (measured, with a margin); bilinear: within_1 and max_step
// of the fields where both take the same texel.
struct TexturedBody {
    std::string name;
    const char* model;
    std::optional<std::string> texture{};  // --texture, under tests/data/models
    std::vector<Vec3q16> eyes{};
    double other_texels;
    double bilinear_within_1;
    double bilinear_max_step;
};

// The bounds: the worst of the case's eyes, over the modes and mappings, measured (fxr compare
// --grid 4, docs/accuracy.md) with a margin.
const TexturedBody kTexturedBodies[] = {
    // Measured: other 0.0035, bilinear within_1 0.993, max_step 1.75.
    {"numbered_cube", "textured/numbered_cube.obj", {}, {}, 0.005, 0.98, 2.5},
    // Seen at a grazing angle from three sides: the texture repeats 4 x 4 times over two triangles.
    // Measured: other 0.0705, bilinear within_1 0.913, max_step 2.45 (a texel of the checker is a
    // fraction of a pixel along the view: a sample there is all edge).
    {"checker_plane_grazing",
     "textured/checker_plane.obj",
     {},
     {q16(0, 0.25, 2.5), q16(2.4, 0.3, 0.6), q16(-1.8, 0.2, -1.8)},
     0.085,
     0.89,
     3.5},
    // Measured: other 0.0035, bilinear within_1 0.984, max_step 2.23.
    {"uv_sphere", "textured/uv_sphere.obj", {}, {}, 0.005, 0.97, 3},
    // Small faces (5,856): measured other 0.0018, bilinear within_1 0.983, max_step 2.04.
    {"spot", "textured/spot.obj", std::string("textured/spot_grid.png"), {}, 0.003, 0.97, 3},
};

void PrintTo(const TexturedBody& body, std::ostream* os) { *os << body.name; }

using TexturedCase = std::tuple<TexturedBody, ShadeMode, Sampling, bool>;  // ..., perspective-correct texels

class TexturedAccuracy : public testing::TestWithParam<TexturedCase> {};

TEST_P(TexturedAccuracy, WithinBounds) {
    const auto& [body, mode, sampling, perspective] = GetParam();
    TextureOptions textures;
    textures.sampling = sampling;
    textures.texture = body.texture;
    LoadedBody core;
    ASSERT_NO_FATAL_FAILURE(test::load_with_surface(body.model, core, textures));
    ReferenceBody reference;
    ASSERT_EQ(reference_body_of(core, reference), Status::ok);
    CompareOptions options;
    options.render.scene.mode = mode;
    options.render.scene.texturing.perspective = perspective;
    const std::vector<Vec3q16> eyes = body.eyes.empty() ? grid_eyes(options.render.scene.camera, 4) : body.eyes;
    const std::string what = body.name + " " + mode_name(mode) +
                             (sampling == Sampling::bilinear ? " bilinear" : " nearest") +
                             (perspective ? " perspective" : " linear");
    for (const Vec3q16& eye : eyes) {
        options.render.scene.camera.eye = eye;
        CompareSummary s;
        ASSERT_TRUE(run_comparison(core, reference, options, s));
        std::cout << what << " at " << eye.x / 65536.0 << "," << eye.y / 65536.0 << "," << eye.z / 65536.0
                  << ": covered " << s.covered_int << ", texels " << s.texel_pixels << " other " << s.texel_other_ratio
                  << " far " << s.texel_far_ratio << ", same texel fields max " << s.textured_fields.max_step
                  << " mean " << s.textured_fields.mean_step << " within_1 " << s.textured_fields.within_1 << " ("
                  << s.textured_fields.pixels << " px)\n";
        expect_geometry(s, what);
        ASSERT_TRUE(s.surface && s.texels_measured) << what;
        EXPECT_GT(s.texel_pixels, 500u) << what;
        // No sample point more than one texel step off; the neighbour's share as measured.
        EXPECT_EQ(s.texel_far_ratio, 0.0) << what;
        EXPECT_LE(s.texel_other_ratio, body.other_texels) << what;
        EXPECT_GT(s.textured_fields.pixels, s.texel_pixels / 2) << what;
        if (sampling == Sampling::nearest) {
            EXPECT_LE(s.textured_fields.max_step, 0.75) << what;
            EXPECT_EQ(s.textured_fields.within_1, 1.0) << what;
        } else {
            EXPECT_LE(s.textured_fields.max_step, body.bilinear_max_step) << what;
            EXPECT_GE(s.textured_fields.within_1, body.bilinear_within_1) << what;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Textures, TexturedAccuracy,
                         testing::Combine(testing::ValuesIn(kTexturedBodies),
                                          testing::Values(ShadeMode::flat, ShadeMode::gouraud, ShadeMode::phong),
                                          testing::Values(Sampling::nearest, Sampling::bilinear), testing::Bool()),
                         [](const testing::TestParamInfo<TexturedCase>& param_info) {
                             const TexturedCase& c = param_info.param;
                             return std::get<0>(c).name + "_" + mode_name(std::get<1>(c)) +
                                    (std::get<2>(c) == Sampling::bilinear ? "_bilinear" : "_nearest") +
                                    (std::get<3>(c) ? "_perspective" : "_linear");
                         });

// ---- materials and vertex colours -----------------------------------------------------------------

// Four coloured lights, two of them directional, with a highlight (the materials' own Ks and Ns
// where they give them), whose sum exceeds 255 on parts of the bodies: --rgb --color ffffff
// --ambient 255,0.15 --diffuse 255,0.6 --specular 0.35,24 --light -2,4,5:ff503c --sun
// 1,1,1:3cdc5a --light 2,-1,3:285aff --sun -1,-0.5,2:787878 (the options' rgb lighting takes the
// surface colour into ka and kd: white leaves them).
Lighting four_lights() {
    Lighting lighting = Scene{}.lighting;
    lighting.rgb = true;
    lighting.ambient_level = {255, 255, 255};
    lighting.ambient_k = same_k(k15(0.15));
    lighting.diffuse_k = same_k(k15(0.6));
    lighting.specular_k = same_k(k15(0.35));
    lighting.shininess = 24;
    test::four_coloured_lights(lighting);
    return lighting;
}

struct MaterialScene {
    std::string name;
    Lighting lighting;
    TextureUse use = TextureUse::lit;
    double mean_abs_err_shading = 0.1;  // measured at most 0.058 (three_materials, Gouraud, one channel)
};

std::vector<MaterialScene> material_scenes() {
    // --ambient 255,0.4 --diffuse 255,1 --range frame-max: the peak beyond 255, scaled.
    Lighting frame_max = Scene{}.lighting;
    frame_max.ambient_k = same_k(k15(0.4));
    frame_max.diffuse_k = same_k(k15(1));
    frame_max.range = RangePolicy::frame_max;
    return {{"one_channel", Scene{}.lighting},
            {"four_lights", four_lights()},
            {"frame_max", frame_max},
            // 255 Kd is a tie of the rounding to levels (three_materials' Kd 0.9: 229.5), which the
            // core's Q1.15 Kd takes to either side: measured 0.83.
            {"unlit", Scene{}.lighting, TextureUse::unlit, 0.9}};
}

// A body of materials or vertex colours and the eyes it is seen from: 4 orbiting the default eye
// (fxr compare --grid 4), or the given ones.
struct MaterialBody {
    std::string name;
    const char* model;
    std::vector<Vec3q16> eyes{};
};

const MaterialBody kMaterialBodies[] = {
    {"three_materials", "textured/three_materials.obj"},
    // Into the open box, from in front of it: seen from outside, the walls' backs are one colour and
    // the blocks' faces on the floor lie in its plane (the faces shown there are either's).
    {"cornell_box",
     "textured/cornell_box.obj",
     {q16(0, 0, -3), q16(0.8, 0.5, -2.8), q16(-0.9, -0.3, -2.8), q16(0.3, 1.0, -2.7)}},
    {"cube_vertexcol", "textured/cube-vertexcol.obj"},
};

void PrintTo(const MaterialBody& body, std::ostream* os) { *os << body.name; }
void PrintTo(const MaterialScene& scene, std::ostream* os) { *os << scene.name; }

using MaterialCase = std::tuple<MaterialBody, ShadeMode, MaterialScene>;

class MaterialAccuracy : public testing::TestWithParam<MaterialCase> {};

TEST_P(MaterialAccuracy, WithinBounds) {
    const auto& [body, mode, scene] = GetParam();
    LoadedBody core;
    ASSERT_NO_FATAL_FAILURE(test::load_with_surface(body.model, core));
    ReferenceBody reference;
    ASSERT_EQ(reference_body_of(core, reference), Status::ok);
    CompareOptions options;
    options.render.scene.mode = mode;
    options.render.scene.lighting = scene.lighting;
    options.render.scene.texturing.use = scene.use;
    const std::vector<Vec3q16> eyes = body.eyes.empty() ? grid_eyes(options.render.scene.camera, 4) : body.eyes;
    const std::string what = body.name + " " + mode_name(mode) + " " + scene.name;
    for (const Vec3q16& eye : eyes) {
        options.render.scene.camera.eye = eye;
        CompareSummary s;
        ASSERT_TRUE(run_comparison(core, reference, options, s));
        std::cout << what << " at " << eye.x / 65536.0 << "," << eye.y / 65536.0 << "," << eye.z / 65536.0
                  << ": covered " << s.covered_int << ", faces " << s.face_mismatch << ", shading max "
                  << s.max_abs_err_shading << " within_1 " << s.within_1_shading << " mean " << s.mean_abs_err_shading
                  << ", fields max " << s.fields.max_step << " mean " << s.fields.mean_step << " within_1 "
                  << s.fields.within_1 << "\n";
        expect_geometry(s, what);
        EXPECT_EQ(s.channels, 3) << what;  // a surface: three channels, whatever the scene's lighting
        ASSERT_TRUE(s.surface) << what;
        EXPECT_FALSE(s.texels_measured) << what;
        EXPECT_LE(s.max_abs_err_shading, 1) << what;
        EXPECT_GE(s.within_1_shading, test::kMinShadingWithinOne) << what;
        EXPECT_LE(s.mean_abs_err_shading, scene.mean_abs_err_shading) << what;
        EXPECT_LE(s.fields.max_step, 0.75) << what;
        EXPECT_EQ(s.fields.within_1, 1.0) << what;
    }
}

INSTANTIATE_TEST_SUITE_P(Materials, MaterialAccuracy,
                         testing::Combine(testing::ValuesIn(kMaterialBodies),
                                          testing::Values(ShadeMode::flat, ShadeMode::gouraud, ShadeMode::phong),
                                          testing::ValuesIn(material_scenes())),
                         [](const testing::TestParamInfo<MaterialCase>& param_info) {
                             const MaterialCase& c = param_info.param;
                             return std::get<0>(c).name + "_" + mode_name(std::get<1>(c)) + "_" + std::get<2>(c).name;
                         });

// Phong with TextureUse::unlit on a white textured material draws the texel itself (frame_faces.hpp's
// plain texels: the corners carry the texels alone; before, the shader read Phong's normal as
// s q, t q and q and the texture was noise). The bound is nearest sampling's above.
TEST(TexturedAccuracy, PhongUnlitDrawsTheTexels) {
    LoadedBody core;
    ASSERT_NO_FATAL_FAILURE(test::load_with_surface("textured/numbered_cube.obj", core));
    ReferenceBody reference;
    ASSERT_EQ(reference_body_of(core, reference), Status::ok);
    CompareOptions options;
    options.render.scene.mode = ShadeMode::phong;
    options.render.scene.texturing.use = TextureUse::unlit;
    CompareSummary s;
    ASSERT_TRUE(run_comparison(core, reference, options, s));
    EXPECT_LE(s.textured_fields.max_step, 0.75);
    EXPECT_GE(s.fields.within_1, 0.95);  // measured 0.13 before the mend
}

}  // namespace
}  // namespace fxr::host
