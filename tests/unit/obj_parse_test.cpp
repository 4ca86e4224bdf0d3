// count_obj and parse_obj: line kinds, corner forms, fan splitting, every error with its line, and
// the course's and third-party sample files (counts from their README tables).

#include "mesh/obj_parse.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

namespace fxr {
namespace {

constexpr std::int64_t q(std::int64_t units) { return units * kOneQ32; }

struct Parsed {
    ObjResult result;
    std::vector<Vec3q32> vertices;  // what was stored
    std::vector<Triangle> triangles;
};

Parsed parse(std::string_view text, std::size_t vertex_capacity = 64, std::size_t triangle_capacity = 64) {
    std::vector<Vec3q32> vertices(vertex_capacity);
    std::vector<Triangle> triangles(triangle_capacity);
    const ObjResult result = parse_obj(text, {vertices, triangles});
    vertices.resize(result.vertex_count);
    triangles.resize(result.triangle_count);
    return {result, vertices, triangles};
}

void expect_error(std::string_view text, Status status, std::uint32_t line) {
    const ObjResult r = parse(text).result;
    EXPECT_EQ(r.status, status) << "text: " << text;
    EXPECT_EQ(r.line, line) << "text: " << text;
}

constexpr std::string_view kTetrahedron =
    "# tetrahedron.obj created by hand.\n"
    "#\n"
    " \n"
    "g tetrahedron\n"
    " \n"
    "v 1.00 1.00 1.00\n"
    "v 2.00 1.00 1.00\n"
    "v 1.00 2.00 1.00\n"
    "v 1.00 1.00 2.00\n"
    " \n"
    "f 1 3 2\n"
    "f 1 4 3\n"
    "f 1 2 4\n"
    "f 2 3 4\n";

// Three vertices: the unit points on the x and y axes and the origin.
constexpr std::string_view kTriangleVertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

TEST(ObjParse, Tetrahedron) {
    const Parsed p = parse(kTetrahedron);
    EXPECT_EQ(p.result.status, Status::ok);
    EXPECT_EQ(p.result.line, 0u);
    const std::vector<Vec3q32> vertices = {
        {q(1), q(1), q(1)}, {q(2), q(1), q(1)}, {q(1), q(2), q(1)}, {q(1), q(1), q(2)}};
    const std::vector<Triangle> triangles = {{0, 2, 1}, {0, 3, 2}, {0, 1, 3}, {1, 2, 3}};
    EXPECT_EQ(p.vertices, vertices);
    EXPECT_EQ(p.triangles, triangles);
}

TEST(ObjParse, SkipsCommentsOtherKeywordsAndBlankLines) {
    const std::string text = std::string(
                                 "# comment\n"
                                 "mtllib body.mtl\n"
                                 "o body\n"
                                 "g group one\n"
                                 "s off\n"
                                 "s 1\n"
                                 "usemtl R255G255B255\n"
                                 "\n"
                                 " \n"
                                 "\t\n"
                                 "   \t  \n"
                                 "vn 0 0 1\n"
                                 "vt 0.5 0.5\n"
                                 "vp 0.1 0.2\n"
                                 "v 1 2 3 # a trailing comment\n"
                                 "vertex 9 9 9\n"
                                 "v 4 5 6#comment right after\n"
                                 "#v 7 7 7\n"
                                 "v 7 8 9\n"
                                 "l 1 2\n"
                                 "p 1\n"
                                 "c 1 5 3 2\n"
                                 "fo 1 2 3\n"
                                 "#se\n"
                                 "f 1 2 3#no space before the comment\n"
                                 "# f 1 2 3\n"
                                 "#") +
                             '\n';
    const Parsed p = parse(text);
    EXPECT_EQ(p.result.status, Status::ok);
    const std::vector<Vec3q32> vertices = {{q(1), q(2), q(3)}, {q(4), q(5), q(6)}, {q(7), q(8), q(9)}};
    EXPECT_EQ(p.vertices, vertices);
    EXPECT_EQ(p.triangles, (std::vector<Triangle>{{0, 1, 2}}));
}

TEST(ObjParse, TabsAndRunsOfBlanks) {
    const Parsed p = parse("  v\t1   2\t\t3  \n\tv 4 5 6\nv 7 8 9\t\n   f\t1  2\t3 \n");
    EXPECT_EQ(p.result.status, Status::ok);
    EXPECT_EQ(p.vertices.size(), 3u);
    EXPECT_EQ(p.vertices[0], (Vec3q32{q(1), q(2), q(3)}));
    EXPECT_EQ(p.triangles, (std::vector<Triangle>{{0, 1, 2}}));
}

TEST(ObjParse, CrLfLineEnds) {
    const Parsed p = parse("# dos\r\nv 0 0 0\r\nv 1 0 0\r\n\r\nv 0 1 0\r\nf 1 2 3\r\n");
    EXPECT_EQ(p.result.status, Status::ok);
    EXPECT_EQ(p.vertices.size(), 3u);
    EXPECT_EQ(p.vertices[1], (Vec3q32{q(1), 0, 0}));
    EXPECT_EQ(p.triangles, (std::vector<Triangle>{{0, 1, 2}}));
    // Line numbers count CRLF lines too.
    expect_error("v 0 0 0\r\nv 1 0 0\r\nv 0 1\r\n", Status::missing_coordinate, 3);
}

// A UTF-8 byte-order mark before the first line is skipped: line 1 is read, not dropped (it once
// was, and the error then blamed a later line).
TEST(ObjParse, ByteOrderMarkIsSkipped) {
    const Parsed p = parse("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_EQ(p.result.status, Status::ok);
    EXPECT_EQ(p.vertices.size(), 3u);
    EXPECT_EQ(count_obj("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").vertices, 3u);
    expect_error("\xEF\xBB\xBFv 0 0\n", Status::missing_coordinate, 1);
    // Two at the start (a file converted twice): both skipped, line 1 read (it once was dropped).
    expect_error("\xEF\xBB\xBF\xEF\xBB\xBFv 0 0\n", Status::missing_coordinate, 1);
    EXPECT_EQ(count_obj("\xEF\xBB\xBF\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").vertices, 3u);
    // Only at the start: elsewhere the bytes are a keyword of their own, a line skipped.
    expect_error("v 0 0 0\n\xEF\xBB\xBFv 1 0 0\nv 0 1 0\nf 1 2 3\n", Status::bad_index, 4);
}

// Old Mac files end lines with a lone CR; the line numbers count them.
TEST(ObjParse, LoneCrLineEnds) {
    const Parsed p = parse("# mac\rv 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r");
    EXPECT_EQ(p.result.status, Status::ok);
    EXPECT_EQ(p.vertices.size(), 3u);
    EXPECT_EQ(p.triangles, (std::vector<Triangle>{{0, 1, 2}}));
    expect_error("v 0 0 0\rv 1 0 0\rv 0 1\r", Status::missing_coordinate, 3);
    expect_error("v 0 0 0\r\nv 1 0 0\rv 0 1 0\nf 1 2 4\n", Status::bad_index, 4);  // mixed ends
}

// A backslash right before a line end continues the line; an error reports the line it starts on.
TEST(ObjParse, BackslashContinuesTheLine) {
    const Parsed p = parse("v 0 0 0\nv 1 \\\n 0 0\nv 0 1 0\nf 1 \\\r\n2 \\\n3\nv 1 1 1\n");
    EXPECT_EQ(p.result.status, Status::ok);
    ASSERT_EQ(p.vertices.size(), 4u);
    EXPECT_EQ(p.vertices[1], (Vec3q32{q(1), 0, 0}));
    EXPECT_EQ(p.triangles, (std::vector<Triangle>{{0, 1, 2}}));
    EXPECT_EQ(count_obj("v 0 0 0\nv 1 \\\n 0 0\nv 0 1 0\nf 1 \\\r\n2 \\\n3\n").vertices, 3u);
    // Line numbers go on counting the physical lines.
    expect_error("v 0 0 0\nv 1 \\\n0 0\nv 0 1 0\nf 1 2 9\n", Status::bad_index, 5);
    expect_error("v 0 0 0\nv 1 0 0\nv 0 \\\n1\n", Status::missing_coordinate, 3);
    // A number may end at the continuation; a backslash elsewhere is not a blank.
    EXPECT_EQ(parse("v 0 0 0\nv 1\\\n0 0\nv 0 1 0\nf 1 2 3\n").result.status, Status::ok);
    expect_error("v 0 0 0\nv 1\\ 0 0\n", Status::bad_number, 2);
    expect_error(std::string(kTriangleVertices) + "f 1\\2 3\n", Status::bad_corner, 4);
}

TEST(ObjParse, NoFinalNewline) {
    const Parsed face_last = parse(std::string(kTriangleVertices) + "f 1 2 3");
    EXPECT_EQ(face_last.result.status, Status::ok);
    EXPECT_EQ(face_last.triangles, (std::vector<Triangle>{{0, 1, 2}}));
    const Parsed vertex_last = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nv 0.5 0.25 -2");
    EXPECT_EQ(vertex_last.result.status, Status::ok);
    ASSERT_EQ(vertex_last.vertices.size(), 4u);
    EXPECT_EQ(vertex_last.vertices[3], (Vec3q32{q(1) / 2, q(1) / 4, -q(2)}));
    const Parsed crlf_without_lf = parse(std::string(kTriangleVertices) + "f 1 2 3\r");
    EXPECT_EQ(crlf_without_lf.result.status, Status::ok);
}

TEST(ObjParse, ExtraVertexNumbersAreIgnored) {
    const Parsed p = parse("v 1 2 3 1\nv 4 5 6 0.5 0.25 1\nv 7 8 9 1 0 0 1\nf 1 2 3\n");
    EXPECT_EQ(p.result.status, Status::ok);
    const std::vector<Vec3q32> vertices = {{q(1), q(2), q(3)}, {q(4), q(5), q(6)}, {q(7), q(8), q(9)}};
    EXPECT_EQ(p.vertices, vertices);
}

TEST(ObjParse, DecimalCoordinates) {
    // 0.1 * 2^32 = 429496729.6; -0.0015 * 2^32 = -6442450.944.
    const Parsed p = parse("v 0.1 -1.5e-3 1E5\nv 0 0 0\nv 0 0 0\nf 1 2 3\n");
    EXPECT_EQ(p.result.status, Status::ok);
    EXPECT_EQ(p.vertices[0], (Vec3q32{429496730, -6442451, q(100000)}));
}

TEST(ObjParse, ConvexPolygonsAreFanSplit) {
    const Parsed p = parse(
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 1 0\n"
        "f 1 2 3 4\n"
        "f 1 2 3 4 5\n"
        "f 5 4 3\n");
    EXPECT_EQ(p.result.status, Status::ok);
    const std::vector<Triangle> triangles = {{0, 1, 2}, {0, 2, 3},             // quad
                                             {0, 1, 2}, {0, 2, 3}, {0, 3, 4},  // pentagon
                                             {4, 3, 2}};
    EXPECT_EQ(p.triangles, triangles);
    EXPECT_EQ(p.result.polygons.polygons, 2u);
    EXPECT_EQ(p.result.polygons.concave, 0u);
}

// A dart (reflex at its second corner): the fan's first triangle would turn against it and fill
// the notch; ear clipping gives two triangles that turn the polygon's way (polygon_test.cpp holds
// the splits to the polygon's area).
TEST(ObjParse, ConcavePolygonsAreEarClipped) {
    const Parsed p = parse(
        "v 0 0 0\nv 2 1 0\nv 4 0 0\nv 2 4 0\n"
        "f 1 2 3 4\n"
        "f 1 2 3 4 1 2 3 4\n");  // crossing itself: fan-split and counted
    EXPECT_EQ(p.result.status, Status::ok);
    ASSERT_EQ(p.triangles.size(), 8u);
    for (std::size_t i = 0; i < 2; ++i) {
        const Triangle& t = p.triangles[i];
        const Vec3q32 &a = p.vertices[t.a], &b = p.vertices[t.b], &c = p.vertices[t.c];
        EXPECT_GT((b.x - a.x) / kOneQ32 * ((c.y - a.y) / kOneQ32) - (b.y - a.y) / kOneQ32 * ((c.x - a.x) / kOneQ32), 0);
    }
    EXPECT_EQ(p.result.polygons.polygons, 2u);
    EXPECT_EQ(p.result.polygons.concave, 1u);
    EXPECT_EQ(p.result.polygons.non_simple + p.result.polygons.flat, 1u);
}

TEST(ObjParse, PolygonsOfMoreThan64CornersAreFanSplitUnchecked) {
    std::string text;
    for (int k = 0; k < 65; ++k) text += "v " + std::to_string(k) + " " + std::to_string(k * k % 7) + " 0\n";
    for (int corners : {64, 65}) {
        std::string face = "f";
        for (int k = 1; k <= corners; ++k) face += " " + std::to_string(k);
        const Parsed p = parse(text + face + "\n", 65, 64);
        ASSERT_EQ(p.result.status, Status::ok);
        EXPECT_EQ(p.result.polygons.unchecked, corners == 65 ? 1u : 0u);
        if (corners == 65) {
            for (std::uint32_t k = 1; k + 1 < 65; ++k) EXPECT_EQ(p.triangles[k - 1], (Triangle{0, k, k + 1}));
        }
    }
}

TEST(ObjParse, AllFourCornerForms) {
    const Parsed p = parse(std::string(kTriangleVertices) +
                           "vt 0 0\nvn 0 0 1\n"
                           "f 1 2 3\n"
                           "f 1/1 2/1 3/1\n"
                           "f 1/1/1 2/1/1 3/1/1\n"
                           "f 1//1 2//1 3//1\n"
                           "f 3/1 1//1 2/1/1\n"                  // mixed
                           "f 1/-1/-1 +2/+1 -1//7\n"             // signed t and n
                           "f 1/99999999999999999999/1 2 3\n");  // t is not checked, but read safely
    EXPECT_EQ(p.result.status, Status::ok);
    const std::vector<Triangle> triangles = {{0, 1, 2}, {0, 1, 2}, {0, 1, 2}, {0, 1, 2},
                                             {2, 0, 1}, {0, 1, 2}, {0, 1, 2}};
    EXPECT_EQ(p.triangles, triangles);
}

TEST(ObjParse, NegativeIndicesCountBackFromTheLastVertexRead) {
    const Parsed p = parse(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
        "f -3 -2 -1\n"
        "v 0 0 1\n"
        "f -1 -2 -3\n"
        "f -4 1 -1/1/1\n");
    EXPECT_EQ(p.result.status, Status::ok);
    const std::vector<Triangle> triangles = {{0, 1, 2}, {3, 2, 1}, {0, 0, 3}};
    EXPECT_EQ(p.triangles, triangles);
}

TEST(ObjParse, VertexErrorsWithTheirLine) {
    expect_error("v 1 2\n", Status::missing_coordinate, 1);
    expect_error("v\n", Status::missing_coordinate, 1);
    expect_error("# c\nv 0 0 0\nv 1 2 x\n", Status::bad_number, 3);
    expect_error("v 1 2 3/4\n", Status::bad_number, 1);
    expect_error("v 1 2 3 x\n", Status::bad_number, 1);
    expect_error("v 1 2 3 1 0 0 red\n", Status::bad_number, 1);
    expect_error("v 1,2,3\n", Status::bad_number, 1);
    expect_error("v 1 2 3.0.0\n", Status::bad_number, 1);
    expect_error("v 1 2 nan\n", Status::bad_number, 1);
    expect_error("\n\nv 1 2 3\nv 1 2 3 4 5 6 7 8 foo", Status::bad_number, 4);
    expect_error(std::string_view("v 1 2 \0 3\n", 10), Status::bad_number, 1);
    expect_error(std::string_view("v 1 2 3\0\n", 9), Status::bad_number, 1);
    expect_error(std::string_view("v 1 2 3\0", 8), Status::bad_number, 1);
    expect_error("v 0 0 0\nv 1e10 0 0\n", Status::number_out_of_range, 2);
    expect_error("v 0 0 1073741824\n", Status::number_out_of_range, 1);
    expect_error("v 0 0 -1073741824\n", Status::number_out_of_range, 1);
}

TEST(ObjParse, FaceErrorsWithTheirLine) {
    const std::string v3(kTriangleVertices);  // lines 1-3
    // Indices that name no vertex read so far.
    for (const std::string_view face :
         {"f 0 1 2", "f 1 2 4", "f 1 2 -4", "f 1 2 -0", "f 1 2 99999999999999999999", "f 1 2 -99999999999999999999",
          "f 1 2 4294967296", "f 1 2 4294967297", "f 1 2 3 4"}) {
        expect_error(v3 + std::string(face) + "\n", Status::bad_index, 4);
    }
    // Corners that are not of the forms i, i/t, i/t/n, i//n with integers.
    for (const std::string_view face :
         {"f 1 2 x", "f 1 2 3x", "f 1 2 3.0", "f 1 2 3/", "f 1 2 3//", "f 1 2 3/x", "f 1 2 3/1/", "f 1 2 3/1/x",
          "f 1 2 3/1/1/1", "f 1 2 3///1", "f 1 2 /3", "f 1 2 +", "f 1 2 -", "f 1 2 3/-/1", "f 1 2 3/1.5"}) {
        expect_error(v3 + std::string(face) + "\n", Status::bad_corner, 4);
    }
    // A forward reference is an error even when the vertex comes later.
    expect_error("v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n", Status::bad_index, 3);
    expect_error(v3 + std::string("f 1 2\0 3\n", 9), Status::bad_corner, 4);
    expect_error(v3 + std::string("f 1 2 3\0", 8), Status::bad_corner, 4);
    expect_error(v3 + "f 1 2\n", Status::too_few_corners, 4);
    expect_error(v3 + "f\n", Status::too_few_corners, 4);
    expect_error(v3 + "f 1 2 # 3\n", Status::too_few_corners, 4);
    expect_error(v3 + "f 1 2 3\n\r\n# c\nf 3 2 1\nf 1 0 2\n", Status::bad_index, 8);
}

TEST(ObjParse, StorageTooSmall) {
    const std::string v4 = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
    const Parsed vertices = parse(v4 + "f 1 2 3\n", 3, 8);
    EXPECT_EQ(vertices.result.status, Status::too_many_vertices);
    EXPECT_EQ(vertices.result.line, 4u);
    EXPECT_EQ(vertices.result.vertex_count, 3u);

    const Parsed exact = parse(v4 + "f 1 2 3 4\n", 4, 2);
    EXPECT_EQ(exact.result.status, Status::ok);
    EXPECT_EQ(exact.triangles.size(), 2u);

    // The quad's second triangle does not fit.
    const Parsed quad = parse(v4 + "f 1 2 3 4\n", 4, 1);
    EXPECT_EQ(quad.result.status, Status::too_many_faces);
    EXPECT_EQ(quad.result.line, 5u);
    EXPECT_EQ(quad.result.triangle_count, 1u);

    const Parsed second_face = parse(v4 + "f 1 2 3\nf 1 3 4\n", 4, 1);
    EXPECT_EQ(second_face.result.status, Status::too_many_faces);
    EXPECT_EQ(second_face.result.line, 6u);

    // A bad corner on the same line is reported before the full storage.
    const Parsed bad_corner = parse(v4 + "f 1 2 3 4 9\n", 4, 1);
    EXPECT_EQ(bad_corner.result.status, Status::bad_index);
    EXPECT_EQ(bad_corner.result.line, 5u);

    const Parsed no_storage = parse(v4 + "f 1 2 3\n", 0, 0);
    EXPECT_EQ(no_storage.result.status, Status::too_many_vertices);
    EXPECT_EQ(no_storage.result.line, 1u);
}

TEST(ObjParse, NoVerticesOrNoFaces) {
    for (const std::string_view text : {"", "\n", "# only a comment\n", "g group\nvn 0 0 1\n"}) {
        const ObjResult r = parse(text).result;
        EXPECT_EQ(r.status, Status::no_vertices) << "text: " << text;
        EXPECT_EQ(r.line, 0u);
    }
    const ObjResult r = parse(kTriangleVertices).result;
    EXPECT_EQ(r.status, Status::no_faces);
    EXPECT_EQ(r.line, 0u);
    EXPECT_EQ(r.vertex_count, 3u);
    // A face before any vertex refers forward.
    expect_error("f 1 2 3\n", Status::bad_index, 1);
}

TEST(ObjCount, UpperBounds) {
    EXPECT_EQ(count_obj(kTetrahedron).vertices, 4u);
    EXPECT_EQ(count_obj(kTetrahedron).triangles, 4u);
    const ObjCounts polygons = count_obj(
        "v 0 0 0\r\n v 1 0 0\nvn 0 0 1\nvt 1 1\n# v 1 1 1\n"
        "f 1 2 3 4\nf 1/1 2/2 3/3 4/4 5/5 # x y\nf 1 2\nfo 1 2 3\n"
        "\tf 1//1 2//2 3//3");
    EXPECT_EQ(polygons.vertices, 2u);
    EXPECT_EQ(polygons.triangles, 2u + 3u + 0u + 1u);
    EXPECT_EQ(count_obj("").vertices, 0u);
    EXPECT_EQ(count_obj("").triangles, 0u);
    // Counts are bounds, not validation: malformed lines still count.
    const ObjCounts malformed = count_obj("v x y z\nf 0 0 0 0\n");
    EXPECT_EQ(malformed.vertices, 1u);
    EXPECT_EQ(malformed.triangles, 2u);
}

// ---- The sample files. ---------------------------------------------------------------------------

std::string read_model(const std::string& relative_path) {
    const std::string path = std::string(FXR_TEST_DATA) + "/models/" + relative_path;
    std::ifstream file(path, std::ios::binary);
    EXPECT_TRUE(file.good()) << "cannot open " << path;
    std::ostringstream contents;
    contents << file.rdbuf();
    return contents.str();
}

struct Model {
    Parsed parsed;
    ObjCounts counts;
};

// Sizes the storage with count_obj, then parses.
Model load_model(const std::string& relative_path) {
    const std::string text = read_model(relative_path);
    const ObjCounts counts = count_obj(text);
    return {parse(text, counts.vertices, counts.triangles), counts};
}

struct ModelCounts {
    const char* path;
    std::uint32_t vertices;
    std::uint32_t triangles;
};

class ObjSampleFile : public testing::TestWithParam<ModelCounts> {};

// Vertex and face counts from fer/SOURCES.md and real/README.md.
INSTANTIATE_TEST_SUITE_P(
    ObjReadme, ObjSampleFile,
    testing::Values(ModelCounts{"fer/kocka.obj", 8, 12}, ModelCounts{"fer/tetrahedron.obj", 4, 4},
                    ModelCounts{"fer/teddy.obj", 1598, 3192}, ModelCounts{"fer/bird.obj", 699, 1394},
                    ModelCounts{"fer/frog.obj", 6308, 12612}, ModelCounts{"fer/teapot.obj", 3644, 6320},
                    ModelCounts{"fer/bull.obj", 6202, 12398}, ModelCounts{"fer/porsche.obj", 4099, 7322},
                    ModelCounts{"fer/all.obj", 3618, 7124}, ModelCounts{"fer/dragon.obj", 25542, 50000},
                    ModelCounts{"fer/skull.obj", 26596, 51411}, ModelCounts{"fer/tsd00.obj", 35962, 58931},
                    ModelCounts{"real/cube.obj", 8, 12}, ModelCounts{"real/icosahedron.obj", 12, 20},
                    ModelCounts{"real/bunny.obj", 1839, 3674}, ModelCounts{"real/teapot.obj", 792, 992},
                    ModelCounts{"real/cow.obj", 2904, 5804}, ModelCounts{"real/spider.obj", 762, 1368},
                    ModelCounts{"real/snowden.obj", 18743, 37629}));

TEST_P(ObjSampleFile, CountsMatchTheReadme) {
    const ModelCounts expected = GetParam();
    const Model model = load_model(expected.path);
    EXPECT_EQ(model.counts.vertices, expected.vertices);
    EXPECT_EQ(model.counts.triangles, expected.triangles);
    EXPECT_EQ(model.parsed.result.status, Status::ok) << "line " << model.parsed.result.line;
    EXPECT_EQ(model.parsed.result.vertex_count, expected.vertices);
    EXPECT_EQ(model.parsed.result.triangle_count, expected.triangles);
}

TEST(ObjSampleFiles, Tetrahedron) {
    const Parsed p = load_model("fer/tetrahedron.obj").parsed;
    ASSERT_EQ(p.result.status, Status::ok);
    EXPECT_EQ(p.vertices[1], (Vec3q32{q(2), q(1), q(1)}));  // v 2.00 1.00 1.00
    EXPECT_EQ(p.triangles[3], (Triangle{1, 2, 3}));         // f 2 3 4
}

TEST(ObjSampleFiles, Kocka) {
    const Parsed p = load_model("fer/kocka.obj").parsed;
    ASSERT_EQ(p.result.status, Status::ok);
    EXPECT_EQ(p.vertices[1], (Vec3q32{0, 0, q(1)}));  // v 0.0 0.0 1.0
    EXPECT_EQ(p.triangles[0], (Triangle{0, 2, 1}));   // f 1 3 2
    EXPECT_EQ(p.triangles[11], (Triangle{1, 5, 7}));  // f 2 6 8
}

TEST(ObjSampleFiles, TeddyFirstVertex) {
    // v -4.75738 8.49991 8.28592: 0.75738 * 2^32 = 3252922330.64, 0.49991 * 2^32 = 2147097100.94,
    // 0.28592 * 2^32 = 1228017049.27.
    const Parsed p = load_model("fer/teddy.obj").parsed;
    ASSERT_EQ(p.result.status, Status::ok);
    EXPECT_EQ(p.vertices[0], (Vec3q32{-(q(4) + 3252922331), q(8) + 2147097101, q(8) + 1228017049}));
    EXPECT_EQ(p.triangles[0], (Triangle{2, 3, 1}));  // f 3 4 2
}

TEST(ObjSampleFiles, BullFirstVertexAndLastFace) {
    // v -1859.073975 372.000702 -105.245453: 0.073975 * 2^32 = 317720205.72,
    // 0.000702 * 2^32 = 3015067.04, 0.245453 * 2^32 = 1054212607.71.
    const Parsed p = load_model("fer/bull.obj").parsed;
    ASSERT_EQ(p.result.status, Status::ok);
    EXPECT_EQ(p.vertices[0], (Vec3q32{-(q(1859) + 317720206), q(372) + 3015067, -(q(105) + 1054212608)}));
    EXPECT_EQ(p.triangles.back(), (Triangle{6192, 6181, 6200}));  // f 6193 6182 6201
}

TEST(ObjSampleFiles, FrogFirstVertex) {
    // v -7.878950 0.588893 -2.541620: 0.87895 * 2^32 = 3775061504.82, 0.588893 * 2^32 =
    // 2529276175.84, 0.54162 * 2^32 = 2326240186.86.
    const Parsed p = load_model("fer/frog.obj").parsed;
    ASSERT_EQ(p.result.status, Status::ok);
    EXPECT_EQ(p.vertices[0], (Vec3q32{-(q(7) + 3775061505), 2529276176, -(q(2) + 2326240187)}));
    EXPECT_EQ(p.triangles.back(), (Triangle{4947, 5113, 5021}));  // f 4948 5114 5022
}

TEST(ObjSampleFiles, BunnyFirstVertexAndLowestPoint) {
    // v 1.301895 0.122622 2.550061: 0.301895 * 2^32 = 1296629151.83, 0.122622 * 2^32 =
    // 526657479.77, 0.550061 * 2^32 = 2362494005.81.
    const Parsed p = load_model("real/bunny.obj").parsed;
    ASSERT_EQ(p.result.status, Status::ok);
    EXPECT_EQ(p.vertices[0], (Vec3q32{q(1) + 1296629152, 526657480, q(2) + 2362494006}));
    EXPECT_EQ(p.triangles[0], (Triangle{2, 1661, 3}));  // f 3 1662 4
    // The README's bbox minimum y, -0.003149 (line `v -2.095142 -0.003149 -0.094574`):
    // 0.003149 * 2^32 = 13524852.02.
    std::int64_t min_y = p.vertices[0].y;
    for (const Vec3q32& v : p.vertices) min_y = v.y < min_y ? v.y : min_y;
    EXPECT_EQ(min_y, -13524852);
}

}  // namespace
}  // namespace fxr
