// A target of a user's own (examples/custom_target/mono_pages_target.hpp: one bit a pixel in an
// SSD1306's pages, a format the library does not ship) through the pipeline's templates
// (fxr/custom_target.hpp, compiled for it in the example's mono_pages_target.cpp): every pixel is lit exactly where the built-in Gray8Target's level passes
// the dither there, in every mode, and its bands of whole pages are the whole frame's.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <vector>

#include <fxr/fxr.hpp>

#include "mono_pages_target.hpp"
#include "teapot.hpp"

namespace fxr {
namespace {

namespace teapot = baked::teapot;
constexpr int kWidth = 128, kHeight = 64;

struct Frames {
    std::vector<std::uint8_t> gray8 = std::vector<std::uint8_t>(kWidth * kHeight);
    std::vector<std::uint8_t> pages = std::vector<std::uint8_t>(kWidth * kHeight / 8);
};

bool bit_at(const std::vector<std::uint8_t>& pages, int x, int y) {
    return (pages[static_cast<std::size_t>(y / 8 * kWidth + x)] >> (y % 8) & 1) != 0;
}

Scene teapot_scene(ShadeMode mode) {
    Scene scene;
    scene.mode = mode;
    scene.camera.eye = {0.5_q16, 0.8_q16, 3_q16};
    return scene;
}

Frames render_both(ShadeMode mode) {
    const Scene scene = teapot_scene(mode);
    Frames frames;
    std::vector<std::uint16_t> depth(kWidth * kHeight);
    std::vector<ScreenVertex> screen(teapot::vertex_count);
    std::vector<std::uint16_t> intensities(teapot::vertex_count);
    Gray8Target gray8{frames.gray8, depth, kWidth, kHeight, kEveryRow, 0};  // on black, as MonoPagesTarget clears
    gray8.clear();
    EXPECT_EQ(render(teapot::body, scene, {screen, intensities}, gray8), Status::ok);
    MonoPagesTarget mono{frames.pages, depth, kWidth, kHeight};
    mono.clear();
    EXPECT_EQ(render(teapot::body, scene, {screen, intensities}, mono), Status::ok);
    return frames;
}

TEST(MonoPagesTarget, LightsWhereGray8PassesTheDitherInEveryMode) {
    for (const ShadeMode mode : {ShadeMode::wire, ShadeMode::flat, ShadeMode::gouraud, ShadeMode::phong}) {
        const Frames frames = render_both(mode);
        int lit = 0, grey = 0;
        for (int y = 0; y < kHeight; ++y) {
            for (int x = 0; x < kWidth; ++x) {
                const std::uint8_t level = frames.gray8[static_cast<std::size_t>(y * kWidth + x)];
                ASSERT_EQ(bit_at(frames.pages, x, y), MonoPages::lit(level, x, y)) << x << "," << y;
                lit += bit_at(frames.pages, x, y) ? 1 : 0;
                grey += level > 8 && level < 248 ? 1 : 0;  // where the dither decides
            }
        }
        EXPECT_GT(lit, 150) << static_cast<int>(mode);
        if (mode != ShadeMode::wire) {
            EXPECT_GT(grey, 400) << static_cast<int>(mode);  // shaded, not only lines (465-479 pixels)
        }
    }
}

TEST(MonoPagesTarget, AFlatLevelKeepsItsBrightnessInEveryCell) {
    for (int level = 0; level < 256; ++level) {
        int lit = 0;
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x) lit += MonoPages::lit(static_cast<std::uint8_t>(level), x, y) ? 1 : 0;
        EXPECT_LE(std::abs(lit * 255 - level * 16), 255) << level;  // |lit - 16 level / 255| <= 1
    }
    EXPECT_FALSE(MonoPages::lit(0, 0, 0));
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) EXPECT_TRUE(MonoPages::lit(255, x, y)) << x << "," << y;
}

TEST(MonoPagesTarget, BandsOfWholePagesAreTheWholeFrame) {
    const Frames whole = render_both(ShadeMode::gouraud);
    constexpr int kRows = 16;  // two pages
    std::vector<std::uint8_t> band_pages(kWidth * kRows / 8), frame(kWidth * kHeight / 8);
    std::vector<std::uint16_t> depth(kWidth * kRows);
    std::vector<ScreenVertex> screen(teapot::vertex_count);
    std::vector<std::uint16_t> intensities(teapot::vertex_count);
    std::vector<std::uint32_t> bins(band_bin_entries(teapot::triangle_count, kHeight, kRows));
    MonoPagesTarget band{band_pages, depth, kWidth, kHeight};
    const auto copy = [](void* context, const MonoPagesTarget& b) {
        auto& out = *static_cast<std::vector<std::uint8_t>*>(context);
        const std::size_t first = static_cast<std::size_t>(b.band.begin / 8) * kWidth;
        for (std::size_t i = 0; i < b.pixels.size(); ++i) out[first + i] = b.pixels[i];
        return Status::ok;
    };
    RenderStats stats;
    ASSERT_EQ(render_bands(teapot::body, teapot_scene(ShadeMode::gouraud), {screen, intensities, {}, bins}, band, kRows,
                           {&frame, copy}, stats),
              Status::ok);
    EXPECT_EQ(frame, whole.pages);
}

}  // namespace
}  // namespace fxr
