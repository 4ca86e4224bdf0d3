// Golden images: the frames of tests/golden/cases.txt (fxr render's default scene of six bodies in
// each mode, the full lighting model, Phong, perspective, open parts, the eye inside a body), each
// checked by the hash of its RGB565 frame in tests/golden/NAME.txt beside the PNG it was reviewed
// as, rendered both as fxr render renders it and in bands. After a deliberate change, run with
// FXR_UPDATE_GOLDEN=1 to rewrite both, then look at every PNG before committing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "file_io.hpp"
#include "frame_hash.hpp"
#include "golden_cases.hpp"
#include "png.hpp"
#include "render_command.hpp"
#include "test_bodies.hpp"

namespace fxr {
namespace test {
// gtest prints a case by its name (found by argument-dependent lookup).
void PrintTo(const GoldenCase& c, std::ostream* out) { *out << c.name; }
}  // namespace test
namespace {

std::vector<test::GoldenCase> cases() {
    std::vector<test::GoldenCase> all;
    if (auto r = test::read_golden_cases(std::string(FXR_GOLDEN_DIR) + "/cases.txt", all); !r)
        ADD_FAILURE() << r.error();
    return all;
}

class Golden : public testing::TestWithParam<test::GoldenCase> {};

// The frame's hash against tests/golden/NAME.txt (or, with FXR_UPDATE_GOLDEN set, rewrites it and
// NAME.png); on a mismatch the new frame is left in the test's temporary directory for review.
TEST_P(Golden, FrameMatchesReviewedImage) {
    test::CaseFrame frame;
    ASSERT_TRUE(test::render_case(GetParam(), test::model_path(""), 0, frame));
    const std::string actual = "fnv1a64 " + test::hex64(frame_hash(frame.pixels)) + "\n";
    const std::string stem = std::string(FXR_GOLDEN_DIR) + "/" + GetParam().name;
    if (std::getenv("FXR_UPDATE_GOLDEN") != nullptr) {
        const auto png = host::encode_png(frame.pixels, frame.width, frame.height);
        const auto image = host::write_file_atomic(stem + ".png", png);
        ASSERT_TRUE(image) << image.error();
        const auto hash = host::write_file_atomic(
            stem + ".txt", {reinterpret_cast<const unsigned char*>(actual.data()), actual.size()});
        ASSERT_TRUE(hash) << hash.error();
        return;
    }
    const auto expected = host::read_file(stem + ".txt");
    ASSERT_TRUE(expected) << expected.error();
    if (*expected != actual) {
        const std::string review = testing::TempDir() + GetParam().name + ".actual.png";
        static_cast<void>(host::write_file_atomic(review, host::encode_png(frame.pixels, frame.width, frame.height)));
        FAIL() << GetParam().name << ": frame " << actual << "differs from the reviewed " << *expected
               << "the new frame is in " << review;
    }
}

// fxr render itself draws the same frame from the same options.
TEST_P(Golden, IsWhatFxrRenderDraws) {
    host::RenderOptions options;
    const std::vector<std::string_view> args(GetParam().options.begin(), GetParam().options.end());
    ASSERT_TRUE(host::parse_render_options(args, options));
    if (options.textures.texture) options.textures.texture = test::model_path(*options.textures.texture);
    host::LoadedBody body;
    test::load_body(GetParam().model, body, options.body, options.textures);
    host::fit_scene_to_body(options, body.body());
    host::Frame cli;
    ASSERT_TRUE(host::render_frame(body, options, cli));
    test::CaseFrame frame;
    ASSERT_TRUE(test::render_case(GetParam(), test::model_path(""), 0, frame));
    EXPECT_EQ(cli.pixels, frame.pixels);
}

// Strip rendering gives the same frame: bands of 16 rows (15 KB of buffers at 240 wide), of 7 rows
// (bands that do not divide the height) and of one row.
TEST_P(Golden, BandsAreBitIdenticalToTheWholeFrame) {
    test::CaseFrame whole;
    ASSERT_TRUE(test::render_case(GetParam(), test::model_path(""), 0, whole));
    for (const int rows : {16, 7, 1}) {
        test::CaseFrame banded;
        ASSERT_TRUE(test::render_case(GetParam(), test::model_path(""), rows, banded));
        ASSERT_EQ(banded.pixels, whole.pixels) << rows << "-row bands";
        EXPECT_EQ(banded.stats.drawn, whole.stats.drawn);
        EXPECT_EQ(banded.stats.culled, whole.stats.culled);
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, Golden, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<test::GoldenCase>& param_info) {
                             return param_info.param.name;
                         });

// The two teapots differ where the open patches are seen from behind: the golden images could not
// tell a renderer that ignores --open from one that does not.
TEST(OpenPartsGolden, OneSidedAndTwoSidedFramesDiffer) {
    const auto one = host::read_file(std::string(FXR_GOLDEN_DIR) + "/teapot_one_sided.txt");
    ASSERT_TRUE(one) << one.error();
    const auto two = host::read_file(std::string(FXR_GOLDEN_DIR) + "/teapot_two_sided.txt");
    ASSERT_TRUE(two) << two.error();
    EXPECT_NE(*one, *two);
}

// Every hash in tests/golden/ belongs to a case or to a scene golden (scene_test.cpp), and every
// case has its hash and its PNG: none is left stale or unreviewed.
TEST(GoldenCases, AccountForEveryFile) {
    std::set<std::string> names{"scene_four_gouraud", "scene_ring_flat"};
    for (const test::GoldenCase& c : cases()) EXPECT_TRUE(names.insert(c.name).second) << c.name << " listed twice";
    std::set<std::string> on_disk;
    for (const auto& entry : std::filesystem::directory_iterator(FXR_GOLDEN_DIR)) {
        if (entry.path().extension() == ".txt" && entry.path().stem() != "cases")
            on_disk.insert(entry.path().stem().string());
    }
    EXPECT_EQ(on_disk, names);
    for (const std::string& name : names) {
        EXPECT_TRUE(std::filesystem::exists(std::string(FXR_GOLDEN_DIR) + "/" + name + ".png")) << name;
    }
}

}  // namespace
}  // namespace fxr
