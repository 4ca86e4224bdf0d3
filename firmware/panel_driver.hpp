// ST7789 / ILI9341 driver: reset and init sequence with the datasheet's delays, frame windows
// (CASET, RASET, RAMWR + RGB565 big-endian pixels), display on and off.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "panel_geometry.hpp"
#include "transport.hpp"

namespace fxr::panel {

// A rectangle of the frame, inclusive corners, x0 <= x1 and y0 <= y1.
struct Window {
    int x0, y0, x1, y1;
    constexpr int width() const { return x1 - x0 + 1; }
    constexpr int height() const { return y1 - y0 + 1; }
    friend bool operator==(const Window&, const Window&) = default;
};

inline constexpr std::size_t kBytesPerPixel = 2;  // RGB565
// Bytes to open a window: CASET + 4 parameter bytes, RASET + 4, RAMWR.
inline constexpr std::size_t kWindowOpenBytes = 1 + 4 + 1 + 4 + 1;

// Bytes on the bus for one window: opening it and its pixels.
constexpr std::size_t window_bytes(const Window& w) {
    return kWindowOpenBytes + kBytesPerPixel * static_cast<std::size_t>(w.width()) * static_cast<std::size_t>(w.height());
}

class PanelDriver {
public:
    // `spec` must pass check_spec().
    PanelDriver(Transport& transport, const PanelSpec& spec);

    const Geometry& geometry() const { return geometry_; }

    // Backlight off, NOP, reset pulse, SWRESET, (on the ILI9341 its power block, commands.hpp),
    // SLPOUT, COLMOD, MADCTL, INVON/INVOFF, NORON. The display
    // stays off (showing nothing of GRAM's power-on contents) until display_on().
    Problem start();
    // Writes `window` of `frame` (RGB565, geometry().width x height, row-major).
    Problem write_window(const Window& window, std::span<const std::uint16_t> frame);
    // DISPON, then the backlight.
    Problem display_on();
    // The orderly end: backlight off, DISPOFF, SLPIN.
    Problem stop();
    // After a failure: every step that may still work to leave the panel dark (backlight off,
    // DISPOFF, RESET held low), errors ignored.
    void force_off();

private:
    Problem command(std::uint8_t code, std::span<const std::uint8_t> parameters = {});
    Problem address_range(std::uint8_t code, int first, int last);

    Transport& transport_;
    PanelSpec spec_;
    Geometry geometry_;
    std::vector<std::uint8_t> pixel_bytes_;  // one window's pixels, big-endian
};

} // namespace fxr::panel
