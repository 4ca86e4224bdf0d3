// The built-in 4-bit grey targets (target.hpp): the rounding of a level to a nibble and the
// ordered dither as their contract states them, the packing (left pixel high), and frames through
// the pipeline: each pixel the nibble of the 8-bit grey frame's level, bands the whole frame's.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <vector>

#include <fxr/fxr.hpp>

#include "test_bodies.hpp"

namespace fxr {
namespace {

TEST(Gray4, NearestIsTheNearestOfSixteen) {
    EXPECT_EQ(gray4_nearest(0), 0);
    EXPECT_EQ(gray4_nearest(255), 15);
    EXPECT_EQ(gray4_nearest(10), 1);    // 10 * 15 / 255 = 0.59 (10 >> 4 is 0)
    EXPECT_EQ(gray4_nearest(245), 14);  // 14.41 (245 >> 4 is 15)
    for (int level = 0; level < 256; ++level) {
        const int n = gray4_nearest(static_cast<std::uint8_t>(level));
        EXPECT_LE(std::abs(n * 255 - level * 15), 127) << level;  // |n - 15 level / 255| < 1/2
        if (level > 0) {
            EXPECT_GE(n, gray4_nearest(static_cast<std::uint8_t>(level - 1))) << level;
        }
    }
}

TEST(Gray4, DitherKeepsEachBlocksMean) {
    for (int level = 0; level < 256; ++level) {
        int sum = 0;
        for (int b = 0; b < 16; ++b) {
            const int n = gray4_dithered(static_cast<std::uint8_t>(level), static_cast<std::uint8_t>(b));
            ASSERT_LE(n, 15);
            // Within one level of the exact 15 level / 255, never further.
            EXPECT_LT(std::abs(n * 255 - level * 15), 255) << level << " " << b;
            sum += n;
        }
        // The 16 cells of a 4x4 block sum to 16 x 15 level / 255 within 1/2.
        EXPECT_LE(std::abs(sum * 255 * 2 - 16 * 15 * level * 2), 255) << level;
    }
    EXPECT_EQ(gray4_dithered(0, 15), 0);
    EXPECT_EQ(gray4_dithered(255, 0), 15);
    // The matrix holds each threshold once.
    int seen = 0;
    for (const auto& row : kBayer4) {
        for (const std::uint8_t b : row) seen |= 1 << b;
    }
    EXPECT_EQ(seen, 0xFFFF);
}

TEST(Gray4, LeftPixelIsTheHighNibble) {
    std::uint8_t bytes[2] = {};
    std::uint16_t depth[4];
    Gray4Target target{bytes, depth, 4, 1, kEveryRow, 3};
    target.clear();
    EXPECT_EQ(bytes[0], 0x33);
    EXPECT_EQ(depth[3], kDepthFar);
    target.put(0, 255);
    target.put(3, 0);
    EXPECT_EQ(bytes[0], 0xF3);
    EXPECT_EQ(bytes[1], 0x30);
    EXPECT_EQ(target.pixels_held(), 4u);
}

constexpr int kWidth = 128, kHeight = 64;

struct Frames {
    std::vector<std::uint8_t> gray8 = std::vector<std::uint8_t>(kWidth * kHeight);
    std::vector<std::uint8_t> gray4 = std::vector<std::uint8_t>(kWidth / 2 * kHeight);
};

void render_both(const host::LoadedBody& body, const Scene& scene, Frames& frames, int band_rows, bool dither) {
    std::vector<std::uint16_t> depth(kWidth * kHeight);
    std::vector<ScreenVertex> screen(body.vertex_count());
    std::vector<std::uint16_t> intensities(body.vertex_count());
    Gray8Target gray8{frames.gray8, depth, kWidth, kHeight, kEveryRow, 0};  // on black, as the nibbles below
    gray8.clear();
    ASSERT_EQ(render(body.body(), scene, {screen, intensities}, gray8), Status::ok);
    if (band_rows == 0) {
        Gray4Target gray4{frames.gray4, depth, kWidth, kHeight, kEveryRow, 0, dither};
        gray4.clear();
        ASSERT_EQ(render(body.body(), scene, {screen, intensities}, gray4), Status::ok);
        return;
    }
    std::vector<std::uint8_t> band_bytes(static_cast<std::size_t>(kWidth / 2 * band_rows));
    std::vector<std::uint32_t> bins(band_bin_entries(body.body().triangles.size(), kHeight, band_rows));
    Gray4Target band{band_bytes, depth, kWidth, kHeight, kEveryRow, 0, dither};
    const auto copy = [](void* context, const Gray4Target& b) {
        auto& out = *static_cast<std::vector<std::uint8_t>*>(context);
        const std::size_t first = static_cast<std::size_t>(b.band.begin) * kWidth / 2;
        const std::size_t count = static_cast<std::size_t>(b.band.end - b.band.begin) * kWidth / 2;
        for (std::size_t i = 0; i < count; ++i) out[first + i] = b.bytes[i];
        return Status::ok;
    };
    RenderStats stats;
    ASSERT_EQ(render_bands(body.body(), scene, {screen, intensities, {}, bins}, band, band_rows, {&frames.gray4, copy},
                           stats),
              Status::ok);
}

int nibble(const std::vector<std::uint8_t>& gray4, std::size_t i) {
    return i % 2 == 0 ? gray4[i / 2] >> 4 : gray4[i / 2] & 0x0F;
}

Scene teddy_scene() {
    Scene scene;
    scene.camera.eye = {0_q16, 0.6_q16, 3_q16};
    scene.camera.projection = Projection::lab_window(1.1_q16);
    return scene;
}

TEST(Gray4, FramesAreTheNibblesOfTheGreyFrameWholeAndInBands) {
    host::LoadedBody body;
    ASSERT_NO_FATAL_FAILURE(test::load_body("fer/teddy.obj", body));
    for (const int band_rows : {0, 5}) {  // 5 does not divide 64
        Frames nearest, dithered;
        ASSERT_NO_FATAL_FAILURE(render_both(body, teddy_scene(), nearest, band_rows, false));
        ASSERT_NO_FATAL_FAILURE(render_both(body, teddy_scene(), dithered, band_rows, true));
        int lit = 0, dither_differs = 0;
        for (std::size_t i = 0; i < nearest.gray8.size(); ++i) {
            const std::uint8_t level = nearest.gray8[i];
            const std::size_t x = i % kWidth, y = i / kWidth;
            ASSERT_EQ(nibble(nearest.gray4, i), gray4_nearest(level)) << band_rows << ": pixel " << x << "," << y;
            ASSERT_EQ(nibble(dithered.gray4, i), gray4_dithered(level, kBayer4[y % 4][x % 4]))
                << band_rows << ": pixel " << x << "," << y;
            lit += level != 0 ? 1 : 0;
            dither_differs += nibble(dithered.gray4, i) != nibble(nearest.gray4, i) ? 1 : 0;
        }
        EXPECT_GT(lit, 1500);            // the teddy: 1807 of the 8192 pixels
        EXPECT_GT(dither_differs, 300);  // and the dither shows in its shading (487)
    }
}

}  // namespace
}  // namespace fxr
