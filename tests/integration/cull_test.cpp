// Back-face removal (6.1 in the scene, 6.3 on the screen) on real bodies.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <fxr/render.hpp>
#include <fxr/detail/shade.hpp>
#include <fxr/detail/view.hpp>
#include <fxr/detail/cull.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include "test_bodies.hpp"

namespace fxr {
namespace {
using namespace fxr::detail;  // the core's internals under test

Vec3q16 q16(double x, double y, double z) {
    return {static_cast<std::int32_t>(std::lround(x * 65536)), static_cast<std::int32_t>(std::lround(y * 65536)),
            static_cast<std::int32_t>(std::lround(z * 65536))};
}

struct Survivors {
    int scene = 0, screen = 0;
};

RasterVertex raster(const ScreenVertex& s) { return {s.x_q8, s.y_q8, s.depth_q30, 0}; }

Survivors count_survivors(const Body& body, const Vec3q16& eye) {
    View view{};
    EXPECT_EQ(make_view({eye, {0, 0, 0}, q16(0, 1, 0)}, {240, 240}, kWorkSpaceBounds, view), Status::ok);
    Survivors n;
    for (std::size_t i = 0; i < body.triangles.size(); ++i) {
        const Triangle& t = body.triangles[i];
        if (faces_eye(body.face_normals[i], body.positions[t.a], eye)) ++n.scene;
        const ScreenVertex a = project(view, body.positions[t.a]), b = project(view, body.positions[t.b]),
                           c = project(view, body.positions[t.c]);
        EXPECT_TRUE(a.drawable && b.drawable && c.drawable);
        if (faces_viewer(raster(a), raster(b), raster(c))) ++n.screen;
    }
    return n;
}

TEST(Cull, CubeFromACornerShowsThreeFaces) {
    host::LoadedBody cube;
    test::load_body("fer/kocka.obj", cube);
    const Survivors n = count_survivors(cube.body(), q16(3, 2.5, 2));
    EXPECT_EQ(n.scene, 6);
    EXPECT_EQ(n.screen, 6);
    // And they are the +x, +y and +z faces.
    for (std::size_t i = 0; i < cube.body().triangles.size(); ++i) {
        const Vec3q14 nrm = cube.body().face_normals[i];
        const bool outward_positive = nrm.x == kOneQ14 || nrm.y == kOneQ14 || nrm.z == kOneQ14;
        EXPECT_EQ(faces_eye(nrm, cube.body().positions[cube.body().triangles[i].a], q16(3, 2.5, 2)), outward_positive);
    }
}

TEST(Cull, CubeFromTheFrontShowsOneFace) {
    host::LoadedBody cube;
    test::load_body("fer/kocka.obj", cube);
    const Survivors n = count_survivors(cube.body(), q16(0.2, -0.3, 3));
    EXPECT_EQ(n.scene, 2);
    EXPECT_EQ(n.screen, 2);
}

// On a closed body the two tests must agree face by face; they may differ only on faces seen so
// nearly edge-on that rounding decides: rounding each corner to 1/2^kSubpixelBits pixel moves it
// by at most sqrt(2)/(2 kSub) px, which changes the projected area by at most
// (perimeter / 2) * sqrt(2)/(2 kSub) px^2.
constexpr double kSub = 1 << kSubpixelBits;  // screen units per pixel

double rounding_bound_area2(const RasterVertex& a, const RasterVertex& b, const RasterVertex& c) {
    const auto length_px = [](const RasterVertex& p, const RasterVertex& q) {
        return std::hypot(p.x_q8 - q.x_q8, p.y_q8 - q.y_q8) / kSub;
    };
    const double perimeter = length_px(a, b) + length_px(b, c) + length_px(c, a);
    return 2 * kSub * kSub * perimeter / 2 * std::sqrt(2.0) / (2 * kSub);  // area2: 2 kSub^2 per px^2
}

// The scene test in 32-bit words (the M0+'s, positive_dot_words) against the 64-bit dot product:
// random normals over the whole Q1.14 range and differences over the whole +-2^27, the extremes,
// and dot products of exactly 0 and +-1 (where only the low words decide).
TEST(Cull, SceneTestInWordsMatchesWideProduct) {
    std::mt19937_64 rng(1729);
    std::uniform_int_distribution<int> normal(-32768, 32767), small(-3, 3);
    std::uniform_int_distribution<std::int32_t> difference(-(1 << 27), 1 << 27);
    const auto check = [](const Vec3q14& n, const Vec3q16& d) {
        ASSERT_EQ(positive_dot_words(n, d), dot64(n, d) > 0)
            << n.x << " " << n.y << " " << n.z << " . " << d.x << " " << d.y << " " << d.z;
    };
    const auto i16 = [](int v) { return static_cast<std::int16_t>(v); };
    for (int i = 0; i < 200000; ++i) {
        const Vec3q14 n{i16(normal(rng)), i16(normal(rng)), i16(normal(rng))};
        check(n, {difference(rng), difference(rng), difference(rng)});
        // N.d = e for e in -3..3: d = (n.y k, -n.x k, 0) is orthogonal to n, and d.z = e / n.z where n.z = +-1.
        const std::int32_t k = difference(rng) >> 15, e = small(rng);
        const Vec3q14 m{i16(normal(rng)), i16(normal(rng)), i16(i % 2 == 0 ? 1 : -1)};
        const Vec3q16 d{m.y * k, -m.x * k, m.z * e};
        ASSERT_EQ(dot64(m, d), e);
        check(m, d);
    }
    for (const std::int32_t c : {-(1 << 27), (1 << 27), -(1 << 13), (1 << 13) - 1, -1, 1, 0}) {
        for (const int v : {-32768, 32767, -1, 1}) {
            check({i16(v), i16(v), i16(v)}, {c, c, c});
            check({i16(v), i16(-v - 1), i16(v)}, {c, c, -c});
        }
    }
}

class CullAgreement : public testing::TestWithParam<const char*> {};

TEST_P(CullAgreement, SceneAndScreenTestsAgreeOnClosedBodies) {
    host::LoadedBody loaded;
    test::load_body(GetParam(), loaded);
    const Body& body = loaded.body();
    int edge_on = 0;
    for (int k = 0; k < 24; ++k) {
        const double azimuth = 2 * M_PI * k / 24, elevation = 0.9 * std::sin(3.0 * k);
        const Vec3q16 eye = q16(3.2 * std::cos(azimuth) * std::cos(elevation), 3.2 * std::sin(elevation),
                                3.2 * std::sin(azimuth) * std::cos(elevation));
        View view{};
        ASSERT_EQ(make_view({eye, {0, 0, 0}, q16(0, 1, 0)}, {240, 240}, kWorkSpaceBounds, view), Status::ok);
        for (std::size_t i = 0; i < body.triangles.size(); ++i) {
            const Triangle& t = body.triangles[i];
            const RasterVertex a = raster(project(view, body.positions[t.a]));
            const RasterVertex b = raster(project(view, body.positions[t.b]));
            const RasterVertex c = raster(project(view, body.positions[t.c]));
            const bool scene = faces_eye(body.face_normals[i], body.positions[t.a], eye);
            const bool screen = faces_viewer(a, b, c);
            if (scene == screen) continue;
            ++edge_on;
            EXPECT_LE(static_cast<double>(std::llabs(signed_area2(a, b, c))), rounding_bound_area2(a, b, c))
                << GetParam() << " face " << i << " view " << k;
        }
    }
    RecordProperty("edge_on_disagreements", edge_on);
}

INSTANTIATE_TEST_SUITE_P(Bodies, CullAgreement,
                         testing::Values("fer/kocka.obj", "fer/tetrahedron.obj", "fer/teddy.obj", "fer/bird.obj",
                                         "fer/frog.obj", "real/bunny.obj", "real/cow.obj", "real/icosahedron.obj"),
                         test::model_test_name);

// render() projects (and lights) a vertex on its first use by a face the scene test keeps: after a
// frame, exactly the vertices of those faces hold their projection and Gouraud intensity, the
// others are left kUnprojected; with culling off every vertex is projected.
TEST(Cull, RenderProjectsOnlyTheVerticesOfFacesTheSceneTestKeeps) {
    host::LoadedBody teddy;
    test::load_body("fer/teddy.obj", teddy);
    const Body& body = teddy.body();
    for (const CullMode cull : {CullMode::scene, CullMode::none}) {
        Scene scene = bench_scene(ShadeMode::gouraud);
        scene.cull = cull;
        std::vector<ScreenVertex> screen(body.positions.size(), ScreenVertex{1, 2, 3, true});
        std::vector<std::uint16_t> intensity(body.positions.size(), 0xFFFF);
        std::vector<std::uint16_t> pixels(240 * 240), depth(240 * 240);
        Rgb565Target target{pixels, depth, 240, 240};
        target.clear();
        ASSERT_EQ(render(body, scene, {screen, intensity}, target), Status::ok);
        std::vector<bool> used(body.positions.size(), false);
        for (std::size_t i = 0; i < body.triangles.size(); ++i) {
            const Triangle& t = body.triangles[i];
            if (cull == CullMode::none || faces_eye(body.face_normals[i], body.positions[t.a], scene.camera.eye)) {
                used[t.a] = used[t.b] = used[t.c] = true;
            }
        }
        View view{};
        ASSERT_EQ(make_view(scene.camera, {240, 240}, body.bounds, view), Status::ok);
        const LightTerms light = light_terms(scene.lighting, scene.camera.eye, scene.camera.target);
        std::size_t unprojected = 0;
        for (std::size_t v = 0; v < body.positions.size(); ++v) {
            if (!used[v]) {
                EXPECT_FALSE(projected(screen[v])) << v;
                EXPECT_EQ(intensity[v], 0xFFFF) << v;
                ++unprojected;
                continue;
            }
            const ScreenVertex want = project(view, body.positions[v]);
            ASSERT_TRUE(projected(screen[v])) << v;
            EXPECT_EQ(screen[v].x_q8, want.x_q8) << v;
            EXPECT_EQ(screen[v].y_q8, want.y_q8) << v;
            EXPECT_EQ(screen[v].depth_q30, want.depth_q30) << v;
            EXPECT_EQ(screen[v].drawable, want.drawable) << v;
            EXPECT_EQ(intensity[v],
                      ranged_q8(shade_q8(light, body.vertex_normals[v], body.positions[v]).q8[0], kOneQ16))
                << v;
        }
        // Culled in the scene, some two fifths of the teddy's vertices are never projected.
        if (cull == CullMode::scene) {
            EXPECT_GT(unprojected, body.positions.size() / 4);
        } else {
            EXPECT_EQ(unprojected, 0u);
        }
    }
}

}  // namespace
}  // namespace fxr
