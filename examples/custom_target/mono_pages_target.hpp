// A target of your own: one bit a pixel in the page layout of monochrome OLED controllers (SSD1306,
// SH1106), a format the library does not ship. Byte x of page p holds column x of rows 8p .. 8p + 7,
// bit 0 the top row, so a 128x64 frame is 1 KiB and goes to the display as it is. A level lights its
// pixel where it passes the 4x4 ordered dither's threshold there (fxr::kBayer4), so a shaded surface
// keeps its brightness as the density of lit pixels. MonoPages is the format (fxr::PixelFormat,
// fxr/target.hpp): how a shaded pixel is stored; fxr::PixelTarget<MonoPages> is the target, with
// every member fxr::BandTarget names. render() and render_bands() are compiled for it in
// mono_pages_target.cpp, the file that includes <fxr/custom_target.hpp>.
#pragma once

#include <cstddef>
#include <cstdint>

#include <fxr/target.hpp>

struct MonoPages {
    using Stored = std::uint8_t;              // 8 pixels of a column, bit 0 the top one
    static constexpr Stored kBackground = 0;  // every pixel dark
    static constexpr std::size_t pixels_in(std::size_t bytes) { return 8 * bytes; }

    // Pixel (x, y) of the frame lit for `level`: 16 level / 255 above the threshold b + 1/2 of the
    // dither cell, b = kBayer4[y % 4][x % 4] (0-15), in integers 32 level > 510 b + 255. Over a 4x4
    // cell of one level, round(16 level / 255) of the 16 pixels are lit (within one): 0 stays dark,
    // 255 lights all.
    static constexpr bool lit(std::uint8_t level, int x, int y) {
        return 32 * level > 510 * fxr::kBayer4[y % 4][x % 4] + 255;
    }

    // Pixel i of the band whose rows are `rows`: its bit in byte x of the band's page row / 8.
    void put(std::uint8_t* pages, fxr::PlaneRows rows, std::size_t i, std::uint8_t level) const {
        const std::size_t row = i / rows.width, x = i - row * rows.width;  // row within the band
        const int y = static_cast<int>(rows.first_row + row);
        std::uint8_t& byte = pages[row / 8 * rows.width + x];
        const auto bit = static_cast<std::uint8_t>(1u << (row % 8));
        byte = lit(level, static_cast<int>(x), y) ? static_cast<std::uint8_t>(byte | bit)
                                                  : static_cast<std::uint8_t>(byte & ~bit);
    }
    void put_color(std::uint8_t* pages, fxr::PlaneRows rows, std::size_t i, fxr::Rgb888 c) const {
        put(pages, rows, i, fxr::luma(c));
    }
};

// pixels: width * ((rows held + 7) / 8) bytes; in bands, a multiple of 8 rows each, so that a band
// is whole pages.
using MonoPagesTarget = fxr::PixelTarget<MonoPages>;
static_assert(fxr::BandTarget<MonoPagesTarget>);
