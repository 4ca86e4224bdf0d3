// A target of a user's own (examples/custom_target/gray4_target.hpp; ::Gray4Target, not the
// built-in fxr::Gray4Target) through the pipeline's templates (fxr/custom_target.hpp): every
// 4-bit pixel is the nearest of 16 to what the built-in Gray8Target gets, in every mode, and its
// bands are the whole frame's.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include <fxr/custom_target.hpp>
#include <fxr/fxr.hpp>

#include "gray4_target.hpp"
#include "teapot.hpp"

namespace fxr {
namespace {

namespace teapot = baked::teapot;
constexpr int kWidth = 96, kHeight = 64;

struct Frames {
    std::vector<std::uint8_t> gray8 = std::vector<std::uint8_t>(kWidth * kHeight);
    std::vector<std::uint8_t> gray4 = std::vector<std::uint8_t>(kWidth / 2 * kHeight);
};

Frames render_both(ShadeMode mode) {
    Scene scene;
    scene.mode = mode;
    scene.camera.eye = {0.5_q16, 0.8_q16, 3_q16};
    Frames frames;
    std::vector<std::uint16_t> depth(kWidth * kHeight);
    std::vector<ScreenVertex> screen(teapot::vertex_count);
    std::vector<std::uint16_t> intensities(teapot::vertex_count);
    Gray8Target gray8{frames.gray8, depth, kWidth, kHeight, kEveryRow, 0};  // on black, as ::Gray4Target clears
    gray8.clear();
    EXPECT_EQ(render(teapot::body, scene, {screen, intensities}, gray8), Status::ok);
    ::Gray4Target gray4{frames.gray4, depth, kWidth, kHeight};
    gray4.clear();
    EXPECT_EQ(render(teapot::body, scene, {screen, intensities}, gray4), Status::ok);
    return frames;
}

TEST(Gray4Target, IsTheNearestOfSixteenToGray8InEveryMode) {
    for (const ShadeMode mode : {ShadeMode::wire, ShadeMode::flat, ShadeMode::gouraud, ShadeMode::phong}) {
        const Frames frames = render_both(mode);
        int lit = 0;
        for (std::size_t i = 0; i < frames.gray8.size(); ++i) {
            const std::uint8_t pair = frames.gray4[i / 2];
            const int nibble = i % 2 == 0 ? pair >> 4 : pair & 0x0F;
            ASSERT_EQ(nibble, ::Gray4Target::grey4(frames.gray8[i])) << "pixel " << i;
            lit += nibble != 0 ? 1 : 0;
        }
        EXPECT_GT(lit, 150) << static_cast<int>(mode);  // the teapot whole in 64 rows: 215 to 264 lit
    }
}

TEST(Gray4Target, RoundsToTheNearestLevel) {
    for (int level = 0; level < 256; ++level) {
        const int g = ::Gray4Target::grey4(static_cast<std::uint8_t>(level));
        EXPECT_LE(std::abs(g * 255 - level * 15), 255 / 2) << level;  // |g - 15 level / 255| <= 1/2
    }
}

TEST(Gray4Target, BandsAreTheWholeFrame) {
    const Frames whole = render_both(ShadeMode::gouraud);
    constexpr int kRows = 6;  // does not divide 64
    std::vector<std::uint8_t> band_bytes(kWidth / 2 * kRows), frame(kWidth / 2 * kHeight);
    std::vector<std::uint16_t> depth(kWidth * kRows);
    std::vector<ScreenVertex> screen(teapot::vertex_count);
    std::vector<std::uint16_t> intensities(teapot::vertex_count);
    std::vector<std::uint32_t> bins(band_bin_entries(teapot::triangle_count, kHeight, kRows));
    ::Gray4Target band{band_bytes, depth, kWidth, kHeight};
    Scene scene;
    scene.camera.eye = {0.5_q16, 0.8_q16, 3_q16};
    const auto copy = [](void* context, const ::Gray4Target& b) {
        auto& out = *static_cast<std::vector<std::uint8_t>*>(context);
        const std::size_t first = static_cast<std::size_t>(b.band.begin) * kWidth / 2;
        for (std::size_t i = 0; i < static_cast<std::size_t>(b.band.end - b.band.begin) * kWidth / 2; ++i)
            out[first + i] = b.bytes[i];
        return Status::ok;
    };
    RenderStats stats;
    ASSERT_EQ(render_bands(teapot::body, scene, {screen, intensities}, band, {kRows, bins}, {&frame, copy}, stats),
              Status::ok);
    EXPECT_EQ(frame, whole.gray4);
}

}  // namespace
}  // namespace fxr
