// weld.hpp and prepare_body's Weld option: a mesh converted from STL (every triangle three vertices
// of its own) welded back into one closed part, meshes that share vertices left as they are unless
// asked, and weld_vertices' mapping on random meshes with repeated positions.
#include "mesh/weld.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <random>
#include <string>
#include <vector>

#include <fxr/body.hpp>

namespace fxr {
namespace {

constexpr std::int32_t kOne = kOneQ16;
const std::vector<Vec3q16> kCubeCorners = {{0, 0, 0},    {kOne, 0, 0},    {0, kOne, 0},    {kOne, kOne, 0},
                                           {0, 0, kOne}, {kOne, 0, kOne}, {0, kOne, kOne}, {kOne, kOne, kOne}};
const std::vector<Triangle> kCubeFaces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                          {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};

// The cube as STL gives it: three new vertices per triangle.
Mesh unshared_cube(std::vector<Vec3q16>& positions, std::vector<Triangle>& triangles) {
    positions.clear();
    triangles.clear();
    for (const Triangle& t : kCubeFaces) {
        const auto v = static_cast<std::uint32_t>(positions.size());
        for (const std::uint32_t corner : {t.a, t.b, t.c}) positions.push_back(kCubeCorners[corner]);
        triangles.push_back({v, v + 1, v + 2});
    }
    return {positions, triangles};
}

struct Prepared {
    std::vector<std::byte> arena;
    Body body;
    BodyReport report;
};

void prepare(const Mesh& mesh, Weld weld, Prepared& out) {
    BodyOptions options;
    options.weld = weld;
    out.arena.resize(body_needs(mesh.positions.size(), mesh.triangles.size(), options).arena_bytes);
    out.report = prepare_body(mesh, out.arena, out.body, options);
    ASSERT_EQ(out.report.status, Status::ok);
}

TEST(Weld, AnUnsharedMeshIsWeldedIntoOneClosedPart) {
    std::vector<Vec3q16> positions;
    std::vector<Triangle> triangles;
    const Mesh mesh = unshared_cube(positions, triangles);
    Prepared welded, shared;
    prepare(mesh, Weld::if_unshared, welded);
    prepare({kCubeCorners, kCubeFaces}, Weld::if_unshared, shared);
    EXPECT_TRUE(welded.report.weld.unshared);
    EXPECT_TRUE(welded.report.weld.welded);
    EXPECT_EQ(welded.report.weld.vertices_before, 36u);
    EXPECT_EQ(welded.report.weld.vertices_after, 8u);
    EXPECT_EQ(welded.body.positions.size(), 8u);
    EXPECT_EQ(welded.report.winding.parts, 1u);
    EXPECT_EQ(welded.report.winding.closed_parts, 1u);
    EXPECT_TRUE(welded.body.two_sided.empty() || std::all_of(welded.body.two_sided.begin(), welded.body.two_sided.end(),
                                                             [](std::uint8_t f) { return f == 0; }));
    // The same cube as the shared one, its vertices in the order of their first use.
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const Triangle& t = welded.body.triangles[i];
        const Triangle& s = shared.body.triangles[i];
        for (const auto& [w, r] : {std::pair{t.a, s.a}, {t.b, s.b}, {t.c, s.c}}) {
            EXPECT_EQ(welded.body.positions[w], shared.body.positions[r]);
            EXPECT_EQ(welded.body.vertex_normals[w], shared.body.vertex_normals[r]);
        }
    }
}

TEST(Weld, NeverLeavesTheFacesApart) {
    std::vector<Vec3q16> positions;
    std::vector<Triangle> triangles;
    Prepared apart;
    prepare(unshared_cube(positions, triangles), Weld::never, apart);
    EXPECT_FALSE(apart.report.weld.welded);
    EXPECT_FALSE(apart.report.weld.unshared);  // not looked at
    EXPECT_EQ(apart.body.positions.size(), 36u);
    EXPECT_EQ(apart.report.winding.parts, 12u);
    EXPECT_EQ(apart.report.winding.closed_parts, 0u);
}

TEST(Weld, ASharedMeshIsWeldedOnlyWhenAsked) {
    // The cube with a ninth vertex at corner 0's position, used by one face: shared otherwise.
    std::vector<Vec3q16> positions = kCubeCorners;
    positions.push_back(kCubeCorners[0]);
    std::vector<Triangle> triangles = kCubeFaces;
    triangles[0].a = 8;
    Prepared as_given, welded;
    prepare({positions, triangles}, Weld::if_unshared, as_given);
    EXPECT_FALSE(as_given.report.weld.unshared);
    EXPECT_FALSE(as_given.report.weld.welded);
    EXPECT_EQ(as_given.body.positions.size(), 9u);
    EXPECT_EQ(as_given.report.winding.closed_parts, 0u);
    prepare({positions, triangles}, Weld::always, welded);
    EXPECT_TRUE(welded.report.weld.welded);
    EXPECT_EQ(welded.body.positions.size(), 8u);
    EXPECT_EQ(welded.report.winding.closed_parts, 1u);
}

TEST(Weld, ObjTextOfAnStlConversion) {
    std::string obj;
    for (const Triangle& t : kCubeFaces) {
        for (const std::uint32_t corner : {t.a, t.b, t.c}) {
            const Vec3q16& p = kCubeCorners[corner];
            obj += "v " + std::to_string(p.x / kOne) + " " + std::to_string(p.y / kOne) + " " +
                   std::to_string(p.z / kOne) + "\n";
        }
        obj += "f -3 -2 -1\n";
    }
    std::vector<std::byte> arena(body_needs(obj).arena_bytes);
    Body body;
    const BodyReport report = prepare_body(obj, arena, body);
    ASSERT_EQ(report.status, Status::ok);
    EXPECT_TRUE(report.weld.welded);
    EXPECT_EQ(report.raw_positions.size(), 8u);
    EXPECT_EQ(report.winding.closed_parts, 1u);
}

TEST(Weld, RandomMeshesKeepEveryCornersPosition) {
    std::mt19937 random(9);  // 32-bit draws, in unsigned long
    for (int trial = 0; trial < 50; ++trial) {
        const std::size_t vertices = 1 + random() % 300, triangles = 1 + random() % 300;
        std::vector<Vec3q32> positions(vertices);
        const std::uint64_t spread = 1 + random() % 6;  // few values: many repeats
        const auto coordinate = [&] { return static_cast<std::int64_t>(random() % spread); };
        for (Vec3q32& p : positions) p = {coordinate() - 2, coordinate() % 2, coordinate() << 40};
        std::vector<Triangle> faces(triangles);
        for (Triangle& t : faces) {
            t = {static_cast<std::uint32_t>(random() % vertices), static_cast<std::uint32_t>(random() % vertices),
                 static_cast<std::uint32_t>(random() % vertices)};
        }
        const std::vector<Vec3q32> before = positions;
        const std::vector<Triangle> faces_before = faces;
        std::vector<std::uint32_t> scratch(2 * vertices);
        const std::uint32_t kept = weld_vertices(positions, faces, scratch);
        // Kept positions are distinct, in the order of their first occurrence.
        std::vector<Vec3q32> expected;
        for (const Vec3q32& p : before) {
            if (std::find(expected.begin(), expected.end(), p) == expected.end()) expected.push_back(p);
        }
        ASSERT_EQ(kept, expected.size());
        EXPECT_TRUE(std::equal(expected.begin(), expected.end(), positions.begin()));
        for (std::size_t i = 0; i < triangles; ++i) {
            ASSERT_LT(faces[i].a, kept);
            ASSERT_LT(faces[i].b, kept);
            ASSERT_LT(faces[i].c, kept);
            EXPECT_EQ(positions[faces[i].a], before[faces_before[i].a]);
            EXPECT_EQ(positions[faces[i].b], before[faces_before[i].b]);
            EXPECT_EQ(positions[faces[i].c], before[faces_before[i].c]);
        }
    }
}

}  // namespace
}  // namespace fxr
