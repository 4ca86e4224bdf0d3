// mtl_parse.hpp: the materials of MTL text, the values' ranges (clamped and counted), map_Kd and its
// options, the keywords read and not used, and every error with its line.
#include "mesh/mtl_parse.hpp"

#include <gtest/gtest.h>

#include <string_view>
#include <vector>

namespace fxr {
namespace {

struct Read {
    MtlResult result;
    std::vector<MtlMaterial> materials;
    MaterialReport report;
};

Read read(std::string_view text, std::size_t capacity = 8) {
    Read r{{}, std::vector<MtlMaterial>(capacity), {}};
    r.result = parse_mtl(text, 3, r.materials, r.report);
    r.materials.resize(r.result.count);
    return r;
}

Q15 q15(double v) { return Q15{static_cast<std::int32_t>(v * kOneQ15 + 0.5)}; }

TEST(MtlParse, ReadsEachMaterialsColoursExponentAndTexture) {
    const Read r = read(
        "# a library\n"
        "newmtl red paint\n"
        "Ka 0.1 0.2 0.3\nKd 1 0 0\nKs 0.5\nNs 96.4\n"
        "newmtl grid\n"
        "Kd 0.25 0.5 0.75\n"
        "map_Kd -s 2 2 1 -clamp on -o 0.5 textures/grid 1.png  \n");
    ASSERT_EQ(r.result.status, Status::ok);
    ASSERT_EQ(r.materials.size(), 2u);
    const MtlMaterial& red = r.materials[0];
    EXPECT_EQ(red.name, "red paint");
    EXPECT_EQ(red.line, 2u);
    EXPECT_EQ(red.library, 3);
    EXPECT_EQ(red.material.ambient_k, (ChannelK{q15(0.1), q15(0.2), q15(0.3)}));
    EXPECT_EQ(red.material.diffuse_k, (ChannelK{Q15{kOneQ15}, Q15{0}, Q15{0}}));
    EXPECT_EQ(red.material.specular_k, same_k(q15(0.5)));  // one number: grey
    EXPECT_EQ(red.material.shininess, 96);
    EXPECT_TRUE(red.material.own_specular);
    EXPECT_TRUE(red.texture.empty());
    const MtlMaterial& grid = r.materials[1];
    EXPECT_EQ(grid.material.ambient_k, same_k(Q15{kOneQ15}));  // not given: white
    EXPECT_FALSE(grid.material.own_specular);                  // neither Ks nor Ns: the scene's
    EXPECT_EQ(grid.texture, "textures/grid 1.png");            // the rest of the line, blanks inside kept
    EXPECT_EQ(grid.texture_line, 9u);
    EXPECT_TRUE(grid.texture_clamp);
    EXPECT_EQ(grid.material.texture, kNoTexture);                                            // numbered by prepare_body
    EXPECT_NE(r.report.ignored & (1u << static_cast<int>(MtlKeyword::texture_option)), 0u);  // -s and -o
}

TEST(MtlParse, ValuesBeyondTheirRangeAreClampedAndCounted) {
    const Read r = read("newmtl light\nKa 20 20 20\nKd -1 0.5 1.5\nNs 5000\nnewmtl ok\nNs -3\n");
    ASSERT_EQ(r.result.status, Status::ok);
    EXPECT_EQ(r.materials[0].material.ambient_k, same_k(Q15{kOneQ15}));
    EXPECT_EQ(r.materials[0].material.diffuse_k, (ChannelK{Q15{0}, q15(0.5), Q15{kOneQ15}}));
    EXPECT_EQ(r.materials[0].material.shininess, kMaxShininess);
    EXPECT_EQ(r.materials[0].clamped, 6u);
    EXPECT_EQ(r.materials[1].material.shininess, 0);
    EXPECT_EQ(r.materials[1].clamped, 1u);
}

TEST(MtlParse, KeywordsReadAndNotUsedAreReportedUnknownOnesCounted) {
    const Read r =
        read("newmtl m\nd 0.5\nillum 2\nmap_Bump n.png\nPr 0.3\nmap_Ks s.png\nfrobnicate 1\nKd 1 1 1\nwobble\n");
    ASSERT_EQ(r.result.status, Status::ok);
    const auto has = [&](MtlKeyword k) { return (r.report.ignored >> static_cast<int>(k) & 1u) != 0; };
    EXPECT_TRUE(has(MtlKeyword::d));
    EXPECT_TRUE(has(MtlKeyword::illum));
    EXPECT_TRUE(has(MtlKeyword::bump));
    EXPECT_TRUE(has(MtlKeyword::pbr));
    EXPECT_TRUE(has(MtlKeyword::map_ks));
    EXPECT_FALSE(has(MtlKeyword::tr));
    EXPECT_EQ(r.report.ignored_lines, 5u);
    EXPECT_EQ(r.report.unknown_lines, 2u);
    EXPECT_EQ(r.report.first_unknown_line, 7u);
    EXPECT_EQ(r.report.first_unknown_library, 3);
    EXPECT_EQ(std::string_view(mtl_keyword_name(MtlKeyword::illum)), "illum");
}

TEST(MtlParse, ErrorsCarryTheirLine) {
    const auto fails = [](std::string_view text, Status status, std::uint32_t line) {
        const Read r = read(text);
        EXPECT_EQ(r.result.status, status) << text;
        EXPECT_EQ(r.result.line, line) << text;
    };
    fails("newmtl a\nKd 1 one 1\n", Status::bad_number, 2);
    fails("newmtl a\nKd 1 1\n", Status::bad_statement, 2);      // two numbers
    fails("newmtl a\nKd 1 1 1 1\n", Status::bad_statement, 2);  // four
    fails("newmtl a\nKd\n", Status::bad_statement, 2);
    fails("# comment\nKd 1 1 1\nnewmtl a\n", Status::bad_statement, 2);  // before any newmtl
    fails("newmtl\n", Status::bad_statement, 1);                         // no name
    fails("newmtl a\nmap_Kd -clamp on\n", Status::bad_statement, 2);     // no file
    fails("newmtl a\nNs 1 2\n", Status::bad_statement, 2);
    fails("newmtl a\nNs 1e40\n", Status::number_out_of_range, 2);
}

TEST(MtlParse, TooManyMaterialsForTheStorage) {
    const Read r = read("newmtl a\nnewmtl b\nnewmtl c\n", 2);
    EXPECT_EQ(r.result.status, Status::too_many_materials);
    EXPECT_EQ(r.result.line, 3u);
    EXPECT_EQ(r.result.count, 2u);
}

TEST(MtlParse, CountsTheNewmtlLinesAsParseStoresThem) {
    constexpr std::string_view kText = "newmtl a\r\nKd 1 \\\n 0 0\rnewmtl b\n# newmtl d\n  newmtl e\n";
    EXPECT_EQ(count_mtl(kText), 3u);
    const Read r = read(kText);
    ASSERT_EQ(r.result.status, Status::ok);
    ASSERT_EQ(r.materials.size(), 3u);
    EXPECT_EQ(r.materials[0].material.diffuse_k, (ChannelK{Q15{kOneQ15}, Q15{0}, Q15{0}}));  // a continued line
    EXPECT_EQ(r.materials[1].name, "b");
    EXPECT_EQ(r.materials[1].line, 4u);  // CRLF, continuation, lone CR
    EXPECT_EQ(r.materials[2].name, "e");
    EXPECT_EQ(count_mtl(""), 0u);
}

}  // namespace
}  // namespace fxr
