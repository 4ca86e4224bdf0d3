// winding.hpp: parts, closed or open, consistent orientation, signed volume and repair on hand-made
// meshes. The unit cube has its corners at index x + 2y + 4z and its 12 faces counter-clockwise
// from outside (each normal (V2-V1)x(V3-V1) checked by hand to point out of the cube).
#include "mesh/winding.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "vector_testing.hpp"

namespace fxr {
namespace {

using testing_helpers::q;

const std::vector<Triangle> kCubeFaces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                          {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};

Triangle turned(const Triangle& t) { return {t.a, t.c, t.b}; }

struct Mesh {
    std::vector<Vec3q32> vertices;
    std::vector<Triangle> triangles;

    // A cube of side `side` (raw Q32.32) with its lowest corner at `corner`; `corners` renames its
    // corner indices (to share vertices with what is already there), empty for eight new ones.
    void add_cube(const Vec3q32& corner, std::int64_t side, bool inward = false,
                  std::vector<std::uint32_t> corners = {}) {
        if (corners.empty()) {
            for (std::int64_t i = 0; i < 8; ++i) {
                corners.push_back(static_cast<std::uint32_t>(vertices.size()));
                vertices.push_back(
                    {corner.x + (i & 1) * side, corner.y + ((i >> 1) & 1) * side, corner.z + (i >> 2) * side});
            }
        }
        for (const Triangle& t : kCubeFaces) {
            const Triangle renamed{corners[t.a], corners[t.b], corners[t.c]};
            triangles.push_back(inward ? turned(renamed) : renamed);
        }
    }
};

struct Result {
    Status status;
    WindingReport report;
    std::vector<WindingPart> parts;
    std::vector<Triangle> repaired;
};

Result repair(const Mesh& mesh) {
    const WindingSizes sizes = winding_scratch_sizes(mesh.triangles.size());
    std::vector<WindingHalfEdge> half_edges(sizes.half_edges);
    std::vector<WindingFace> faces(sizes.faces);
    std::vector<WindingPartSums> sums(sizes.part_sums);
    Result r{Status::ok, {}, std::vector<WindingPart>(sizes.parts), mesh.triangles};
    r.status = repair_winding(mesh.vertices, r.repaired, {half_edges, faces, sums}, r.parts, r.report);
    r.parts.resize(r.report.parts);
    return r;
}

Mesh unit_cube(bool inward = false) {
    Mesh m;
    m.add_cube({0, 0, 0}, q(1), inward);
    return m;
}

TEST(Winding, OutwardCubeIsOneClosedOutwardPartLeftAsItIs) {
    const Mesh cube = unit_cube();
    const Result r = repair(cube);
    ASSERT_EQ(r.status, Status::ok);
    ASSERT_EQ(r.report.parts, 1u);
    const WindingPart& p = r.parts[0];
    EXPECT_EQ(p.faces, 12u);
    EXPECT_TRUE(p.closed);
    EXPECT_TRUE(p.orientable);
    EXPECT_EQ(p.volume, VolumeSign::positive);
    EXPECT_EQ(p.boundary_edges, 0u);
    EXPECT_EQ(p.disagreeing_faces, 0u);
    EXPECT_EQ(r.report.flipped_faces, 0u);
    EXPECT_EQ(r.report.closed_parts, 1u);
    EXPECT_EQ(r.repaired, cube.triangles);
}

TEST(Winding, InwardCubeIsTurnedOverEntirely) {
    const Result r = repair(unit_cube(true));
    ASSERT_EQ(r.status, Status::ok);
    ASSERT_EQ(r.report.parts, 1u);
    EXPECT_EQ(r.parts[0].volume, VolumeSign::negative);
    EXPECT_EQ(r.parts[0].flipped_faces, 12u);
    EXPECT_EQ(r.report.inward_parts, 1u);
    EXPECT_EQ(r.repaired, unit_cube().triangles);
}

TEST(Winding, MixedCubeGetsItsMinorityTurned) {
    Mesh mixed = unit_cube();
    mixed.triangles[3] = turned(mixed.triangles[3]);
    mixed.triangles[8] = turned(mixed.triangles[8]);
    const Result r = repair(mixed);
    ASSERT_EQ(r.status, Status::ok);
    EXPECT_EQ(r.parts[0].disagreeing_faces, 2u);
    EXPECT_EQ(r.parts[0].flipped_faces, 2u);
    EXPECT_EQ(r.parts[0].volume, VolumeSign::positive);
    EXPECT_EQ(r.report.mixed_parts, 1u);
    EXPECT_EQ(r.repaired, unit_cube().triangles);
}

TEST(Winding, MostlyInwardCubeComesOutOutward) {
    Mesh mixed = unit_cube(true);
    for (const std::size_t f : {0u, 5u, 11u}) mixed.triangles[f] = turned(mixed.triangles[f]);
    const Result r = repair(mixed);
    ASSERT_EQ(r.status, Status::ok);
    EXPECT_EQ(r.parts[0].volume, VolumeSign::negative);  // of the majority's winding
    EXPECT_EQ(r.parts[0].disagreeing_faces, 3u);
    EXPECT_EQ(r.parts[0].flipped_faces, 9u);
    EXPECT_EQ(r.repaired, unit_cube().triangles);
}

TEST(Winding, SeparateCubesAreSeparatePartsOnlyTheInwardOneTurned) {
    Mesh two;
    two.add_cube({0, 0, 0}, q(1));
    two.add_cube({q(3), 0, 0}, q(1), true);
    const Result r = repair(two);
    ASSERT_EQ(r.status, Status::ok);
    ASSERT_EQ(r.report.parts, 2u);
    EXPECT_EQ(r.parts[0].first_face, 0u);
    EXPECT_EQ(r.parts[1].first_face, 12u);
    EXPECT_EQ(r.parts[0].volume, VolumeSign::positive);
    EXPECT_EQ(r.parts[1].volume, VolumeSign::negative);
    EXPECT_EQ(r.parts[0].flipped_faces, 0u);
    EXPECT_EQ(r.parts[1].flipped_faces, 12u);
    Mesh expected;
    expected.add_cube({0, 0, 0}, q(1));
    expected.add_cube({q(3), 0, 0}, q(1));
    EXPECT_EQ(r.repaired, expected.triangles);
}

TEST(Winding, CubesTouchingAtACornerStayTwoParts) {
    Mesh two;
    two.add_cube({0, 0, 0}, q(1), true);
    // The second cube spans [1,2]^3: its corner 0 is the first cube's corner 7, (1,1,1).
    std::vector<std::uint32_t> corners{7};
    for (std::int64_t i = 1; i < 8; ++i) {
        corners.push_back(static_cast<std::uint32_t>(two.vertices.size()));
        two.vertices.push_back({q(1) + (i & 1) * q(1), q(1) + ((i >> 1) & 1) * q(1), q(1) + (i >> 2) * q(1)});
    }
    two.add_cube({}, 0, false, corners);
    const Result r = repair(two);
    ASSERT_EQ(r.status, Status::ok);
    ASSERT_EQ(r.report.parts, 2u);
    EXPECT_TRUE(r.parts[0].closed && r.parts[1].closed);
    EXPECT_EQ(r.parts[0].flipped_faces, 12u);
    EXPECT_EQ(r.parts[1].flipped_faces, 0u);
}

TEST(Winding, CubesSharingAnEdgeAreTwoClosedPartsWithANonManifoldEdge) {
    Mesh two;
    two.add_cube({0, 0, 0}, q(1));
    // The second cube spans [1,2] x [1,2] x [0,1]: its edge 0-4 is the first cube's edge 3-7.
    std::vector<std::uint32_t> corners(8);
    for (std::uint32_t i = 0; i < 8; ++i) {
        if (i == 0 || i == 4) {
            corners[i] = i == 0 ? 3 : 7;
            continue;
        }
        corners[i] = static_cast<std::uint32_t>(two.vertices.size());
        two.vertices.push_back({q(1) + (i & 1) * q(1), q(1) + ((i >> 1) & 1) * q(1), (i >> 2) * q(1)});
    }
    two.add_cube({}, 0, true, corners);
    const Result r = repair(two);
    ASSERT_EQ(r.status, Status::ok);
    EXPECT_EQ(r.report.nonmanifold_edges, 1u);
    ASSERT_EQ(r.report.parts, 2u);
    for (const WindingPart& p : r.parts) {
        EXPECT_TRUE(p.closed);
        EXPECT_TRUE(p.orientable);
        EXPECT_EQ(p.nonmanifold_edges, 1u);
    }
    EXPECT_EQ(r.parts[0].flipped_faces, 0u);
    EXPECT_EQ(r.parts[1].volume, VolumeSign::negative);
    EXPECT_EQ(r.parts[1].flipped_faces, 12u);
}

TEST(Winding, ThreeFacesOnOneEdgeAreThreeOpenParts) {
    Mesh fan;
    fan.vertices = {{0, 0, 0}, {q(1), 0, 0}, {0, q(1), 0}, {0, 0, q(1)}, {0, -q(1), 0}};
    fan.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
    const Result r = repair(fan);
    ASSERT_EQ(r.status, Status::ok);
    EXPECT_EQ(r.report.nonmanifold_edges, 1u);
    ASSERT_EQ(r.report.parts, 3u);
    for (const WindingPart& p : r.parts) {
        EXPECT_FALSE(p.closed);
        EXPECT_EQ(p.faces, 1u);
        EXPECT_EQ(p.boundary_edges, 3u);  // the shared edge is a boundary of each part
        EXPECT_EQ(p.volume, VolumeSign::undefined);
    }
    EXPECT_EQ(r.repaired, fan.triangles);
}

TEST(Winding, FinOnACubeEdgeLeavesTheCubeClosed) {
    Mesh finned = unit_cube(true);
    finned.vertices.push_back({q(1) / 2, -q(1), -q(1)});
    finned.triangles.push_back({1, 0, 8});
    const Result r = repair(finned);
    ASSERT_EQ(r.status, Status::ok);
    ASSERT_EQ(r.report.parts, 2u);
    EXPECT_TRUE(r.parts[0].closed);
    EXPECT_EQ(r.parts[0].nonmanifold_edges, 1u);
    EXPECT_EQ(r.parts[0].flipped_faces, 12u);
    EXPECT_FALSE(r.parts[1].closed);
    EXPECT_EQ(r.parts[1].flipped_faces, 0u);
}

TEST(Winding, OpenQuadIsMadeConsistentKeepingItsFirstFace) {
    Mesh quad;
    quad.vertices = {{0, 0, 0}, {q(1), 0, 0}, {q(1), q(1), 0}, {0, q(1), 0}};
    quad.triangles = {{0, 1, 2}, {0, 3, 2}};  // the second runs the shared edge 0-2 the same way
    const Result r = repair(quad);
    ASSERT_EQ(r.status, Status::ok);
    ASSERT_EQ(r.report.parts, 1u);
    EXPECT_FALSE(r.parts[0].closed);
    EXPECT_EQ(r.parts[0].boundary_edges, 4u);
    EXPECT_EQ(r.parts[0].volume, VolumeSign::undefined);
    EXPECT_EQ(r.parts[0].disagreeing_faces, 1u);
    EXPECT_EQ(r.report.boundary_edges, 4u);
    const std::vector<Triangle> expected{{0, 1, 2}, {0, 2, 3}};
    EXPECT_EQ(r.repaired, expected);
}

TEST(Winding, OpenBoxKeepsItsMajorityWindingWhicheverWayThatFaces) {
    // The cube without its top (z = 1) faces, wound inward, one face against the rest: open, so no
    // volume decides; the majority (inward) is kept and only the odd face is turned.
    Mesh box = unit_cube(true);
    box.triangles.erase(box.triangles.begin() + 2, box.triangles.begin() + 4);
    box.triangles[6] = turned(box.triangles[6]);
    const Result r = repair(box);
    ASSERT_EQ(r.status, Status::ok);
    ASSERT_EQ(r.report.parts, 1u);
    EXPECT_FALSE(r.parts[0].closed);
    EXPECT_EQ(r.parts[0].boundary_edges, 4u);
    EXPECT_EQ(r.parts[0].flipped_faces, 1u);
    std::vector<Triangle> expected = unit_cube(true).triangles;
    expected.erase(expected.begin() + 2, expected.begin() + 4);
    EXPECT_EQ(r.repaired, expected);
}

TEST(Winding, MobiusStripIsNotOrientableAndLeftAsItIs) {
    // Five quads around a loop, the last one joined with a half twist (top to bottom).
    constexpr std::uint32_t n = 5;
    Mesh strip;
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::int64_t x = q(i), y = q(static_cast<std::int64_t>(i * i % 7));
        strip.vertices.push_back({x, y, q(3)});      // top 2i
        strip.vertices.push_back({x + q(1), y, 0});  // bottom 2i + 1
    }
    for (std::uint32_t i = 0; i + 1 < n; ++i) {
        const std::uint32_t t0 = 2 * i, b0 = t0 + 1, t1 = t0 + 2, b1 = t0 + 3;
        strip.triangles.push_back({t0, b0, b1});
        strip.triangles.push_back({t0, b1, t1});
    }
    const std::uint32_t t_last = 2 * (n - 1), b_last = t_last + 1;
    strip.triangles.push_back({t_last, b_last, 0});  // bottom continues into top 0
    strip.triangles.push_back({t_last, 0, 1});       // top continues into bottom 1
    const Result r = repair(strip);
    ASSERT_EQ(r.status, Status::ok);
    ASSERT_EQ(r.report.parts, 1u);
    EXPECT_FALSE(r.parts[0].orientable);
    EXPECT_GE(r.parts[0].inconsistent_edges, 1u);
    EXPECT_EQ(r.parts[0].boundary_edges, 2 * n);  // one boundary loop, twice the length
    EXPECT_EQ(r.report.nonorientable_parts, 1u);
    EXPECT_EQ(r.report.flipped_faces, 0u);
    EXPECT_EQ(r.repaired, strip.triangles);
}

TEST(Winding, DegenerateFacesAreCounted) {
    Mesh m = unit_cube();
    m.triangles.push_back({0, 0, 1});  // repeated index: in no part
    m.vertices.push_back({q(5), 0, 0});
    m.vertices.push_back({q(6), q(1), 0});
    m.vertices.push_back({q(8), q(3), 0});
    m.triangles.push_back({8, 9, 10});  // collinear: zero area, a part of its own
    const Result r = repair(m);
    ASSERT_EQ(r.status, Status::ok);
    EXPECT_EQ(r.report.repeated_index_faces, 1u);
    EXPECT_EQ(r.report.zero_area_faces, 1u);
    ASSERT_EQ(r.report.parts, 2u);
    EXPECT_TRUE(r.parts[0].closed);
    EXPECT_EQ(r.parts[0].volume, VolumeSign::positive);
    EXPECT_EQ(r.parts[1].zero_area_faces, 1u);
    EXPECT_EQ(r.repaired, m.triangles);
}

TEST(Winding, ZeroAreaIsExactForCoordinatesNearTheRawLimit) {
    // Products of these differences need about 120 bits: the test is exact, one raw step apart.
    Mesh m;
    const std::int64_t b = std::int64_t{1} << 59;
    m.vertices = {{0, 0, 0}, {2 * b, b, b / 2}, {4 * b, 2 * b, b}, {4 * b, 2 * b + 1, b}};
    m.triangles = {{0, 1, 2}, {0, 1, 3}};
    const Result r = repair(m);
    ASSERT_EQ(r.status, Status::ok);
    EXPECT_EQ(r.report.zero_area_faces, 1u);
    EXPECT_EQ(r.parts[0].zero_area_faces, 1u);
}

TEST(Winding, EachPartIsMeasuredAtItsOwnScale) {
    // A cube of 2^29 units and one of 2^-31 units (two raw steps a side), wound inward: the small
    // one's volume is not lost beside the large one's, and both near the raw limit stay exact.
    Mesh m;
    const std::int64_t half = std::int64_t{1} << 61;  // 2^29 units
    m.add_cube({-half, -half, -half}, 2 * half - 1);
    m.add_cube({half / 2, half / 2, half / 2}, 2, true);
    const Result r = repair(m);
    ASSERT_EQ(r.status, Status::ok);
    ASSERT_EQ(r.report.parts, 2u);
    EXPECT_EQ(r.parts[0].volume, VolumeSign::positive);
    EXPECT_EQ(r.parts[1].volume, VolumeSign::negative);
    EXPECT_EQ(r.report.flipped_faces, 12u);
}

TEST(Winding, FlatClosedSheetHasZeroVolumeAndIsKept) {
    // Two triangles back to back: closed (each edge used twice, in opposite directions), volume 0.
    Mesh m;
    m.vertices = {{0, 0, 0}, {q(1), 0, 0}, {0, q(1), 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 1}};
    const Result r = repair(m);
    ASSERT_EQ(r.status, Status::ok);
    ASSERT_EQ(r.report.parts, 1u);
    EXPECT_TRUE(r.parts[0].closed);
    EXPECT_EQ(r.parts[0].volume, VolumeSign::zero);
    EXPECT_EQ(r.report.flipped_faces, 0u);
}

TEST(Winding, AnalyzeReportsWithoutChangingAnything) {
    const Mesh cube = unit_cube(true);
    const WindingSizes sizes = winding_scratch_sizes(cube.triangles.size());
    std::vector<WindingHalfEdge> half_edges(sizes.half_edges);
    std::vector<WindingFace> faces(sizes.faces);
    std::vector<WindingPartSums> sums(sizes.part_sums);
    std::vector<WindingPart> parts(sizes.parts);
    WindingReport report{};
    ASSERT_EQ(analyze_winding({cube.vertices, cube.triangles}, {half_edges, faces, sums}, parts, report), Status::ok);
    EXPECT_EQ(report.flipped_faces, 12u);
    EXPECT_EQ(report.inward_parts, 1u);
}

// Random triangle soups over a few vertices (fixed seed): shared, non-manifold and repeated edges,
// collinear corners, every winding. Whatever the mesh, repair only swaps corners, accounts for every
// face, and a second repair finds nothing to do (the parts do not change: they depend on the
// undirected edges only).
TEST(Winding, RandomSoupsAreRepairedOnceAndForAll) {
    std::mt19937 random(20261214);
    const auto pick = [&](std::uint32_t n) { return static_cast<std::uint32_t>(random() % n); };
    for (int round = 0; round < 500; ++round) {
        Mesh soup;
        const std::uint32_t vertices = 4 + pick(9);
        for (std::uint32_t v = 0; v < vertices; ++v) {
            soup.vertices.push_back({q(pick(3)), q(pick(3)), q(pick(3))});
        }
        const std::uint32_t faces = 1 + pick(40);
        for (std::uint32_t f = 0; f < faces; ++f) {
            soup.triangles.push_back({pick(vertices), pick(vertices), pick(vertices)});
        }
        const Result once = repair(soup);
        ASSERT_EQ(once.status, Status::ok);
        std::uint32_t in_parts = 0, flipped = 0;
        for (const WindingPart& p : once.parts) {
            in_parts += p.faces;
            flipped += p.flipped_faces;
        }
        EXPECT_EQ(in_parts + once.report.repeated_index_faces, faces) << "round " << round;
        EXPECT_EQ(flipped, once.report.flipped_faces) << "round " << round;
        std::uint32_t swapped = 0;
        for (std::size_t f = 0; f < faces; ++f) {
            const Triangle& before = soup.triangles[f];
            const Triangle& after = once.repaired[f];
            if (after == before) continue;
            EXPECT_EQ(after, turned(before)) << "round " << round << " face " << f;
            ++swapped;
        }
        EXPECT_EQ(swapped, once.report.flipped_faces) << "round " << round;
        const Result twice = repair({soup.vertices, once.repaired});
        ASSERT_EQ(twice.status, Status::ok);
        EXPECT_EQ(twice.report.flipped_faces, 0u) << "round " << round;
        EXPECT_EQ(twice.report.parts, once.report.parts) << "round " << round;
        EXPECT_EQ(twice.report.inward_parts, 0u) << "round " << round;
    }
}

TEST(Winding, RefusesBadIndicesAndShortStorage) {
    Mesh bad = unit_cube();
    bad.triangles.push_back({0, 1, 8});
    EXPECT_EQ(repair(bad).status, Status::bad_index);

    const Mesh cube = unit_cube();
    std::vector<WindingHalfEdge> half_edges(3 * 12);
    std::vector<WindingFace> faces(12);
    std::vector<WindingPartSums> sums(12);
    std::vector<WindingPart> parts(12);
    std::vector<Triangle> triangles = cube.triangles;
    WindingReport report{};
    const auto run = [&](const WindingScratch& scratch, std::span<WindingPart> into) {
        return repair_winding(cube.vertices, triangles, scratch, into, report);
    };
    EXPECT_EQ(run({std::span(half_edges).first(35), faces, sums}, parts), Status::storage_too_small);
    EXPECT_EQ(run({half_edges, std::span(faces).first(11), sums}, parts), Status::storage_too_small);
    EXPECT_EQ(run({half_edges, faces, {}}, parts), Status::storage_too_small);
    EXPECT_EQ(run({half_edges, faces, sums}, {}), Status::storage_too_small);
    // One part needs one entry: the parts span may be as short as the parts are few.
    EXPECT_EQ(run({half_edges, faces, std::span(sums).first(1)}, std::span(parts).first(1)), Status::ok);
    EXPECT_EQ(triangles, cube.triangles);
}

}  // namespace
}  // namespace fxr
