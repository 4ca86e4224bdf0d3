// A target of your own: 4-bit grey, two pixels a byte with the left pixel in the high nibble, the
// format of grey-scale OLED controllers (SSD0323, SSD1322), so that a frame or a band goes to the
// display as it is. The members are what fxr/target.hpp lists; render() is compiled for it in the
// .cpp file that includes <fxr/custom_target.hpp>.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include <fxr/target.hpp>

struct Gray4Target {
    std::span<std::uint8_t> bytes;   // width / 2 per row held (width even)
    std::span<std::uint16_t> depth;  // width per row held
    int width = 0;
    int height = 0;
    fxr::RowRange band = fxr::kEveryRow;

    // Level 0-255 to the nearest of 16: (15 level + 127) / 255 (no level lies half-way).
    static constexpr std::uint8_t grey4(std::uint8_t level) {
        return static_cast<std::uint8_t>((15u * level + 127u) / 255u);
    }

    std::size_t pixels_held() const { return 2 * bytes.size() < depth.size() ? 2 * bytes.size() : depth.size(); }
    bool depth_closer(std::size_t i, std::uint16_t depth16) {
        return fxr::depth_test_and_write(depth.data(), i, depth16);
    }
    void begin_face(std::uint32_t) {}
    void put(std::size_t i, std::uint8_t level) {
        std::uint8_t& pair = bytes[i / 2];
        pair = i % 2 == 0 ? static_cast<std::uint8_t>((pair & 0x0F) | grey4(level) << 4)
                          : static_cast<std::uint8_t>((pair & 0xF0) | grey4(level));
    }
    void put_color(std::size_t i, fxr::Rgb888 c) { put(i, fxr::luma(c)); }
    void clear() {
        for (std::uint8_t& b : bytes) b = 0;
        fxr::clear_depth(depth);
    }
};
