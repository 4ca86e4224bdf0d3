// arrange.hpp: p' = s p + t (end of lab 6.2), a placed body moved into a scene. Expected values are
// exact binary fractions worked out by hand; the normals are checked against normals recomputed from
// the arranged positions.
#include "frame/arrange.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include "mesh/normals.hpp"
#include "test_bodies.hpp"
#include "test_scenes.hpp"
#include "vector_testing.hpp"

namespace fxr {
namespace {

using testing_helpers::t;

constexpr std::int32_t q16(double v) { return static_cast<std::int32_t>(v * kOneQ16); }

TEST(Arrange, ScaleThenOffset) {
    // s = 0.5, t = (1, 2, 3): (1, -1, 0.5) -> (1.5, 1.5, 3.25), (-1, 0, -0.25) -> (0.5, 2, 2.875).
    const std::vector<Vec3q16> placed{{q16(1), q16(-1), q16(0.5)}, {q16(-1), 0, q16(-0.25)}};
    std::vector<Vec3q16> arranged(2);
    ASSERT_EQ(arrange_positions(placed, {q16(0.5), {q16(1), q16(2), q16(3)}}, arranged), Status::ok);
    EXPECT_EQ(t(arranged[0]), t(q16(1.5), q16(1.5), q16(3.25)));
    EXPECT_EQ(t(arranged[1]), t(q16(0.5), q16(2), q16(2.875)));
}

TEST(Arrange, ProductRoundedHalfAwayFromZero) {
    // s = 1.5 times one raw unit is 1.5 units: 2, and -2 for -1; s = 0.25 times 1 is 0.25: 0.
    const std::vector<Vec3q16> placed{{1, -1, 3}};
    std::vector<Vec3q16> arranged(1);
    ASSERT_EQ(arrange_positions(placed, {q16(1.5), {}}, arranged), Status::ok);
    EXPECT_EQ(t(arranged[0]), t(2, -2, 5));  // 4.5 -> 5
    ASSERT_EQ(arrange_positions(placed, {q16(0.25), {0, 0, 7}}, arranged), Status::ok);
    EXPECT_EQ(t(arranged[0]), t(0, 0, 8));  // 0.25 -> 0, -0.25 -> 0, 0.75 -> 1, then + t
}

TEST(Arrange, RangesChecked) {
    const std::vector<Vec3q16> placed{{kOneQ16, -kOneQ16, 0}};
    std::vector<Vec3q16> arranged(1);
    const Vec3q16 origin{};
    EXPECT_EQ(arrange_positions(placed, {0, origin}, arranged), Status::out_of_range);
    EXPECT_EQ(arrange_positions(placed, {-kOneQ16, origin}, arranged), Status::out_of_range);
    EXPECT_EQ(arrange_positions(placed, {kMaxSceneQ16 + 1, origin}, arranged), Status::out_of_range);
    EXPECT_EQ(arrange_positions(placed, {kOneQ16, {kMaxSceneQ16 + 1, 0, 0}}, arranged), Status::out_of_range);
    // The largest scale and the largest offset each fit; together they reach 1025 units.
    EXPECT_EQ(arrange_positions(placed, {kMaxSceneQ16, origin}, arranged), Status::ok);
    EXPECT_EQ(t(arranged[0]), t(kMaxSceneQ16, -kMaxSceneQ16, 0));
    EXPECT_EQ(arrange_positions(placed, {kOneQ16, {kMaxSceneQ16 - kOneQ16, 0, 0}}, arranged), Status::ok);
    EXPECT_EQ(arrange_positions(placed, {kMaxSceneQ16, {kOneQ16, 0, 0}}, arranged), Status::out_of_range);
    EXPECT_EQ(arrange_positions(placed, {kMaxSceneQ16, {0, -1, 0}}, arranged), Status::out_of_range);
    std::vector<Vec3q16> none;
    EXPECT_EQ(arrange_positions(placed, Placement{}, none), Status::storage_too_small);
}

// The arranged body shares triangles and normals with the placed one; normals recomputed from the
// arranged positions (Q16.16 as Q32.32) agree with them to the rounding of the positions.
TEST(Arrange, NormalsUnchangedByUniformScaleAndOffset) {
    host::LoadedBody teddy;
    test::load_body("fer/teddy.obj", teddy);
    const Body& placed = teddy.body();
    std::vector<Vec3q16> positions(placed.positions.size());
    Body arranged{};
    ASSERT_EQ(arrange_body(placed, {q16(2.5), {q16(-2), q16(0.5), q16(10)}}, positions, arranged), Status::ok);
    EXPECT_EQ(arranged.positions.data(), positions.data());
    EXPECT_EQ(arranged.triangles.data(), placed.triangles.data());
    EXPECT_EQ(arranged.face_normals.data(), placed.face_normals.data());
    EXPECT_EQ(arranged.vertex_normals.data(), placed.vertex_normals.data());
    EXPECT_EQ(arranged.neighbours.data(), placed.neighbours.data());

    std::vector<Vec3q32> raw;
    for (const Vec3q16& p : arranged.positions)
        raw.push_back({std::int64_t{p.x} << 16, std::int64_t{p.y} << 16, std::int64_t{p.z} << 16});
    std::vector<Vec3q14> face_normals(placed.triangles.size());
    ASSERT_EQ(compute_face_normals(raw, placed.triangles, face_normals), Status::ok);
    // Each arranged coordinate is within (1 + s) / 2 units of Q16.16 of the exact s p + t (the
    // placement rounded p, then s p + t is rounded), so each edge of a face is off by
    // |eps| <= (1 + s) sqrt 3 units; the cross product (4.9) by at most |e1| |eps| + |eps| |e2| + |eps|^2,
    // and its direction by twice that over |e1 x e2| (all in units of Q16.16), plus the two roundings
    // to Q1.14. Faces where that bound exceeds 1/64 (slivers and faces of a few units) are left out.
    int compared = 0;
    for (std::size_t i = 0; i < placed.triangles.size(); ++i) {
        const Triangle& tri = placed.triangles[i];
        const Vec3q16 e1 = arranged.positions[tri.b] - arranged.positions[tri.a];
        const Vec3q16 e2 = arranged.positions[tri.c] - arranged.positions[tri.a];
        const auto length = [](const Vec3<double>& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); };
        const Vec3<double> a{double(e1.x), double(e1.y), double(e1.z)}, b{double(e2.x), double(e2.y), double(e2.z)};
        const double area2 = length({a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x});
        const double eps = (1 + 2.5) * std::sqrt(3.0);
        const double bound = 2 * (eps * (length(a) + length(b)) + eps * eps) / area2 * kOneQ14 + 2;
        if (!(bound <= kOneQ14 / 64)) continue;
        ++compared;
        const Vec3q14 n = face_normals[i], m = placed.face_normals[i];
        EXPECT_LE(std::max({std::abs(n.x - m.x), std::abs(n.y - m.y), std::abs(n.z - m.z)}), bound) << "face " << i;
    }
    EXPECT_GT(compared, static_cast<int>(placed.triangles.size()) * 9 / 10);
}

}  // namespace
}  // namespace fxr

namespace fxr {
namespace {

// Placement::turn: x' = x cos a + z sin a, z' = z cos a - x sin a before the scale, the normals
// turned with the positions (within a unit of Q1.14 of the exact rotation, still unit within 2);
// a whole turn is the identity, and a turn without normal storage is refused.
TEST(Arrange, TurnRotatesPositionsAndNormalsAboutTheVertical) {
    host::LoadedBody teddy;
    test::load_body("fer/teddy.obj", teddy);
    const Body& placed = teddy.body();
    test::ArrangedBuffers buffers(placed);
    const ArrangedStorage storage = buffers.storage();
    Body arranged{};
    for (const double degrees : {30.0, 90.0, -135.5, 720.25}) {
        const Placement turn{q16(0.5), {q16(1), 0, 0}, Q16{q16(degrees)}};
        ASSERT_EQ(arrange_body(placed, turn, storage, arranged), Status::ok) << degrees;
        EXPECT_EQ(arranged.face_normals.data(), buffers.face_normals.data());
        const double a = degrees * M_PI / 180, c = std::cos(a), sn = std::sin(a);
        for (std::size_t v = 0; v < placed.positions.size(); ++v) {
            const Vec3q16 p = placed.positions[v], q = arranged.positions[v];
            // Two roundings (the turn, then the scale) of half a unit each, and 2^-28 from the CORDIC.
            EXPECT_NEAR(q.x, 0.5 * (p.x * c + p.z * sn) + q16(1), 1.5) << degrees << " vertex " << v;
            EXPECT_NEAR(q.y, 0.5 * p.y, 1.0) << degrees << " vertex " << v;
            EXPECT_NEAR(q.z, 0.5 * (p.z * c - p.x * sn), 1.5) << degrees << " vertex " << v;
            const Vec3q14 n = placed.vertex_normals[v], m = arranged.vertex_normals[v];
            EXPECT_NEAR(m.x, n.x * c + n.z * sn, 1.0) << degrees << " vertex " << v;
            EXPECT_EQ(m.y, n.y);
            EXPECT_NEAR(m.z, n.z * c - n.x * sn, 1.0) << degrees << " vertex " << v;
        }
        for (std::size_t f = 0; f < placed.face_normals.size(); ++f) {
            const Vec3q14 n = placed.face_normals[f], m = arranged.face_normals[f];
            if (n.x == 0 && n.y == 0 && n.z == 0) continue;
            const double length = std::sqrt(double(m.x) * m.x + double(m.y) * m.y + double(m.z) * m.z);
            EXPECT_NEAR(length, std::sqrt(double(n.x) * n.x + double(n.y) * n.y + double(n.z) * n.z), 2.0)
                << degrees << " face " << f;
        }
    }
    // A whole number of turns: the placed body's own normals, the positions only scaled and moved.
    ASSERT_EQ(arrange_body(placed, {q16(0.5), {}, Q16{q16(-720)}}, storage, arranged), Status::ok);
    EXPECT_EQ(arranged.face_normals.data(), placed.face_normals.data());
    std::vector<Vec3q16> unturned(placed.positions.size());
    ASSERT_EQ(arrange_positions(placed.positions, {q16(0.5), {}}, unturned), Status::ok);
    EXPECT_TRUE(std::equal(unturned.begin(), unturned.end(), buffers.positions.begin()));
    // A turn needs the normals' storage.
    EXPECT_EQ(arrange_body(placed, {q16(0.5), {}, Q16{q16(10)}}, buffers.positions, arranged),
              Status::storage_too_small);
}

// An open body keeps its two-sided faces in the scene (render_scene drew them one-sided before).
TEST(Arrange, KeepsTheTwoSidedFlagsAndTheSharedEdges) {
    host::LoadedBody teapot;
    test::load_body("fer/teapot.obj", teapot);
    const Body& placed = teapot.body();
    ASSERT_FALSE(placed.two_sided.empty());
    std::vector<Vec3q16> positions(placed.positions.size());
    Body arranged{};
    ASSERT_EQ(arrange_body(placed, {0.5_q16, {1_q16, 0_q16, 0_q16}}, positions, arranged), Status::ok);
    EXPECT_EQ(arranged.two_sided.data(), placed.two_sided.data());
    EXPECT_EQ(arranged.two_sided.size(), placed.two_sided.size());
    EXPECT_EQ(arranged.neighbours.size(), placed.neighbours.size());
}

}  // namespace
}  // namespace fxr
