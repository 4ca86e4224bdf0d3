// normals.hpp: face normals (V2 - V1) x (V3 - V1), unit, and vertex normals (6.4): the normalised
// average of the unit normals of the triangles around each vertex.
//
// Expected values: for the unit cube (kocka.obj's data) from geometry (each triangle lies on a
// face of the cube, whose outward normal is an axis vector); the cube's vertex normals by hand;
// everything else from a long double computation on the same raw Q32.32 coordinates (raw values
// and their differences are exact in long double).
//
// Error bounds used: Q2.30 face normals of well-shaped triangles within 2^-26 per component (the
// edges keep 30 significant bits, 2^-30 relative, which the cross product and normalize_q30
// (promise: 2^-30 + 2^-28) turn into a few 2^-29); Q1.14 results within 2^-14 per component (half
// a unit of rounding from Q2.30 plus the Q2.30 error, well below 2^-15 more).

#include "mesh/normals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <tuple>
#include <vector>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include "vector_testing.hpp"

namespace fxr {
namespace {

using testing_helpers::q;
using testing_helpers::t;

struct Ref {
    long double x, y, z;
};

Ref sub(const Vec3q32& a, const Vec3q32& b) {
    return {static_cast<long double>(a.x - b.x), static_cast<long double>(a.y - b.y),
            static_cast<long double>(a.z - b.z)};
}
Ref cross(const Ref& a, const Ref& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Ref unit(const Ref& v) {
    const long double length = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    if (length == 0) return {0, 0, 0};
    return {v.x / length, v.y / length, v.z / length};
}
Ref reference_face_normal(const std::vector<Vec3q32>& raw, const Triangle& tri) {
    return unit(cross(sub(raw[tri.b], raw[tri.a]), sub(raw[tri.c], raw[tri.a])));
}

// Largest component difference between n (frac_bits fractional bits) and the reference.
template <typename T, int F>
long double error(const Vec3<T, F>& n, const Ref& r, int frac_bits) {
    const auto e = [frac_bits](T c, long double ref) {
        return std::fabs(std::ldexp(static_cast<long double>(c), -frac_bits) - ref);
    };
    return std::fmax(e(n.x, r.x), std::fmax(e(n.y, r.y), e(n.z, r.z)));
}

// kocka.obj: the unit cube [0,1]^3, 8 vertices, 12 triangles counter-clockwise seen from outside
// (the file's 1-based faces, made 0-based).
const std::vector<Vec3q32> kCube = {
    {0, 0, 0},       {0, 0, q(1)},       {q(1), 0, 0}, {q(1), 0, q(1)},
    {q(1), q(1), 0}, {q(1), q(1), q(1)}, {0, q(1), 0}, {0, q(1), q(1)},
};
const std::vector<Triangle> kCubeTriangles = {
    {0, 2, 1}, {2, 3, 1}, {2, 4, 3}, {4, 5, 3}, {4, 6, 5}, {6, 7, 5},
    {6, 0, 7}, {0, 1, 7}, {0, 4, 2}, {0, 6, 4}, {1, 3, 5}, {1, 5, 7},
};

// The outward normal of the cube face a triangle lies on: the axis on which its three corners
// share a coordinate, pointing away from the cube (-1 on the 0 side, +1 on the 1 side).
Vec3<std::int64_t> cube_face_axis(const Triangle& tri) {
    const Vec3q32 &a = kCube[tri.a], &b = kCube[tri.b], &c = kCube[tri.c];
    if (a.x == b.x && b.x == c.x) return {a.x == 0 ? -1 : 1, 0, 0};
    if (a.y == b.y && b.y == c.y) return {0, a.y == 0 ? -1 : 1, 0};
    return {0, 0, a.z == 0 ? -1 : 1};
}

TEST(FaceNormals, UnitCubeGivesExactAxisNormals) {
    std::vector<Vec3q14> normals(kCubeTriangles.size());
    ASSERT_EQ(compute_face_normals(kCube, kCubeTriangles, normals), Status::ok);
    for (std::size_t i = 0; i < kCubeTriangles.size(); ++i) {
        const Vec3<std::int64_t> axis = cube_face_axis(kCubeTriangles[i]);
        EXPECT_EQ(t(normals[i]), t(axis.x * kOneQ14, axis.y * kOneQ14, axis.z * kOneQ14)) << "triangle " << i;
        EXPECT_EQ(t(face_normal_q30(kCube, kCubeTriangles[i])), t(axis.x * kOneQ30, axis.y * kOneQ30, axis.z * kOneQ30))
            << "triangle " << i;
    }
    // Spot checks by hand: f 1 3 2 = (0,0,0), (1,0,0), (0,0,1): (1,0,0) x (0,0,1) = (0,-1,0).
    EXPECT_EQ(t(normals[0]), t(0, -16384, 0));
    // f 2 4 6 = (0,0,1), (1,0,1), (1,1,1): (1,0,0) x (1,1,0) = (0,0,1).
    EXPECT_EQ(t(normals[10]), t(0, 0, 16384));
}

TEST(FaceNormals, ScaledAndShiftedCubeStillExact) {
    // The same cube 1000 units across, moved to (-3000, 2000, 500): normals are unchanged.
    std::vector<Vec3q32> raw;
    for (const Vec3q32& v : kCube) raw.push_back({v.x * 1000 - q(3000), v.y * 1000 + q(2000), v.z * 1000 + q(500)});
    std::vector<Vec3q14> normals(kCubeTriangles.size());
    ASSERT_EQ(compute_face_normals(raw, kCubeTriangles, normals), Status::ok);
    for (std::size_t i = 0; i < kCubeTriangles.size(); ++i) {
        const Vec3<std::int64_t> axis = cube_face_axis(kCubeTriangles[i]);
        EXPECT_EQ(t(normals[i]), t(axis.x * kOneQ14, axis.y * kOneQ14, axis.z * kOneQ14)) << "triangle " << i;
    }
}

TEST(FaceNormals, TiltedTriangleAgainstReference) {
    // (0.3, -1.2, 2.5), (1.7, 0.4, -0.9), (-2.2, 3.1, 0.6) as raw Q32.32.
    const auto r = [](long double units) { return static_cast<std::int64_t>(std::llroundl(units * 4294967296.0L)); };
    const std::vector<Vec3q32> raw = {
        {r(0.3L), r(-1.2L), r(2.5L)}, {r(1.7L), r(0.4L), r(-0.9L)}, {r(-2.2L), r(3.1L), r(0.6L)}};
    const Triangle tri{0, 1, 2};
    const Ref expected = reference_face_normal(raw, tri);
    // By hand: e1 = (1.4, 1.6, -3.4), e2 = (-2.5, 4.3, -1.9); e1 x e2 = (1.6*-1.9 - -3.4*4.3,
    // -3.4*-2.5 - 1.4*-1.9, 1.4*4.3 - 1.6*-2.5) = (11.58, 11.16, 10.02), length sqrt(359.0424) = 18.94841:
    // (0.611133, 0.588967, 0.528804).
    EXPECT_NEAR(static_cast<double>(expected.x), 0.611133, 1e-5);
    EXPECT_NEAR(static_cast<double>(expected.y), 0.588967, 1e-5);
    EXPECT_NEAR(static_cast<double>(expected.z), 0.528804, 1e-5);
    // In Q1.14: 10012.80, 9649.64, 8663.93.
    std::vector<Vec3q14> by_hand(1);
    ASSERT_EQ(compute_face_normals(raw, std::vector<Triangle>{tri}, by_hand), Status::ok);
    EXPECT_EQ(t(by_hand[0]), t(10013, 9650, 8664));
    EXPECT_LT(error(face_normal_q30(raw, tri), expected, kQ30), std::ldexp(1.0L, -26));
    std::vector<Vec3q14> normals(1);
    ASSERT_EQ(compute_face_normals(raw, std::vector<Triangle>{tri}, normals), Status::ok);
    EXPECT_LT(error(normals[0], expected, kQ14), std::ldexp(1.0L, -14));
    // The opposite winding gives the opposite normal.
    EXPECT_LT(error(face_normal_q30(raw, Triangle{0, 2, 1}), Ref{-expected.x, -expected.y, -expected.z}, kQ30),
              std::ldexp(1.0L, -26));
}

TEST(FaceNormals, RandomWellShapedTrianglesOfEveryScale) {
    // Triangles whose edges are within a factor 4 of each other and whose angles are not tiny:
    // the normal is well conditioned, so the bounds above apply at every scale and position.
    std::mt19937_64 rng(404);
    std::uniform_real_distribution<double> unit_interval(-1.0, 1.0);
    int checked = 0;
    for (int scale_bits = 4; scale_bits <= 60; ++scale_bits) {
        for (int i = 0; i < 200; ++i) {
            const long double size = std::ldexp(1.0L, scale_bits);
            const long double room = std::ldexp(1.0L, 61) - 4 * size;
            const auto coordinate = [&](long double centre) {
                return static_cast<std::int64_t>(std::llroundl(centre + size * unit_interval(rng)));
            };
            const long double cx = room * unit_interval(rng), cy = room * unit_interval(rng),
                              cz = room * unit_interval(rng);
            const std::vector<Vec3q32> raw = {{coordinate(cx), coordinate(cy), coordinate(cz)},
                                              {coordinate(cx), coordinate(cy), coordinate(cz)},
                                              {coordinate(cx), coordinate(cy), coordinate(cz)}};
            // Keep only well-shaped ones: |e1 x e2| >= |e1| |e2| / 4 and edges >= size / 4.
            const Ref e1 = sub(raw[1], raw[0]), e2 = sub(raw[2], raw[0]), c = cross(e1, e2);
            const long double l1 = std::sqrt(e1.x * e1.x + e1.y * e1.y + e1.z * e1.z);
            const long double l2 = std::sqrt(e2.x * e2.x + e2.y * e2.y + e2.z * e2.z);
            const long double lc = std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z);
            if (lc < l1 * l2 / 4 || l1 < size / 4 || l2 < size / 4) continue;
            ++checked;
            const Triangle tri{0, 1, 2};
            const Ref expected = reference_face_normal(raw, tri);
            const Vec3q30 n = face_normal_q30(raw, tri);
            ASSERT_LT(error(n, expected, kQ30), std::ldexp(1.0L, -26))
                << "scale 2^" << scale_bits << ": (" << n.x << ", " << n.y << ", " << n.z << ")";
            std::vector<Vec3q14> n14(1);
            ASSERT_EQ(compute_face_normals(raw, std::vector<Triangle>{tri}, n14), Status::ok);
            ASSERT_LT(error(n14[0], expected, kQ14), std::ldexp(1.0L, -14)) << "scale 2^" << scale_bits;
        }
    }
    EXPECT_GT(checked, 3000);
}

TEST(FaceNormals, ThinSliversOfLargeTriangles) {
    // Long thin triangles (corner sine 2^-12..2^-6, edges ~2^41 raw = 512 units, so the edges are
    // rescaled by 2^12): rounding each edge component by 1/2 after the shift moves the cross
    // product by about 2^31 against |e1' x e2'| ~ sin * 2^59, a direction error of ~2^-28 / sin.
    // They are not degenerate and must keep their normal to within that plus the rounding.
    std::mt19937_64 rng(1212);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    for (int i = 0; i < 3000; ++i) {
        Ref u{uniform(rng), uniform(rng), uniform(rng)}, w{uniform(rng), uniform(rng), uniform(rng)};
        u = unit(u);
        const long double along = w.x * u.x + w.y * u.y + w.z * u.z;
        w = unit(Ref{w.x - along * u.x, w.y - along * u.y, w.z - along * u.z});  // perpendicular to u
        const long double length = std::ldexp(1.0L, 41);
        const long double thin = std::ldexp(1.0L, -13 + static_cast<int>(i % 7));
        const auto r = [](long double v) { return static_cast<std::int64_t>(std::llroundl(v)); };
        const Vec3q32 a{r(std::ldexp(uniform(rng), 58)), r(std::ldexp(uniform(rng), 58)),
                        r(std::ldexp(uniform(rng), 58))};
        const std::vector<Vec3q32> raw = {
            a,
            {a.x + r(u.x * length), a.y + r(u.y * length), a.z + r(u.z * length)},
            {a.x + r((u.x / 2 + w.x * thin) * length), a.y + r((u.y / 2 + w.y * thin) * length),
             a.z + r((u.z / 2 + w.z * thin) * length)},
        };
        const Triangle tri{0, 1, 2};
        const Ref e1 = sub(raw[1], raw[0]), e2 = sub(raw[2], raw[0]), c = cross(e1, e2);
        const long double sine = std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z) /
                                 std::sqrt(e1.x * e1.x + e1.y * e1.y + e1.z * e1.z) /
                                 std::sqrt(e2.x * e2.x + e2.y * e2.y + e2.z * e2.z);
        const Ref expected = reference_face_normal(raw, tri);
        const Vec3q30 n = face_normal_q30(raw, tri);
        ASSERT_LT(error(n, expected, kQ30), std::ldexp(1.0L, -26) / sine + std::ldexp(1.0L, -28))
            << "sine " << static_cast<double>(sine) << ": (" << n.x << ", " << n.y << ", " << n.z << ")";
        std::vector<Vec3q14> n14(1);
        ASSERT_EQ(compute_face_normals(raw, std::vector<Triangle>{tri}, n14), Status::ok);
        ASSERT_LT(error(n14[0], expected, kQ14), std::ldexp(1.0L, -14)) << "sine " << static_cast<double>(sine);
    }
}

TEST(FaceNormals, TinyTrianglesOnALargeBody) {
    // Coordinates ~3000 units, edges ~1e-3 units (~4.3e6 raw): the normal keeps its precision.
    const auto r = [](long double units) { return static_cast<std::int64_t>(std::llroundl(units * 4294967296.0L)); };
    std::mt19937_64 rng(3000);
    std::uniform_real_distribution<double> jitter(-1.0, 1.0);
    for (int i = 0; i < 2000; ++i) {
        const long double x = 3000.123L + 10 * jitter(rng), y = -2999.5L + 10 * jitter(rng), z = 2500.25L + jitter(rng);
        const std::vector<Vec3q32> raw = {
            {r(x), r(y), r(z)},
            {r(x + 1e-3L), r(y + 0.2e-3L), r(z - 0.1e-3L)},
            {r(x + 0.3e-3L * jitter(rng)), r(y + 0.9e-3L), r(z + 0.4e-3L * jitter(rng))},
        };
        const Triangle tri{0, 1, 2};
        const Ref expected = reference_face_normal(raw, tri);
        std::vector<Vec3q14> n14(1);
        ASSERT_EQ(compute_face_normals(raw, std::vector<Triangle>{tri}, n14), Status::ok);
        ASSERT_LT(error(n14[0], expected, kQ14), std::ldexp(1.0L, -14)) << i;
        ASSERT_LT(error(face_normal_q30(raw, tri), expected, kQ30), std::ldexp(1.0L, -26)) << i;
    }
}

TEST(FaceNormals, DegenerateTrianglesGiveZero) {
    const std::vector<Vec3q32> raw = {
        {0, 0, 0},
        {q(1), q(1), q(1)},
        {q(2), q(2), q(2)},   // collinear
        {q(5), q(-3), q(7)},  // a point used twice below
        {q(-1000), q(2000), q(-3000)},
        {q(1000), q(-2000), q(3000)},  // collinear with the origin
    };
    EXPECT_EQ(t(face_normal_q30(raw, {0, 1, 2})), t(0, 0, 0));
    EXPECT_EQ(t(face_normal_q30(raw, {2, 0, 1})), t(0, 0, 0));
    EXPECT_EQ(t(face_normal_q30(raw, {3, 3, 0})), t(0, 0, 0));
    EXPECT_EQ(t(face_normal_q30(raw, {3, 0, 3})), t(0, 0, 0));
    EXPECT_EQ(t(face_normal_q30(raw, {3, 3, 3})), t(0, 0, 0));
    EXPECT_EQ(t(face_normal_q30(raw, {4, 0, 5})), t(0, 0, 0));
    std::vector<Vec3q14> normals(2, Vec3q14{1, 1, 1});
    ASSERT_EQ(compute_face_normals(raw, std::vector<Triangle>{{0, 1, 2}, {3, 3, 0}}, normals), Status::ok);
    EXPECT_EQ(t(normals[0]), t(0, 0, 0));
    EXPECT_EQ(t(normals[1]), t(0, 0, 0));
}

TEST(FaceNormals, ExactlyCollinearWithOddLowBitsGivesZero) {
    // Exactly collinear raw points, V3 - V1 = 2 (V2 - V1), whose edges need rescaling to 30 bits
    // and whose low bits do not survive it: still zero area, so the zero vector (normals.hpp).
    const std::vector<Vec3q32> raw = {
        {0, 0, 0}, {(std::int64_t{1} << 33) + 1, 17, 0}, {(std::int64_t{1} << 34) + 2, 34, 0}};
    EXPECT_EQ(t(face_normal_q30(raw, {0, 1, 2})), t(0, 0, 0));
    // Random exactly collinear triples V1, V1 + d, V1 + k d with edges of 31..61 bits.
    std::mt19937_64 rng(31);
    for (int i = 0; i < 3000; ++i) {
        const int bits = 28 + static_cast<int>(rng() % 31);  // |d| < 2^bits, |k d| < 2^(bits + 2)
        const auto component = [&](int b) {
            const std::int64_t m = static_cast<std::int64_t>(rng() >> (64 - b));
            return (rng() & 1) ? m : -m;
        };
        const Vec3q32 d{component(bits), component(bits), component(bits)};
        const std::int64_t k = static_cast<std::int64_t>(rng() % 7) - 3;  // -3..3
        const Vec3q32 a{component(59), component(59), component(59)};
        const std::vector<Vec3q32> line = {
            a, {a.x + d.x, a.y + d.y, a.z + d.z}, {a.x + k * d.x, a.y + k * d.y, a.z + k * d.z}};
        ASSERT_EQ(t(face_normal_q30(line, {0, 1, 2})), t(0, 0, 0)) << "bits " << bits << " k " << k;
        ASSERT_EQ(t(face_normal_q30(line, {2, 1, 0})), t(0, 0, 0)) << "bits " << bits << " k " << k;
    }
}

TEST(FaceNormals, StorageTooSmall) {
    std::vector<Vec3q14> normals(kCubeTriangles.size() - 1);
    EXPECT_EQ(compute_face_normals(kCube, kCubeTriangles, normals), Status::storage_too_small);
    EXPECT_EQ(compute_face_normals(kCube, kCubeTriangles, {}), Status::storage_too_small);
    EXPECT_EQ(compute_face_normals(kCube, {}, {}), Status::ok);
}

// Found by the random scenes: a triangle and its reverse (a two-sided sheet) share corners whose
// face normals cancel. Their sum is the rounding residue, whose direction means nothing: such a
// corner gets no normal, while a corner with one more face keeps that face's direction.
TEST(VertexNormals, CancellingFaceNormalsGiveZero) {
    const std::vector<Vec3q32> raw = {{0, 0, 0}, {q(3), q(1), 0}, {q(1), q(2), q(1)}, {0, 0, q(-2)}};
    const std::vector<Triangle> triangles = {{0, 1, 2}, {1, 0, 2}, {0, 1, 3}};
    std::vector<Vec3<std::int64_t, kQ30>> sums(raw.size());
    std::vector<Vec3q14> normals(raw.size());
    ASSERT_EQ(compute_vertex_normals(raw, triangles, sums, normals), Status::ok);
    EXPECT_EQ(t(normals[2]), t(0, 0, 0));  // only the sheet's two faces
    // Vertices 0 and 1 also touch face (0,1,3), whose direction they take:
    // (V1-V0) x (V3-V0) = (3,1,0) x (0,0,-2) = (-2, 6, 0) / sqrt(40).
    EXPECT_NEAR(normals[0].x / 16384.0, -2 / std::sqrt(40.0), 1.0 / 16384);
    EXPECT_NEAR(normals[0].y / 16384.0, 6 / std::sqrt(40.0), 1.0 / 16384);
    EXPECT_EQ(normals[0].z, 0);
}

TEST(VertexNormals, UnitCubeCornersByHand) {
    // Vertex 1 of kocka.obj, (0,0,0), is a corner of triangles f1 (y = 0 face), f7 and f8 (x = 0)
    // and f9 and f10 (z = 0): sum (-2, -1, -2), length 3, so (-2/3, -1/3, -2/3) ->
    // (-10922.67, -5461.33, -10922.67) -> (-10923, -5461, -10923).
    // Vertex 2, (0,0,1): f1, f2 (y = 0), f8 (x = 0), f11, f12 (z = 1): (-1, -2, 2) / 3.
    std::vector<Vec3<std::int64_t, kQ30>> sums(kCube.size());
    std::vector<Vec3q14> normals(kCube.size());
    ASSERT_EQ(compute_vertex_normals(kCube, kCubeTriangles, sums, normals), Status::ok);
    EXPECT_EQ(t(normals[0]), t(-10923, -5461, -10923));
    EXPECT_EQ(t(normals[1]), t(-5461, -10923, 10923));
}

TEST(VertexNormals, UnitCubeAllCornersFromTheTriangleCounts) {
    // For every vertex: the sum of the axis normals of the triangles touching it (from geometry),
    // normalised in long double.
    std::vector<Vec3<std::int64_t, kQ30>> sums(kCube.size());
    std::vector<Vec3q14> normals(kCube.size());
    ASSERT_EQ(compute_vertex_normals(kCube, kCubeTriangles, sums, normals), Status::ok);
    for (std::uint32_t v = 0; v < kCube.size(); ++v) {
        Ref sum{0, 0, 0};
        for (const Triangle& tri : kCubeTriangles) {
            if (tri.a != v && tri.b != v && tri.c != v) continue;
            const Vec3<std::int64_t> axis = cube_face_axis(tri);
            sum = {sum.x + static_cast<long double>(axis.x), sum.y + static_cast<long double>(axis.y),
                   sum.z + static_cast<long double>(axis.z)};
        }
        const Ref expected = unit(sum);
        // Every corner points into its own octant, away from the cube's centre (0.5, 0.5, 0.5).
        EXPECT_EQ(expected.x > 0, kCube[v].x != 0);
        EXPECT_EQ(expected.y > 0, kCube[v].y != 0);
        EXPECT_EQ(expected.z > 0, kCube[v].z != 0);
        EXPECT_LT(error(normals[v], expected, kQ14), std::ldexp(1.0L, -14) + std::ldexp(1.0L, -28)) << "vertex " << v;
    }
}

TEST(VertexNormals, TetrahedronAgainstReference) {
    // A tilted irregular tetrahedron: vertex normals are the normalised sums of the unit face
    // normals around each vertex, computed in long double.
    const auto r = [](long double units) { return static_cast<std::int64_t>(std::llroundl(units * 4294967296.0L)); };
    const std::vector<Vec3q32> raw = {{r(0.1L), r(0.2L), r(-0.3L)},
                                      {r(2.2L), r(-0.4L), r(0.1L)},
                                      {r(0.3L), r(1.9L), r(0.2L)},
                                      {r(0.5L), r(0.6L), r(1.7L)}};
    // Counter-clockwise from outside (checked below: each normal points away from the centroid).
    const std::vector<Triangle> triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    Ref centroid{0, 0, 0};
    for (const Vec3q32& v : raw) {
        centroid = {centroid.x + static_cast<long double>(v.x) / 4, centroid.y + static_cast<long double>(v.y) / 4,
                    centroid.z + static_cast<long double>(v.z) / 4};
    }
    std::vector<Ref> sum(raw.size(), Ref{0, 0, 0});
    for (const Triangle& tri : triangles) {
        const Ref n = reference_face_normal(raw, tri);
        const Ref out{static_cast<long double>(raw[tri.a].x) - centroid.x,
                      static_cast<long double>(raw[tri.a].y) - centroid.y,
                      static_cast<long double>(raw[tri.a].z) - centroid.z};
        ASSERT_GT(n.x * out.x + n.y * out.y + n.z * out.z, 0) << "test data: winding";
        for (const std::uint32_t v : {tri.a, tri.b, tri.c}) sum[v] = {sum[v].x + n.x, sum[v].y + n.y, sum[v].z + n.z};
    }
    std::vector<Vec3<std::int64_t, kQ30>> sums(raw.size());
    std::vector<Vec3q14> normals(raw.size());
    ASSERT_EQ(compute_vertex_normals(raw, triangles, sums, normals), Status::ok);
    for (std::size_t v = 0; v < raw.size(); ++v) {
        // Each sum of three unit normals is at least ~1 long here, so the Q2.30 inputs' error
        // (a few 2^-29) stays far below 2^-20 in the direction.
        EXPECT_LT(error(normals[v], unit(sum[v]), kQ14), std::ldexp(1.0L, -14) + std::ldexp(1.0L, -20)) << v;
    }
}

TEST(VertexNormals, WeightsEachTriangleOnce) {
    // A fan of 4 triangles around vertex 0 in the plane z = 0 (normal +z) and one triangle tilted
    // to normal +x: vertex 0 gets (1, 0, 4) / sqrt(17) -> (3973.69, 0, 15894.76) -> (3974, 0, 15895).
    const std::vector<Vec3q32> raw = {
        {0, 0, 0}, {q(1), 0, 0}, {0, q(1), 0}, {-q(1), 0, 0}, {0, -q(1), 0}, {0, 0, q(1)},
    };
    const std::vector<Triangle> triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {0, 2, 5}};
    // (0,2,5): (0,1,0) x (0,0,1) = (1,0,0).
    std::vector<Vec3<std::int64_t, kQ30>> sums(raw.size());
    std::vector<Vec3q14> normals(raw.size());
    ASSERT_EQ(compute_vertex_normals(raw, triangles, sums, normals), Status::ok);
    EXPECT_EQ(t(normals[0]), t(3974, 0, 15895));
    // Vertex 2 is in (0,1,2), (0,2,3) and (0,2,5): (1, 0, 2) / sqrt(5) -> (7327.10, 0, 14654.21).
    EXPECT_EQ(t(normals[2]), t(7327, 0, 14654));
    // Vertex 5 is only in (0,2,5): exactly +x.
    EXPECT_EQ(t(normals[5]), t(16384, 0, 0));
    // Vertex 1 is in (0,1,2) and (0,4,1): +z.
    EXPECT_EQ(t(normals[1]), t(0, 0, 16384));
}

TEST(VertexNormals, UnusedVertexDegenerateFacesAndCancellingNormals) {
    const std::vector<Vec3q32> raw = {
        {0, 0, 0},          {q(1), 0, 0}, {0, q(1), 0},  // a triangle, and the same one wound backwards
        {q(7), q(7), q(7)},                              // used by no triangle
        {q(2), 0, 0},       {q(3), 0, 0},                // collinear with vertex 1: degenerate with it
    };
    const std::vector<Triangle> triangles = {{0, 1, 2}, {0, 2, 1}, {1, 4, 5}, {4, 5, 2}};
    std::vector<Vec3<std::int64_t, kQ30>> sums(raw.size());
    std::vector<Vec3q14> normals(raw.size(), Vec3q14{1, 2, 3});
    ASSERT_EQ(compute_vertex_normals(raw, triangles, sums, normals), Status::ok);
    EXPECT_EQ(t(normals[0]), t(0, 0, 0));  // +z and -z cancel
    EXPECT_EQ(t(normals[3]), t(0, 0, 0));  // no faces
    // Vertex 4 and 5: the degenerate (1,4,5) adds nothing; (4,5,2) = (1,0,0) x (-2,1,0) = (0,0,1).
    EXPECT_EQ(t(normals[4]), t(0, 0, 16384));
    EXPECT_EQ(t(normals[5]), t(0, 0, 16384));
    // Vertex 1: +z, -z and the degenerate one: zero.
    EXPECT_EQ(t(normals[1]), t(0, 0, 0));
    // Vertex 2: +z, -z, and (4,5,2)'s +z.
    EXPECT_EQ(t(normals[2]), t(0, 0, 16384));
}

TEST(VertexNormals, StorageTooSmall) {
    std::vector<Vec3<std::int64_t, kQ30>> sums(kCube.size()), short_sums(kCube.size() - 1);
    std::vector<Vec3q14> normals(kCube.size()), short_normals(kCube.size() - 1);
    EXPECT_EQ(compute_vertex_normals(kCube, kCubeTriangles, short_sums, normals), Status::storage_too_small);
    EXPECT_EQ(compute_vertex_normals(kCube, kCubeTriangles, sums, short_normals), Status::storage_too_small);
    EXPECT_EQ(compute_vertex_normals(kCube, kCubeTriangles, {}, {}), Status::storage_too_small);
    EXPECT_EQ(compute_vertex_normals(kCube, kCubeTriangles, sums, normals), Status::ok);
}

}  // namespace
}  // namespace fxr
