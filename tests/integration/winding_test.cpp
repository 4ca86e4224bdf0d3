// Winding repair on the shipped bodies: the closed ones (tests/data/models/*/README*) are closed
// and outward and survive being turned inside out; tsd00.obj (the course's temple, wound inward) is
// repaired, and then shows its front faces when back faces are culled.
#include <gtest/gtest.h>

#include "measure/measure_targets.hpp"

#include <string>
#include <vector>

#include "compare_command.hpp"
#include "file_io.hpp"
#include "loaded_body.hpp"
#include "render_command.hpp"
#include "mesh/winding.hpp"
#include "test_bodies.hpp"

namespace fxr {
namespace {

const char* const kClosedBodies[] = {"fer/kocka.obj", "fer/tetrahedron.obj", "fer/teddy.obj",
                                     "fer/bird.obj",  "fer/frog.obj",        "real/bunny.obj",
                                     "real/cow.obj",  "real/cube.obj",       "real/icosahedron.obj"};

const char* const kAllBodies[] = {"fer/all.obj",      "fer/bird.obj",    "fer/bull.obj",        "fer/dragon.obj",
                                  "fer/frog.obj",     "fer/kocka.obj",   "fer/porsche.obj",     "fer/skull.obj",
                                  "fer/teapot.obj",   "fer/teddy.obj",   "fer/tetrahedron.obj", "fer/tsd00.obj",
                                  "real/bunny.obj",   "real/cow.obj",    "real/cube.obj",       "real/icosahedron.obj",
                                  "real/snowden.obj", "real/spider.obj", "real/teapot.obj"};

void load(const std::string& name, host::LoadedBody& body, Winding winding) {
    const auto text = host::read_file(test::model_path(name));
    ASSERT_TRUE(text) << text.error();
    const auto loaded = body.load(*text, name, {.winding = winding});
    ASSERT_TRUE(loaded) << loaded.error();
}

// The core's winding stage on its own: analysed and, with `repair`, repaired in place.
struct Analysis {
    WindingReport report{};
    std::vector<WindingPart> parts;
    std::vector<WindingFace> faces;
};
Analysis wind(std::span<const Vec3q32> vertices, std::span<Triangle> triangles, bool repair) {
    const WindingSizes sizes = winding_scratch_sizes(triangles.size());
    std::vector<WindingHalfEdge> half_edges(sizes.half_edges);
    std::vector<WindingPartSums> sums(sizes.part_sums);
    Analysis a;
    a.faces.resize(sizes.faces);
    a.parts.resize(sizes.parts);
    const WindingScratch scratch{half_edges, a.faces, sums};
    const Status status = repair ? repair_winding(vertices, triangles, scratch, a.parts, a.report)
                                 : analyze_winding({vertices, triangles}, scratch, a.parts, a.report);
    EXPECT_EQ(status, Status::ok);
    a.parts.resize(a.report.parts);
    return a;
}

class ClosedBody : public testing::TestWithParam<const char*> {};

TEST_P(ClosedBody, IsClosedOutwardAndLeftAsItIs) {
    host::LoadedBody body;
    load(GetParam(), body, Winding::trust);
    const WindingReport& r = body.winding();
    EXPECT_EQ(r.parts, 1u);
    EXPECT_EQ(r.closed_parts, r.parts);
    EXPECT_EQ(r.inward_parts, 0u);
    EXPECT_EQ(r.mixed_parts, 0u);
    EXPECT_EQ(r.nonmanifold_edges, 0u);
    EXPECT_EQ(r.repeated_index_faces + r.zero_area_faces, 0u);
    EXPECT_EQ(r.flipped_faces, 0u);
    for (const WindingPart& p : body.parts()) EXPECT_EQ(p.volume, VolumeSign::positive);
}

TEST_P(ClosedBody, TurnedInsideOutIsRepairedBackToTheSameTriangles) {
    host::LoadedBody body;
    load(GetParam(), body, Winding::repair);
    const std::span<const Triangle> triangles = body.body().triangles;
    std::vector<Triangle> turned;
    for (const Triangle& t : triangles) turned.push_back({t.a, t.c, t.b});
    const Analysis analysis = wind(body.raw_positions(), turned, true);
    EXPECT_EQ(analysis.report.inward_parts, analysis.report.parts);
    EXPECT_EQ(analysis.report.flipped_faces, triangles.size());
    EXPECT_TRUE(std::equal(turned.begin(), turned.end(), triangles.begin(), triangles.end()));
}

INSTANTIATE_TEST_SUITE_P(Shipped, ClosedBody, testing::ValuesIn(kClosedBodies));

class AnyBody : public testing::TestWithParam<const char*> {};

// Repair is idempotent: a repaired body needs nothing more, and its closed parts face outward.
TEST_P(AnyBody, RepairedOnceNeedsNoMore) {
    host::LoadedBody body;
    load(GetParam(), body, Winding::repair);
    std::vector<Triangle> again(body.body().triangles.begin(), body.body().triangles.end());
    const Analysis analysis = wind(body.raw_positions(), again, true);
    EXPECT_EQ(analysis.report.flipped_faces, 0u);
    EXPECT_EQ(analysis.report.inward_parts, 0u);
    EXPECT_EQ(analysis.report.mixed_parts, 0u);
    // The same parts as the file's own analysis: repair turns faces, it does not reconnect them.
    EXPECT_EQ(analysis.report.parts, body.winding().parts);
    EXPECT_EQ(analysis.report.closed_parts, body.winding().closed_parts);
}

INSTANTIATE_TEST_SUITE_P(Shipped, AnyBody, testing::ValuesIn(kAllBodies));

TEST(Tsd00, IsWoundInwardAndRepaired) {
    host::LoadedBody body;
    load("fer/tsd00.obj", body, Winding::repair);
    const WindingReport& r = body.winding();
    EXPECT_GT(r.closed_parts, 2000u);  // the SOURCES.md survey counts 2009 closed parts by vertices
    EXPECT_EQ(r.inward_parts, r.closed_parts);
    EXPECT_GT(r.flipped_faces, r.triangles / 2);
    EXPECT_EQ(r.nonorientable_parts, 0u);
}

// The face each pixel shows (kNoFace where none), culling as `cull`.
std::vector<std::uint32_t> faces_shown(const host::LoadedBody& body, CullMode cull) {
    host::RenderOptions options;
    options.scene.mode = ShadeMode::flat;
    options.scene.cull = cull;
    host::LevelFrame frame;
    EXPECT_TRUE(host::render_levels(body, options, frame));
    return frame.faces;
}

// Per face: whether it belongs to a closed part (the core's own analysis of the body's triangles).
std::vector<bool> in_closed_part(const host::LoadedBody& body) {
    std::vector<Triangle> triangles(body.body().triangles.begin(), body.body().triangles.end());
    const Analysis a = wind(body.raw_positions(), triangles, false);
    std::vector<bool> closed(triangles.size(), false);
    for (std::size_t f = 0; f < closed.size(); ++f)
        closed[f] = a.faces[f].part != kNoPart && a.parts[a.faces[f].part].closed;
    return closed;
}

// Of the pixels where `nearest` shows a face (of a closed part, when `closed_only`), the fraction
// where `shown` shows the same face.
double same_face_fraction(const std::vector<std::uint32_t>& shown, const std::vector<std::uint32_t>& nearest,
                          const std::vector<bool>& closed, bool closed_only) {
    std::size_t counted = 0, same = 0;
    for (std::size_t i = 0; i < nearest.size(); ++i) {
        if (nearest[i] == kNoFace || (closed_only && !closed[nearest[i]])) continue;
        ++counted;
        if (shown[i] == nearest[i]) ++same;
    }
    return counted == 0 ? 0.0 : static_cast<double>(same) / static_cast<double>(counted);
}

// Without culling the depth buffer alone shows the nearest face, whatever the winding. Culling the
// repaired body's back faces must show the same faces wherever they belong to closed parts (measured:
// all of them); culling the file's shows what lies behind them (measured: none the same). The open
// parts (the roof's sheets) are only made consistent, and about 15 % of the pixels show a face of
// one that faces away: those need two-sided rendering (measured: 85.1 % the same overall).
TEST(Tsd00, RepairedShowsItsFrontFacesWhenCulled) {
    host::LoadedBody repaired, trusted;
    load("fer/tsd00.obj", repaired, Winding::repair);
    load("fer/tsd00.obj", trusted, Winding::trust);
    const std::vector<std::uint32_t> nearest = faces_shown(repaired, CullMode::none);
    ASSERT_EQ(faces_shown(trusted, CullMode::none), nearest);
    const std::vector<bool> closed = in_closed_part(repaired);
    const std::vector<std::uint32_t> repaired_shown = faces_shown(repaired, CullMode::scene);
    const std::vector<std::uint32_t> trusted_shown = faces_shown(trusted, CullMode::scene);
    EXPECT_GE(same_face_fraction(repaired_shown, nearest, closed, true), 0.99);
    EXPECT_LE(same_face_fraction(trusted_shown, nearest, closed, true), 0.05);
    EXPECT_GE(same_face_fraction(repaired_shown, nearest, closed, false), 0.8);
}

}  // namespace
}  // namespace fxr
