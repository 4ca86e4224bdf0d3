// The float reference (host/reference.*): its two camera paths against each other and against hand
// values, the integer core against it (projection, placement, normals), and its frames against
// values worked out by hand or by ray casting.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "camera.hpp"
#include "file_io.hpp"
#include "fixed.hpp"
#include "reference.hpp"
#include "render_command.hpp"
#include "target.hpp"
#include "test_bodies.hpp"

namespace fxr::host {
namespace {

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
    {{1, 1, 3}, {0, 0, 0}, {0, 1, 0}, 0},
    {{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 0},
    {{-2.5, 0.75, -1.25}, {0.1, -0.2, 0.3}, {0.2, 1, -0.1}, 0},
    {{0.5, 4, 0.25}, {0, 0, 0}, {0, 0, -1}, 0},  // from above, up along -z
    {{3, -2, 2.5}, {0, 0.5, 0}, {0, 1, 1}, 0},   // up not perpendicular to the view direction
    {{0, 0, -6}, {0, 0, 0}, {1, 1, 0}, 0},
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
    const ReferenceCamera lab = make_camera({{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 0}, 240, 240);
    const ReferenceVertex right_edge = project(lab, {1.5, 0, 0});
    EXPECT_TRUE(right_edge.drawable);
    EXPECT_NEAR(right_edge.screen.x, 240, 1e-12);
    EXPECT_NEAR(right_edge.screen.y, 120, 1e-12);
    EXPECT_NEAR(project(lab, {0, 1, 1}).screen.y, 0, 1e-12);  // z = 2: y H / z = 1.5, the top edge
    // 320x240 uses the shorter side: (1.5, -1.5) on the plane lands at (160 + 120, 120 + 120).
    const ReferenceVertex corner = project(make_camera({{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 0}, 320, 240), {1.5, -1.5, 0});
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
    const ReferenceCamera camera = make_camera({{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 0}, 240, 240);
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
        worst.screen = std::max({worst.screen, std::abs(std::ldexp(s.x_q8, -kSubpixelBits) - r.screen.x), std::abs(std::ldexp(s.y_q8, -kSubpixelBits) - r.screen.y)});
        worst.depth = std::max(worst.depth, std::abs(s.depth_q30 / 1073741824.0 - r.depth));
    }
}

std::vector<Camera> core_cameras() {
    std::vector<Camera> cameras;
    for (const ReferenceCameraSpec& c : kCameras) {
        for (std::int32_t fov : {0, 45 << 16, 60 << 16, 100 << 16}) {
            cameras.push_back({q16(c.eye.x, c.eye.y, c.eye.z), q16(c.target.x, c.target.y, c.target.z),
                               q16(c.up.x, c.up.y, c.up.z), fov});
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

void load_both(const std::string& name, LoadedBody& core, ReferenceBody& reference) {
    test::load_body(name, core);
    std::string text, error;
    ASSERT_TRUE(read_file(test::model_path(name), text, error)) << error;
    ASSERT_TRUE(load_reference_body(text, name, reference, error)) << error;
    ASSERT_EQ(reference.positions.size(), core.vertex_count());
    ASSERT_EQ(reference.triangles.size(), core.body().triangles.size());
}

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
    ASSERT_NO_FATAL_FAILURE(load_both(GetParam(), core, reference));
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
    const Camera default_camera = RenderOptions::default_scene().camera;
    compare_projection(default_camera, 240, 240, core_points, reference.positions, lab);
    compare_projection({q16(0, 0.5, 3.5), {0, 0, 0}, q16(0, 1, 0), 40 << 16}, 320, 240, core_points, reference.positions, fov);
    std::cout << GetParam() << ": worst vertex normal component error " << vertex_normals << " (2^"
              << std::log2(vertex_normals) << "), face normal " << face_normals << ", placed position "
              << positions << ", projected lab " << lab.screen << " px, fov " << fov.screen << " px\n";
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
    std::string error;
    ASSERT_TRUE(load_reference_body("v 9 19.5 30\nv 11 19.5 30\nv 11 20.5 30\nv 9 20.5 30\nf 1 2 3 4\n", "r", body, error))
        << error;
    EXPECT_EQ(body.positions[0], glm::dvec3(-1, -0.5, 0));
    EXPECT_EQ(body.positions[2], glm::dvec3(1, 0.5, 0));
    EXPECT_EQ(body.face_normals[0], glm::dvec3(0, 0, 1));
    EXPECT_EQ(body.vertex_normals[3], glm::dvec3(0, 0, 1));
    // Two faces at a right angle: the shared vertices get the normalised sum (1, 0, 1) / sqrt 2.
    ASSERT_TRUE(load_reference_body("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 4 3\n", "r", body, error)) << error;
    EXPECT_NEAR(body.vertex_normals[0].x, -std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(body.vertex_normals[0].z, -std::sqrt(0.5), 1e-15);
    EXPECT_FALSE(load_reference_body("v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n", "same", body, error));
    EXPECT_EQ(error, "same: " + std::string(status_text(Status::zero_extent)));
    EXPECT_FALSE(load_reference_body("v 1 1 1\nf 1 2 3\n", "bad", body, error));
    EXPECT_EQ(error.rfind("bad:2: ", 0), 0u) << error;
}

// ---- frames ----

Scene scene_of(const ReferenceCameraSpec& c, ShadeMode mode, CullMode cull, const Lighting& lighting) {
    return {{q16(c.eye.x, c.eye.y, c.eye.z), q16(c.target.x, c.target.y, c.target.z), q16(c.up.x, c.up.y, c.up.z),
             static_cast<std::int32_t>(std::lround(c.fov_deg * 65536))},
            lighting, mode, cull};
}

const Lighting kLighting = {q16(-2, 4, 5), 255, kOneQ15 / 5, 255, kOneQ15 * 4 / 5};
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
    std::string text, error;
    ASSERT_TRUE(read_file(test::model_path("fer/kocka.obj"), text, error)) << error;
    ASSERT_TRUE(load_reference_body(text, "kocka", cube, error)) << error;
    const ReferenceCameraSpec corner{{3, 2.5, 2}, {0, 0, 0}, {0, 1, 0}, 0};
    ReferenceFrame frame;
    for (CullMode cull : {CullMode::scene, CullMode::screen}) {
        ASSERT_EQ(render_reference(cube, scene_of(corner, ShadeMode::flat, cull, kLighting), 240, 240, kColor,
                                   kBackground, frame), Status::ok);
        EXPECT_EQ(frame.stats.triangles, 12u);
        EXPECT_EQ(frame.stats.culled, 6u);
        EXPECT_EQ(frame.stats.rejected, 0u);
        EXPECT_EQ(frame.stats.drawn, 6u);
    }
    ASSERT_EQ(render_reference(cube, scene_of(corner, ShadeMode::gouraud, CullMode::none, kLighting), 240, 240, kColor,
                               kBackground, frame), Status::ok);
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
const Lighting kSquareLighting = {q16(-1, 1, -2), 200, kOneQ15 / 4, 200, kOneQ15 * 3 / 4};

ReferenceFrame render_square(ShadeMode mode) {
    ReferenceBody body;
    std::string error;
    EXPECT_TRUE(load_reference_body(kSquare, "square", body, error)) << error;
    ReferenceFrame frame;
    EXPECT_EQ(render_reference(body, scene_of(kSquareCamera, mode, CullMode::scene, kSquareLighting), 240, 240, kColor,
                               kBackground, frame), Status::ok);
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
    // Depth: the plane is at view z 3, n = 3 - sqrt 3, f = 3 + sqrt 3.
    const double n = 3 - std::sqrt(3.0), f = 3 + std::sqrt(3.0);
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
    std::string error;
    ASSERT_TRUE(core.load(kSquare, "square", error)) << error;
    for (ShadeMode mode : {ShadeMode::flat, ShadeMode::gouraud}) {
        const Scene scene = scene_of(kSquareCamera, mode, CullMode::scene, kSquareLighting);
        std::vector<std::uint8_t> levels(240 * 240);
        std::vector<std::uint16_t> depth(240 * 240);
        Intensity8Target target{levels, {depth}, 240, 240};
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

} // namespace
} // namespace fxr::host
