// Wireframe lines: Bresenham pixels, symmetry, and clipping to the frame.
#include <gtest/gtest.h>

#include <set>
#include <utility>
#include <vector>

#include <fxr/detail/line.hpp>

namespace fxr {
namespace {
using namespace fxr::detail;  // the core's internals under test

struct PixelSet {
    int width, height;
    std::vector<int> writes;
    PixelSet(int w, int h) : width(w), height(h), writes(static_cast<std::size_t>(w * h)) {}
    void put(std::size_t i, std::uint8_t) {
        ASSERT_LT(i, writes.size());
        ++writes[i];
    }
    std::set<std::pair<int, int>> pixels() const {
        std::set<std::pair<int, int>> out;
        for (std::size_t i = 0; i < writes.size(); ++i) {
            if (writes[i] != 0) out.insert({static_cast<int>(i) % width, static_cast<int>(i) / width});
        }
        return out;
    }
};

// Pixel (x, y) as a screen point (kSubpixelBits fractional bits) at its centre.
constexpr std::int32_t c(int v) { return (v << kSubpixelBits) + (1 << (kSubpixelBits - 1)); }

TEST(Line, HorizontalVerticalAndDiagonal) {
    PixelSet t(10, 10);
    draw_line(t, c(1), c(2), c(6), c(2), 255);
    draw_line(t, c(8), c(1), c(8), c(4), 255);
    draw_line(t, c(0), c(9), c(3), c(6), 255);
    const std::set<std::pair<int, int>> expected{{1, 2}, {2, 2}, {3, 2}, {4, 2}, {5, 2}, {6, 2}, {8, 1},
                                                 {8, 2}, {8, 3}, {8, 4}, {0, 9}, {1, 8}, {2, 7}, {3, 6}};
    EXPECT_EQ(t.pixels(), expected);
}

TEST(Line, ShallowSlopeTakesOnePixelPerColumn) {
    // From (0,0) to (8,2): Bresenham steps y twice, at the midpoints x = 2 and x = 6.
    PixelSet t(10, 4);
    draw_line(t, c(0), c(0), c(8), c(2), 255);
    const std::set<std::pair<int, int>> expected{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 1},
                                                 {5, 1}, {6, 2}, {7, 2}, {8, 2}};
    EXPECT_EQ(t.pixels(), expected);
}

TEST(Line, BothDirectionsGiveTheSamePixels) {
    for (int k = 0; k < 40; ++k) {
        PixelSet forward(32, 32), backward(32, 32);
        const int x0 = (k * 7) % 32, y0 = (k * 13) % 32, x1 = (k * 29 + 5) % 32, y1 = (k * 3 + 11) % 32;
        draw_line(forward, c(x0), c(y0), c(x1), c(y1), 255);
        draw_line(backward, c(x1), c(y1), c(x0), c(y0), 255);
        EXPECT_EQ(forward.pixels(), backward.pixels()) << k;
    }
}

TEST(Line, ClippedLinesStayInsideAndKeepTheirCourse) {
    // A horizontal line through the frame from far outside: exactly the row inside.
    PixelSet t(20, 10);
    draw_line(t, c(-5000), c(4), c(9000), c(4), 255);
    for (int x = 0; x < 20; ++x) EXPECT_EQ(t.writes[static_cast<std::size_t>(4 * 20 + x)], 1) << x;
    EXPECT_EQ(t.pixels().size(), 20u);
    // A diagonal entering at the top-left corner region: pixels on y = x only.
    PixelSet d(20, 10);
    draw_line(d, c(-100), c(-100), c(100), c(100), 255);
    for (const auto& [x, y] : d.pixels()) EXPECT_EQ(x, y);
    EXPECT_EQ(d.pixels().size(), 10u);
}

// Clipping changes no pixel: in a small frame, a line draws exactly the pixels of the same line in
// a frame big enough to hold it whole, minus those outside the small one.
TEST(Line, ClippingKeepsExactlyThePixelsOfTheWholeLine) {
    std::uint32_t seed = 2024;
    const auto next = [&seed](int range) {
        seed = seed * 1664525u + 1013904223u;
        return static_cast<int>((seed >> 8) % static_cast<std::uint32_t>(range)) - range / 2;
    };
    for (int k = 0; k < 3000; ++k) {
        const int x0 = next(120), y0 = next(120), x1 = next(120), y1 = next(120);
        PixelSet whole(256, 256), clipped(24, 16);
        draw_line_px(whole, x0 + 128, y0 + 128, x1 + 128, y1 + 128, 255);
        draw_line_px(clipped, x0, y0, x1, y1, 255);
        std::set<std::pair<int, int>> expected;
        for (const auto& [x, y] : whole.pixels()) {
            if (x - 128 >= 0 && x - 128 < 24 && y - 128 >= 0 && y - 128 < 16) expected.insert({x - 128, y - 128});
        }
        ASSERT_EQ(clipped.pixels(), expected) << x0 << "," << y0 << " -> " << x1 << "," << y1;
    }
}

TEST(Line, LinesOutsideTheFrameDrawNothing) {
    PixelSet t(20, 10);
    draw_line(t, c(-50), c(3), c(-1), c(8), 255);
    draw_line(t, c(25), c(-40), c(60), c(40), 255);
    draw_line(t, c(-30), c(5), c(5), c(-30), 255);  // passes the corner outside: x + y = -25
    EXPECT_TRUE(t.pixels().empty());
}

}  // namespace
}  // namespace fxr
