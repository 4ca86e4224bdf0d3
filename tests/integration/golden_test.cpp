// Golden images: the default scene (fxr render's defaults, 240x240) of six bodies in each mode (and
// the repaired tsd00 filled),
// checked by the hash of the RGB565 frame. Each hash sits in tests/golden/NAME_MODE.txt beside the
// PNG it was reviewed as. After a deliberate change, run with FXR_UPDATE_GOLDEN=1 to rewrite both,
// then look at every PNG before committing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "file_io.hpp"
#include "frame_hash.hpp"
#include "png.hpp"
#include "render_command.hpp"
#include "test_bodies.hpp"

namespace fxr {
namespace {

using Case = std::tuple<const char*, ShadeMode>;

std::string case_name(const Case& c) {
    std::string model = std::get<0>(c);
    model = model.substr(model.find('/') + 1);
    return model.substr(0, model.find('.')) + "_" + std::string(host::kModeNames[static_cast<std::size_t>(std::get<1>(c))]);
}

// The case's body and fxr render's default scene in the case's mode.
class Golden : public testing::TestWithParam<Case> {
protected:
    void SetUp() override {
        test::load_body(std::get<0>(GetParam()), body);
        options.scene.mode = std::get<1>(GetParam());
    }
    host::LoadedBody body;
    host::RenderOptions options;
};

// The frame's hash against tests/golden/NAME.txt (or, with FXR_UPDATE_GOLDEN set, rewrites it and
// NAME.png); on a mismatch the new frame is left in the test's temporary directory for review.
void expect_golden(const host::Frame& frame, const std::string& name) {
    const std::string actual = "fnv1a64 " + test::hex64(test::fnv1a64(frame.pixels)) + "\n";
    const std::string stem = std::string(FXR_GOLDEN_DIR) + "/" + name;
    std::string error;
    if (std::getenv("FXR_UPDATE_GOLDEN") != nullptr) {
        const auto png = host::encode_png(frame.pixels, frame.width, frame.height);
        ASSERT_TRUE(host::write_file_atomic(stem + ".png", png, error)) << error;
        ASSERT_TRUE(host::write_file_atomic(stem + ".txt", {reinterpret_cast<const unsigned char*>(actual.data()), actual.size()}, error)) << error;
        return;
    }
    std::string expected;
    ASSERT_TRUE(host::read_file(stem + ".txt", expected, error)) << error;
    if (expected != actual) {
        const std::string review = testing::TempDir() + name + ".actual.png";
        const auto png = host::encode_png(frame.pixels, frame.width, frame.height);
        host::write_file_atomic(review, png, error);
        FAIL() << name << ": frame " << actual << "differs from the reviewed " << expected << "the new frame is in " << review;
    }
}

// Strip rendering gives the same frame: bands of 16 rows (15 KB of buffers at 240 wide), of 7 rows
// (bands that do not divide the height) and of one row.
void expect_bands_identical(const host::LoadedBody& body, host::RenderOptions options) {
    host::Frame whole;
    ASSERT_FALSE(host::render_frame(body, options, whole));
    for (const int rows : {16, 7, 1}) {
        options.band_rows = rows;
        host::Frame banded;
        ASSERT_FALSE(host::render_frame(body, options, banded));
        ASSERT_EQ(banded.pixels, whole.pixels) << rows << "-row bands";
        EXPECT_EQ(banded.stats.drawn, whole.stats.drawn);
        EXPECT_EQ(banded.stats.culled, whole.stats.culled);
    }
}

TEST_P(Golden, FrameMatchesReviewedImage) {
    host::Frame frame;
    ASSERT_FALSE(host::render_frame(body, options, frame));
    expect_golden(frame, case_name(GetParam()));
}

TEST_P(Golden, BandsAreBitIdenticalToTheWholeFrame) { expect_bands_identical(body, options); }

INSTANTIATE_TEST_SUITE_P(Bodies, Golden,
                         testing::Combine(testing::Values("fer/kocka.obj", "fer/tetrahedron.obj", "fer/teddy.obj",
                                                          "fer/bird.obj", "fer/frog.obj", "real/bunny.obj"),
                                          testing::Values(ShadeMode::wire, ShadeMode::flat, ShadeMode::gouraud)),
                         [](const testing::TestParamInfo<Case>& param_info) { return case_name(param_info.param); });

// The course's temple, wound inward in the file: repaired by default, so culling shows its front faces.
INSTANTIATE_TEST_SUITE_P(Repaired, Golden,
                         testing::Combine(testing::Values("fer/tsd00.obj"), testing::Values(ShadeMode::flat, ShadeMode::gouraud)),
                         [](const testing::TestParamInfo<Case>& param_info) { return case_name(param_info.param); });

// fxr render's default scene with the case's options: the full lighting model (light.hpp), Phong
// shading, perspective-correct interpolation, open parts drawn from both sides. Each image is
// reviewed like the others.
struct OptionCase {
    const char* name;
    const char* model;
    std::vector<std::string_view> options;
};

void PrintTo(const OptionCase& c, std::ostream* out) { *out << c.name; }

class OptionGolden : public testing::TestWithParam<OptionCase> {
protected:
    // The options first: --winding and --open say how the body is prepared.
    void SetUp() override {
        ASSERT_FALSE(host::parse_render_options(GetParam().options, options));
        test::load_body(GetParam().model, body, options.body);
    }
    host::LoadedBody body;
    host::RenderOptions options;
};

TEST_P(OptionGolden, FrameMatchesReviewedImage) {
    host::Frame frame;
    ASSERT_FALSE(host::render_frame(body, options, frame));
    expect_golden(frame, GetParam().name);
}

TEST_P(OptionGolden, BandsAreBitIdenticalToTheWholeFrame) { expect_bands_identical(body, options); }

// Two coloured lights with specular highlights, the look-at-it case, in Phong and Gouraud.
#define FXR_TWO_LIGHTS "--light", "-2,4,5:ff8040", "--light", "3,1,2:4080ff", "--specular", "0.6,32", "--ambient", "255,0.1"
INSTANTIATE_TEST_SUITE_P(
    Lights, OptionGolden,
    testing::Values(OptionCase{"bunny_phong_two_lights", "real/bunny.obj", {"--mode", "phong", FXR_TWO_LIGHTS}},
                    OptionCase{"bunny_gouraud_two_lights", "real/bunny.obj", {"--mode", "gouraud", FXR_TWO_LIGHTS}},
                    OptionCase{"teddy_phong_specular", "fer/teddy.obj", {"--mode", "phong", "--diffuse", "255,0.5", "--specular", "0.3,64"}},
                    OptionCase{"teddy_flat_four_lights_frame_max", "fer/teddy.obj",
                                 {"--mode", "flat", "--light", "-2,4,5:ff0000", "--light", "2,4,5:00ff00", "--sun", "0,-1,1:0000ff",
                                  "--sun", "0,1,0:ffffff", "--ambient", "255,0.3", "--range", "frame-max"}},
                    OptionCase{"frog_gouraud_distance", "fer/frog.obj", {"--distance", "0.25", "--eye", "0.6,0.8,1.8"}},
                    OptionCase{"kocka_phong_perspective", "fer/kocka.obj",
                                 {"--mode", "phong", "--perspective", "--eye", "0.9,1.2,1.7", "--light", "0.3,0.4,1.4", "--specular", "0.7,128"}}),
    [](const testing::TestParamInfo<OptionCase>& param_info) { return std::string(param_info.param.name); });
#undef FXR_TWO_LIGHTS

// The course's teapot is open patches: from above, the inside of the spout and the gap under the lid
// show lit from behind (two-sided, the default), or the background through them (one-sided).
// The two teapots differ where the open patches are seen from behind: the golden images could not
// tell a renderer that ignores --open from one that does not.
TEST(OpenPartsGolden, OneSidedAndTwoSidedFramesDiffer) {
    std::string one, two, error;
    ASSERT_TRUE(host::read_file(std::string(FXR_GOLDEN_DIR) + "/teapot_one_sided.txt", one, error)) << error;
    ASSERT_TRUE(host::read_file(std::string(FXR_GOLDEN_DIR) + "/teapot_two_sided.txt", two, error)) << error;
    EXPECT_NE(one, two);
}

INSTANTIATE_TEST_SUITE_P(
    OpenParts, OptionGolden,
    testing::Values(OptionCase{"teapot_two_sided", "fer/teapot.obj", {"--eye", "0.6,2.2,1.2"}},
                    OptionCase{"teapot_one_sided", "fer/teapot.obj", {"--eye", "0.6,2.2,1.2", "--open", "one-sided"}},
                    OptionCase{"teapot_phong_two_sided", "fer/teapot.obj", {"--eye", "0.6,2.2,1.2", "--mode", "phong", "--specular", "0.4,32"}}),
    [](const testing::TestParamInfo<OptionCase>& param_info) { return std::string(param_info.param.name); });

} // namespace
} // namespace fxr
