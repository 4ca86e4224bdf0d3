// The float reference (host/reference.*): its two camera paths against each other and against hand
// values, the integer core against it (projection, placement, normals), and its frames against
// values worked out by hand or by ray casting.
#include <gtest/gtest.h>

#include <fxr/detail/shade.hpp>

#include "test_scenes.hpp"

#include "measure/measure_targets.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include <fxr/detail/view.hpp>
#include "file_io.hpp"
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include "reference.hpp"
#include "render_command.hpp"
#include <fxr/target.hpp>
#include "reference_bodies.hpp"
#include "test_bodies.hpp"

namespace fxr::host {
namespace {
using namespace fxr::detail;  // the core's internals under test

Vec3q16 q16(double x, double y, double z) {
    return {static_cast<std::int32_t>(std::lround(x * 65536)), static_cast<std::int32_t>(std::lround(y * 65536)),
            static_cast<std::int32_t>(std::lround(z * 65536))};
}

ReferenceCamera make_camera(const ReferenceCameraSpec& spec, int width, int height) {
    ReferenceCamera camera{};
    EXPECT_EQ(make_reference_camera(spec, width, height, camera), Status::ok);
    return camera;
}

// Random points of the work space, Q16.16, so that the core and the reference see the same values.
struct Points {
    std::uint32_t seed = 12345;
    std::int32_t coordinate() {
        seed = seed * 1664525u + 1013904223u;
        return static_cast<std::int32_t>((seed >> 8) % 131072) - 65536;
    }
    Vec3q16 next() { return {coordinate(), coordinate(), coordinate()}; }
};

glm::dvec3 exact(const Vec3q16& v) { return {v.x / 65536.0, v.y / 65536.0, v.z / 65536.0}; }

const ReferenceCameraSpec kCameras[] = {
    // the lab's form with the fixed square [-1.5, 1.5]^2
    {{1, 1, 3}, {0, 0, 0}, {0, 1, 0}, 0, 1.5},
    {{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 0, 1.5},
    {{-2.5, 0.75, -1.25}, {0.1, -0.2, 0.3}, {0.2, 1, -0.1}, 0, 1.5},
    {{0.5, 4, 0.25}, {0, 0, 0}, {0, 0, -1}, 0, 1.5},  // from above, up along -z
    {{3, -2, 2.5}, {0, 0.5, 0}, {0, 1, 1}, 0, 1.5},   // up not perpendicular to the view direction
    {{0, 0, -6}, {0, 0, 0}, {1, 1, 0}, 0, 1.5},
};

// ---- the camera ----

TEST(ReferenceCamera, LabViewHandValues) {
    // Eye on +z looking at the origin, up +y: view (x, y, 3 - z); x keeps its sign (T5's mirror
    // undoes the half turn of T3).
    const glm::dmat4 t = lab_view_matrix({0, 0, 3}, {0, 0, 0}, {0, 1, 0});
    const glm::dvec4 v = t * glm::dvec4(1, 0.5, 0, 1);
    EXPECT_NEAR(v.x, 1, 1e-15);
    EXPECT_NEAR(v.y, 0.5, 1e-15);
    EXPECT_NEAR(v.z, 3, 1e-15);
    // From -z the world's +x is on the left of the screen.
    const glm::dvec4 w = lab_view_matrix({0, 0, -3}, {0, 0, 0}, {0, 1, 0}) * glm::dvec4(1, 0.5, 0, 1);
    EXPECT_EQ(w, glm::dvec4(-1, 0.5, 3, 1));
}

TEST(ReferenceCamera, LookAtBasisIsTheLabBasisWithZMirrored) {
    const glm::dmat4 mirror_z = glm::scale(glm::dmat4(1.0), glm::dvec3(1, 1, -1));
    for (const ReferenceCameraSpec& c : kCameras) {
        const glm::dmat4 lab = lab_view_matrix(c.eye, c.target, c.up);
        const glm::dmat4 look = mirror_z * glm::lookAt(c.eye, c.target, c.up);
        for (int col = 0; col < 4; ++col) {
            for (int row = 0; row < 4; ++row) EXPECT_NEAR(lab[col][row], look[col][row], 1e-12) << col << row;
        }
    }
}

TEST(ReferenceCamera, ProjectionHandValues) {
    // Lab form, H = 3: the plane square [-1.5, 1.5]^2 spans 240 px, 80 px per unit on the plane.
    const ReferenceCamera lab = make_camera({{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 0, 1.5}, 240, 240);
    const ReferenceVertex right_edge = project(lab, {1.5, 0, 0});
    EXPECT_TRUE(right_edge.drawable);
    EXPECT_NEAR(right_edge.screen.x, 240, 1e-12);
    EXPECT_NEAR(right_edge.screen.y, 120, 1e-12);
    EXPECT_NEAR(project(lab, {0, 1, 1}).screen.y, 0, 1e-12);  // z = 2: y H / z = 1.5, the top edge
    // 320x240 uses the shorter side: (1.5, -1.5) on the plane lands at (160 + 120, 120 + 120).
    const ReferenceVertex corner =
        project(make_camera({{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 0, 1.5}, 320, 240), {1.5, -1.5, 0});
    EXPECT_NEAR(corner.screen.x, 280, 1e-12);
    EXPECT_NEAR(corner.screen.y, 240, 1e-12);
    // fov 90: cot 45 = 1; view (1, 1, 2) has x/z = y/z = 0.5, 60 px from the centre.
    const ReferenceVertex fov = project(make_camera({{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 90}, 240, 240), {1, 1, 1});
    EXPECT_NEAR(fov.screen.x, 180, 1e-12);
    EXPECT_NEAR(fov.screen.y, 60, 1e-12);
    // Depth: n = 3 - sqrt 3, f = 3 + sqrt 3, (1/n - 1/z) / (1/n - 1/f) for both forms.
    const double n = 3 - std::sqrt(3.0), f = 3 + std::sqrt(3.0), z = 2.5;
    const double depth = (1 / n - 1 / z) / (1 / n - 1 / f);
    EXPECT_NEAR(project(lab, {0.1, 0.2, 0.5}).depth, depth, 1e-12);
    EXPECT_NEAR(fov.depth, (1 / n - 1 / 2.0) / (1 / n - 1 / f), 1e-12);
}

TEST(ReferenceCamera, FittedLabFormShowsTheSphereWithAMargin) {
    // The sphere of radius 1 about the origin from (0,0,3): seen within sin a = 1/3, its outline at
    // f tan a = f / sqrt 8 from the centre, 8/9 of the 120 px half side, from any distance.
    for (const double distance : {3.0, 30.0}) {
        const ReferenceCamera fitted =
            make_camera({{0, 0, distance}, {0, 0, 0}, {0, 1, 0}, 0, 0, {0, 0, 0}, 1}, 240, 240);
        const double tangent = 1 / std::sqrt(distance * distance - 1);
        EXPECT_NEAR(fitted.focal_px * tangent, 120 * 8 / 9.0, 1e-9);
    }
    // An eye inside the sphere sees 120 degrees across the shorter side.
    const ReferenceCamera inside = make_camera({{0, 0, 0.5}, {0, 0, 0}, {0, 1, 0}, 0, 0, {0, 0, 0}, 1}, 320, 240);
    EXPECT_NEAR(inside.focal_px * std::sqrt(3.0), 120, 1e-9);
}

TEST(ReferenceCamera, LabFormEqualsFovFormOfTheSameSquare) {
    // At a square viewport the lab's plane square [-1.5, 1.5]^2 at distance H is the field of view
    // 2 atan(1.5 / H).
    for (const ReferenceCameraSpec& c : kCameras) {
        const double h = glm::length(c.target - c.eye);
        ReferenceCameraSpec fov = c;
        fov.fov_deg = 2 * std::atan(1.5 / h) * 180 / std::acos(-1.0);
        for (int side : {240, 101}) {
            const ReferenceCamera lab_camera = make_camera(c, side, side), fov_camera = make_camera(fov, side, side);
            Points points;
            for (int i = 0; i < 500; ++i) {
                const glm::dvec3 p = exact(points.next());
                const ReferenceVertex a = project(lab_camera, p), b = project(fov_camera, p);
                ASSERT_TRUE(a.drawable && b.drawable);
                EXPECT_NEAR(a.screen.x, b.screen.x, 1e-9);
                EXPECT_NEAR(a.screen.y, b.screen.y, 1e-9);
                EXPECT_NEAR(a.view_z, b.view_z, 1e-12);
                EXPECT_NEAR(a.depth, b.depth, 1e-12);
            }
        }
    }
}

TEST(ReferenceCamera, NearPlaneAndGuardBand) {
    const ReferenceCamera camera = make_camera({{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 0, 1.5}, 240, 240);
    EXPECT_FALSE(project(camera, {0, 0, 3}).drawable);
    EXPECT_FALSE(project(camera, {0.5, 0.5, 4}).drawable);
    EXPECT_FALSE(project(camera, {0, 0, 3 - 1.0 / 128}).drawable);
    EXPECT_TRUE(project(camera, {0, 0, 3 - 1.0 / 32}).drawable);
    EXPECT_FALSE(project(camera, {1000, 0, 3 - 1.0 / 16}).drawable);
    EXPECT_TRUE(std::isnan(project(camera, {1000, 0, 3 - 1.0 / 16}).screen.x));
}

TEST(ReferenceCamera, RejectsWhatTheCoreRejects) {
    ReferenceCamera camera{};
    EXPECT_EQ(make_reference_camera({{1, 1, 1}, {1, 1, 1}, {0, 1, 0}, 0}, 240, 240, camera), Status::bad_camera);
    EXPECT_EQ(make_reference_camera({{0, 3, 0}, {0, 0, 0}, {0, 1, 0}, 0}, 240, 240, camera), Status::bad_camera);
    EXPECT_EQ(make_reference_camera({{0, 0, 3}, {0, 0, 0}, {0, 0, 0}, 0}, 240, 240, camera), Status::bad_camera);
    EXPECT_EQ(make_reference_camera({{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 180}, 240, 240, camera), Status::out_of_range);
    EXPECT_EQ(make_reference_camera({{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 0}, 0, 240, camera), Status::bad_frame_size);
    EXPECT_EQ(make_reference_camera({{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 0}, 240, 4097, camera), Status::bad_frame_size);
}

// The core's make_view + project on Q16.16 inputs against the reference on the same values.
struct ProjectionError {
    double screen = 0, depth = 0;
};

void compare_projection(const Camera& core_camera, int width, int height, const std::vector<Vec3q16>& core_points,
                        const std::vector<glm::dvec3>& points, ProjectionError& worst) {
    View view{};
    ASSERT_EQ(make_view(core_camera, {width, height}, kWorkSpaceBounds, view), Status::ok);
    const ReferenceCamera camera = make_camera(to_reference(core_camera), width, height);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const ScreenVertex s = project(view, core_points[i]);
        const ReferenceVertex r = project(camera, points[i]);
        ASSERT_EQ(s.drawable, r.drawable) << i;
        if (!s.drawable) continue;
        worst.screen = std::max({worst.screen, std::abs(std::ldexp(s.x_q8, -kSubpixelBits) - r.screen.x),
                                 std::abs(std::ldexp(s.y_q8, -kSubpixelBits) - r.screen.y)});
        worst.depth = std::max(worst.depth, std::abs(s.depth_q30 / 1073741824.0 - r.depth));
    }
}

std::vector<Camera> core_cameras() {
    std::vector<Camera> cameras;
    for (const ReferenceCameraSpec& c : kCameras) {
        for (std::int32_t fov : {0, 45 << 16, 60 << 16, 100 << 16}) {
            cameras.push_back(test::camera_of(q16(c.eye.x, c.eye.y, c.eye.z), q16(c.target.x, c.target.y, c.target.z),
                                              q16(c.up.x, c.up.y, c.up.z), fov));
        }
    }
    return cameras;
}

TEST(ReferenceCamera, CoreProjectsWithinOneSixteenthPixel) {
    Points random;
    std::vector<Vec3q16> core_points;
    std::vector<glm::dvec3> points;
    for (int i = 0; i < 1000; ++i) {
        core_points.push_back(random.next());
        points.push_back(exact(core_points.back()));
    }
    ProjectionError worst;
    for (const Camera& camera : core_cameras()) {
        for (const auto& [w, h] : {std::pair{240, 240}, {320, 240}, {240, 320}, {97, 61}}) {
            compare_projection(camera, w, h, core_points, points, worst);
        }
    }
    std::cout << "random points: worst projected error " << worst.screen << " px, depth " << worst.depth << "\n";
    EXPECT_LE(worst.screen, 1.0 / 16);
    EXPECT_LE(worst.depth, 1e-4);  // the core's r is sqrt 3 rounded up to Q16.16
}

// ---- the body ----

double worst_component_error(std::span<const Vec3q14> core, const std::vector<glm::dvec3>& reference) {
    double worst = 0;
    for (std::size_t i = 0; i < core.size(); ++i) {
        const glm::dvec3 c{core[i].x / 16384.0, core[i].y / 16384.0, core[i].z / 16384.0};
        const glm::dvec3 d = glm::abs(c - reference[i]);
        worst = std::max({worst, d.x, d.y, d.z});
    }
    return worst;
}

class ReferenceModels : public testing::TestWithParam<const char*> {};

TEST_P(ReferenceModels, CoreNormalsPositionsAndProjectionMatch) {
    LoadedBody core;
    ReferenceBody reference;
    ASSERT_NO_FATAL_FAILURE(test::load_both(GetParam(), core, reference));
    ASSERT_EQ(reference.positions.size(), core.vertex_count());
    ASSERT_EQ(reference.triangles.size(), core.body().triangles.size());
    const double vertex_normals = worst_component_error(core.body().vertex_normals, reference.vertex_normals);
    const double face_normals = worst_component_error(core.body().face_normals, reference.face_normals);
    double positions = 0;
    std::vector<glm::dvec3> core_positions;
    for (std::size_t i = 0; i < reference.positions.size(); ++i) {
        core_positions.push_back(exact(core.body().positions[i]));
        const glm::dvec3 d = glm::abs(core_positions.back() - reference.positions[i]);
        positions = std::max({positions, d.x, d.y, d.z});
    }
    // Each side projects its own placed positions: the error includes the core's placement.
    const std::vector<Vec3q16> core_points(core.body().positions.begin(), core.body().positions.end());
    ProjectionError lab, fov;
    const Camera default_camera = Scene{}.camera;
    compare_projection(default_camera, 240, 240, core_points, reference.positions, lab);
    compare_projection(test::camera_of(q16(0, 0.5, 3.5), {0, 0, 0}, q16(0, 1, 0), 40 << 16), 320, 240, core_points,
                       reference.positions, fov);
    std::cout << GetParam() << ": worst vertex normal component error " << vertex_normals << " (2^"
              << std::log2(vertex_normals) << "), face normal " << face_normals << ", placed position " << positions
              << ", projected lab " << lab.screen << " px, fov " << fov.screen << " px\n";
    EXPECT_LE(vertex_normals, 1.0 / 4096);
    EXPECT_LE(face_normals, 1.0 / 4096);
    EXPECT_LE(positions, 1.0 / 65536);
    EXPECT_LE(lab.screen, 1.0 / 16);
    EXPECT_LE(fov.screen, 1.0 / 16);
}

INSTANTIATE_TEST_SUITE_P(Models, ReferenceModels,
                         testing::Values("fer/teddy.obj", "real/bunny.obj", "fer/bull.obj", "fer/tsd00.obj"));

TEST(ReferenceBody, PlacementAndNormalsByHand) {
    // A 2 x 1 x 0 rectangle at (10, 20, 30): centred and scaled by 2/2, normal +z.
    ReferenceBody body;
    const auto rectangle =
        load_reference_body("v 9 19.5 30\nv 11 19.5 30\nv 11 20.5 30\nv 9 20.5 30\nf 1 2 3 4\n", "r", body);
    ASSERT_TRUE(rectangle) << rectangle.error();
    EXPECT_EQ(body.positions[0], glm::dvec3(-1, -0.5, 0));
    EXPECT_EQ(body.positions[2], glm::dvec3(1, 0.5, 0));
    EXPECT_EQ(body.face_normals[0], glm::dvec3(0, 0, 1));
    EXPECT_EQ(body.vertex_normals[3], glm::dvec3(0, 0, 1));
    // Two faces at a right angle: the shared vertices get the normalised sum (1, 0, 1) / sqrt 2.
    const auto corner = load_reference_body("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 4 3\n", "r", body);
    ASSERT_TRUE(corner) << corner.error();
    EXPECT_NEAR(body.vertex_normals[0].x, -std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(body.vertex_normals[0].z, -std::sqrt(0.5), 1e-15);
    const auto same = load_reference_body("v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n", "same", body);
    ASSERT_FALSE(same);
    EXPECT_EQ(same.error(), "same: " + std::string(status_text(Status::zero_extent)));
    const auto bad = load_reference_body("v 1 1 1\nf 1 2 3\n", "bad", body);
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().rfind("bad:2: ", 0), 0u) << bad.error();
}

// ---- frames ----

Scene scene_of(const ReferenceCameraSpec& c, ShadeMode mode, CullMode cull, const Lighting& lighting) {
    return {test::camera_of(q16(c.eye.x, c.eye.y, c.eye.z), q16(c.target.x, c.target.y, c.target.z),
                            q16(c.up.x, c.up.y, c.up.z), static_cast<std::int32_t>(std::lround(c.fov_deg * 65536))),
            lighting, mode, cull};
}

const Lighting kLighting = test::lab_light(q16(-2, 4, 5), false, 255, kOneQ15 / 5, 255, kOneQ15 * 4 / 5);
constexpr Rgb888 kColor{200, 100, 50};
constexpr Rgb888 kBackground{0x1C, 0x22, 0x2E};

// The work-space cube [-1, 1]^3 hit by the ray through each pixel centre, by the slab method: the
// view depth of the hit, or NaN.
double ray_cast_cube(const ReferenceCameraSpec& c, double focal, int size, int px, int py) {
    const glm::dvec3 forward = glm::normalize(c.target - c.eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, c.up));
    const glm::dvec3 up = glm::cross(right, forward);
    const double x = (px + 0.5 - size / 2.0) / focal, y = -(py + 0.5 - size / 2.0) / focal;
    const glm::dvec3 dir = forward + x * right + y * up;  // view z of a point at t dir is t
    double enter = 0, leave = 1e30;
    for (int axis = 0; axis < 3; ++axis) {
        const double t1 = (-1 - c.eye[axis]) / dir[axis], t2 = (1 - c.eye[axis]) / dir[axis];
        enter = std::max(enter, std::min(t1, t2));
        leave = std::min(leave, std::max(t1, t2));
    }
    return enter <= leave ? enter : std::nan("");
}

TEST(ReferenceRender, CubeFromACornerByRayCasting) {
    ReferenceBody cube;
    const auto text = read_file(test::model_path("fer/kocka.obj"));
    ASSERT_TRUE(text) << text.error();
    const auto loaded = load_reference_body(*text, "kocka", cube);
    ASSERT_TRUE(loaded) << loaded.error();
    const ReferenceCameraSpec corner{{3, 2.5, 2}, {0, 0, 0}, {0, 1, 0}, 0};
    ReferenceFrame frame;
    for (CullMode cull : {CullMode::scene, CullMode::screen}) {
        ASSERT_EQ(render_reference(cube, scene_of(corner, ShadeMode::flat, cull, kLighting), 240, 240, kColor,
                                   kBackground, frame),
                  Status::ok);
        EXPECT_EQ(frame.stats.triangles, 12u);
        EXPECT_EQ(frame.stats.culled, 6u);
        EXPECT_EQ(frame.stats.rejected, 0u);
        EXPECT_EQ(frame.stats.drawn, 6u);
    }
    ASSERT_EQ(render_reference(cube, scene_of(corner, ShadeMode::gouraud, CullMode::none, kLighting), 240, 240, kColor,
                               kBackground, frame),
              Status::ok);
    EXPECT_EQ(frame.stats.culled, 0u);
    EXPECT_EQ(frame.stats.drawn, 12u);
    // Every pixel whose centre ray hits the cube is covered, at the hit's depth, and no other.
    const double h = glm::length(corner.eye), focal = h * 240 / 3;
    const double n = h - std::sqrt(3.0), f = h + std::sqrt(3.0);
    int covered = 0;
    for (int y = 0; y < 240; ++y) {
        for (int x = 0; x < 240; ++x) {
            const std::size_t i = static_cast<std::size_t>(y * 240 + x);
            const double z = ray_cast_cube(corner, focal, 240, x, y);
            ASSERT_EQ(std::isnan(z), std::isnan(frame.intensity[i])) << x << "," << y;
            if (std::isnan(z)) {
                EXPECT_EQ(frame.depth[i], 1.0f);
                continue;
            }
            ++covered;
            EXPECT_NEAR(frame.depth[i], (1 / n - 1 / z) / (1 / n - 1 / f), 1e-6) << x << "," << y;  // float storage
        }
    }
    EXPECT_GT(covered, 10000);
}

// A square of two faces in the plane z = 0, seen from -z at distance 3 (lab form), where every
// transform is exact: its corners land on whole pixels, A (40, 200), B (200, 200), C (40, 40),
// D (200, 40), and the view coordinates (X, Y) of a plane point are ((sx - 120) / 80, (120 - sy) / 80).
constexpr const char* kSquare = "v 1 -1 0\nv -1 -1 0\nv -1 1 0\nv 1 1 0\nf 1 2 4\nf 2 3 4\n";  // A B D C
const ReferenceCameraSpec kSquareCamera{{0, 0, -3}, {0, 0, 0}, {0, 1, 0}, 0};
// Light at view (1, 1) two units in front of the plane; Ia ka = 200 * 0.25, Ii kd = 200 * 0.75.
const Lighting kSquareLighting = test::lab_light(q16(-1, 1, -2), false, 200, kOneQ15 / 4, 200, kOneQ15 * 3 / 4);

ReferenceFrame render_square(ShadeMode mode, const Lighting& lighting = kSquareLighting) {
    ReferenceBody body;
    const auto loaded = load_reference_body(kSquare, "square", body);
    EXPECT_TRUE(loaded) << loaded.error();
    ReferenceFrame frame;
    EXPECT_EQ(render_reference(body, scene_of(kSquareCamera, mode, CullMode::scene, lighting), 240, 240, kColor,
                               kBackground, frame),
              Status::ok);
    return frame;
}

std::size_t at(int x, int y) { return static_cast<std::size_t>(y * 240 + x); }

TEST(ReferenceRender, SquareCoverageAndGouraudByHand) {
    const ReferenceFrame frame = render_square(ShadeMode::gouraud);
    EXPECT_EQ(frame.stats.drawn, 2u);
    EXPECT_NEAR(frame.projected[0].x, 40, 1e-12);
    EXPECT_NEAR(frame.projected[0].y, 200, 1e-12);
    EXPECT_NEAR(frame.projected[2].x, 200, 1e-12);
    EXPECT_NEAR(frame.projected[2].y, 40, 1e-12);
    // Pixel centres inside [40, 200]^2: 160 x 160, each once.
    for (int y = 0; y < 240; ++y) {
        for (int x = 0; x < 240; ++x) {
            const bool inside = x >= 40 && x < 200 && y >= 40 && y < 200;
            ASSERT_EQ(!std::isnan(frame.intensity[at(x, y)]), inside) << x << "," << y;
        }
    }
    // (6.7) at the corners: A sees the light along (2, 2, 2), B and C along (0, 2, 2), D along (0, 0, 2).
    const double ia = 50 + 150 / std::sqrt(3.0), ib = 50 + 150 / std::sqrt(2.0), id = 200;
    // Pixel (79, 159): X = -0.50625, Y = -0.49375, in face A B C with weights of B (X+1)/2, C (Y+1)/2.
    const double in_abc = ia + (ib - ia) * ((1 - 0.50625) / 2 + (1 - 0.49375) / 2);
    EXPECT_NEAR(frame.intensity[at(79, 159)], in_abc, 1e-4);  // float storage
    // Pixel (160, 60): X = 0.50625, Y = 0.74375, in face B D C with the weight of D (X+Y)/2.
    const double w_d = (0.50625 + 0.74375) / 2, in_bdc = ib * (1 - w_d) + id * w_d;
    EXPECT_NEAR(frame.intensity[at(160, 60)], in_bdc, 1e-4);
    // Colours: surface * I / 255 rounded once; RGB565 through the palette at the nearest level.
    EXPECT_EQ(frame.rgb888[3 * at(160, 60)], std::lround(200 * in_bdc / 255));
    EXPECT_EQ(frame.rgb888[3 * at(160, 60) + 1], std::lround(100 * in_bdc / 255));
    EXPECT_EQ(frame.rgb888[3 * at(160, 60) + 2], std::lround(50 * in_bdc / 255));
    EXPECT_EQ(frame.rgb565[at(160, 60)], make_palette(kColor).entries[std::lround(in_bdc)]);
    // Depth: the plane is at view z 3; the body's sphere (Body::bounds, about its box [-1,1]^2 x 0)
    // has the radius sqrt 2, rounded up to Q16.16 (92682): n = 3 - r, f = 3 + r.
    const double r = 92682 / 65536.0, n = 3 - r, f = 3 + r;
    EXPECT_NEAR(frame.depth[at(79, 159)], (1 / n - 1.0 / 3) / (1 / n - 1 / f), 1e-6);
    // Background.
    EXPECT_TRUE(std::isnan(frame.intensity[at(0, 0)]));
    EXPECT_EQ(frame.depth[at(0, 0)], 1.0f);
    EXPECT_EQ(frame.rgb565[at(0, 0)], pack_rgb565(kBackground));
    EXPECT_EQ(frame.rgb888[3 * at(239, 239) + 2], kBackground.b);
}

TEST(ReferenceRender, SquareFlatAndTheTopLeftRule) {
    const ReferenceFrame frame = render_square(ShadeMode::flat);
    // (6.7) from the centroids: A B C at view (-1/3, -1/3), B D C at (1/3, 1/3), both 2 units from
    // the light's plane offset: L.N = 2 / sqrt(2 (4/3)^2 + 4) and 2 / sqrt(2 (2/3)^2 + 4).
    const double abc = 50 + 150 * 6 / std::sqrt(68.0), bdc = 50 + 150 * 6 / std::sqrt(44.0);
    EXPECT_NEAR(frame.intensity[at(100, 101)], abc, 1e-4);  // below the diagonal sx = sy
    EXPECT_NEAR(frame.intensity[at(101, 100)], bdc, 1e-4);  // above it
    // Centres on the diagonal: B D C's left edge C -> B owns them, not A B C's edge B -> C (which is
    // drawn first and would keep them under the LESS depth test).
    for (int k = 40; k < 200; ++k) EXPECT_NEAR(frame.intensity[at(k, k)], bdc, 1e-4) << k;
}

TEST(ReferenceRender, SquareWire) {
    const ReferenceFrame frame = render_square(ShadeMode::wire);
    // The outline of pixels 40..200 (4 x 161 - 4) and the diagonal's 159 inner pixels.
    int lit = 0;
    for (float v : frame.intensity) lit += v == 255;
    EXPECT_EQ(lit, 640 + 159);
    EXPECT_EQ(frame.intensity[at(200, 200)], 255);
    EXPECT_EQ(frame.intensity[at(120, 120)], 255);
    EXPECT_TRUE(std::isnan(frame.intensity[at(120, 121)]));
    EXPECT_EQ(frame.rgb565[at(40, 40)], make_palette(kColor).entries[255]);
}

TEST(ReferenceRender, CoreMatchesTheSquareWithinOneLevel) {
    LoadedBody core;
    const auto loaded = core.load(kSquare, "square");
    ASSERT_TRUE(loaded) << loaded.error();
    for (ShadeMode mode : {ShadeMode::flat, ShadeMode::gouraud}) {
        const Scene scene = scene_of(kSquareCamera, mode, CullMode::scene, kSquareLighting);
        std::vector<std::uint8_t> levels(240 * 240);
        std::vector<std::uint16_t> depth(240 * 240);
        Intensity8Target target{levels, depth, 240, 240};
        target.clear();
        std::vector<ScreenVertex> screen(4);
        std::vector<std::uint16_t> shades(4);
        RenderStats stats{};
        ASSERT_EQ(render(core.body(), scene, {screen, shades}, target, stats), Status::ok);
        const ReferenceFrame frame = render_square(mode);
        for (std::size_t i = 0; i < levels.size(); ++i) {
            ASSERT_EQ(levels[i] != 0, !std::isnan(frame.intensity[i])) << i;
            if (levels[i] != 0) {
                EXPECT_NEAR(levels[i], frame.intensity[i], 1.0) << i;
            }
        }
    }
}

// ---- the lighting model (6.8-6.10) ----

Q15 k15(double k) { return {static_cast<std::int32_t>(std::lround(k * kOneQ15))}; }

// One light of level `ii` on every channel, no ambient term, kd and ks, shininess n.
Lighting one_light(const Vec3q16& light, bool directional, int ii, double kd, double ks, int n) {
    Lighting lighting = test::lab_light(light, directional, 0, 0, ii, k15(kd).raw);
    lighting.specular_k = {k15(ks), k15(ks), k15(ks)};
    lighting.shininess = n;
    return lighting;
}

const glm::dvec3 kUp{0, 0, 1};  // the surface normal N of the hand cases

TEST(ReferenceLighting, SpecularHeadOnIsKsTimesIi) {
    // Light and eye straight above the point: L = R = V = N, so R.V = 1 and (R.V)^n = 1 for every n:
    // I = Ii kd + Ii ks = 200 (0.25 + 0.5), exactly.
    const glm::dvec3 point{0.25, -0.5, 0};
    for (const int n : {0, 1, 8, 128, 1024}) {
        const Lighting lighting = one_light(q16(0.25, -0.5, 2), false, 200, 0.25, 0.5, n);
        const ReferenceLighting reference = to_reference(lighting, {0.25, -0.5, 3}, {0, 0, 0});
        EXPECT_EQ(shade(reference, kUp, point), glm::dvec3(150)) << n;
    }
}

TEST(ReferenceLighting, SpecularFallsOffAsRDotVToTheN) {
    // Light along N (directional): R = N. The eye along (3, 0, 4) / 5 from the point: R.V = 0.8.
    for (const int n : {1, 8, 32, 128}) {
        const Lighting lighting = one_light(q16(0, 0, 1), true, 200, 0.25, 0.5, n);
        const ReferenceLighting reference = to_reference(lighting, {3, 0, 4}, {0, 0, 0});
        EXPECT_NEAR(shade(reference, kUp, {0, 0, 0}).x, 50 + 100 * std::pow(0.8, n), 1e-12) << n;
        // The eye beyond the reflection's half-space (R.V = -0.8): diffuse alone.
        EXPECT_NEAR(shade(to_reference(lighting, {3, 0, -4}, {0, 0, 0}), kUp, {0, 0, 0}).x, 50, 1e-12) << n;
    }
    // A light just below the surface (L.N < 0) and the eye along its R = 2 (L.N) N - L: R.V = 1, but
    // the specular term needs L.N > 0; with no diffuse either, the ambient term alone is left.
    const glm::dvec3 to_light = glm::normalize(glm::dvec3(1, 0, -0.1));
    const glm::dvec3 reflected = 2 * glm::dot(to_light, kUp) * kUp - to_light;
    Lighting below = one_light(q16(1, 0, -0.1), true, 200, 0.25, 0.5, 1);
    below.ambient_level = {100, 100, 100};
    below.ambient_k = {k15(0.5), k15(0.5), k15(0.5)};
    EXPECT_EQ(shade(to_reference(below, 3.0 * reflected, {0, 0, 0}), kUp, {0, 0, 0}), glm::dvec3(50));
}

TEST(ReferenceLighting, TerminatorMarginIsTheSmallestLDotNWithASpecularTerm) {
    // Lights at 60 and 80 degrees from N: L.N = 0.5 and cos 80; with no specular term no margin.
    const double c80 = std::cos(80 * std::acos(-1.0) / 180), s80 = std::sin(80 * std::acos(-1.0) / 180);
    Lighting lighting = one_light(q16(std::sqrt(0.75), 0, 0.5), true, 200, 0.5, 0.5, 8);
    lighting.lights[1] = directional_light(q16(s80, 0, c80), {200, 200, 200});
    lighting.light_count = 2;
    EXPECT_NEAR(terminator_margin(to_reference(lighting, {0, 0, 3}, {0, 0, 0}), kUp, {0, 0, 0}), c80, 1e-4);
    lighting.lights[1].position = q16(s80, 0, -c80);  // as far below the surface
    EXPECT_NEAR(terminator_margin(to_reference(lighting, {0, 0, 3}, {0, 0, 0}), kUp, {0, 0, 0}), c80, 1e-4);
    lighting.specular_k = {};
    EXPECT_EQ(terminator_margin(to_reference(lighting, {0, 0, 3}, {0, 0, 0}), kUp, {0, 0, 0}),
              std::numeric_limits<double>::infinity());
}

TEST(ReferenceLighting, DistanceFactorIsOneAtTheViewPointsDistance) {
    // O = (0, 0, 3), G = 0: r0 = 3. f(r) = (3 + k) / (r + k), at most kMaxDistanceFactor.
    Lighting lighting = one_light(q16(0, 0, 1), true, 200, 0.5, 0.5, 4);
    lighting.distance_k = Q16{kOneQ16};  // k = 1
    const glm::dvec3 eye{0, 0, 3};
    ReferenceLighting reference = to_reference(lighting, eye, {0, 0, 0});
    EXPECT_EQ(distance_factor(reference, {0, 0, 0}), 1.0);   // r = r0
    EXPECT_EQ(distance_factor(reference, {0, 0, -1}), 0.8);  // r = 4: 4 / 5
    EXPECT_EQ(distance_factor(reference, {0, 0, 2}), 2.0);   // r = 1: 4 / 2
    // Diffuse and specular weakened, not the ambient term: at (0, 0, -1), V = L = R = N, so
    // I = 50 + 0.8 (100 + 100).
    reference.ambient = glm::dvec3(50);
    EXPECT_NEAR(shade(reference, kUp, {0, 0, -1}).x, 210, 1e-12);
    lighting.distance_k = Q16{0};  // k = 0: f = r0 / r, bounded near the eye
    reference = to_reference(lighting, eye, {0, 0, 0});
    EXPECT_NEAR(distance_factor(reference, {0, 0, 1.5}), 2.0, 1e-15);
    EXPECT_EQ(distance_factor(reference, {0, 0, 2.9}), static_cast<double>(kMaxDistanceFactor));  // 30
    EXPECT_EQ(distance_factor(reference, eye), static_cast<double>(kMaxDistanceFactor));          // r + k = 0
    lighting.distance_k.reset();
    EXPECT_EQ(distance_factor(to_reference(lighting, eye, {0, 0, 0}), {0, 0, 2.9}), 1.0);
}

TEST(ReferenceLighting, LightsAdd) {
    // Two directional lights 45 degrees either side of N: L.N = 1 / sqrt 2 each.
    Lighting lighting = one_light(q16(1, 0, 1), true, 200, 0.5, 0, 1);
    lighting.lights[1] = directional_light(q16(-1, 0, 1), {200, 200, 200});
    lighting.light_count = 2;
    const ReferenceLighting both = to_reference(lighting, {0, 0, 3}, {0, 0, 0});
    EXPECT_NEAR(shade(both, kUp, {0, 0, 0}).x, 2 * 100 / std::sqrt(2.0), 1e-12);
    // A point light at (0.5, 0, 1) added, and eight lights, each alone and together.
    lighting.lights[2] = point_light(q16(0.5, 0, 1), {100, 100, 100});
    lighting.light_count = 3;
    EXPECT_NEAR(shade(to_reference(lighting, {0, 0, 3}, {0, 0, 0}), kUp, {0, 0, 0}).x,
                2 * 100 / std::sqrt(2.0) + 50 / std::sqrt(1.25), 1e-12);
    for (int l = 3; l < kMaxLights; ++l)
        lighting.lights[static_cast<std::size_t>(l)] = directional_light(q16(0, 0, 1), {10, 10, 10});
    lighting.light_count = kMaxLights;
    EXPECT_NEAR(shade(to_reference(lighting, {0, 0, 3}, {0, 0, 0}), kUp, {0, 0, 0}).x,
                2 * 100 / std::sqrt(2.0) + 50 / std::sqrt(1.25) + 5 * 5, 1e-12);
    lighting.light_count = 0;
    EXPECT_EQ(shade(to_reference(lighting, {0, 0, 3}, {0, 0, 0}), kUp, {0, 0, 0}), glm::dvec3(0));
}

TEST(ReferenceLighting, RgbChannelsAndOneChannel) {
    // Ia (100, 50, 0) ka (0.5, 1, 1): (50, 50, 0); Ii (255, 0, 128) kd (1, 0.5, 0.25) at L.N = 1:
    // (255, 0, 32).
    Lighting lighting = one_light(q16(0, 0, 1), true, 255, 1, 0, 1);
    lighting.ambient_level = {100, 50, 0};
    lighting.ambient_k = {k15(0.5), k15(1), k15(1)};
    lighting.diffuse_k = {k15(1), k15(0.5), k15(0.25)};
    lighting.lights[0].level = {255, 0, 128};
    lighting.rgb = true;
    const glm::dvec3 rgb = shade(to_reference(lighting, {0, 0, 3}, {0, 0, 0}), kUp, {0, 0, 0});
    EXPECT_EQ(rgb, glm::dvec3(305, 50, 32));
    EXPECT_EQ(ranged(rgb, 1), glm::dvec3(255, 50, 32));
    // One channel: channel 0 alone, repeated.
    lighting.rgb = false;
    EXPECT_EQ(shade(to_reference(lighting, {0, 0, 3}, {0, 0, 0}), kUp, {0, 0, 0}), glm::dvec3(305));
}

TEST(ReferenceLighting, RangePolicy) {
    EXPECT_EQ(range_scale(RangePolicy::clamp, 510), 1.0);
    EXPECT_EQ(range_scale(RangePolicy::frame_max, 510), 0.5);
    EXPECT_EQ(range_scale(RangePolicy::frame_max, 255), 1.0);
    EXPECT_EQ(range_scale(RangePolicy::frame_max, 100), 1.0);
    EXPECT_EQ(ranged({510, 100, 300}, 0.5), glm::dvec3(255, 50, 150));
    EXPECT_EQ(ranged({510, 100, 300}, 1), glm::dvec3(255, 100, 255));
}

// kSquareLighting's light twice: Ia ka = 50, 2 Ii kd = 300 at the same place.
Lighting square_two_lights(RangePolicy range) {
    Lighting lighting = kSquareLighting;
    lighting.lights[1] = lighting.lights[0];
    lighting.light_count = 2;
    lighting.range = range;
    return lighting;
}

TEST(ReferenceRender, SquareFrameMaxScalesThePeakTo255) {
    // Gouraud: the vertices A, B (= C), D at 50 + 300 / sqrt 3, 50 + 300 / sqrt 2, 350. The peak is
    // D's 350: every vertex scaled by 255 / 350, none clamped.
    const double ia = 50 + 300 / std::sqrt(3.0), ib = 50 + 300 / std::sqrt(2.0), id = 350;
    const double w_d = (0.50625 + 0.74375) / 2, x_abc = (1 - 0.50625) / 2 + (1 - 0.49375) / 2;
    const ReferenceFrame scaled = render_square(ShadeMode::gouraud, square_two_lights(RangePolicy::frame_max));
    EXPECT_NEAR(scaled.peak, 350, 1e-12);
    EXPECT_NEAR(scaled.range_scale, 255.0 / 350, 1e-15);
    EXPECT_NEAR(scaled.intensity[at(160, 60)], (ib * (1 - w_d) + id * w_d) * 255 / 350, 1e-4);
    EXPECT_NEAR(scaled.intensity[at(79, 159)], (ia + (ib - ia) * x_abc) * 255 / 350, 1e-4);
    float brightest = 0;
    for (const float v : scaled.intensity) brightest = std::isnan(v) ? brightest : std::max(brightest, v);
    EXPECT_LE(brightest, 255.0f);
    EXPECT_GT(brightest, 254.0f);  // the pixel at D
    // Clamp: B, C and D saturate at 255 before interpolation, so B D C is 255 throughout.
    const ReferenceFrame clamped = render_square(ShadeMode::gouraud, square_two_lights(RangePolicy::clamp));
    EXPECT_EQ(clamped.range_scale, 1.0);
    EXPECT_NEAR(clamped.peak, 350, 1e-12);
    EXPECT_NEAR(clamped.intensity[at(160, 60)], 255, 1e-4);
    EXPECT_NEAR(clamped.intensity[at(79, 159)], ia + (255 - ia) * x_abc, 1e-4);
    // Flat: the face centres' values 50 + 300 * 6 / sqrt 68 and 50 + 300 * 6 / sqrt 44; the second
    // is the peak and becomes 255.
    const double abc = 50 + 1800 / std::sqrt(68.0), bdc = 50 + 1800 / std::sqrt(44.0);
    const ReferenceFrame flat = render_square(ShadeMode::flat, square_two_lights(RangePolicy::frame_max));
    EXPECT_NEAR(flat.peak, bdc, 1e-12);
    EXPECT_NEAR(flat.intensity[at(101, 100)], 255, 1e-4);
    EXPECT_NEAR(flat.intensity[at(100, 101)], abc * 255 / bdc, 1e-4);
}

// View (X, Y) of the pixel centre (x, y) on the square's plane, 80 px a unit about (120, 120).
glm::dvec2 square_point(int x, int y) { return {(x + 0.5 - 120) / 80, (120 - y - 0.5) / 80}; }

TEST(ReferenceRender, SquarePhongByHand) {
    // The model per pixel at the plane point (world (-X, Y, 0)) with N towards the eye: L.N is
    // 2 / |(1 - X, 1 - Y, 2)|, the light being at view (1, 1) two units in front. The plane is at
    // one depth, so perspective-correct interpolation changes nothing.
    for (const bool perspective : {false, true}) {
        ReferenceBody body;
        const auto loaded = load_reference_body(kSquare, "square", body);
        ASSERT_TRUE(loaded) << loaded.error();
        Scene scene = scene_of(kSquareCamera, ShadeMode::phong, CullMode::scene, kSquareLighting);
        scene.perspective_correct = perspective;
        ReferenceFrame frame;
        ASSERT_EQ(render_reference(body, scene, 240, 240, kColor, kBackground, frame), Status::ok);
        for (const auto& [x, y] : {std::pair{79, 159}, {160, 60}, {40, 40}, {199, 199}, {120, 120}}) {
            const glm::dvec2 p = square_point(x, y);
            const double expected = 50 + 150 * 2 / glm::length(glm::dvec3(1 - p.x, 1 - p.y, 2));
            EXPECT_NEAR(frame.intensity[at(x, y)], expected, 1e-4) << x << "," << y << " perspective " << perspective;
        }
        EXPECT_NEAR(frame.peak, 200, 1e-12);  // D, under the light
    }
}

TEST(ReferenceRender, PhongOfAPlaneUnderADirectionalLightIsFlat) {
    // The same normal everywhere and the same L: one value over the whole square, in every mode.
    const Lighting directional = test::lab_light(q16(-1, 1, -2), true, 200, kOneQ15 / 4, 200, kOneQ15 * 3 / 4);
    const ReferenceFrame flat = render_square(ShadeMode::flat, directional);
    const ReferenceFrame phong = render_square(ShadeMode::phong, directional);
    const ReferenceFrame gouraud = render_square(ShadeMode::gouraud, directional);
    int covered = 0;
    for (std::size_t i = 0; i < flat.intensity.size(); ++i) {
        ASSERT_EQ(std::isnan(flat.intensity[i]), std::isnan(phong.intensity[i])) << i;
        if (std::isnan(flat.intensity[i])) continue;
        ++covered;
        EXPECT_NEAR(phong.intensity[i], 50 + 150 * 2 / std::sqrt(6.0), 1e-4) << i;
        EXPECT_NEAR(phong.intensity[i], flat.intensity[i], 1e-5) << i;
        EXPECT_NEAR(gouraud.intensity[i], flat.intensity[i], 1e-5) << i;
    }
    EXPECT_EQ(covered, 160 * 160);
    // A point light with a highlight does vary over the face: Phong differs from flat.
    Lighting shiny = kSquareLighting;
    shiny.specular_k = {k15(0.5), k15(0.5), k15(0.5)};
    shiny.shininess = 16;
    const ReferenceFrame highlight = render_square(ShadeMode::phong, shiny),
                         plain = render_square(ShadeMode::flat, shiny);
    float largest = 0;
    for (std::size_t i = 0; i < plain.intensity.size(); ++i) {
        if (!std::isnan(plain.intensity[i]))
            largest = std::max(largest, std::abs(highlight.intensity[i] - plain.intensity[i]));
    }
    EXPECT_GT(largest, 20.0f);
}

// A floor, the square y = 0 of side 2 facing +y (placement leaves it as it is), seen obliquely.
constexpr const char* kFloor = "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nf 1 3 2\nf 1 4 3\n";
const ReferenceCameraSpec kFloorCamera{{0.3, 1.2, -2.5}, {0, 0, 0}, {0, 1, 0}, 0};

// The floor point seen through the centre of pixel (x, y) (as ray_cast_cube), or nothing.
std::optional<glm::dvec3> floor_point(int x, int y) {
    const ReferenceCameraSpec& c = kFloorCamera;
    const glm::dvec3 forward = glm::normalize(c.target - c.eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, c.up));
    const glm::dvec3 up = glm::cross(right, forward);
    const double focal = glm::length(c.eye - c.target) * 240 / 3;
    const glm::dvec3 dir = forward + (x + 0.5 - 120) / focal * right - (y + 0.5 - 120) / focal * up;
    const glm::dvec3 p = c.eye + (-c.eye.y / dir.y) * dir;
    if (std::abs(p.x) > 1 || std::abs(p.z) > 1) return std::nullopt;
    return p;
}

// The barycentric weights of p in the triangle a b c (all in the plane y = 0).
glm::dvec3 weights_in(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& p) {
    const auto area = [](const glm::dvec3& u, const glm::dvec3& v, const glm::dvec3& w) {
        return (v.x - u.x) * (w.z - u.z) - (w.x - u.x) * (v.z - u.z);
    };
    const double whole = area(a, b, c);
    return {area(p, b, c) / whole, area(a, p, c) / whole, area(a, b, p) / whole};
}

TEST(ReferenceRender, PerspectiveCorrectInterpolationFollowsTheSurface) {
    ReferenceBody floor;
    const auto loaded = load_reference_body(kFloor, "floor", floor);
    ASSERT_TRUE(loaded) << loaded.error();
    ASSERT_EQ(floor.vertex_normals[0], glm::dvec3(0, 1, 0));
    Lighting lighting = test::lab_light(q16(0.4, 0.6, 0.2), false, 255, kOneQ15 / 10, 255, kOneQ15 * 6 / 10);
    lighting.specular_k = {k15(0.3), k15(0.3), k15(0.3)};
    lighting.shininess = 8;
    const ReferenceLighting model = to_reference(lighting, kFloorCamera.eye, kFloorCamera.target);
    for (const ShadeMode mode : {ShadeMode::phong, ShadeMode::gouraud}) {
        double worst_correct = 0, worst_linear = 0;
        int compared = 0;
        for (const bool perspective : {true, false}) {
            Scene scene = scene_of(kFloorCamera, mode, CullMode::scene, lighting);
            scene.perspective_correct = perspective;
            ReferenceFrame frame;
            ASSERT_EQ(render_reference(floor, scene, 240, 240, kColor, kBackground, frame), Status::ok);
            for (int y = 0; y < 240; ++y) {
                for (int x = 0; x < 240; ++x) {
                    const std::optional<glm::dvec3> p = floor_point(x, y);
                    const float got = frame.intensity[at(x, y)];
                    if (!p || std::isnan(got)) continue;
                    // Phong: the model at the surface point; Gouraud: the vertices' values mixed by
                    // the point's weights in its triangle.
                    double expected = ranged(shade(model, {0, 1, 0}, *p), 1).x;
                    if (mode == ShadeMode::gouraud) {
                        const Triangle& t = floor.triangles[frame.face[at(x, y)]];
                        const glm::dvec3 w =
                            weights_in(floor.positions[t.a], floor.positions[t.b], floor.positions[t.c], *p);
                        const auto vertex = [&](std::uint32_t v) {
                            return ranged(shade(model, {0, 1, 0}, floor.positions[v]), 1).x;
                        };
                        expected = w.x * vertex(t.a) + w.y * vertex(t.b) + w.z * vertex(t.c);
                    }
                    const double error_levels = std::abs(got - expected);
                    (perspective ? worst_correct : worst_linear) =
                        std::max(perspective ? worst_correct : worst_linear, error_levels);
                    compared += perspective ? 1 : 0;
                }
            }
        }
        EXPECT_GT(compared, 10000);
        EXPECT_LE(worst_correct, 1e-3) << (mode == ShadeMode::phong ? "phong" : "gouraud");
        EXPECT_GT(worst_linear, 2.0) << (mode == ShadeMode::phong ? "phong" : "gouraud");  // the option matters here
    }
}

TEST(ReferenceRender, RgbColoursAreTheChannelLevels) {
    // A directional light straight at the square (L.N = 1): ambient (40, 20, 0) plus diffuse
    // (200, 0, 100) kd (0.5, 0.5, 0.25): (140, 20, 25) on every pixel.
    Lighting lighting = test::lab_light(q16(0, 0, -1), true, 0, 0, 200, kOneQ15 / 2);
    lighting.rgb = true;
    lighting.ambient_level = {80, 40, 0};
    lighting.ambient_k = {k15(0.5), k15(0.5), k15(0.5)};
    lighting.lights[0].level = {200, 0, 100};
    lighting.diffuse_k = {k15(0.5), k15(0.5), k15(0.25)};
    for (const ShadeMode mode : {ShadeMode::flat, ShadeMode::gouraud, ShadeMode::phong}) {
        const ReferenceFrame frame = render_square(mode, lighting);
        EXPECT_TRUE(frame.rgb);
        const std::size_t i = at(100, 120);
        EXPECT_NEAR(frame.intensity[i], 140, 1e-4);
        EXPECT_NEAR(frame.channels[3 * i], 140, 1e-4);
        EXPECT_NEAR(frame.channels[3 * i + 1], 20, 1e-4);
        EXPECT_NEAR(frame.channels[3 * i + 2], 25, 1e-4);
        EXPECT_EQ(frame.rgb888[3 * i], 140);
        EXPECT_EQ(frame.rgb888[3 * i + 1], 20);
        EXPECT_EQ(frame.rgb888[3 * i + 2], 25);
        EXPECT_EQ(frame.rgb565[i], pack_rgb565({140, 20, 25}));
        EXPECT_EQ(frame.rgb565[at(0, 0)], pack_rgb565(kBackground));
        EXPECT_TRUE(std::isnan(frame.channels[3 * at(0, 0) + 2]));
    }
    // Wire draws the surface colour at level 255, without lighting, as in one channel.
    const ReferenceFrame wire = render_square(ShadeMode::wire, lighting);
    EXPECT_EQ(wire.rgb565[at(40, 40)], make_palette(kColor).entries[255]);
    EXPECT_EQ(wire.rgb888[3 * at(40, 40)], kColor.r);
    EXPECT_EQ(wire.channels[3 * at(40, 40) + 1], 255.0f);
    // One channel: channel 0 through the palette, and repeated in `channels`.
    lighting.rgb = false;
    const ReferenceFrame mono = render_square(ShadeMode::flat, lighting);
    EXPECT_FALSE(mono.rgb);
    EXPECT_EQ(mono.rgb565[at(100, 120)], make_palette(kColor).entries[140]);
    EXPECT_EQ(mono.channels[3 * at(100, 120) + 2], mono.intensity[at(100, 120)]);
}

}  // namespace
}  // namespace fxr::host
