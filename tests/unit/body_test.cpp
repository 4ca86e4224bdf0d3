// body.hpp: body_needs and prepare_body, from a mesh and from OBJ text: placed positions (6.2),
// face normals (4.9) and vertex normals (6.4) of a small mesh, winding repair, two-sided flags and
// shared edges, all in one arena of the caller's storage, and the errors.
//
// The mesh is the tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1) with its faces counter-clockwise
// from outside. By hand: the bounding box is [0,1]^3, centre 0.5, extent 1, so each coordinate c
// is placed at (c - 0.5) * 2 = -1 or +1 (-65536 or 65536). Face normals: the three axis faces
// -x, -y, -z, and (1,1,1)/sqrt(3) -> 16384 * 0.57735 = 9459.31 -> 9459. Vertex normals: the
// origin averages -x, -y, -z: (-1,-1,-1)/sqrt(3) -> -9459 each; (1,0,0) averages -y, -z and
// (a,a,a), a = 1/sqrt(3): (a, a-1, a-1) / |.| = (0.694747, -0.508593, -0.508593) ->
// (11382.73, -8332.74, -8332.74) -> (11383, -8333, -8333); the others by symmetry.
#include <fxr/body.hpp>

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/normals.hpp"
#include "mesh/place.hpp"
#include "vector_testing.hpp"

namespace fxr {
namespace {

using testing_helpers::t;

constexpr std::int32_t kOne = kOneQ16;
const std::vector<Vec3q16> kVertices = {{0, 0, 0}, {kOne, 0, 0}, {0, kOne, 0}, {0, 0, kOne}};
const std::vector<Triangle> kTriangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
constexpr std::string_view kTetrahedronObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

// An arena of exactly what body_needs says, at an odd address (prepare_body aligns for itself).
struct Arena {
    std::vector<std::byte> bytes;
    std::span<std::byte> span;
    explicit Arena(std::size_t size) : bytes(size + 1), span(bytes.data() + 1, size) {}
};

BodyReport prepare(const Mesh& mesh, Body& body, const BodyOptions& options = {}) {
    const BodyNeeds needs = body_needs(mesh.positions.size(), mesh.triangles.size(), options);
    EXPECT_EQ(needs.status, Status::ok);
    static std::vector<Arena> arenas;  // the bodies of a test outlive this call
    arenas.emplace_back(needs.arena_bytes);
    return prepare_body(mesh, arenas.back().span, body, options);
}

void expect_tetrahedron(const Body& body) {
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
    ASSERT_EQ(body.triangles.size(), kTriangles.size());
    for (std::size_t i = 0; i < kTriangles.size(); ++i) EXPECT_EQ(body.triangles[i], kTriangles[i]) << i;
}

TEST(PrepareBody, TetrahedronByHand) {
    Body body{};
    const BodyReport report = prepare({kVertices, kTriangles}, body);
    ASSERT_EQ(report.status, Status::ok);
    expect_tetrahedron(body);
    // One closed part, nothing turned over; no face two-sided; every edge shared by two faces.
    EXPECT_EQ(report.winding.parts, 1u);
    EXPECT_EQ(report.winding.closed_parts, 1u);
    EXPECT_EQ(report.winding.flipped_faces, 0u);
    ASSERT_EQ(report.parts.size(), 1u);
    EXPECT_EQ(report.parts[0].volume, VolumeSign::positive);
    ASSERT_EQ(body.two_sided.size(), 4u);
    for (const std::uint8_t f : body.two_sided) EXPECT_EQ(f, 0);
    ASSERT_EQ(body.neighbours.size(), 12u);
    for (const std::uint32_t n : body.neighbours) EXPECT_LT(n, 4u);
    // The positions as given, in Q32.32.
    ASSERT_EQ(report.raw_positions.size(), 4u);
    EXPECT_EQ(report.raw_positions[1].x, kOneQ32);
}

TEST(PrepareBody, ObjTextGivesTheSameBodyAsTheMesh) {
    const BodyNeeds needs = body_needs(kTetrahedronObj);
    EXPECT_EQ(needs.vertices, 4u);
    EXPECT_EQ(needs.triangles, 4u);
    Arena arena(needs.arena_bytes);
    Body body{};
    ASSERT_EQ(prepare_body(kTetrahedronObj, arena.span, body).status, Status::ok);
    expect_tetrahedron(body);
}

// --up-axis: a body whose file has AXIS up is exactly the body of the file with its coordinates
// turned by hand (body.hpp's rotations), file normals included; every position, normal, triangle.
TEST(PrepareBody, UpAxisTurnsTheFileToYUpExactly) {
    // An irregular body (a tetrahedron with distinct extents), with a vn per corner.
    const auto obj = [](const char* a, const char* b, const char* c, const char* d, const char* n) {
        return std::string("v ") + a + "\nv " + b + "\nv " + c + "\nv " + d + "\nvn " + n +
               "\nf 1//1 3//1 2//1\nf 1//1 2//1 4//1\nf 1//1 4//1 3//1\nf 2//1 3//1 4//1\n";
    };
    const std::string z_up = obj("0.1 0.2 0.3", "1.7 0.2 0.3", "0.1 0.9 0.3", "0.1 0.2 2.5", "0.3 0.5 0.8");
    struct Case {
        UpAxis up;
        std::string by_hand;  // the same coordinates turned: what the rotation must give
    };
    const Case cases[] = {
        {UpAxis::z, obj("0.1 0.3 -0.2", "1.7 0.3 -0.2", "0.1 0.3 -0.9", "0.1 2.5 -0.2", "0.3 0.8 -0.5")},
        {UpAxis::x, obj("-0.2 0.1 0.3", "-0.2 1.7 0.3", "-0.9 0.1 0.3", "-0.2 0.1 2.5", "-0.5 0.3 0.8")},
        {UpAxis::minus_y, obj("0.1 -0.2 -0.3", "1.7 -0.2 -0.3", "0.1 -0.9 -0.3", "0.1 -0.2 -2.5", "0.3 -0.5 -0.8")},
        {UpAxis::minus_z, obj("0.1 -0.3 0.2", "1.7 -0.3 0.2", "0.1 -0.3 0.9", "0.1 -2.5 0.2", "0.3 -0.8 0.5")},
        {UpAxis::minus_x, obj("0.2 -0.1 0.3", "0.2 -1.7 0.3", "0.9 -0.1 0.3", "0.2 -0.1 2.5", "0.5 -0.3 0.8")},
        {UpAxis::y, z_up},
    };
    for (const Case& c : cases) {
        for (const Normals normals : {Normals::computed, Normals::file}) {
            BodyOptions turned_options;
            turned_options.up = c.up;
            turned_options.normals = normals;
            BodyOptions plain_options;
            plain_options.normals = normals;
            Arena a(body_needs(z_up, turned_options).arena_bytes), b(body_needs(c.by_hand, plain_options).arena_bytes);
            Body turned{}, by_hand{};
            ASSERT_EQ(prepare_body(z_up, a.span, turned, turned_options).status, Status::ok);
            ASSERT_EQ(prepare_body(c.by_hand, b.span, by_hand, plain_options).status, Status::ok);
            const int up = static_cast<int>(c.up);
            ASSERT_EQ(turned.positions.size(), by_hand.positions.size()) << up;
            for (std::size_t v = 0; v < turned.positions.size(); ++v) {
                EXPECT_EQ(t(turned.positions[v]), t(by_hand.positions[v])) << up << " vertex " << v;
                EXPECT_EQ(t(turned.vertex_normals[v]), t(by_hand.vertex_normals[v])) << up << " vertex " << v;
            }
            for (std::size_t f = 0; f < turned.triangles.size(); ++f) {
                EXPECT_EQ(t(turned.face_normals[f]), t(by_hand.face_normals[f])) << up << " face " << f;
                EXPECT_EQ(turned.triangles[f].b, by_hand.triangles[f].b) << up << " face " << f;  // the winding kept
            }
        }
    }
}

TEST(PrepareBody, InwardWindingRepairedOrTrusted) {
    std::vector<Triangle> inward;
    for (const Triangle& f : kTriangles) inward.push_back({f.a, f.c, f.b});
    Body repaired{}, trusted{};
    const BodyReport report = prepare({kVertices, inward}, repaired);
    ASSERT_EQ(report.status, Status::ok);
    EXPECT_EQ(report.winding.inward_parts, 1u);
    EXPECT_EQ(report.winding.flipped_faces, 4u);
    expect_tetrahedron(repaired);  // turned outward: the faces (a, c, b) back to (a, b, c)
    ASSERT_EQ(prepare({kVertices, inward}, trusted, {.winding = Winding::trust}).status, Status::ok);
    EXPECT_EQ(trusted.triangles[3], inward[3]);
    EXPECT_EQ(t(trusted.face_normals[3]), t(-9459, -9459, -9459));
}

TEST(PrepareBody, OpenPartsAreTwoSidedUnlessAskedOtherwise) {
    // Three faces of the tetrahedron: an open part.
    const std::vector<Triangle> open(kTriangles.begin(), kTriangles.begin() + 3);
    Body two{}, one{}, plain{};
    ASSERT_EQ(prepare({kVertices, open}, two).status, Status::ok);
    // Its hole is a quarter of it, not nearly closed (holes.hpp): every face two-sided, no hole kept.
    ASSERT_EQ(two.two_sided.size(), 3u);
    for (const std::uint8_t f : two.two_sided) EXPECT_EQ(f, kTwoSided);
    EXPECT_TRUE(two.holes.empty());
    ASSERT_EQ(prepare({kVertices, open}, one, {.open = OpenParts::one_sided}).status, Status::ok);
    EXPECT_TRUE(one.two_sided.empty());
    // Neither repair nor flags: no winding analysis at all, and no neighbours when not asked for.
    const BodyOptions bare{.winding = Winding::trust, .open = OpenParts::one_sided, .shared_edges = false};
    const BodyReport report = prepare({kVertices, open}, plain, bare);
    ASSERT_EQ(report.status, Status::ok);
    EXPECT_EQ(report.winding.parts, 0u);
    EXPECT_TRUE(plain.neighbours.empty());
    EXPECT_LT(body_needs(4, 3, bare).arena_bytes, body_needs(4, 3).arena_bytes);
}

TEST(PrepareBody, ConsistentWithTheStages) {
    // An irregular mesh: what prepare_body returns is what the stages compute on their own.
    const std::vector<Vec3q16> given = {{3 * kOne, -kOne / 3, 2 * kOne},
                                        {-7 * kOne / 2, 5 * kOne, kOne},
                                        {kOne / 7, 2 * kOne, -4 * kOne},
                                        {kOne, kOne, kOne},
                                        {-2 * kOne, -3 * kOne, 5 * kOne / 4}};
    const std::vector<Triangle> triangles = {{0, 1, 2}, {0, 2, 3}, {1, 3, 4}, {4, 3, 2}, {0, 4, 1}};
    Body body{};
    const BodyReport report = prepare({given, triangles}, body, {.winding = Winding::trust});
    ASSERT_EQ(report.status, Status::ok);
    std::vector<Vec3q32> raw;
    for (const Vec3q16& p : given)
        raw.push_back({std::int64_t{p.x} << 16, std::int64_t{p.y} << 16, std::int64_t{p.z} << 16});
    std::vector<Vec3q16> positions(raw.size());
    std::vector<Vec3q14> face_normals(triangles.size()), vertex_normals(raw.size());
    std::vector<Vec3<std::int64_t, kQ30>> sums(raw.size());
    ASSERT_EQ(place_in_work_space(raw, positions), Status::ok);
    ASSERT_EQ(compute_face_normals(raw, triangles, face_normals), Status::ok);
    ASSERT_EQ(compute_vertex_normals(raw, triangles, sums, vertex_normals), Status::ok);
    ASSERT_EQ(body.positions.size(), raw.size());
    ASSERT_EQ(body.face_normals.size(), triangles.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
        EXPECT_EQ(t(body.positions[i]), t(positions[i])) << i;
        EXPECT_EQ(t(body.vertex_normals[i]), t(vertex_normals[i])) << i;
    }
    for (std::size_t i = 0; i < triangles.size(); ++i) EXPECT_EQ(t(body.face_normals[i]), t(face_normals[i])) << i;
    // By hand: x spans -3.5..3 (centre -0.25), y -3..5 (centre 1), z -4..2 (centre -1); the extent
    // is 8 (y), scale 2/8 = 0.25. The longest side spans [-1, 1] exactly.
    EXPECT_EQ(body.positions[1].y, 65536);
    EXPECT_EQ(body.positions[4].y, -65536);
    EXPECT_EQ(t(body.positions[3]), t(20480, 0, 32768));  // (1.25, 0, 2) * 0.25
}

TEST(PrepareBody, TheBodyKeepsTheArenasFirstBytesOnly) {
    const BodyNeeds needs = body_needs(4, 4);
    ASSERT_LT(needs.body_bytes, needs.arena_bytes);
    Arena arena(needs.arena_bytes);
    Body body{};
    ASSERT_EQ(prepare_body({kVertices, kTriangles}, arena.span, body).status, Status::ok);
    const std::byte* const end = arena.span.data() + needs.body_bytes + 7;  // + the alignment skipped
    for (const void* p :
         {static_cast<const void*>(body.positions.data() + 4), static_cast<const void*>(body.triangles.data() + 4),
          static_cast<const void*>(body.neighbours.data() + 12)}) {
        EXPECT_LE(static_cast<const std::byte*>(p), end);
    }
    // Wiping the rest leaves the body as it was.
    for (std::byte* b = arena.span.data() + needs.body_bytes + 7; b < arena.span.data() + arena.span.size(); ++b)
        *b = std::byte{0xA5};
    expect_tetrahedron(body);
}

TEST(PrepareBody, BadTriangleIndex) {
    Body body{};
    for (const Triangle bad : {Triangle{4, 1, 2}, Triangle{0, 4, 2}, Triangle{0, 1, 4}, Triangle{0, 1, 0xFFFFFFFFu}}) {
        const std::vector<Triangle> triangles = {{0, 2, 1}, bad};
        EXPECT_EQ(prepare({kVertices, triangles}, body).status, Status::bad_index)
            << bad.a << " " << bad.b << " " << bad.c;
        EXPECT_TRUE(body.positions.empty());
    }
}

TEST(PrepareBody, NoVerticesNoFacesZeroExtent) {
    Body body{};
    EXPECT_EQ(prepare({{}, kTriangles}, body).status, Status::no_vertices);
    EXPECT_EQ(prepare({kVertices, {}}, body).status, Status::no_faces);
    const std::vector<Vec3q16> point(3, Vec3q16{kOne, 2 * kOne, 3 * kOne});
    EXPECT_EQ(prepare({point, std::vector<Triangle>{{0, 1, 2}}}, body).status, Status::zero_extent);
}

// Placement from exact decimals: the tetrahedron written at 1e-9, 1e-12, 1e-300, 5e12 and 1e400
// (below 10^-4, or beyond Q32.32's 2^30) is read with its decimals moved and placed exactly as the
// one of 1 is: every position and normal the same, the shift in the report.
TEST(PrepareBody, TinyAndHugeBodiesArePlacedFromTheirExactDecimals) {
    const auto at = [](const std::string& one) {
        return "v 0 0 0\nv " + one + " 0 0\nv 0 " + one + " 0\nv 0 0 " + one + "\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    };
    struct Case {
        std::string one;
        std::int64_t shift;
    };
    for (const Case& c : {Case{"1", 0}, Case{"1e-9", 9}, Case{"0.000000000001", 12}, Case{"1e-300", 300},
                          Case{"0.00009", 5}, Case{"0.0001", 0}, Case{"5e12", -12}, Case{"1e400", -400}}) {
        const std::string text = at(c.one);
        Arena arena(body_needs(text).arena_bytes);
        Body body{};
        const BodyReport report = prepare_body(text, arena.span, body);
        ASSERT_EQ(report.status, Status::ok) << c.one;
        EXPECT_EQ(report.decimal_shift, c.shift) << c.one;
        expect_tetrahedron(body);
    }
    // A vt out of range stays an error of its line after the shift of the positions.
    const std::string bad_vt = at("5e12") + "vt 1e12 0\n";
    Arena arena(body_needs(bad_vt).arena_bytes);
    Body body{};
    const BodyReport report = prepare_body(bad_vt, arena.span, body);
    EXPECT_EQ(report.status, Status::number_out_of_range);
    EXPECT_EQ(report.line, 9u);
}

TEST(PrepareBody, ObjErrorsCarryTheirLine) {
    constexpr std::string_view text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n";
    Arena arena(body_needs(text).arena_bytes);
    Body body{};
    const BodyReport report = prepare_body(text, arena.span, body);
    EXPECT_EQ(report.status, Status::bad_index);
    EXPECT_EQ(report.line, 5u);
    EXPECT_TRUE(body.triangles.empty());
}

TEST(PrepareBody, AnArenaBelowTheNeedsIsRefusedBeforeAnyWrite) {
    const BodyNeeds needs = body_needs(kTetrahedronObj);
    for (const std::size_t size : {std::size_t{0}, needs.body_bytes, needs.arena_bytes - 8}) {
        std::vector<std::byte> bytes(size + 8, std::byte{0x5A});
        Body body{};
        // An 8-aligned arena of `size` bytes: what a 7-byte alignment slack does not cover.
        EXPECT_EQ(prepare_body(kTetrahedronObj, std::span(bytes.data(), size), body).status, Status::storage_too_small)
            << size;
        for (const std::byte b : bytes) ASSERT_EQ(b, std::byte{0x5A});
        EXPECT_TRUE(body.positions.empty());
    }
}

}  // namespace
}  // namespace fxr
