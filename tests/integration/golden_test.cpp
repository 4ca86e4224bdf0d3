// Golden images: the default scene (fxr render's defaults, 240x240) of six bodies in each mode (and
// the repaired tsd00 filled),
// checked by the hash of the RGB565 frame. Each hash sits in tests/golden/NAME_MODE.txt beside the
// PNG it was reviewed as. After a deliberate change, run with FXR_UPDATE_GOLDEN=1 to rewrite both,
// then look at every PNG before committing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <tuple>

#include "file_io.hpp"
#include "frame_hash.hpp"
#include "image_io.hpp"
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

TEST_P(Golden, FrameMatchesReviewedImage) {
    host::Frame frame;
    ASSERT_FALSE(host::render_frame(body, options, frame));
    const std::string actual = "fnv1a64 " + test::hex64(test::fnv1a64(frame.pixels)) + "\n";

    const std::string stem = std::string(FXR_GOLDEN_DIR) + "/" + case_name(GetParam());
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
        const std::string review = testing::TempDir() + case_name(GetParam()) + ".actual.png";
        const auto png = host::encode_png(frame.pixels, frame.width, frame.height);
        host::write_file_atomic(review, png, error);
        FAIL() << case_name(GetParam()) << ": frame " << actual << "differs from the reviewed " << expected
               << "the new frame is in " << review;
    }
}

// Strip rendering gives the same frame: bands of 16 rows (15 KB of buffers at 240 wide), of 7 rows
// (bands that do not divide the height) and of one row.
TEST_P(Golden, BandsAreBitIdenticalToTheWholeFrame) {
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

INSTANTIATE_TEST_SUITE_P(Bodies, Golden,
                         testing::Combine(testing::Values("fer/kocka.obj", "fer/tetrahedron.obj", "fer/teddy.obj",
                                                          "fer/bird.obj", "fer/frog.obj", "real/bunny.obj"),
                                          testing::Values(ShadeMode::wire, ShadeMode::flat, ShadeMode::gouraud)),
                         [](const testing::TestParamInfo<Case>& param_info) { return case_name(param_info.param); });

// The course's temple, wound inward in the file: repaired by default, so culling shows its front faces.
INSTANTIATE_TEST_SUITE_P(Repaired, Golden,
                         testing::Combine(testing::Values("fer/tsd00.obj"), testing::Values(ShadeMode::flat, ShadeMode::gouraud)),
                         [](const testing::TestParamInfo<Case>& param_info) { return case_name(param_info.param); });

} // namespace
} // namespace fxr
