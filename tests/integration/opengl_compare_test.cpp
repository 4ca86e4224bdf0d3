// fxr compare --reference opengl (host/reference/opengl_scene.hpp, opengl.hpp): what is refused
// and why, the lab's projection matrix against the float reference's camera, and, in a build with
// OSMesa, the core against the scene OpenGL draws: coverage, shading and projected vertices on the
// built-in cow and a lab body in both camera forms, and a scene OpenGL draws otherwise far off.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "compare_command.hpp"
#include "json.hpp"
#include "reference/opengl.hpp"
#include "reference/opengl_scene.hpp"
#include "test_bodies.hpp"

namespace fxr::host {
namespace {

#ifdef FXR_HAVE_OSMESA
constexpr bool kConfiguredWithOSMesa = true;
#else
constexpr bool kConfiguredWithOSMesa = false;
#endif

std::vector<std::string_view> views(const std::vector<std::string>& args) {
    return std::vector<std::string_view>(args.begin(), args.end());
}

void load_both(const std::string& name, LoadedBody& core, ReferenceBody& reference) {
    test::load_with_surface(name, core);
    ASSERT_EQ(reference_body_of(core, reference), Status::ok) << name;
}

Scene fov_scene(double degrees) {
    Scene scene;
    scene.camera.projection = Projection::field_of_view(Q16{static_cast<std::int32_t>(std::lround(degrees * kOneQ16))});
    return scene;
}

// ---- what is refused, without GL ----

TEST(OpenGLReference, ParsesTheReference) {
    const std::vector<std::string> opengl{"--reference", "opengl"}, float_glm{"--reference", "float"},
        bad{"--reference", "vulkan"};
    CompareOptions options;
    EXPECT_EQ(options.reference, ReferenceKind::float_glm);  // the default
    ASSERT_TRUE(parse_compare_options(views(opengl), options));
    EXPECT_EQ(options.reference, ReferenceKind::opengl);
    ASSERT_TRUE(parse_compare_options(views(float_glm), options));
    EXPECT_EQ(options.reference, ReferenceKind::float_glm);
    const auto refused = parse_compare_options(views(bad), options);
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().find("float or opengl"), std::string::npos) << refused.error();
}

// A build without OSMesa and GLU says so in one line naming the packages; the float reference
// never asks for them.
TEST(OpenGLReference, ABuildWithoutOSMesaNamesThePackages) {
    LoadedBody core;
    ReferenceBody reference;
    ASSERT_NO_FATAL_FAILURE(load_both("fer/kocka.obj", core, reference));
    const Scene scene;
    const auto refusal = check_reference(ReferenceKind::opengl, false, reference, scene);
    ASSERT_FALSE(refusal);
    EXPECT_EQ(refusal.error(), "--reference opengl: " + std::string(kNoOpenGLReference));
    EXPECT_EQ(refusal.error().find('\n'), std::string::npos);
    EXPECT_NE(refusal.error().find("libosmesa6-dev"), std::string::npos);
    EXPECT_NE(refusal.error().find("libglu1-mesa-dev"), std::string::npos);
    EXPECT_TRUE(check_reference(ReferenceKind::float_glm, false, reference, scene));
    EXPECT_TRUE(check_reference(ReferenceKind::opengl, true, reference, scene));
    EXPECT_EQ(opengl_reference_built(), kConfiguredWithOSMesa);
}

TEST(OpenGLReference, RefusesWhatFixedFunctionGLCannotDrawSo) {
    LoadedBody core, textured_core;
    ReferenceBody reference, textured;
    ASSERT_NO_FATAL_FAILURE(load_both("fer/kocka.obj", core, reference));
    ASSERT_NO_FATAL_FAILURE(load_both("textured/checker_plane.obj", textured_core, textured));
    Scene phong;
    phong.mode = ShadeMode::phong;
    Scene ortho;
    ortho.camera.projection = Projection::orthographic();
    Scene no_textures;
    no_textures.texturing.use = TextureUse::off;
    const struct {
        const ReferenceBody& body;
        const Scene& scene;
        const char* named;
    } refused[] = {{reference, phong, "phong"}, {reference, ortho, "--ortho"}, {textured, Scene{}, "--textures off"}};
    for (const auto& r : refused) {
        const auto refusal = check_opengl_support(r.body, r.scene);
        ASSERT_FALSE(refusal) << r.named;
        EXPECT_NE(refusal.error().find(r.named), std::string::npos) << refusal.error();
        EXPECT_EQ(refusal.error().find('\n'), std::string::npos) << refusal.error();
    }
    EXPECT_TRUE(check_opengl_support(textured, no_textures));
    EXPECT_TRUE(check_opengl_support(reference, fov_scene(40)));
}

// The lab's projection as GL's matrix puts every point where the float reference's camera does,
// depth included: the matrix GL is given is the lab's transform, not an approximation of it.
TEST(OpenGLReference, LabProjectionMatrixIsTheLabsTransform) {
    for (const double half : {0.0, 1.5}) {
        ReferenceCameraSpec spec{{2, 1.5, 3}, {0.1, 0, -0.2}, {0, 1, 0}, 0, half};
        ReferenceCamera camera{};
        ASSERT_EQ(make_reference_camera(spec, 320, 200, camera), Status::ok);
        const glm::dmat4 clip_of = lab_projection(camera) * camera.view;
        for (const glm::dvec3 p : {glm::dvec3(0.5, -0.3, 0.2), glm::dvec3(-1, 1, 1), glm::dvec3(0.9, 0.8, -0.7)}) {
            const ReferenceVertex expected = project(camera, p);
            ASSERT_TRUE(expected.drawable);
            const glm::dvec4 clip = clip_of * glm::dvec4(p, 1);
            const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
            // glViewport(0, 0, W, H), y turned down; window z with glDepthRange(0, 1).
            EXPECT_NEAR((ndc.x + 1) * 160, expected.screen.x, 1e-9);
            EXPECT_NEAR(200 - (ndc.y + 1) * 100, expected.screen.y, 1e-9);
            EXPECT_NEAR((ndc.z + 1) / 2, expected.depth, 1e-12);
        }
    }
}

// ---- the core against OpenGL (OSMesa builds) ----

#define SKIP_WITHOUT_OPENGL() \
    if (!opengl_reference_built()) GTEST_SKIP() << "this build has no OpenGL reference"

// The model `name` compared with OpenGL's frame of it (fxr compare --reference opengl) under the
// rest of `options`.
void compare_with_opengl(const std::string& name, CompareOptions options, CompareSummary& summary) {
    LoadedBody core;
    ReferenceBody reference;
    ASSERT_NO_FATAL_FAILURE(load_both(name, core, reference));
    options.reference = ReferenceKind::opengl;
    ASSERT_TRUE(run_comparison(core, reference, options, summary)) << name;
}

// Body, camera (0: the lab's; else the --fov degrees), mode.
class OpenGLCompare : public testing::TestWithParam<std::tuple<const char*, int, ShadeMode>> {};

TEST_P(OpenGLCompare, CoreMatchesOpenGL) {
    SKIP_WITHOUT_OPENGL();
    const auto [name, fov, mode] = GetParam();
    CompareOptions options;
    if (fov != 0) options.render.scene = fov_scene(fov);
    options.render.scene.mode = mode;
    CompareSummary summary;
    ASSERT_NO_FATAL_FAILURE(compare_with_opengl(name, options, summary));
    EXPECT_NE(summary.renderer.find("OpenGL"), std::string::npos) << summary.renderer;
    EXPECT_GT(summary.covered_int, 3000u);
    EXPECT_GE(summary.coverage_iou, 0.99);
    EXPECT_LE(static_cast<double>(summary.face_mismatch), 0.005 * static_cast<double>(summary.covered_int));
    // Gouraud: OpenGL interpolates perspective-correct, the core on the screen: a level more at most here.
    EXPECT_LE(summary.max_abs_err_shading, mode == ShadeMode::flat ? 1 : 2);
    EXPECT_GE(summary.within_1_shading, 0.999);
    EXPECT_LT(summary.vertex_err_px, 1.0 / 16);  // the core's 1/256 px and its Q16.16 positions
    EXPECT_LT(summary.vertex_err_mean_px, summary.vertex_err_px + 1e-12);
    EXPECT_GT(summary.vertex_err_mean_px, 0);
    EXPECT_EQ(summary.vertex_drawable_mismatch, 0u);
}

INSTANTIATE_TEST_SUITE_P(Bodies, OpenGLCompare,
                         testing::Combine(testing::Values("real/cow.obj", "fer/teddy.obj"), testing::Values(0, 40),
                                          testing::Values(ShadeMode::flat, ShadeMode::gouraud)),
                         [](const testing::TestParamInfo<OpenGLCompare::ParamType>& param_info) {
                             return test::test_name_of(std::get<0>(param_info.param)) +
                                    (std::get<1>(param_info.param) == 0 ? "_lab" : "_fov") +
                                    (std::get<2>(param_info.param) == ShadeMode::flat ? "_flat" : "_gouraud");
                         });

// Materials and vertex colours: each face's or vertex's colour from the float reference's
// surface lighting, the core's RGB565 fields within one step of GL's.
TEST(OpenGLReference, MaterialsAndVertexColoursMatch) {
    SKIP_WITHOUT_OPENGL();
    for (const auto& [name, mode] : {std::pair{"textured/cornell_box.obj", ShadeMode::flat},
                                     std::pair{"textured/cube-vertexcol.obj", ShadeMode::gouraud}}) {
        CompareOptions options;
        options.render.scene.mode = mode;
        options.render.scene.perspective_correct = true;
        CompareSummary summary;
        ASSERT_NO_FATAL_FAILURE(compare_with_opengl(name, options, summary));
        EXPECT_TRUE(summary.surface) << name;
        EXPECT_EQ(summary.channels, 3) << name;
        EXPECT_GE(summary.coverage_iou, 0.999) << name;
        EXPECT_LE(summary.max_abs_err_shading, 1) << name;
        EXPECT_GT(summary.fields.pixels, 5000u) << name;
        EXPECT_EQ(summary.fields.within_1, 1.0) << name;
    }
}

// GL's own projection (gluProject with the matrices GL holds) of every vertex is the float
// reference's within Mesa's single precision: both camera forms reach GL as the same matrices.
TEST(OpenGLReference, GluProjectIsTheFloatReferencesProjection) {
    SKIP_WITHOUT_OPENGL();
    LoadedBody core;
    ReferenceBody reference;
    ASSERT_NO_FATAL_FAILURE(load_both("fer/teddy.obj", core, reference));
    for (const int fov : {0, 40}) {
        RenderOptions options;
        options.width = 200;
        options.height = 150;
        if (fov != 0) options.scene = fov_scene(fov);
        ReferenceFrame float_frame, gl_frame;
        ASSERT_EQ(render_reference(reference, options, float_frame), Status::ok);
        ASSERT_TRUE(render_opengl(reference, options, float_frame, gl_frame));
        ASSERT_EQ(gl_frame.projected.size(), float_frame.projected.size());
        double worst = 0;
        for (std::size_t v = 0; v < gl_frame.projected.size(); ++v) {
            ASSERT_FALSE(std::isnan(gl_frame.projected[v].x)) << v;
            worst = std::max(worst, glm::length(gl_frame.projected[v] - float_frame.projected[v]));
        }
        std::cout << (fov == 0 ? "lab" : "fov") << ": gluProject within " << worst << " px of the float reference\n";
        EXPECT_LT(worst, 1e-3) << (fov == 0 ? "lab" : "fov");
    }
}

// The figures can fail: OpenGL's frame of the eye moved a quarter unit is outside the bounds
// CoreMatchesOpenGL holds (IoU 0.96 measured, a quarter of the pixels another face).
TEST(OpenGLReference, AnotherSceneIsFarOff) {
    SKIP_WITHOUT_OPENGL();
    LoadedBody core;
    ReferenceBody reference;
    ASSERT_NO_FATAL_FAILURE(load_both("fer/teddy.obj", core, reference));
    RenderOptions options;
    options.scene.mode = ShadeMode::flat;
    LevelFrame levels;
    ASSERT_TRUE(render_levels(core, options, levels));
    RenderOptions moved = options;
    moved.scene.camera.eye.x += kOneQ16 / 4;
    ReferenceFrame float_frame, gl_frame;
    ASSERT_EQ(render_reference(reference, moved, float_frame), Status::ok);
    ASSERT_TRUE(render_opengl(reference, moved, float_frame, gl_frame));
    std::vector<std::uint8_t> gl_levels, gl_covered;
    reference_levels(gl_frame, gl_levels, gl_covered);
    const LevelMetrics m =
        compare_levels(240, 240, {levels.levels, levels.covered, levels.faces}, {gl_levels, gl_covered, gl_frame.face});
    EXPECT_LT(m.coverage_iou, 0.99);
    EXPECT_GT(m.face_mismatch, m.both_covered / 4);
}

// OpenGL interpolates colours perspective-correct: on the cube's large faces the core's
// screen-linear Gouraud is many levels off it, and with --perspective within one.
TEST(OpenGLReference, GouraudColoursArePerspectiveCorrectInOpenGL) {
    SKIP_WITHOUT_OPENGL();
    CompareOptions options;
    options.render.scene.camera.eye = {kOneQ16, kOneQ16, 3 * kOneQ16};
    CompareSummary on_the_screen, perspective;
    ASSERT_NO_FATAL_FAILURE(compare_with_opengl("fer/kocka.obj", options, on_the_screen));
    options.render.scene.perspective_correct = true;
    ASSERT_NO_FATAL_FAILURE(compare_with_opengl("fer/kocka.obj", options, perspective));
    EXPECT_GT(on_the_screen.max_abs_err_shading, 10);
    EXPECT_LT(on_the_screen.within_1_shading, 0.5);
    EXPECT_LE(perspective.max_abs_err_shading, 1);
    EXPECT_EQ(perspective.within_1_shading, 1.0);
}

// Wire: GL walks lines by its own rule, but every line pixel has the other's within a pixel.
TEST(OpenGLReference, WireLinesWithinAPixel) {
    SKIP_WITHOUT_OPENGL();
    CompareOptions options;
    options.render.scene.mode = ShadeMode::wire;
    CompareSummary summary;
    ASSERT_NO_FATAL_FAILURE(compare_with_opengl("fer/kocka.obj", options, summary));
    EXPECT_GT(summary.covered_int, 500u);
    EXPECT_EQ(summary.coverage_mismatch_1px, 0u);
    EXPECT_GE(summary.coverage_iou, 0.5);
}

TEST(OpenGLReference, CommandPrintsTheReferenceOrRefusesInOneLine) {
    const std::vector<std::string> flat{"--reference", "opengl", "--size", "64x48", "--mode", "flat"},
        phong{"--reference", "opengl", "--size", "64x48", "--mode", "phong"};
    std::ostringstream out, err;
    const int status = run_compare(views(flat), out, err);
    if (!opengl_reference_built()) {
        EXPECT_EQ(status, 1);
        EXPECT_EQ(err.str(), "fxr compare: --reference opengl: " + std::string(kNoOpenGLReference) + "\n");
        EXPECT_EQ(out.str(), "");
        return;
    }
    ASSERT_EQ(status, 0) << err.str();
    const Json json = Json::parse(out.str());
    EXPECT_EQ(json["reference"], "opengl");
    EXPECT_TRUE(json["renderer"].is_string());
    EXPECT_TRUE(json["coverage_iou"].is_number());
    EXPECT_TRUE(json["vertex_err_mean_px"].is_number());
    std::ostringstream phong_out, phong_err;
    EXPECT_EQ(run_compare(views(phong), phong_out, phong_err), 2);
    EXPECT_EQ(phong_out.str(), "");
    const std::string message = phong_err.str();
    EXPECT_EQ(message.find('\n'), message.size() - 1) << message;
    EXPECT_TRUE(message.starts_with("fxr compare: --reference opengl compares wire, flat and gouraud")) << message;
}

}  // namespace
}  // namespace fxr::host
