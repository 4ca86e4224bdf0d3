// color.hpp: pack_rgb565 (nearest 5/6/5-bit levels), expand_rgb565 (bit replication) and
// make_palette (entries[I] = RGB565 of surface * I / 255, each channel rounded once).
//
// Expected values by hand, and exhaustively against a double computation: round(c * 31 / 255),
// round(c * I / 255 * 31 / 255) and so on. Ties cannot occur in any of them (c * 31 * 2 and
// c * 63 * 2 are never an odd multiple of 255, nor c * I * 62 or c * I * 126 an odd multiple of
// 255^2, for c, I in 0..255), so std::lround's tie rule does not matter.

#include <fxr/color.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <tuple>

namespace fxr {
namespace {

std::tuple<int, int, int> t(const Rgb888& c) { return {c.r, c.g, c.b}; }

std::uint32_t red5(std::uint16_t p) { return p >> 11; }
std::uint32_t green6(std::uint16_t p) { return (p >> 5) & 0x3Fu; }
std::uint32_t blue5(std::uint16_t p) { return p & 0x1Fu; }

std::uint32_t nearest(double value) { return static_cast<std::uint32_t>(std::lround(value)); }

TEST(PackRgb565, PrimariesWhiteAndBlack) {
    EXPECT_EQ(pack_rgb565({255, 0, 0}), 0xF800);
    EXPECT_EQ(pack_rgb565({0, 255, 0}), 0x07E0);
    EXPECT_EQ(pack_rgb565({0, 0, 255}), 0x001F);
    EXPECT_EQ(pack_rgb565({255, 255, 255}), 0xFFFF);
    EXPECT_EQ(pack_rgb565({0, 0, 0}), 0x0000);
    EXPECT_EQ(pack_rgb565({255, 255, 0}), 0xFFE0);
    EXPECT_EQ(pack_rgb565({0, 255, 255}), 0x07FF);
    EXPECT_EQ(pack_rgb565({255, 0, 255}), 0xF81F);
}

TEST(PackRgb565, MidValuesByHand) {
    // 128: 128 * 31 / 255 = 15.56 -> 16, 128 * 63 / 255 = 31.62 -> 32:
    // 16 << 11 | 32 << 5 | 16 = 0x8000 | 0x0400 | 0x0010.
    EXPECT_EQ(pack_rgb565({128, 128, 128}), 0x8410);
    // (100, 150, 200): 12.16 -> 12, 37.06 -> 37, 24.31 -> 24: 0x6000 | 0x04A0 | 0x0018.
    EXPECT_EQ(pack_rgb565({100, 150, 200}), 0x64B8);
    // 4 * 31 / 255 = 0.486 -> 0 and 5 * 31 / 255 = 0.608 -> 1; 2 * 63 / 255 = 0.494 -> 0 and
    // 3 * 63 / 255 = 0.741 -> 1.
    EXPECT_EQ(pack_rgb565({4, 2, 4}), 0x0000);
    EXPECT_EQ(pack_rgb565({5, 3, 5}), 0x0821);
    // 250 * 31 / 255 = 30.39 -> 30, 251 * 31 / 255 = 30.51 -> 31.
    EXPECT_EQ(red5(pack_rgb565({250, 0, 0})), 30u);
    EXPECT_EQ(red5(pack_rgb565({251, 0, 0})), 31u);
}

TEST(PackRgb565, EveryChannelValueAgainstReference) {
    for (std::uint32_t c = 0; c < 256; ++c) {
        const std::uint8_t v = static_cast<std::uint8_t>(c);
        const std::uint8_t w = static_cast<std::uint8_t>(255 - c);
        const std::uint16_t p = pack_rgb565({v, w, v});
        EXPECT_EQ(red5(p), nearest(c * 31 / 255.0)) << c;
        EXPECT_EQ(green6(p), nearest((255 - c) * 63 / 255.0)) << c;
        EXPECT_EQ(blue5(p), nearest(c * 31 / 255.0)) << c;
        const std::uint16_t g = pack_rgb565({w, v, w});
        EXPECT_EQ(green6(g), nearest(c * 63 / 255.0)) << c;
        EXPECT_EQ(red5(g), nearest((255 - c) * 31 / 255.0)) << c;
    }
}

TEST(ExpandRgb565, BitReplicationByHand) {
    EXPECT_EQ(t(expand_rgb565(0xF800)), t({255, 0, 0}));
    EXPECT_EQ(t(expand_rgb565(0x07E0)), t({0, 255, 0}));
    EXPECT_EQ(t(expand_rgb565(0x001F)), t({0, 0, 255}));
    EXPECT_EQ(t(expand_rgb565(0xFFFF)), t({255, 255, 255}));
    EXPECT_EQ(t(expand_rgb565(0x0000)), t({0, 0, 0}));
    // r5 = 16: 10000 -> 10000 100 = 132; g6 = 32: 100000 -> 100000 10 = 130; b5 = 1: 00001 -> 00001 000 = 8.
    EXPECT_EQ(t(expand_rgb565((16u << 11) | (32u << 5) | 1u)), t({132, 130, 8}));
    // r5 = 1: 8; g6 = 1: 4; b5 = 30: 11110 -> 11110 111 = 247.
    EXPECT_EQ(t(expand_rgb565((1u << 11) | (1u << 5) | 30u)), t({8, 4, 247}));
    // g6 = 63 -> 255, g6 = 62: 111110 -> 111110 11 = 251.
    EXPECT_EQ(expand_rgb565(62u << 5).g, 251);
}

TEST(ExpandRgb565, EveryLevelIsNearTheExactScale) {
    // Bit replication approximates v * 255 / max to within one 8-bit step.
    for (std::uint32_t v = 0; v < 32; ++v) {
        const Rgb888 c = expand_rgb565(static_cast<std::uint16_t>((v << 11) | v));
        EXPECT_NEAR(c.r, v * 255 / 31.0, 1.0) << v;
        EXPECT_EQ(c.r, c.b);
        EXPECT_EQ(c.g, 0);
    }
    for (std::uint32_t v = 0; v < 64; ++v) {
        const Rgb888 c = expand_rgb565(static_cast<std::uint16_t>(v << 5));
        EXPECT_NEAR(c.g, v * 255 / 63.0, 1.0) << v;
        EXPECT_EQ(c.r, 0);
        EXPECT_EQ(c.b, 0);
    }
}

TEST(ExpandRgb565, PackOfExpandIsTheIdentity) {
    // Every one of the 65536 pixels survives the round trip.
    int failures = 0;
    for (std::uint32_t p = 0; p <= 0xFFFF; ++p) {
        if (pack_rgb565(expand_rgb565(static_cast<std::uint16_t>(p))) != p) ++failures;
    }
    EXPECT_EQ(failures, 0);
}

TEST(MakePalette, EndsAndHandValues) {
    const Palette white = make_palette({255, 255, 255});
    EXPECT_EQ(white.entries[0], 0);
    EXPECT_EQ(white.entries[255], 0xFFFF);
    // Level 128 of white is pack(128, 128, 128): 0x8410 (one rounding of 255 * 128 / 255 = 128).
    EXPECT_EQ(white.entries[128], 0x8410);
    const Palette orange = make_palette({255, 128, 0});
    EXPECT_EQ(orange.entries[255], pack_rgb565({255, 128, 0}));
    EXPECT_EQ(orange.entries[0], 0);
    // Level 51 (20 %): red 255 * 51 / 255 * 31 / 255 = 6.2 -> 6; green 128 * 51 * 63 / 65025 =
    // 6.32 -> 6: 6 << 11 | 6 << 5 = 0x30C0.
    EXPECT_EQ(orange.entries[51], 0x30C0);
}

// Checks every entry of one palette against the double reference, entry 255 against pack and
// entry 0 against black, and that every channel is non-decreasing in the level.
void check_palette(Rgb888 surface) {
    const Palette palette = make_palette(surface);
    SCOPED_TRACE(::testing::Message() << "surface (" << int{surface.r} << ", " << int{surface.g} << ", "
                                      << int{surface.b} << ")");
    EXPECT_EQ(palette.entries[0], 0);
    EXPECT_EQ(palette.entries[255], pack_rgb565(surface));
    int failures = 0;
    for (std::uint32_t level = 0; level < 256; ++level) {
        const std::uint16_t e = palette.entries[level];
        const double f = level / 255.0;
        const bool ok = red5(e) == nearest(surface.r * f * 31 / 255.0) &&
                        green6(e) == nearest(surface.g * f * 63 / 255.0) &&
                        blue5(e) == nearest(surface.b * f * 31 / 255.0);
        const bool monotonic = level == 0 || (red5(e) >= red5(palette.entries[level - 1]) &&
                                              green6(e) >= green6(palette.entries[level - 1]) &&
                                              blue5(e) >= blue5(palette.entries[level - 1]));
        if ((!ok || !monotonic) && ++failures <= 3) {
            ADD_FAILURE() << "level " << level << ": entry 0x" << std::hex << e << std::dec << " (" << red5(e) << ", "
                          << green6(e) << ", " << blue5(e) << ")";
        }
    }
    EXPECT_EQ(failures, 0);
}

TEST(MakePalette, EveryChannelValueAgainstReference) {
    // 256 surfaces that together give every value to every channel.
    for (std::uint32_t c = 0; c < 256; ++c) {
        check_palette({static_cast<std::uint8_t>(c), static_cast<std::uint8_t>((c * 7 + 3) % 256),
                       static_cast<std::uint8_t>(255 - c)});
    }
}

TEST(MakePalette, RandomSurfaces) {
    std::mt19937 rng(565);
    for (int i = 0; i < 64; ++i) {
        check_palette(
            {static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng())});
    }
}

TEST(MakePalette, UsableAtCompileTime) {
    constexpr Palette p = make_palette({255, 0, 0});
    static_assert(p.entries[255] == 0xF800);
    static_assert(p.entries[0] == 0);
    EXPECT_EQ(red5(p.entries[128]), 16u);  // 255 * 128 / 255 * 31 / 255 = 15.56 -> 16
}

}  // namespace
}  // namespace fxr
