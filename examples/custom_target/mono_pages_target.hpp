// A target of your own: one bit a pixel in the page layout of monochrome OLED controllers (SSD1306,
// SH1106), a format the library does not ship. Byte x of page p holds column x of rows 8p .. 8p + 7,
// bit 0 the top row, so a 128x64 frame is 1 KiB and goes to the display as it is. A level lights its
// pixel where it passes the 4x4 ordered dither's threshold there (fxr::kBayer4), so a shaded surface
// keeps its brightness as the density of lit pixels. The members are what fxr::BandTarget names
// (fxr/target.hpp); render() is compiled for it in the .cpp file that includes <fxr/custom_target.hpp>.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include <fxr/target.hpp>

struct MonoPagesTarget {
    std::span<std::uint8_t> pages;   // width * ((rows held + 7) / 8) bytes
    std::span<std::uint16_t> depth;  // width * rows held
    int width = 0;
    int height = 0;
    fxr::RowRange band = fxr::kEveryRow;  // in bands: a multiple of 8 rows each, so that a band is whole pages

    // Pixel (x, y) of the frame lit for `level`: 16 level / 255 above the threshold b + 1/2 of the
    // dither cell, b = kBayer4[y % 4][x % 4] (0-15), in integers 32 level > 510 b + 255. Over a 4x4
    // cell of one level, round(16 level / 255) of the 16 pixels are lit (within one): 0 stays dark,
    // 255 lights all.
    static constexpr bool lit(std::uint8_t level, int x, int y) {
        return 32 * level > 510 * fxr::kBayer4[y % 4][x % 4] + 255;
    }

    std::size_t pixels_held() const { return 8 * pages.size() < depth.size() ? 8 * pages.size() : depth.size(); }
    bool depth_closer(std::size_t i, std::uint16_t depth16) {
        return fxr::depth_test_and_write(depth.data(), i, depth16);
    }
    void begin_face(std::uint32_t) {}
    void put(std::size_t i, std::uint8_t level) {
        const std::size_t columns = static_cast<std::size_t>(width);
        const std::size_t row = i / columns, x = i - row * columns;  // row within the band
        const int y = band.begin + static_cast<int>(row);
        std::uint8_t& byte = pages[row / 8 * columns + x];
        const auto bit = static_cast<std::uint8_t>(1u << (row % 8));
        byte = lit(level, static_cast<int>(x), y) ? static_cast<std::uint8_t>(byte | bit)
                                                  : static_cast<std::uint8_t>(byte & ~bit);
    }
    void put_color(std::size_t i, fxr::Rgb888 c) { put(i, fxr::luma(c)); }
    void clear() {
        for (std::uint8_t& b : pages) b = 0;
        fxr::clear_depth(depth);
    }
};
static_assert(fxr::BandTarget<MonoPagesTarget>);
