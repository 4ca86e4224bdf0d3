// Bodies with per-corner data and materials (body.hpp, docs/textures.md): what parse_obj stores for
// vt, vn, vertex colours, usemtl and s; the split of positions into vertices in prepare_body
// (seams, creases, smoothing groups, materials), the materials numbered by first use, the errors
// with their line and library, and a body without any of it prepared exactly as before.
#include <fxr/body.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "mesh/obj_parse.hpp"

namespace fxr {
namespace {

// A body prepared from OBJ text and libraries in an arena of exactly what body_needs says.
struct Prepared {
    std::vector<std::byte> arena;
    Body body;
    BodyReport report;
};
Prepared prepare(std::string_view obj, std::span<const MaterialLibrary> libraries = {},
                 const BodyOptions& options = {}) {
    const ObjInput input{obj, libraries};
    const BodyNeeds needs = body_needs(input, options);
    EXPECT_EQ(needs.status, Status::ok);
    Prepared p{std::vector<std::byte>(needs.arena_bytes), {}, {}};
    p.report = prepare_body(input, p.arena, p.body, options);
    return p;
}

// The unit cube, six quads counter-clockwise from outside, each face's corners at the texture
// coordinates (0,0) (1,0) (1,1) (0,1): every position meets three (uv) pairs.
constexpr std::string_view kCubePositions =
    "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
constexpr std::string_view kCubeFaces =
    "f 5/1 6/2 7/3 8/4\nf 2/1 1/2 4/3 3/4\nf 6/1 2/2 3/3 7/4\nf 1/1 5/2 8/3 4/4\nf 8/1 7/2 3/3 4/4\nf 1/1 2/2 6/3 5/4\n";

std::string cube() { return std::string(kCubePositions) + std::string(kCubeFaces); }

TEST(SurfaceParse, StoresTexcoordsNormalsColoursAndEachCornersReferences) {
    constexpr std::string_view kText =
        "v 0 0 0 1 0 0.5\nv 1 0 0\nv 0 1 0 0 2 0\n"
        "vt 0.25 0.75\nvt -3 40000.5\nvt 1\n"
        "vn 0 0 2\n"
        "usemtl b\ns 4\nf 1/1/1 2/-1 3//1\ns off\nusemtl a\nf 1 2 3 \n";
    std::vector<Vec3q32> vertices(3);
    std::vector<Triangle> triangles(2);
    std::vector<TexCoord> texcoords(3);
    std::vector<Vec3q14> normals(1);
    std::vector<Rgb888> colors(3);
    std::vector<std::uint32_t> corner_uvs(6), corner_normals(6), groups(2);
    std::vector<std::uint16_t> materials(2);
    std::array<MtlMaterial, 2> catalog{};
    catalog[0].name = "a";
    catalog[1].name = "b";
    ObjStorage storage{vertices, triangles, texcoords, normals, colors, corner_uvs, corner_normals, materials, groups};
    storage.catalog = {catalog, false, true};
    storage.surface = true;
    ObjResult r = parse_obj(kText, storage);
    // vt 40000.5 is beyond +-32767: number_out_of_range on its line
    EXPECT_EQ(r.status, Status::number_out_of_range);
    EXPECT_EQ(r.line, 5u);
    const std::string fixed = [&] {
        std::string t(kText);
        t.replace(t.find("40000.5"), 7, "4.5");
        return t;
    }();
    r = parse_obj(fixed, storage);
    ASSERT_EQ(r.status, Status::ok);
    EXPECT_EQ(r.texcoord_count, 3u);
    EXPECT_EQ(r.normal_count, 1u);
    EXPECT_EQ(texcoords[0], (TexCoord{Q16{16384}, Q16{49152}}));
    EXPECT_EQ(texcoords[1], (TexCoord{Q16{-3 * kOneQ16}, Q16{static_cast<std::int32_t>(4.5 * kOneQ16)}}));
    EXPECT_EQ(texcoords[2], (TexCoord{Q16{kOneQ16}, Q16{0}}));  // v not given: 0
    EXPECT_EQ(normals[0], (Vec3q14{0, 0, 16384}));
    EXPECT_EQ(colors[0], (Rgb888{255, 0, 128}));
    EXPECT_EQ(colors[1], (Rgb888{255, 255, 255}));  // no colour: white
    EXPECT_EQ(colors[2], (Rgb888{0, 255, 0}));      // 2 clamped to 1
    EXPECT_EQ(r.colored_vertices, 2u);
    EXPECT_EQ(r.colors_clamped, 1u);
    EXPECT_EQ(corner_uvs, (std::vector<std::uint32_t>{0, 2, kNoReference, kNoReference, kNoReference, kNoReference}));
    EXPECT_EQ(corner_normals[0], 0u);
    EXPECT_EQ(corner_normals[1], kNoReference);
    EXPECT_EQ(corner_normals[2], 0u);
    EXPECT_EQ(r.corners_without_uv, 4u);
    EXPECT_EQ(materials, (std::vector<std::uint16_t>{1, 0}));
    EXPECT_EQ(groups, (std::vector<std::uint32_t>{4, 0}));
    const ObjCounts counts = count_obj(fixed);
    EXPECT_EQ(counts.texcoords, 3u);
    EXPECT_EQ(counts.normals, 1u);
    EXPECT_TRUE(counts.colors && counts.corner_uvs && counts.corner_normals && counts.materials && counts.groups);
}

TEST(SurfaceParse, CornerReferencesFollowAConcavePolygonsEarClipping) {
    // An L-shaped hexagon (concave at corner 4): its triangles' corners keep their own vt.
    constexpr std::string_view kText =
        "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\n"
        "vt 0 0\nvt 1 0\nvt 2 0\nvt 3 0\nvt 4 0\nvt 5 0\n"
        "f 1/1 2/2 3/3 4/4 5/5 6/6\n";
    std::vector<Vec3q32> vertices(6);
    std::vector<Triangle> triangles(4);
    std::vector<TexCoord> texcoords(6);
    std::vector<std::uint32_t> corner_uvs(12);
    ObjStorage storage{vertices, triangles, texcoords};
    storage.corner_uvs = corner_uvs;
    storage.surface = true;
    const ObjResult r = parse_obj(kText, storage);
    ASSERT_EQ(r.status, Status::ok);
    EXPECT_EQ(r.polygons.concave, 1u);
    for (std::size_t i = 0; i < 4; ++i) {
        const std::uint32_t corner[3] = {triangles[i].a, triangles[i].b, triangles[i].c};
        for (std::size_t k = 0; k < 3; ++k)
            EXPECT_EQ(corner_uvs[3 * i + k], corner[k]) << "triangle " << i << " corner " << k;
    }
}

TEST(SurfaceParse, ErrorsOfTheCornersReferencesAndMaterials) {
    std::vector<Vec3q32> vertices(3);
    std::vector<Triangle> triangles(1);
    std::vector<TexCoord> texcoords(1);
    std::vector<Vec3q14> normals(1);
    std::vector<std::uint32_t> refs(3), normal_refs(3);
    std::vector<std::uint16_t> materials(1);
    std::array<MtlMaterial, 1> catalog{};
    catalog[0].name = "known";
    const auto parse = [&](std::string_view text, bool missing_library) {
        ObjStorage storage{vertices, triangles, texcoords, normals, {}, refs, normal_refs, materials};
        storage.catalog = {catalog, missing_library, true};
        storage.surface = true;
        return parse_obj(text, storage);
    };
    constexpr std::string_view kTri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n";
    const auto line_of = [&](std::string_view face, bool missing = false) {
        const ObjResult r = parse(std::string(kTri) + std::string(face), missing);
        return std::pair{r.status, r.line};
    };
    EXPECT_EQ(line_of("f 1/2 2/1 3/1\n"), (std::pair{Status::bad_texture_index, 6u}));
    EXPECT_EQ(line_of("f 1/0 2/1 3/1\n"), (std::pair{Status::bad_texture_index, 6u}));
    EXPECT_EQ(line_of("f 1/-2 2/1 3/1\n"), (std::pair{Status::bad_texture_index, 6u}));
    EXPECT_EQ(line_of("f 1//2 2//1 3//1\n"), (std::pair{Status::bad_normal_index, 6u}));
    EXPECT_EQ(line_of("usemtl nothing\nf 1 2 3\n"), (std::pair{Status::unknown_material, 6u}));
    EXPECT_EQ(line_of("usemtl nothing\nf 1 2 3\n", true), (std::pair{Status::ok, 0u}));  // its library was not found
    EXPECT_EQ(line_of("s x\nf 1 2 3\n"), (std::pair{Status::bad_number, 6u}));
    EXPECT_EQ(line_of("vt 1 2 3 4\nf 1 2 3\n"), (std::pair{Status::missing_coordinate, 6u}));
    // Without the surface read, vt and normal references are not checked (as they never were).
    ObjStorage plain{vertices, triangles};
    EXPECT_EQ(parse_obj(std::string(kTri) + "f 1/9 2/9/9 3//9\nusemtl nothing\n", plain).status, Status::ok);
}

// The distinct (position, vt) pairs of kCubeFaces' corners.
std::size_t cube_corner_pairs() {
    std::set<std::pair<int, int>> pairs;
    for (std::size_t at = kCubeFaces.find('/'); at != std::string_view::npos; at = kCubeFaces.find('/', at + 1)) {
        pairs.insert({kCubeFaces[at - 1] - '0', kCubeFaces[at + 1] - '0'});
    }
    return pairs.size();
}

TEST(SurfaceBody, SeamsSplitEachPositionOncePerTexCoord) {
    const Prepared p = prepare(cube());
    ASSERT_EQ(p.report.status, Status::ok);
    const std::size_t pairs = cube_corner_pairs();
    EXPECT_EQ(pairs, 20u);  // two of a corner's three faces see it at the same vt in this layout, or all three differ
    EXPECT_EQ(p.report.corners.vertices_before, 8u);
    EXPECT_EQ(p.report.corners.vertices_after, pairs);
    ASSERT_EQ(p.body.positions.size(), pairs);
    ASSERT_EQ(p.body.uvs.size(), pairs);
    EXPECT_TRUE(p.report.corners.uvs_used);
    EXPECT_TRUE(p.body.materials.empty());  // uvs alone: no surface to draw (has_surface false)
    EXPECT_FALSE(has_surface(p.body));
    // Each vertex keeps the position and the normal of the position it came from: the smooth
    // (6.4) normals of the unsplit cube.
    const Prepared plain = prepare(std::string(kCubePositions.substr(0, kCubePositions.find("vt"))) +
                                   "f 5 6 7 8\nf 2 1 4 3\nf 6 2 3 7\nf 1 5 8 4\nf 8 7 3 4\nf 1 2 6 5\n");
    ASSERT_EQ(plain.body.positions.size(), 8u);
    std::set<std::tuple<int, int, int, int, int, int>> split, unsplit;
    for (std::size_t v = 0; v < pairs; ++v) {
        const Vec3q16& q = p.body.positions[v];
        const Vec3q14& n = p.body.vertex_normals[v];
        split.insert({q.x, q.y, q.z, n.x, n.y, n.z});
    }
    for (std::size_t v = 0; v < 8; ++v) {
        const Vec3q16& q = plain.body.positions[v];
        const Vec3q14& n = plain.body.vertex_normals[v];
        unsplit.insert({q.x, q.y, q.z, n.x, n.y, n.z});
    }
    EXPECT_EQ(split, unsplit);
    // The faces keep their corners' coordinates: corner k of each quad's first triangle.
    for (std::size_t f = 0; f < 12; f += 2) {
        const Triangle& t = p.body.triangles[f];
        EXPECT_EQ(p.body.uvs[t.a], (TexCoord{Q16{0}, Q16{0}}));
        EXPECT_EQ(p.body.uvs[t.b], (TexCoord{Q16{kOneQ16}, Q16{0}}));
        EXPECT_EQ(p.body.uvs[t.c], (TexCoord{Q16{kOneQ16}, Q16{kOneQ16}}));
    }
    // The wireframe's shared edges were found on the positions: every edge of the cube has a face
    // across it, the seams' too.
    for (const std::uint32_t across : p.body.neighbours) EXPECT_NE(across, kNoNeighbour);
}

TEST(SurfaceBody, ACreaseKeepsABoxsFacesFlat) {
    BodyOptions creased;
    creased.crease = Q16{45 * kOneQ16};
    const Prepared p = prepare(cube(), {}, creased);
    ASSERT_EQ(p.report.status, Status::ok);
    EXPECT_EQ(p.body.positions.size(), 24u);  // each of a corner's three faces has its own normal
    for (std::size_t f = 0; f < p.body.triangles.size(); ++f) {
        const Triangle& t = p.body.triangles[f];
        for (const std::uint32_t v : {t.a, t.b, t.c}) EXPECT_EQ(p.body.vertex_normals[v], p.body.face_normals[f]) << f;
    }
    // 180 degrees: every face counts, the smooth normals again.
    creased.crease = Q16{180 * kOneQ16};
    const Prepared smooth = prepare(cube(), {}, creased);
    const Prepared plain = prepare(cube());
    ASSERT_EQ(smooth.body.vertex_normals.size(), plain.body.vertex_normals.size());
    for (std::size_t v = 0; v < plain.body.vertex_normals.size(); ++v)
        EXPECT_EQ(smooth.body.vertex_normals[v], plain.body.vertex_normals[v]);
}

TEST(SurfaceBody, SmoothingGroupsWhereTheFileNumbersThem) {
    // Two squares meeting at an edge at 30 degrees: one group smooths across it, two keep it.
    const std::string positions = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 1.866 0 -0.5\nv 1.866 1 -0.5\n";
    const Prepared one = prepare(positions + "s 1\nf 1 2 3 4\nf 2 5 6 3\n");
    const Prepared two = prepare(positions + "s 1\nf 1 2 3 4\ns 2\nf 2 5 6 3\n");
    const Prepared off = prepare(positions + "s off\nf 1 2 3 4\nf 2 5 6 3\n");  // only off: as 6.4
    const Prepared none = prepare(positions + "f 1 2 3 4\nf 2 5 6 3\n");
    ASSERT_EQ(one.report.status, Status::ok);
    EXPECT_EQ(one.body.positions.size(), 6u);
    EXPECT_EQ(two.body.positions.size(), 8u);  // the shared edge's two positions split
    EXPECT_TRUE(two.report.corners.smoothing_groups);
    EXPECT_FALSE(off.report.corners.smoothing_groups);
    ASSERT_EQ(off.body.vertex_normals.size(), none.body.vertex_normals.size());
    for (std::size_t v = 0; v < none.body.vertex_normals.size(); ++v)
        EXPECT_EQ(off.body.vertex_normals[v], none.body.vertex_normals[v]);
    // Groups turned off in the options: as the file without them.
    BodyOptions ignore;
    ignore.smoothing_groups = false;
    EXPECT_EQ(prepare(positions + "s 1\nf 1 2 3 4\ns 2\nf 2 5 6 3\n", {}, ignore).body.positions.size(), 6u);
}

TEST(SurfaceBody, FileNormalsWhereAsked) {
    const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 1 0 0\nvn 0 1 0\nf 1//1 2//2 3\n";
    BodyOptions file;
    file.normals = Normals::file;
    const Prepared p = prepare(text, {}, file);
    ASSERT_EQ(p.report.status, Status::ok);
    EXPECT_TRUE(p.report.corners.normals_used);
    EXPECT_EQ(p.report.corners.corners_without_normal, 1u);
    std::set<std::tuple<int, int, int>> normals;
    for (const Vec3q14& n : p.body.vertex_normals) normals.insert({n.x, n.y, n.z});
    EXPECT_EQ(normals, (std::set<std::tuple<int, int, int>>{{16384, 0, 0}, {0, 16384, 0}, {0, 0, 16384}}));
    // Computed (the default): the vn read and not used.
    const Prepared computed = prepare(text);
    EXPECT_FALSE(computed.report.corners.normals_used);
    EXPECT_EQ(computed.report.corners.normals, 2u);
}

constexpr std::string_view kLibrary =
    "newmtl red\nKd 1 0 0\nnewmtl unused\nnewmtl grid\nmap_Kd grid.png\nnewmtl grid too\nmap_Kd grid.png\n";

TEST(SurfaceBody, MaterialsNumberedByFirstUseWithTheirTextures) {
    const std::array<MaterialLibrary, 1> libraries{MaterialLibrary{"lib.mtl", kLibrary}};
    const Prepared p = prepare(
        "mtllib lib.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\n"
        "f 1/1 2/1 3/1\nusemtl grid\nf 2/1 4/1 3/1\nusemtl red\nf 1/1 3/1 2/1\nusemtl grid too\nf 3/1 4/1 2/1\n",
        libraries);
    ASSERT_EQ(p.report.status, Status::ok);
    ASSERT_EQ(p.body.materials.size(), 4u);  // the default (first face), grid, red, grid too
    EXPECT_EQ(p.body.materials[0], kDefaultMaterial);
    EXPECT_EQ(p.body.face_materials.size(), 4u);
    EXPECT_EQ(std::vector<std::uint8_t>(p.body.face_materials.begin(), p.body.face_materials.end()),
              (std::vector<std::uint8_t>{0, 1, 2, 3}));
    EXPECT_EQ(p.body.materials[2].diffuse_k, (ChannelK{Q15{kOneQ15}, Q15{0}, Q15{0}}));
    EXPECT_EQ(p.body.materials[1].texture, 0);
    EXPECT_EQ(p.body.materials[3].texture, 0);  // the same file of the same library: one texture
    EXPECT_EQ(p.body.materials[2].texture, kNoTexture);
    ASSERT_EQ(p.report.textures.size(), 1u);
    EXPECT_EQ(p.report.textures[0].path, "grid.png");
    EXPECT_EQ(p.report.textures[0].line, 5u);
    ASSERT_EQ(p.report.materials.size(), 4u);
    EXPECT_EQ(p.report.materials[0].library, kFromObj);
    EXPECT_EQ(p.report.materials[2].name, "red");
    EXPECT_EQ(p.report.materials[2].line, 1u);
    EXPECT_EQ(p.report.materials[2].faces, 1u);
    EXPECT_TRUE(has_surface(p.body));
    // The material boundary splits the positions the faces share: no vertex between two materials.
    for (std::size_t f = 0; f < 4; ++f) {
        for (std::size_t g = f + 1; g < 4; ++g) {
            const Triangle& a = p.body.triangles[f];
            const Triangle& b = p.body.triangles[g];
            for (const std::uint32_t v : {a.a, a.b, a.c}) {
                EXPECT_TRUE(v != b.a && v != b.b && v != b.c) << "faces " << f << " and " << g << " share vertex " << v;
            }
        }
    }
}

TEST(SurfaceBody, ErrorsNameTheirLibraryAndLine) {
    const std::array<MaterialLibrary, 2> libraries{MaterialLibrary{"a.mtl", "newmtl a\n"},
                                                   MaterialLibrary{"b.mtl", "newmtl b\nKs 1 x 1\n"}};
    Prepared p = prepare("mtllib a.mtl b.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n", libraries);
    EXPECT_EQ(p.report.status, Status::bad_number);
    EXPECT_EQ(p.report.library, 1);
    EXPECT_EQ(p.report.line, 2u);
    EXPECT_TRUE(p.body.positions.empty());
    const std::array<MaterialLibrary, 1> one{MaterialLibrary{"a.mtl", "newmtl a\n"}};
    p = prepare("v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl b\nf 1 2 3\n", one);
    EXPECT_EQ(p.report.status, Status::unknown_material);
    EXPECT_EQ(p.report.library, kFromObj);
    EXPECT_EQ(p.report.line, 4u);
    // Libraries not found: usemtl falls back to the default material, counted.
    const std::array<MaterialLibrary, 1> missing{MaterialLibrary{"gone.mtl", {}, false}};
    p = prepare("v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl b\nf 1 2 3\n", missing);
    EXPECT_EQ(p.report.status, Status::ok);
    EXPECT_EQ(p.report.extras.usemtl_unresolved, 1u);
    EXPECT_TRUE(p.body.materials.empty());  // no material resolved: a body of one colour
}

TEST(SurfaceBody, MoreThan256MaterialsAreRefused) {
    std::string library, obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (int m = 0; m < 257; ++m) {
        library += "newmtl m" + std::to_string(m) + "\n";
        obj += "usemtl m" + std::to_string(m) + "\nf 1 2 3\n";
    }
    const std::array<MaterialLibrary, 1> libraries{MaterialLibrary{"big.mtl", library}};
    const Prepared p = prepare(obj, libraries);
    EXPECT_EQ(p.report.status, Status::too_many_materials);
    // Named at the first material past the 256: its newmtl line in its library.
    EXPECT_EQ(p.report.library, 0u);
    EXPECT_EQ(p.report.line, 257u);
}

TEST(SurfaceBody, MoreLibrariesThanTheirIndicesHoldAreRefused) {
    // A library's index is 16-bit (BodyReport::library, with kFromObj its last value).
    std::vector<MaterialLibrary> libraries(kMaxLibraries + 1, MaterialLibrary{"a.mtl", "newmtl a\n"});
    const std::string_view obj = "mtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n";
    EXPECT_EQ(prepare(obj, libraries).report.status, Status::too_many_materials);
    libraries.resize(kMaxLibraries);  // 65,535 copies of one library: the first defines usemtl's a
    EXPECT_EQ(prepare(obj, libraries).report.status, Status::ok);
}

TEST(SurfaceBody, ABodyOfOneColourTakesTheArenaItAlwaysHas) {
    constexpr std::string_view kText = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    const BodyNeeds text = body_needs(kText);
    const BodyNeeds mesh = body_needs(4, 4);
    EXPECT_EQ(text.arena_bytes, mesh.arena_bytes);
    EXPECT_EQ(text.body_bytes, mesh.body_bytes);
    // vt lines that no corner names, `s off` everywhere and usemtl without a library change nothing.
    const BodyNeeds extra = body_needs(std::string(kText) + "vt 0 0\ns off\nusemtl x\n");
    EXPECT_EQ(extra.arena_bytes, mesh.arena_bytes);
    // Without the surface read a body with vt is prepared as of one colour too.
    BodyOptions plain;
    plain.surface = false;
    const Prepared p = prepare(cube(), {}, plain);
    EXPECT_EQ(p.body.positions.size(), 8u);
    EXPECT_TRUE(p.body.uvs.empty());
}

TEST(SurfaceBody, VertexColoursFollowWeldingAndTheSplit) {
    // Two triangles that share no vertex (as an STL conversion writes them): welded, the colour of
    // each position's first vertex kept.
    const Prepared p = prepare(
        "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nv 1 0 0 0 1 0\nv 1 1 0 1 1 1\nv 0 1 0 0 0 1\n"
        "f 1 2 3\nf 4 5 6\n");
    ASSERT_EQ(p.report.status, Status::ok);
    EXPECT_TRUE(p.report.weld.welded);
    ASSERT_EQ(p.body.positions.size(), 4u);
    ASSERT_EQ(p.body.colors.size(), 4u);
    EXPECT_EQ(p.body.colors[0], (Rgb888{255, 0, 0}));
    EXPECT_EQ(p.body.colors[1], (Rgb888{0, 255, 0}));
    EXPECT_EQ(p.body.colors[2], (Rgb888{0, 0, 255}));
    EXPECT_EQ(p.body.colors[3], (Rgb888{255, 255, 255}));
    EXPECT_TRUE(has_surface(p.body));
}

TEST(SurfaceBody, LibraryNamesAsTheObjListsThem) {
    std::array<LibraryName, 2> names{};
    const std::size_t count = material_library_names("# x\nmtllib a.mtl  b.mtl\nv 0 0 0\nmtllib c.mtl\n", names);
    EXPECT_EQ(count, 3u);
    EXPECT_EQ(names[0].name, "a.mtl");
    EXPECT_EQ(names[1].name, "b.mtl");
    EXPECT_EQ(names[1].line, 2u);
    EXPECT_EQ(material_library_names("v 0 0 0\n", {}), 0u);
}

}  // namespace
}  // namespace fxr
