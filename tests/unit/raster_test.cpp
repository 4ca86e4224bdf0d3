// Triangle filling: coverage by the top-left rule, shared edges, interpolation and the depth test.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

#include <fxr/detail/raster.hpp>

namespace fxr {
namespace {
using namespace fxr::detail;  // the core's internals under test

// Counts the writes per pixel and keeps the last level; every depth test passes.
struct CountingTarget {
    int width, height;
    std::vector<int> writes;
    std::vector<int> levels;
    CountingTarget(int w, int h)
        : width(w), height(h), writes(static_cast<std::size_t>(w * h)), levels(writes.size(), -1) {}
    bool depth_closer(std::size_t, std::uint16_t) { return true; }
    void put(std::size_t i, std::uint8_t level) {
        ++writes[i];
        levels[i] = level;
    }
    int at(int x, int y) const { return writes[static_cast<std::size_t>(y * width + x)]; }
    int total() const {
        int n = 0;
        for (int w : writes) n += w;
        return n;
    }
};

constexpr double kSub = 1 << kSubpixelBits;  // screen units per pixel

RasterVertex px(double x, double y, std::int32_t intensity_q22 = 0) {
    return {static_cast<std::int32_t>(std::lround(x * kSub)), static_cast<std::int32_t>(std::lround(y * kSub)), 0,
            intensity_q22};
}

TEST(Raster, SignedAreaIsPositiveForCounterClockwiseOnScreen) {
    // On the screen (y down) going right, then up, is counter-clockwise as the viewer sees it.
    EXPECT_GT(signed_area2(px(0, 0), px(1, 0), px(0, -1)), 0);
    EXPECT_LT(signed_area2(px(0, 0), px(0, -1), px(1, 0)), 0);
    EXPECT_EQ(signed_area2(px(0, 0), px(1, 1), px(2, 2)), 0);
}

// The M0+'s form (32-bit products where the corner offsets fit 16 bits) is the 64-bit one: at the
// ends of the short range, just past them, and at random offsets up to the guard band's 2^23.
TEST(Raster, SignedAreaInWordsIsTheWideOne) {
    struct Corner {
        std::int32_t x_q8, y_q8;
    };
    const auto wide = [](const Corner& a, const Corner& b, const Corner& c) {
        return std::int64_t{c.x_q8 - a.x_q8} * (b.y_q8 - a.y_q8) - std::int64_t{c.y_q8 - a.y_q8} * (b.x_q8 - a.x_q8);
    };
    const std::int32_t edges[] = {-(1 << 15) - 1, -(1 << 15), -(1 << 15) + 1, -1, 0, 1, (1 << 15) - 1, 1 << 15};
    for (const std::int32_t x1 : edges) {
        for (const std::int32_t y1 : edges) {
            for (const std::int32_t x2 : edges) {
                for (const std::int32_t y2 : edges) {
                    const Corner a{1000, -700}, b{1000 + x1, -700 + y1}, c{1000 + x2, -700 + y2};
                    ASSERT_EQ(signed_area2_words(a, b, c), wide(a, b, c)) << x1 << " " << y1 << " " << x2 << " " << y2;
                }
            }
        }
    }
    std::mt19937 random(2);
    for (int i = 0; i < 200000; ++i) {
        const std::int32_t range = i % 2 == 0 ? 1 << 16 : 1 << 24;
        const auto coordinate = [&] {
            return static_cast<std::int32_t>(random() % static_cast<std::uint32_t>(range)) - range / 2;
        };
        const Corner a{coordinate(), coordinate()}, b{coordinate(), coordinate()}, c{coordinate(), coordinate()};
        ASSERT_EQ(signed_area2_words(a, b, c), wide(a, b, c));
    }
}

TEST(Raster, PixelAlignedSquareOfTwoTrianglesCoversEachPixelOnce) {
    // Square [2,12) x [3,8): pixel centres 2.5..11.5 and 3.5..7.5, 10 x 5 pixels.
    CountingTarget t(16, 16);
    fill_triangle(t, px(2, 8), px(12, 8), px(12, 3), FlatShader{1});
    fill_triangle(t, px(2, 8), px(12, 3), px(2, 3), FlatShader{1});
    for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 16; ++x) {
            const bool inside = x >= 2 && x < 12 && y >= 3 && y < 8;
            EXPECT_EQ(t.at(x, y), inside ? 1 : 0) << x << "," << y;
        }
    }
}

TEST(Raster, TopLeftRuleOwnsCentresOnTopAndLeftEdgesOnly) {
    // A triangle whose edges pass exactly through pixel centres: top edge y = 2.5 (owned), left
    // edge x = 1.5 (owned), and the diagonal from (1.5, 6.5) to (5.5, 2.5) (a right edge, not owned).
    CountingTarget t(8, 8);
    fill_triangle(t, px(1.5, 2.5), px(1.5, 6.5), px(5.5, 2.5), FlatShader{1});
    // Row y=2 (centre 2.5): x = 1..4 lie on the top edge; x = 5 is the corner on the diagonal.
    for (int x = 1; x <= 4; ++x) EXPECT_EQ(t.at(x, 2), 1) << x;
    EXPECT_EQ(t.at(5, 2), 0);
    // Row y=4 (centre 4.5): the diagonal passes x = 3.5, so x = 1, 2 only.
    EXPECT_EQ(t.at(1, 4), 1);
    EXPECT_EQ(t.at(2, 4), 1);
    EXPECT_EQ(t.at(3, 4), 0);
    // Row y=6: only the corner (1.5, 6.5), on the diagonal: not owned.
    EXPECT_EQ(t.at(1, 6), 0);
    EXPECT_EQ(t.total(), 4 + 3 + 2 + 1);
}

TEST(Raster, DegenerateAndBackwardTrianglesDrawNothing) {
    CountingTarget t(8, 8);
    fill_triangle(t, px(1, 1), px(4, 4), px(7, 7), FlatShader{1});  // collinear
    fill_triangle(t, px(1, 1), px(1, 1), px(7, 2), FlatShader{1});  // repeated corner
    fill_triangle(t, px(1, 1), px(7, 1), px(1, 7), FlatShader{1});  // clockwise on the screen
    EXPECT_EQ(t.total(), 0);
}

// A convex polygon cut into a fan around an inner point, corners at sub-pixel positions: the fan's
// triangles share edges, and every pixel must be written exactly as often as the polygon covers it.
TEST(Raster, FanWithSharedEdgesHasNoGapsAndNoDoubleWrites) {
    const int size = 64;
    for (int trial = 0; trial < 50; ++trial) {
        CountingTarget t(size, size);
        const double cx = 32 + 0.37 * trial / 50, cy = 31.7 - 0.21 * trial / 50;
        const int corners = 5 + trial % 13;
        std::vector<RasterVertex> ring;
        for (int k = 0; k < corners; ++k) {
            const double a = -2 * M_PI * k / corners + 0.1 * trial;  // decreasing angle, y down: counter-clockwise
            ring.push_back(px(cx + 27 * std::cos(a), cy + 25 * std::sin(a)));
        }
        const RasterVertex centre = px(cx + 0.3, cy - 0.45);
        for (int k = 0; k < corners; ++k) {
            const RasterVertex& a = ring[static_cast<std::size_t>(k)];
            const RasterVertex& b = ring[static_cast<std::size_t>((k + 1) % corners)];
            ASSERT_GT(signed_area2(centre, a, b), 0);
            fill_triangle(t, centre, a, b, FlatShader{1});
        }
        // Pixel centres strictly inside the polygon (by a margin) are covered exactly once.
        for (int y = 0; y < size; ++y) {
            for (int x = 0; x < size; ++x) {
                ASSERT_LE(t.at(x, y), 1) << trial << ": " << x << "," << y;
                bool inside = true;
                for (int k = 0; k < corners; ++k) {
                    const RasterVertex& a = ring[static_cast<std::size_t>(k)];
                    const RasterVertex& b = ring[static_cast<std::size_t>((k + 1) % corners)];
                    const double ex = (b.x_q8 - a.x_q8) / kSub, ey = (b.y_q8 - a.y_q8) / kSub;
                    const double cross = (x + 0.5 - a.x_q8 / kSub) * ey - (y + 0.5 - a.y_q8 / kSub) * ex;
                    if (cross > -0.01 * std::hypot(ex, ey)) inside = false;
                }
                if (inside) {
                    ASSERT_EQ(t.at(x, y), 1) << trial << ": " << x << "," << y;
                }
            }
        }
    }
}

TEST(Raster, ClipsToTheFrameWithoutWrapping) {
    // A triangle far larger than the frame, corners near the guard band: every pixel once.
    CountingTarget t(40, 30);
    fill_triangle(t, px(-16000, -16000), px(-16000, 16000), px(16000, 0), FlatShader{1});
    for (int w : t.writes) ASSERT_EQ(w, 1);
}

TEST(Raster, GouraudInterpolatesLinearly) {
    // Intensity 0 at (0,0) and 200 at x = 64 along a right triangle; level grows by 200/64 per pixel.
    CountingTarget t(64, 64);
    const std::int32_t full = 200 << 22;
    fill_triangle(t, px(0, 0), px(0, 64), px(64, 0, full), GouraudShader{});
    for (int x = 0; x < 60; x += 7) {
        const double expected = 200.0 * (x + 0.5) / 64;
        EXPECT_NEAR(t.levels[static_cast<std::size_t>(2 * 64 + x)], expected, 0.51) << x;
    }
}

TEST(Raster, ConstantCornersGiveConstantShade) {
    CountingTarget t(64, 64);
    const std::int32_t level = 97 << 22;
    fill_triangle(t, px(3.3, 60.1, level), px(61.2, 50.7, level), px(20.9, 1.4, level), GouraudShader{});
    int drawn = 0;
    for (std::size_t i = 0; i < t.levels.size(); ++i) {
        if (t.writes[i] == 0) continue;
        ++drawn;
        ASSERT_EQ(t.levels[i], 97);
    }
    EXPECT_GT(drawn, 1000);
}

// A real depth buffer: the nearer of two overlapping triangles wins whatever the drawing order.
struct DepthTarget {
    int width = 16, height = 16;
    std::vector<std::uint16_t> depth = std::vector<std::uint16_t>(256, 0xFFFF);
    std::vector<int> levels = std::vector<int>(256, 0);
    bool depth_closer(std::size_t i, std::uint16_t d) {
        if (d >= depth[i]) return false;
        depth[i] = d;
        return true;
    }
    void put(std::size_t i, std::uint8_t level) { levels[i] = level; }
};

TEST(Raster, DepthTestKeepsTheNearerSurface) {
    for (bool near_first : {true, false}) {
        DepthTarget t;
        RasterVertex a = px(0, 16), b = px(16, 16), c = px(8, 0);
        const auto draw = [&](std::int32_t depth_q30, std::uint8_t level) {
            a.depth_q30 = b.depth_q30 = c.depth_q30 = depth_q30;
            fill_triangle(t, a, b, c, FlatShader{level});
        };
        if (near_first) {
            draw(1 << 28, 1);
            draw(1 << 29, 2);
        } else {
            draw(1 << 29, 2);
            draw(1 << 28, 1);
        }
        EXPECT_EQ(t.levels[8 * 16 + 8], 1);
        EXPECT_EQ(t.depth[8 * 16 + 8], (1 << 28) >> 14);
    }
}

TEST(Raster, DepthIsInterpolatedAcrossTheTriangle) {
    DepthTarget t;
    RasterVertex a = px(0, 0), b = px(0, 16), c = px(16, 0);
    a.depth_q30 = 0;
    b.depth_q30 = 0;
    c.depth_q30 = 1 << 30;  // depth grows with x: at pixel centre x + 0.5, (x + 0.5) / 16
    fill_triangle(t, a, b, c, FlatShader{1});
    for (int x = 0; x < 7; ++x) {
        const double expected = (x + 0.5) / 16 * 65536;
        EXPECT_NEAR(t.depth[static_cast<std::size_t>(16 * 4 + x)], expected, 1.0) << x;
    }
}

// The rows' spans come from DDAs that carry each edge's crossing down the rows; they must give
// exactly the pixels whose centres pass the three edge functions (the top-left rule included),
// for random triangles of every size, on and off the frame, and in any band of rows.
struct BandCounting : CountingTarget {
    RowRange band;
    BandCounting(int w, int h, RowRange rows) : CountingTarget(w, rows.end - rows.begin), band(rows) { height = h; }
};

// The edge functions' verdict on pixel (x, y): inside triangle a b c where all three are
// non-negative (the top-left rule is in their bias).
bool covers(const RasterVertex& a, const RasterVertex& b, const RasterVertex& c, int x, int y) {
    return (detail::edge_at(b, c, x, y) | detail::edge_at(c, a, x, y) | detail::edge_at(a, b, x, y)) >= 0;
}

TEST(Raster, SpansAreExactlyTheEdgeFunctionTest) {
    std::mt19937 random(11);
    const int width = 48, height = 40;
    for (int trial = 0; trial < 4000; ++trial) {
        const int scale = trial % 4 == 0 ? 1 << 22 : (trial % 4 == 1 ? 256 * 60 : (trial % 4 == 2 ? 256 * 8 : 256 * 2));
        std::uniform_int_distribution<int> coordinate(-scale / 2, scale / 2 + width * 256);
        RasterVertex a{coordinate(random), coordinate(random), 1 << 20, 0};
        RasterVertex b{coordinate(random), coordinate(random), 1 << 20, 0};
        RasterVertex c{coordinate(random), coordinate(random), 1 << 20, 0};
        if (trial % 7 == 0) b.y_q8 = a.y_q8;                                   // a horizontal edge
        if (trial % 11 == 0) c.y_q8 = (c.y_q8 & ~255) + 128, a.y_q8 = c.y_q8;  // on pixel centres
        if (signed_area2(a, b, c) < 0) std::swap(b, c);
        if (signed_area2(a, b, c) <= 0) continue;
        std::uniform_int_distribution<int> row(0, height - 1);
        const int first = trial % 3 == 0 ? 0 : row(random);
        const int last = trial % 3 == 0 ? height - 1 : first + row(random) % (height - first);
        const RowRange rows{first, last + 1};
        BandCounting t(width, height, rows);
        fill_triangle(t, a, b, c, FlatShader{1});
        for (int y = rows.begin; y < rows.end; ++y) {
            for (int x = 0; x < width; ++x) {
                const bool inside = covers(a, b, c, x, y);
                ASSERT_EQ(t.at(x, y - rows.begin), inside ? 1 : 0) << trial << ": " << x << "," << y;
            }
        }
    }
}

// The case of the row walk a triangle takes: its middle corner (in y) after the top one or before
// it, going round, and whether that corner is level with a row's pixel centres.
struct RowCase {
    bool middle_after_top;
    bool middle_level_with_a_row;
};
RowCase row_case(const RasterVertex v[3]) {
    const int top =
        v[1].y_q8 < v[0].y_q8 && v[1].y_q8 <= v[2].y_q8 ? 1 : (v[2].y_q8 < v[0].y_q8 && v[2].y_q8 < v[1].y_q8 ? 2 : 0);
    const bool after = v[(top + 1) % 3].y_q8 <= v[(top + 2) % 3].y_q8;
    const std::int32_t middle_y = after ? v[(top + 1) % 3].y_q8 : v[(top + 2) % 3].y_q8;
    return {after, (middle_y & 255) == 128};
}

// Every case of the row walk (the middle corner after the top one or before it, a row level with
// it, horizontal edges, slivers whose attributes are evaluated exactly per row, clipping by the
// frame and by bands) against the three edge functions, and the depth written at each covered
// pixel against the plane through the corners (rounded down to Q0.16; slivers, where a fraction
// of a pixel spans the whole range, are checked for coverage only).
struct DepthRecording : BandCounting {
    std::vector<int> depth;
    DepthRecording(int w, int h, RowRange rows) : BandCounting(w, h, rows), depth(writes.size(), -1) {}
    bool depth_closer(std::size_t i, std::uint16_t d) {
        depth[i] = d;
        return true;
    }
};

TEST(Raster, EveryRowCaseIsExactAndInterpolatesDepth) {
    std::mt19937 random(23);
    const int width = 40, height = 32;
    std::uniform_int_distribution<std::int32_t> depth_q30(kDepthMarginQ30, (1 << 30) - kDepthMarginQ30);
    int slivers = 0, level_rows = 0, middle_after_top = 0, middle_before_top = 0;
    for (int trial = 0; trial < 6000; ++trial) {
        const int scale = trial % 3 == 0 ? 256 * 50 : (trial % 3 == 1 ? 256 * 6 : 256 * 2);
        std::uniform_int_distribution<int> coordinate(-scale / 4, width * 256 + scale / 4);
        std::uniform_int_distribution<int> offset(-scale, scale);
        RasterVertex v[3];
        const int cx = coordinate(random), cy = coordinate(random);
        for (RasterVertex& c : v) c = {cx + offset(random), cy + offset(random), depth_q30(random), {}};
        if (trial % 5 == 0) v[1].y_q8 = (v[1].y_q8 & ~255) + 128;  // corner 1 level with a row
        if (trial % 9 == 0) v[2].y_q8 = v[0].y_q8;                 // a horizontal edge
        if (trial % 13 == 0)
            v[2] = {v[0].x_q8 + (v[1].x_q8 - v[0].x_q8) / 64 + 1,
                    v[0].y_q8 + (v[1].y_q8 - v[0].y_q8) / 64,
                    depth_q30(random),
                    {}};  // nearly on the edge v0 v1: a sliver
        if (signed_area2(v[0], v[1], v[2]) < 0) std::swap(v[1], v[2]);
        const std::int64_t area2 = signed_area2(v[0], v[1], v[2]);
        if (area2 <= 0) continue;
        // The plane depth(x, y) = d0 + gx (x - x0) + gy (y - y0), pixels and Q30.
        const double ax = v[1].x_q8 - v[0].x_q8, ay = v[1].y_q8 - v[0].y_q8, bx = v[2].x_q8 - v[0].x_q8,
                     by = v[2].y_q8 - v[0].y_q8;
        const double da = v[1].depth_q30 - v[0].depth_q30, db = v[2].depth_q30 - v[0].depth_q30;
        const double det = ax * by - ay * bx;
        const double gx = (da * by - db * ay) / det * kSub, gy = (db * ax - da * bx) / det * kSub;
        const bool sliver = std::abs(gx) >= std::ldexp(1.0, 31) || std::abs(gy) >= std::ldexp(1.0, 31);
        slivers += sliver ? 1 : 0;
        const RowCase row_walk = row_case(v);
        (row_walk.middle_after_top ? middle_after_top : middle_before_top) += 1;
        level_rows += row_walk.middle_level_with_a_row ? 1 : 0;

        std::uniform_int_distribution<int> row(0, height - 1);
        const int first = trial % 4 == 0 ? row(random) : 0;
        const RowRange rows{first, trial % 4 == 0 ? first + 1 + row(random) % (height - first) : height};
        DepthRecording t(width, height, rows);
        fill_triangle(t, v[0], v[1], v[2], FlatShader{1});
        for (int y = rows.begin; y < rows.end; ++y) {
            for (int x = 0; x < width; ++x) {
                const bool inside = covers(v[0], v[1], v[2], x, y);
                const std::size_t i = static_cast<std::size_t>((y - rows.begin) * width + x);
                ASSERT_EQ(t.writes[i], inside ? 1 : 0) << trial << ": " << x << "," << y;
                if (!inside || sliver) continue;
                const double plane_q30 = v[0].depth_q30 + gx * (x + 0.5 - v[0].x_q8 / kSub) +
                                         gy * (y + 0.5 - v[0].y_q8 / kSub);
                // depth16_of truncates: the plane's value rounded down, give or take the gradients'
                // rounding and, where the weights are the edge functions (small triangles), their
                // top-left bias of 1: (|da| + |db|) / area2 in Q30.
                const double plane_q16 = plane_q30 / (1 << 14);
                const double slack = 0.05 + (std::abs(da) + std::abs(db)) / static_cast<double>(area2) / (1 << 14);
                ASSERT_GE(t.depth[i], plane_q16 - 1 - slack) << trial << ": " << x << "," << y;
                ASSERT_LE(t.depth[i], plane_q16 + slack) << trial << ": " << x << "," << y;
            }
        }
    }
    // Each case was met (the counts depend only on the seed).
    EXPECT_GT(slivers, 20);
    EXPECT_GT(level_rows, 100);
    EXPECT_GT(middle_after_top, 1000);
    EXPECT_GT(middle_before_top, 1000);
}

// Slivers of area2 1 (2^-16 pixel^2: a third corner on the lattice point next to the edge's line)
// along edges of up to 200 pixels, with the depth across its whole range between the corners: a
// gradient that saturates the accumulator (2^62 a pixel). The pipeline fuzzer found main's span
// step of such a sliver overflowing (a signed product in 64 bits; UBSan aborts the test build).
// Coverage by the edge functions (a sliver this thin rarely holds a pixel centre), and every depth
// written within the corners' range give or take one step.
TEST(Raster, SteepestSliversStayInTheirFormats) {
    std::mt19937 random(62);
    const int width = 220, height = 220;
    std::uniform_int_distribution<int> corner(10 * 256, 200 * 256), extent(-190 * 256, 190 * 256);
    // x, y with a x + b y = gcd(a, b) (extended Euclid).
    const auto bezout = [](std::int64_t a, std::int64_t b) {
        std::int64_t x0 = 1, y0 = 0, x1 = 0, y1 = 1;
        while (b != 0) {
            const std::int64_t q = a / b;
            std::tie(a, b) = std::make_pair(b, a - q * b);
            std::tie(x0, x1) = std::make_pair(x1, x0 - q * x1);
            std::tie(y0, y1) = std::make_pair(y1, y0 - q * y1);
        }
        return std::make_tuple(a, x0, y0);
    };
    int slivers = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const std::int32_t x0 = corner(random) / 2, y0 = corner(random) / 2, dx = extent(random) / 2,
                           dy = extent(random) / 2;
        const auto [g, p, q] = bezout(dx, dy);  // dx p + dy q = g
        if (g != 1 && g != -1) continue;
        // (c, d) = (-q, p) g: dx d - dy c = 1, moved along the line to near its middle.
        std::int64_t c = -q * g, d = p * g;
        const std::int64_t k = dx != 0 ? (dx / 2 - c) / dx : (dy / 2 - d) / dy;
        c += k * dx, d += k * dy;
        RasterVertex v[3] = {{x0, y0, kDepthMarginQ30, {}},
                             {x0 + dx, y0 + dy, (1 << 30) - kDepthMarginQ30, {}},
                             {static_cast<std::int32_t>(x0 + c),
                              static_cast<std::int32_t>(y0 + d),
                              trial % 3 == 0 ? kDepthMarginQ30 : (1 << 30) - kDepthMarginQ30,
                              {}}};
        if (signed_area2(v[0], v[1], v[2]) < 0) std::swap(v[1], v[2]);
        ASSERT_EQ(signed_area2(v[0], v[1], v[2]), 1) << trial;
        ++slivers;
        DepthRecording t(width, height, {0, height});
        fill_triangle(t, v[0], v[1], v[2], FlatShader{1});
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                const bool inside = covers(v[0], v[1], v[2], x, y);
                const std::size_t i = static_cast<std::size_t>(y * width + x);
                ASSERT_EQ(t.writes[i], inside ? 1 : 0) << trial << ": " << x << "," << y;
                if (!inside) continue;
                ASSERT_GE(t.depth[i] + 1, kDepthMarginQ30 >> 14) << trial;
                ASSERT_LE(t.depth[i], (((1 << 30) - kDepthMarginQ30) >> 14) + 1) << trial;
            }
        }
    }
    EXPECT_GT(slivers, 100);
}

// Medium triangles (boxes of at most kMediumBoxSide pixels inside the frame's columns): with each
// row's bounds by division (the M3 and up, x86) and by the DDA (the M0+), the same pixels as the
// three edge functions, in bands too, and the same depths.
struct Medium {
    detail::PixelBox box;
    detail::Pixel reference;
};
// The box and the reference pixel as fill_triangle makes them, for a triangle inside the frame.
Medium medium_box(const RasterVertex v[3], RowRange rows) {
    const auto min3 = [](std::int32_t a, std::int32_t b, std::int32_t c) { return std::min(a, std::min(b, c)); };
    const auto max3 = [](std::int32_t a, std::int32_t b, std::int32_t c) { return std::max(a, std::max(b, c)); };
    detail::PixelBox box{detail::first_pixel(min3(v[0].x_q8, v[1].x_q8, v[2].x_q8)),
                         detail::first_pixel(max3(v[0].x_q8, v[1].x_q8, v[2].x_q8) + 1),
                         detail::first_pixel(min3(v[0].y_q8, v[1].y_q8, v[2].y_q8)),
                         detail::first_pixel(max3(v[0].y_q8, v[1].y_q8, v[2].y_q8) + 1)};
    const detail::Pixel reference{box.x_begin, std::max(box.y_begin, 0)};
    box.y_begin = std::max(box.y_begin, rows.begin);
    box.y_end = std::min(box.y_end, rows.end);
    return {box, reference};
}

// Whether a triangle of `area2` whose box is `box` is medium: fill_triangle's medium path takes it.
bool is_medium(std::int64_t area2, const detail::PixelBox& box) {
    return area2 >= detail::kMediumMinArea2 && box.x_end - box.x_begin <= detail::kMediumBoxSide &&
           box.y_end - box.y_begin <= detail::kMediumBoxSide;
}

// Random triangles for the medium-triangle tests in a kMediumFrame x kMediumFrame frame: the
// corners within 40 pixels of a point in [8, 72)^2, clamped into the frame, each corner's depth and
// attributes set by depth_and_attributes(corner) after its position is drawn.
constexpr int kMediumFrame = 80;
struct MediumCorners {
    std::uniform_int_distribution<int> centre{8 * 256, 72 * 256}, offset{-40 * 256, 40 * 256};
    template <typename DepthAndAttributes>
    void draw(std::mt19937& random, RasterVertex (&v)[3], DepthAndAttributes depth_and_attributes) {
        const int cx = centre(random), cy = centre(random);
        for (RasterVertex& c : v) {
            const int x = std::clamp(cx + offset(random), 0, kMediumFrame * 256 - 1);
            const int y = std::clamp(cy + offset(random), 0, kMediumFrame * 256 - 1);
            c = {x, y, 0, {}};
            depth_and_attributes(c);
        }
    }
};

TEST(Raster, MediumTrianglesByDivisionAndBySteppingAreExact) {
    std::mt19937 random(64);
    const int width = kMediumFrame, height = kMediumFrame;
    std::uniform_int_distribution<std::int32_t> depth_q30(kDepthMarginQ30, (1 << 30) - kDepthMarginQ30);
    MediumCorners corners;
    int filled = 0, level_rows = 0, horizontal = 0, middle_after_top = 0, middle_before_top = 0;
    for (int trial = 0; trial < 4000; ++trial) {
        RasterVertex v[3];
        corners.draw(random, v, [&](RasterVertex& c) { c.depth_q30 = depth_q30(random); });
        if (trial % 5 == 0) v[1].y_q8 = (v[1].y_q8 & ~255) + 128;  // corner 1 level with a row
        if (trial % 7 == 0) v[2].y_q8 = v[0].y_q8;                 // a horizontal edge
        if (signed_area2(v[0], v[1], v[2]) < 0) std::swap(v[1], v[2]);
        const std::int64_t area2 = signed_area2(v[0], v[1], v[2]);
        std::uniform_int_distribution<int> row(0, height - 1);
        const int first = trial % 3 == 0 ? row(random) : 0;
        const RowRange rows{first, trial % 3 == 0 ? first + 1 + row(random) % (height - first) : height};
        const Medium m = medium_box(v, rows);
        const detail::PixelBox whole = medium_box(v, {0, height}).box;
        if (!is_medium(area2, whole) || m.box.y_begin >= m.box.y_end) continue;
        DepthRecording by_division(width, height, rows), by_stepping(width, height, rows);
        const bool fits = detail::fill_medium_triangle<true>(by_division, v[0], v[1], v[2], FlatShader{1},
                                                             static_cast<std::uint32_t>(area2), m.box, m.reference,
                                                             rows.begin);
        ASSERT_EQ(
            detail::fill_medium_triangle<false>(by_stepping, v[0], v[1], v[2], FlatShader{1},
                                                static_cast<std::uint32_t>(area2), m.box, m.reference, rows.begin),
            fits)
            << trial;
        if (!fits) continue;  // a sliver: its gradients pass 2^31, fill_large_triangle takes it
        ++filled;
        const RowCase row_walk = row_case(v);
        (row_walk.middle_after_top ? middle_after_top : middle_before_top) += 1;
        level_rows += row_walk.middle_level_with_a_row ? 1 : 0;
        horizontal += v[0].y_q8 == v[1].y_q8 || v[1].y_q8 == v[2].y_q8 || v[2].y_q8 == v[0].y_q8 ? 1 : 0;
        for (int y = rows.begin; y < rows.end; ++y) {
            for (int x = 0; x < width; ++x) {
                const bool inside = covers(v[0], v[1], v[2], x, y);
                const std::size_t i = static_cast<std::size_t>((y - rows.begin) * width + x);
                ASSERT_EQ(by_division.writes[i], inside ? 1 : 0) << trial << ": " << x << "," << y;
                ASSERT_EQ(by_stepping.writes[i], inside ? 1 : 0) << trial << ": " << x << "," << y;
                ASSERT_EQ(by_division.depth[i], by_stepping.depth[i]) << trial << ": " << x << "," << y;
            }
        }
    }
    EXPECT_GT(filled, 1500);
    EXPECT_GT(level_rows, 100);
    EXPECT_GT(horizontal, 100);
    EXPECT_GT(middle_after_top, 500);
    EXPECT_GT(middle_before_top, 500);
}

// A medium triangle's attribute at each pixel it covers, against the plane through its corners:
// within MediumPlanes' bound, a gradient error below 2.5 (|d1| + |d2|) 2^-(b + 7) + 1 units a pixel
// times the pixel's distance from the planes' anchor (the top corner, within the box), plus the
// rounding at the reference pixel.
struct ValueRecording : BandCounting {
    std::vector<std::int64_t> value;
    ValueRecording(int w, int h, RowRange rows) : BandCounting(w, h, rows), value(writes.size(), -1) {}
};
struct RecordingShader {
    static constexpr std::size_t kAttributes = 1;
    template <typename Writer>
    void shade(Writer& out, std::size_t index, const std::array<std::int32_t, 1>& a) const {
        out.put(index, 0);
        out.value[index] = a[0];
    }
};

TEST(Raster, MediumPlanesStayWithinTheirErrorBound) {
    std::mt19937 random(65);
    const int width = kMediumFrame, height = kMediumFrame;
    std::uniform_int_distribution<std::int32_t> intensity_q22(0, 255 << 22);
    MediumCorners corners;
    int checked = 0;
    double worst = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        RasterVertex v[3];
        corners.draw(random, v, [&](RasterVertex& c) {
            c.depth_q30 = 1 << 29;
            c.attribute = {intensity_q22(random)};
        });
        if (signed_area2(v[0], v[1], v[2]) < 0) std::swap(v[1], v[2]);
        const std::int64_t area2 = signed_area2(v[0], v[1], v[2]);
        const Medium m = medium_box(v, {0, height});
        if (!is_medium(area2, m.box)) continue;
        ValueRecording t(width, height, {0, height});
        if (!detail::fill_medium_triangle(t, v[0], v[1], v[2], RecordingShader{}, static_cast<std::uint32_t>(area2),
                                          m.box, m.reference, 0))
            continue;
        const double ax = v[1].x_q8 - v[0].x_q8, ay = v[1].y_q8 - v[0].y_q8, bx = v[2].x_q8 - v[0].x_q8,
                     by = v[2].y_q8 - v[0].y_q8;
        const double da = v[1].attribute[0] - v[0].attribute[0], db = v[2].attribute[0] - v[0].attribute[0];
        const double det = ax * by - ay * bx;
        const double gx = (da * by - db * ay) / det * kSub, gy = (db * ax - da * bx) / det * kSub;
        const int bits = static_cast<int>(std::bit_width(static_cast<std::uint64_t>(area2)));
        const double per_pixel = 2.5 * (std::abs(da) + std::abs(db)) / std::ldexp(1.0, bits + 7) + 1;
        for (int y = m.box.y_begin; y < m.box.y_end; ++y) {
            for (int x = m.box.x_begin; x < m.box.x_end; ++x) {
                const std::size_t i = static_cast<std::size_t>(y * width + x);
                if (t.writes[i] == 0) continue;
                const double plane = v[0].attribute[0] + gx * (x + 0.5 - v[0].x_q8 / kSub) +
                                     gy * (y + 0.5 - v[0].y_q8 / kSub);
                double distance = 0;  // in pixels, from the farthest corner (the planes' anchor is one)
                for (const RasterVertex& c : v)
                    distance =
                        std::max(distance, std::abs(x + 0.5 - c.x_q8 / kSub) + std::abs(y + 0.5 - c.y_q8 / kSub));
                const double bound = per_pixel * distance + 1;
                const double error = std::abs(static_cast<double>(t.value[i]) - plane);
                ASSERT_LE(error, bound) << trial << ": " << x << "," << y;
                worst = std::max(worst, error);
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 100000);
    EXPECT_LT(worst, 1 << 12);  // of Q8.22: a thousandth of a level
}

}  // namespace
}  // namespace fxr
