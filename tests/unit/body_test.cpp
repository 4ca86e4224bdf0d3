// body.hpp: prepare_body: placed positions (6.2), face normals (4.9) and vertex normals (6.4) of a
// small mesh, all in the caller's storage, and its errors.
//
// The mesh is the tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1) with its faces counter-clockwise
// from outside. By hand: the bounding box is [0,1]^3, centre 0.5, extent 1, so each coordinate c
// is placed at (c - 0.5) * 2 = -1 or +1 (-65536 or 65536). Face normals: the three axis faces
// -x, -y, -z, and (1,1,1)/sqrt(3) -> 16384 * 0.57735 = 9459.31 -> 9459. Vertex normals: the
// origin averages -x, -y, -z: (-1,-1,-1)/sqrt(3) -> -9459 each; (1,0,0) averages -y, -z and
// (a,a,a), a = 1/sqrt(3): (a, a-1, a-1) / |.| = (0.694747, -0.508593, -0.508593) ->
// (11382.73, -8332.74, -8332.74) -> (11383, -8333, -8333); the others by symmetry.

#include "body.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <tuple>
#include <vector>

#include "fixed.hpp"
#include "vector_testing.hpp"
#include "normals.hpp"
#include "place.hpp"

namespace fxr {
namespace {

using testing_helpers::q;
using testing_helpers::t;

const std::vector<Vec3q32> kVertices = {{0, 0, 0}, {q(1), 0, 0}, {0, q(1), 0}, {0, 0, q(1)}};
const std::vector<Triangle> kTriangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

struct Storage {
    std::vector<Vec3q16> positions;
    std::vector<Vec3q14> face_normals;
    std::vector<Vec3q14> vertex_normals;
    std::vector<Vec3<std::int64_t>> sums;
    Storage(std::size_t vertices, std::size_t triangles, std::size_t extra = 0)
        : positions(vertices + extra), face_normals(triangles + extra), vertex_normals(vertices + extra),
          sums(vertices + extra) {}
    BodyStorage spans() { return {positions, face_normals, vertex_normals, sums}; }
};

TEST(PrepareBody, TetrahedronByHand) {
    Storage storage(kVertices.size(), kTriangles.size());
    Body body{};
    ASSERT_EQ(prepare_body({kVertices, kTriangles}, storage.spans(), body), Status::ok);
    ASSERT_EQ(body.positions.size(), 4u);
    EXPECT_EQ(t(body.positions[0]), t(-65536, -65536, -65536));
    EXPECT_EQ(t(body.positions[1]), t(65536, -65536, -65536));
    EXPECT_EQ(t(body.positions[2]), t(-65536, 65536, -65536));
    EXPECT_EQ(t(body.positions[3]), t(-65536, -65536, 65536));
    ASSERT_EQ(body.face_normals.size(), 4u);
    EXPECT_EQ(t(body.face_normals[0]), t(0, 0, -16384));
    EXPECT_EQ(t(body.face_normals[1]), t(0, -16384, 0));
    EXPECT_EQ(t(body.face_normals[2]), t(-16384, 0, 0));
    EXPECT_EQ(t(body.face_normals[3]), t(9459, 9459, 9459));
    ASSERT_EQ(body.vertex_normals.size(), 4u);
    EXPECT_EQ(t(body.vertex_normals[0]), t(-9459, -9459, -9459));
    EXPECT_EQ(t(body.vertex_normals[1]), t(11383, -8333, -8333));
    EXPECT_EQ(t(body.vertex_normals[2]), t(-8333, 11383, -8333));
    EXPECT_EQ(t(body.vertex_normals[3]), t(-8333, -8333, 11383));
    // The body refers to the raw triangles as they are.
    EXPECT_EQ(body.triangles.data(), kTriangles.data());
    EXPECT_EQ(body.triangles.size(), kTriangles.size());
}

TEST(PrepareBody, MovedAndScaledTetrahedronGivesTheSameBody) {
    // The same shape 250 units across at (-3000, 1000, 42.5): placement and normals are invariant.
    std::vector<Vec3q32> moved;
    for (const Vec3q32& v : kVertices) moved.push_back({v.x * 250 - q(3000), v.y * 250 + q(1000), v.z * 250 + q(85) / 2});
    Storage a(4, 4), b(4, 4);
    Body original{}, copy{};
    ASSERT_EQ(prepare_body({kVertices, kTriangles}, a.spans(), original), Status::ok);
    ASSERT_EQ(prepare_body({moved, kTriangles}, b.spans(), copy), Status::ok);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(t(original.positions[i]), t(copy.positions[i])) << i;
        EXPECT_EQ(t(original.face_normals[i]), t(copy.face_normals[i])) << i;
        EXPECT_EQ(t(original.vertex_normals[i]), t(copy.vertex_normals[i])) << i;
    }
}

TEST(PrepareBody, ConsistentWithTheStages) {
    // An irregular mesh: what prepare_body returns is what the stages compute on their own.
    const std::vector<Vec3q32> raw = {{q(3), -q(1) / 3, q(2)}, {-q(7) / 2, q(5), q(1)}, {q(1) / 7, q(2), -q(4)},
                                      {q(1), q(1), q(1)},       {-q(2), -q(3), q(5) / 4}};
    const std::vector<Triangle> triangles = {{0, 1, 2}, {0, 2, 3}, {1, 3, 4}, {4, 3, 2}, {0, 4, 1}};
    Storage storage(raw.size(), triangles.size(), 3);  // larger than needed
    Body body{};
    ASSERT_EQ(prepare_body({raw, triangles}, storage.spans(), body), Status::ok);
    std::vector<Vec3q16> positions(raw.size());
    std::vector<Vec3q14> face_normals(triangles.size()), vertex_normals(raw.size());
    std::vector<Vec3<std::int64_t>> sums(raw.size());
    ASSERT_EQ(place_in_work_space(raw, positions), Status::ok);
    ASSERT_EQ(compute_face_normals(raw, triangles, face_normals), Status::ok);
    ASSERT_EQ(compute_vertex_normals(raw, triangles, sums, vertex_normals), Status::ok);
    // Exactly as many as the mesh has, in the caller's storage.
    ASSERT_EQ(body.positions.size(), raw.size());
    ASSERT_EQ(body.face_normals.size(), triangles.size());
    ASSERT_EQ(body.vertex_normals.size(), raw.size());
    EXPECT_EQ(body.positions.data(), storage.positions.data());
    EXPECT_EQ(body.face_normals.data(), storage.face_normals.data());
    EXPECT_EQ(body.vertex_normals.data(), storage.vertex_normals.data());
    for (std::size_t i = 0; i < raw.size(); ++i) {
        EXPECT_EQ(t(body.positions[i]), t(positions[i])) << i;
        EXPECT_EQ(t(body.vertex_normals[i]), t(vertex_normals[i])) << i;
    }
    for (std::size_t i = 0; i < triangles.size(); ++i) EXPECT_EQ(t(body.face_normals[i]), t(face_normals[i])) << i;
    // By hand: x spans -3.5..3 (centre -0.25), y -3..5 (centre 1), z -4..2 (centre -1); the
    // extent is 8 (y), scale 2/8 = 0.25. The longest side spans [-1, 1] exactly.
    EXPECT_EQ(body.positions[1].y, 65536);
    EXPECT_EQ(body.positions[4].y, -65536);
    EXPECT_EQ(body.positions[0].x, 53248);                    // (3 + 0.25) * 0.25 = 0.8125
    EXPECT_EQ(t(body.positions[3]), t(20480, 0, 32768));      // (1.25, 0, 2) * 0.25
    EXPECT_EQ(body.positions[2].z, -49152);                   // (-4 + 1) * 0.25 = -0.75
}

TEST(PrepareBody, BadTriangleIndex) {
    Storage storage(4, 4);
    Body body{};
    for (const Triangle bad : {Triangle{4, 1, 2}, Triangle{0, 4, 2}, Triangle{0, 1, 4}, Triangle{0, 1, 0xFFFFFFFFu}}) {
        const std::vector<Triangle> triangles = {{0, 2, 1}, bad};
        EXPECT_EQ(prepare_body({kVertices, triangles}, storage.spans(), body), Status::bad_index)
            << bad.a << " " << bad.b << " " << bad.c;
    }
    // No vertices at all: every index is bad.
    EXPECT_EQ(prepare_body({{}, kTriangles}, storage.spans(), body), Status::bad_index);
}

TEST(PrepareBody, NoFaces) {
    Storage storage(4, 4);
    Body body{};
    EXPECT_EQ(prepare_body({kVertices, {}}, storage.spans(), body), Status::no_faces);
}

TEST(PrepareBody, ZeroExtent) {
    const std::vector<Vec3q32> point = {{q(1), q(2), q(3)}, {q(1), q(2), q(3)}, {q(1), q(2), q(3)}};
    Storage storage(3, 1);
    Body body{};
    EXPECT_EQ(prepare_body({point, std::vector<Triangle>{{0, 1, 2}}}, storage.spans(), body), Status::zero_extent);
}

TEST(PrepareBody, StorageTooSmall) {
    Body body{};
    {
        Storage s(4, 4);
        s.positions.pop_back();
        EXPECT_EQ(prepare_body({kVertices, kTriangles}, s.spans(), body), Status::storage_too_small);
    }
    {
        Storage s(4, 4);
        s.face_normals.pop_back();
        EXPECT_EQ(prepare_body({kVertices, kTriangles}, s.spans(), body), Status::storage_too_small);
    }
    {
        Storage s(4, 4);
        s.vertex_normals.pop_back();
        EXPECT_EQ(prepare_body({kVertices, kTriangles}, s.spans(), body), Status::storage_too_small);
    }
    {
        Storage s(4, 4);
        s.sums.pop_back();
        EXPECT_EQ(prepare_body({kVertices, kTriangles}, s.spans(), body), Status::storage_too_small);
    }
    EXPECT_EQ(prepare_body({kVertices, kTriangles}, BodyStorage{}, body), Status::storage_too_small);
}

} // namespace
} // namespace fxr
