// Colours: 8-bit RGB, RGB565 packing, and the shading palette that turns a 0-255 intensity into the
// RGB565 pixel of a surface colour.
#pragma once

#include <fxr/config.hpp>  // first: below C++20 it stops with what fxr needs

#include <array>
#include <cstdint>

FXR_BEGIN_NAMESPACE

struct Rgb888 {
    std::uint8_t r, g, b;
    friend constexpr bool operator==(const Rgb888&, const Rgb888&) = default;
};

// A colour's grey: its luma, (77 R + 150 G + 29 B + 128) / 256 (BT.601's weights in 1/256; the
// weights sum to 256, so a grey's luma is the grey itself). Channels in 0..255 (or Q1.15 values
// to 2^15: the sum stays below 2^24).
constexpr std::uint32_t luma_of(std::uint32_t r, std::uint32_t g, std::uint32_t b) {
    return (77u * r + 150u * g + 29u * b + 128u) >> 8;
}
constexpr std::uint8_t luma(Rgb888 c) { return static_cast<std::uint8_t>(luma_of(c.r, c.g, c.b)); }

// Nearest 5/6/5-bit levels: round(c * 31 / 255) and round(c * 63 / 255).
constexpr std::uint16_t pack_rgb565(Rgb888 c) {
    const auto to_bits = [](std::uint32_t v, std::uint32_t max) { return (v * max + 127) / 255; };
    return static_cast<std::uint16_t>((to_bits(c.r, 31) << 11) | (to_bits(c.g, 63) << 5) | to_bits(c.b, 31));
}

// Back to 8 bits by bit replication: r8 = r5 << 3 | r5 >> 2, g8 = g6 << 2 | g6 >> 4.
constexpr Rgb888 expand_rgb565(std::uint16_t p) {
    const std::uint32_t r5 = p >> 11, g6 = (p >> 5) & 0x3F, b5 = p & 0x1F;
    return {static_cast<std::uint8_t>((r5 << 3) | (r5 >> 2)), static_cast<std::uint8_t>((g6 << 2) | (g6 >> 4)),
            static_cast<std::uint8_t>((b5 << 3) | (b5 >> 2))};
}

// entries[I] = RGB565 of surface * I / 255, each channel rounded once (no double rounding).
struct Palette {
    std::array<std::uint16_t, 256> entries;
};

constexpr Palette make_palette(Rgb888 surface) {
    Palette palette{};
    for (std::uint32_t level = 0; level < 256; ++level) {
        // channel * level * max / (255 * 255), rounded: exact in 32 bits (255 * 255 * 63 < 2^22).
        const auto bits = [level](std::uint32_t channel, std::uint32_t max) {
            return (channel * level * max + 255 * 255 / 2) / (255 * 255);
        };
        palette.entries[level] =
            static_cast<std::uint16_t>((bits(surface.r, 31) << 11) | (bits(surface.g, 63) << 5) | bits(surface.b, 31));
    }
    return palette;
}

// A white surface: entries[I] is the grey of level I.
inline constexpr Palette kWhitePalette = make_palette({255, 255, 255});

// The defaults of every target, fxr render and fxr-panel alike: a warm surface on a dark blue-grey.
// The grey targets take the background's luma (34 in Gray8Target, 2 of 15 in Gray4Target).
inline constexpr Rgb888 kDefaultSurface{0xE8, 0xB0, 0x6A};
inline constexpr Rgb888 kDefaultBackground{0x1C, 0x22, 0x2E};
inline constexpr Palette kDefaultPalette = make_palette(kDefaultSurface);

FXR_END_NAMESPACE
