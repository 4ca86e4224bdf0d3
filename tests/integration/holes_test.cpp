// The faces of nearly closed parts, drawn from behind only where seen through their holes
// (holes.hpp, docs/culling.md): which parts qualify, and that every frame equals the frame of the
// same body with every open face two-sided, with fewer faces drawn.
#include <gtest/gtest.h>

#include "measure/measure_targets.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fxr/render.hpp>
#include "file_io.hpp"
#include "test_bodies.hpp"

namespace fxr {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A UV sphere of `rings` x `segments`, counter-clockwise seen from outside (or inside: `inward`),
// without the faces of its top `open_rings` rings (0: closed).
std::string sphere(int rings, int segments, int open_rings, bool inward = false) {
    std::ostringstream obj;
    obj.precision(9);
    obj << "v 0 1 0\n";
    for (int r = 1; r < rings; ++r) {
        for (int k = 0; k < segments; ++k) {
            const double theta = kPi * r / rings, phi = 2 * kPi * k / segments;
            obj << "v " << std::sin(theta) * std::cos(phi) << ' ' << std::cos(theta) << ' '
                << std::sin(theta) * std::sin(phi) << '\n';
        }
    }
    obj << "v 0 -1 0\n";
    const auto at = [&](int r, int k) { return 2 + (r - 1) * segments + k % segments; };
    const auto face = [&](int a, int b, int c) {
        obj << "f " << a << ' ' << (inward ? c : b) << ' ' << (inward ? b : c) << '\n';
    };
    for (int k = 0; k < segments && open_rings == 0; ++k) face(1, at(1, k + 1), at(1, k));
    for (int r = 1; r + 1 < rings; ++r) {
        if (r < open_rings) continue;
        for (int k = 0; k < segments; ++k) {
            face(at(r, k), at(r, k + 1), at(r + 1, k + 1));
            face(at(r, k), at(r + 1, k + 1), at(r + 1, k));
        }
    }
    const int last = 2 + (rings - 1) * segments;
    for (int k = 0; k < segments; ++k) face(last, at(rings - 1, k), at(rings - 1, k + 1));
    return obj.str();
}

// The OBJ text without the faces whose ordinals (0-based, in file order) are in `dropped`.
std::string without_faces(const std::string& text, const std::set<int>& dropped) {
    std::istringstream in(text);
    std::string out, line;
    int face = 0;
    while (std::getline(in, line)) {
        if (line.rfind("f ", 0) == 0 && dropped.count(face++) != 0) continue;
        out += line + '\n';
    }
    return out;
}

// The lab's bunny with five small holes in its base, as the Stanford scan has: of the faces whose
// centroid lies in the lowest 1% of its height, five spread along x (each its own hole).
std::string holed_bunny() {
    const auto text = host::read_file(test::model_path("real/bunny.obj"));
    EXPECT_TRUE(text) << text.error();
    if (!text) return {};
    std::vector<std::array<double, 3>> vertices;
    std::vector<std::array<double, 2>> base;  // {x, ordinal} of the lowest faces
    std::vector<std::array<int, 3>> faces;
    std::istringstream in(*text);
    for (std::string line; std::getline(in, line);) {
        std::istringstream words(line);
        std::string key;
        words >> key;
        if (key == "v") {
            std::array<double, 3> v{};
            words >> v[0] >> v[1] >> v[2];
            vertices.push_back(v);
        } else if (key == "f") {
            std::array<int, 3> f{};
            words >> f[0] >> f[1] >> f[2];
            faces.push_back(f);
        }
    }
    double low = vertices[0][1], high = low;
    for (const auto& v : vertices) low = std::min(low, v[1]), high = std::max(high, v[1]);
    for (std::size_t i = 0; i < faces.size(); ++i) {
        const auto& f = faces[i];
        const auto at = [&](int k, int c) {
            return vertices[static_cast<std::size_t>(f[static_cast<std::size_t>(k)] - 1)][static_cast<std::size_t>(c)];
        };
        if ((at(0, 1) + at(1, 1) + at(2, 1)) / 3 < low + 0.01 * (high - low)) {
            base.push_back({(at(0, 0) + at(1, 0) + at(2, 0)) / 3, static_cast<double>(i)});
        }
    }
    std::sort(base.begin(), base.end());
    std::set<int> dropped;
    for (std::size_t k = 0; k < 5; ++k) dropped.insert(static_cast<int>(base[(2 * k + 1) * base.size() / 10][1]));
    return without_faces(*text, dropped);
}

host::LoadedBody loaded(const std::string& text, const BodyOptions& options = {}) {
    host::LoadedBody body;
    const auto loaded = body.load(text, "test.obj", options);
    EXPECT_TRUE(loaded) << loaded.error();
    return body;
}

std::size_t count_of(const Body& body, std::uint8_t side) {
    return static_cast<std::size_t>(std::count(body.two_sided.begin(), body.two_sided.end(), side));
}

TEST(Holes, ANearlyClosedPartGetsItsHole) {
    const host::LoadedBody open = loaded(sphere(12, 16, 2));  // the top cap and its first ring gone
    const Body& body = open.body();
    ASSERT_EQ(body.holes.size(), 1u);
    EXPECT_EQ(count_of(body, kThroughHole), body.triangles.size());
    // One boundary loop of 16 edges, two corners each, each corner on the rim (y = cos(2 pi / 12)).
    EXPECT_EQ(body.holes[0].count, 32u);
    ASSERT_EQ(body.hole_vertices.size(), 32u);
    for (const std::uint32_t v : body.hole_vertices)
        EXPECT_EQ(body.positions[v].y, body.positions[body.hole_vertices[0]].y);
}

TEST(Holes, PartsThatDoNotQualifyStayTwoSided) {
    // Closed: one-sided, no hole.
    const host::LoadedBody closed = loaded(sphere(12, 16, 0));
    EXPECT_EQ(count_of(closed.body(), kOneSided), closed.body().triangles.size());
    EXPECT_TRUE(closed.body().holes.empty());
    // Open and wound inward (repair keeps an open part's majority): its capped volume is negative.
    const host::LoadedBody inward = loaded(sphere(12, 16, 2, true));
    EXPECT_EQ(count_of(inward.body(), kTwoSided), inward.body().triangles.size());
    EXPECT_TRUE(inward.body().holes.empty());
    // Wound inward and trusted: the same. Outward and trusted: its hole.
    EXPECT_TRUE(loaded(sphere(12, 16, 2, true), {.winding = Winding::trust}).body().holes.empty());
    EXPECT_EQ(loaded(sphere(12, 16, 2), {.winding = Winding::trust}).body().holes.size(), 1u);
    // A lone square: its cap is itself, the capped volume zero.
    const host::LoadedBody square = loaded("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    EXPECT_EQ(count_of(square.body(), kTwoSided), 2u);
    // --open one-sided: nothing two-sided, no hole.
    EXPECT_TRUE(loaded(sphere(12, 16, 2), {.open = OpenParts::one_sided}).body().holes.empty());
}

TEST(Holes, TheHolesOfTheHoledBunny) {
    const host::LoadedBody bunny = loaded(holed_bunny());
    const Body& body = bunny.body();
    // One part; five faces gone, two of them sharing a corner: four holes, of 3, 3, 3 and 6 edges.
    ASSERT_EQ(body.holes.size(), 4u);
    EXPECT_EQ(count_of(body, kThroughHole), body.triangles.size());
    std::vector<std::uint32_t> corners;
    for (const HoleRef& hole : body.holes) {
        corners.push_back(hole.count);
        EXPECT_EQ(hole.part, 0u);
    }
    std::sort(corners.begin(), corners.end());
    EXPECT_EQ(corners, (std::vector<std::uint32_t>{6, 6, 6, 12}));
    EXPECT_EQ(body.hole_vertices.size(), 30u);
    for (const std::uint32_t v : body.hole_vertices) EXPECT_LT(v, body.positions.size());
}

// The body with every face of an open part drawn from behind (the rule off).
struct AllTwoSided {
    std::vector<std::uint8_t> sides;
    Body body;
    explicit AllTwoSided(const Body& b) : sides(b.two_sided.begin(), b.two_sided.end()), body(b) {
        for (std::uint8_t& s : sides) s = s == kOneSided ? kOneSided : kTwoSided;
        body.two_sided = sides;
        body.holes = {};
        body.hole_vertices = {};
    }
};

struct Drawn {
    std::vector<std::uint8_t> levels;
    RenderStats stats{};
};

constexpr int kSide = 160;

Drawn draw(const Body& body, const Scene& scene) {
    std::vector<ScreenVertex> screen(body.positions.size());
    std::vector<std::uint16_t> intensity(body.positions.size());
    std::vector<std::uint32_t> drawn_faces(drawn_face_words(body.triangles.size()));
    std::vector<std::uint16_t> depth(kSide * kSide);
    Drawn out{std::vector<std::uint8_t>(kSide * kSide, 0)};
    Intensity8Target target{out.levels, depth, kSide, kSide};
    target.clear();
    EXPECT_EQ(render(body, scene, {screen, intensity, drawn_faces}, target, out.stats), Status::ok);
    return out;
}

Vec3q16 q16(double x, double y, double z) {
    return {static_cast<std::int32_t>(std::lround(x * 65536)), static_cast<std::int32_t>(std::lround(y * 65536)),
            static_cast<std::int32_t>(std::lround(z * 65536))};
}

// 24 eyes: 8 round the body at three heights (below, level, above), three units away.
std::vector<Vec3q16> eyes_round() {
    std::vector<Vec3q16> eyes;
    for (const double height : {-2.0, 0.3, 2.5}) {
        for (int k = 0; k < 8; ++k) eyes.push_back(q16(3 * std::cos(k * kPi / 4), height, 3 * std::sin(k * kPi / 4)));
    }
    return eyes;
}

// Every frame of `text` from every eye, mode and cull: the same pixels as with the rule off; the
// faces drawn in the filled modes under the two culling tests, summed: {with the rule, without}.
std::pair<std::uint64_t, std::uint64_t> same_frames(const std::string& name, const std::string& text) {
    const host::LoadedBody loaded_body = loaded(text);
    const Body& body = loaded_body.body();
    const AllTwoSided off(body);
    std::uint64_t drawn = 0, drawn_off = 0;
    for (const Vec3q16& eye : eyes_round()) {
        for (const ShadeMode mode : {ShadeMode::wire, ShadeMode::flat, ShadeMode::gouraud}) {
            for (const CullMode cull : {CullMode::scene, CullMode::screen, CullMode::none}) {
                Scene scene;
                scene.camera = {eye, {0, 0, 0}, q16(0, 1, 0)};
                scene.mode = mode;
                scene.cull = cull;
                const Drawn with = draw(body, scene), without = draw(off.body, scene);
                std::size_t differing = 0;
                for (std::size_t p = 0; p < with.levels.size(); ++p)
                    differing += with.levels[p] != without.levels[p] ? 1u : 0u;
                EXPECT_EQ(differing, 0u) << name << " eye " << eye.x << "," << eye.y << "," << eye.z << " mode "
                                         << static_cast<int>(mode) << " cull " << static_cast<int>(cull);
                EXPECT_LE(with.stats.drawn, without.stats.drawn);
                if (cull == CullMode::none || mode == ShadeMode::wire) {  // every face, or edges not hidden
                    EXPECT_EQ(with.stats.drawn, without.stats.drawn);
                } else {
                    drawn += with.stats.drawn;
                    drawn_off += without.stats.drawn;
                }
            }
        }
    }
    return {drawn, drawn_off};
}

TEST(Holes, FramesAreThoseOfEveryOpenFaceTwoSided) {
    // A sphere with a small hole (its top cap), a bowl (the upper half gone), the holed bunny and
    // the course's teapot (19 open patches).
    const auto small_hole = same_frames("small hole", sphere(24, 32, 1));
    EXPECT_LT(small_hole.first * 10, small_hole.second * 7);  // well below: most backs culled
    const auto bowl = same_frames("bowl", sphere(24, 32, 12));
    EXPECT_LE(bowl.first, bowl.second);
    const auto bunny = same_frames("holed bunny", holed_bunny());
    EXPECT_LT(bunny.first * 10, bunny.second * 7);
    const auto teapot = host::read_file(test::model_path("fer/teapot.obj"));
    ASSERT_TRUE(teapot) << teapot.error();
    same_frames("teapot", *teapot);
}

// The rule is off while the body's sphere reaches the near plane: from inside, every inside face
// is seen without a hole.
TEST(Holes, FromInsideEveryFaceIsDrawnFromBehind) {
    const host::LoadedBody loaded_body = loaded(sphere(24, 32, 1));
    const AllTwoSided off(loaded_body.body());
    Scene scene;
    scene.camera = {q16(0.1, -0.2, 0.05), q16(1, -0.3, 0.2), q16(0, 1, 0)};
    scene.mode = ShadeMode::flat;
    const Drawn with = draw(loaded_body.body(), scene), without = draw(off.body, scene);
    EXPECT_EQ(with.levels, without.levels);
    EXPECT_EQ(with.stats.drawn, without.stats.drawn);
    EXPECT_GT(with.stats.drawn, 0u);
}

}  // namespace
}  // namespace fxr
