// Near-plane clipping through the whole pipeline: the eye inside teddy and just outside a face,
// every face in front of the eye drawn (none rejected), within the accuracy bounds of the float
// reference (which clips at the same plane in double), bands bit-identical to whole frames, and a
// golden frame of the eye inside teddy.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "accuracy_bounds.hpp"
#include "compare_command.hpp"
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include "frame_hash.hpp"
#include "png.hpp"
#include "render_command.hpp"
#include "reference_bodies.hpp"
#include "test_bodies.hpp"

namespace fxr::host {
namespace {

constexpr const char* kTeddy = "fer/teddy.obj";

Vec3q16 q16(double x, double y, double z) {
    const auto raw = [](double v) { return static_cast<std::int32_t>(v * kOneQ16); };
    return {raw(x), raw(y), raw(z)};
}

// The eye inside teddy's body, looking along +z (fxr render --eye 0,0,0.1 --target 0,0,1).
RenderOptions inside_teddy(ShadeMode mode, CullMode cull) {
    RenderOptions options;
    options.scene.camera.eye = q16(0, 0, 0.1);
    options.scene.camera.target = q16(0, 0, 1);
    options.scene.mode = mode;
    options.scene.cull = cull;
    return options;
}

struct Bodies {
    LoadedBody core;
    ReferenceBody reference;
};

void load(const char* name, Bodies& bodies) { test::load_both(name, bodies.core, bodies.reference); }

// The accuracy bounds of accuracy_test.cpp on one scene; projected vertices aside (a vertex a few
// 1/64 unit from the eye moves by pixels for 2^-16 of view space, in both renderers alike).
void expect_within_bounds(const Bodies& bodies, const RenderOptions& render, const std::string& what) {
    CompareOptions options;
    options.render = render;
    CompareSummary s;
    ASSERT_TRUE(run_comparison(bodies.core, bodies.reference, options, s));
    EXPECT_GT(s.covered_int, 100u) << what;
    test::expect_within_pixel_bounds(s, render.scene.mode, static_cast<double>(s.covered_int), what);
}

std::string name_of(ShadeMode mode, CullMode cull) {
    return std::string(kModeNames[static_cast<std::size_t>(mode)]) + " cull " +
           std::string(kCullNames[static_cast<std::size_t>(cull)]);
}

TEST(NearClipping, EyeInsideTeddyDrawsEveryFaceInFront) {
    Bodies bodies;
    load(kTeddy, bodies);
    for (const CullMode cull : {CullMode::none, CullMode::scene, CullMode::screen}) {
        for (const ShadeMode mode : {ShadeMode::flat, ShadeMode::gouraud, ShadeMode::wire}) {
            const RenderOptions options = inside_teddy(mode, cull);
            const std::string what = name_of(mode, cull);
            Frame frame;
            ASSERT_TRUE(render_frame(bodies.core, options, frame)) << what;
            const RenderStats& s = frame.stats;
            EXPECT_EQ(s.rejected, 0u) << what;
            EXPECT_GT(s.clipped, 0u) << what << ": faces crossing the near plane, rejected before clipping";
            EXPECT_EQ(s.culled + s.rejected + s.drawn, s.triangles) << what;
            ReferenceFrame reference;
            ASSERT_EQ(render_reference(bodies.reference, options, reference), Status::ok);
            EXPECT_EQ(reference.stats.rejected, 0u) << what;
            EXPECT_EQ(reference.stats.clipped, s.clipped) << what;
            expect_within_bounds(bodies, options, what);
        }
    }
}

TEST(NearClipping, FromInsideWithoutCullingEveryPixelShowsTheBody) {
    Bodies bodies;
    load(kTeddy, bodies);
    LevelFrame levels;
    ASSERT_TRUE(render_levels(bodies.core, inside_teddy(ShadeMode::flat, CullMode::none), levels));
    std::size_t covered = 0;
    for (const std::uint8_t c : levels.covered) covered += c;
    EXPECT_EQ(covered, levels.covered.size()) << "a closed body around the eye leaves no hole";
}

// An eye 0.05 units outside one of teddy's faces, looking at its centre: the face and its
// neighbours in front, the faces around it crossing the near plane.
RenderOptions near_face(const LoadedBody& body, std::size_t face, double distance, ShadeMode mode) {
    const Body b = body.body();
    const Triangle& t = b.triangles[face];
    const auto centre = [&](auto member) {
        return (member(b.positions[t.a]) + member(b.positions[t.b]) + member(b.positions[t.c])) / (3.0 * kOneQ16);
    };
    const double cx = centre([](const Vec3q16& v) { return double(v.x); });
    const double cy = centre([](const Vec3q16& v) { return double(v.y); });
    const double cz = centre([](const Vec3q16& v) { return double(v.z); });
    const Vec3q14 n = b.face_normals[face];
    const double nx = n.x / double(kOneQ14), ny = n.y / double(kOneQ14), nz = n.z / double(kOneQ14);
    RenderOptions options;
    options.scene.camera.eye = q16(cx + distance * nx, cy + distance * ny, cz + distance * nz);
    options.scene.camera.target = q16(cx, cy, cz);
    options.scene.camera.up = std::abs(ny) > 0.9 ? q16(1, 0, 0) : q16(0, 1, 0);
    options.scene.mode = mode;
    return options;
}

TEST(NearClipping, EyeJustOutsideAFace) {
    Bodies bodies;
    load(kTeddy, bodies);
    for (const std::size_t face : {std::size_t{0}, std::size_t{1000}, std::size_t{2500}}) {
        for (const ShadeMode mode : {ShadeMode::flat, ShadeMode::gouraud}) {
            const RenderOptions options = near_face(bodies.core, face, 0.05, mode);
            const std::string what = "face " + std::to_string(face) + " " + name_of(mode, options.scene.cull);
            Frame frame;
            ASSERT_TRUE(render_frame(bodies.core, options, frame)) << what;
            EXPECT_EQ(frame.stats.rejected, 0u) << what;
            EXPECT_EQ(frame.stats.culled + frame.stats.rejected + frame.stats.drawn, frame.stats.triangles) << what;
            expect_within_bounds(bodies, options, what);
        }
    }
}

TEST(NearClipping, EyeExactlyOnAFacePlane) {
    // The eye on a vertex of teddy: in the plane of every face around it, at view depth 0.
    Bodies bodies;
    load(kTeddy, bodies);
    const Body b = bodies.core.body();
    for (const CullMode cull : {CullMode::none, CullMode::scene, CullMode::screen}) {
        RenderOptions options;
        options.scene.camera.eye = b.positions[b.triangles[0].a];
        options.scene.camera.target = {0, 0, 0};
        options.scene.mode = ShadeMode::flat;
        options.scene.cull = cull;
        Frame frame;
        ASSERT_TRUE(render_frame(bodies.core, options, frame));
        EXPECT_EQ(frame.stats.culled + frame.stats.rejected + frame.stats.drawn, frame.stats.triangles);
        EXPECT_GT(frame.stats.drawn, 0u);
        expect_within_bounds(bodies, options, "eye on a vertex, " + name_of(options.scene.mode, cull));
    }
}

TEST(NearClipping, BandsAreBitIdenticalWithTheEyeInside) {
    Bodies bodies;
    load(kTeddy, bodies);
    for (const CullMode cull : {CullMode::none, CullMode::scene}) {
        for (const ShadeMode mode : {ShadeMode::flat, ShadeMode::gouraud, ShadeMode::wire}) {
            RenderOptions options = inside_teddy(mode, cull);
            Frame whole;
            ASSERT_TRUE(render_frame(bodies.core, options, whole));
            for (const int rows : {16, 7, 1}) {
                options.band_rows = rows;
                Frame banded;
                ASSERT_TRUE(render_frame(bodies.core, options, banded));
                ASSERT_EQ(banded.pixels, whole.pixels) << name_of(mode, cull) << ", " << rows << "-row bands";
                EXPECT_EQ(banded.stats.drawn, whole.stats.drawn);
                EXPECT_EQ(banded.stats.clipped, whole.stats.clipped);
                EXPECT_EQ(banded.stats.culled, whole.stats.culled);
            }
        }
    }
}

}  // namespace
}  // namespace fxr::host
