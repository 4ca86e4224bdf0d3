// The MIPI-DCS panel driver (ST7789, ILI9341: one descriptor each, controller.hpp): reset and init
// sequence with the datasheet's delays, windows (CASET, RASET, RAMWR, then RGB565 pixels high byte
// first), display on and off, all through the shared command layer (dcs.hpp). It holds no frame:
// pixels come from the caller (a frame, a band of rows, or any run of pixels in window order) and
// leave through a bus buffer the caller provides, in writes of its size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include <fxr_panel/dcs.hpp>
#include <fxr_panel/geometry.hpp>
#include <fxr_panel/status.hpp>
#include <fxr_panel/transport.hpp>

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
    return kWindowOpenBytes +
           kBytesPerPixel * static_cast<std::size_t>(w.width()) * static_cast<std::size_t>(w.height());
}

class PanelDriver {
public:
    // `bus_buffer` (at least 1 byte; the caller's, for the driver's lifetime; the DcsBus's) holds
    // pixels in wire order until it is full or the window's last pixel is in; each fill is one
    // Transport::write.
    // Commands and their parameters are written as they come, after any pixels still held.
    // On Linux spidev's bufsiz makes each write one SPI transfer; on a board, any size (64 bytes
    // to a row's worth is typical).
    PanelDriver(Transport& transport, const PanelSpec& spec, std::span<std::uint8_t> bus_buffer);

    const Geometry& geometry() const { return geometry_; }

    // check_spec(), then: backlight off, NOP, reset pulse, SWRESET, the controller's init writes
    // (ControllerDescriptor::init: on the ILI9341 its power block), SLPOUT, COLMOD, MADCTL,
    // INVON/INVOFF, NORON. The display stays off (showing nothing of GRAM's power-on contents)
    // until display_on(). storage_too_small: an empty bus buffer.
    PanelStatus start();

    // Opens `window` (inside the frame, geometry().width x height: else window_outside_frame) for
    // its pixels: CASET, RASET, RAMWR.
    PanelStatus open_window(const Window& window);
    // The open window's next pixels (RGB565), left to right and top to bottom; pixels_beyond_window
    // when more than it has left. The last one sends what the bus buffer holds.
    PanelStatus write_pixels(std::span<const std::uint16_t> pixels);
    // open_window, then the window's pixels from `rows`: frame rows first_row, first_row + 1, ...,
    // geometry().width pixels each, row-major (the whole frame, or a band of it). rows_out_of_order
    // when the window has rows `rows` does not hold.
    PanelStatus write_window(const Window& window, std::span<const std::uint16_t> rows, int first_row = 0);
    // Pixels the open window still takes (0: none open).
    std::size_t pixels_left() const { return window_pixels_left_; }

    // DISPON, then the backlight.
    PanelStatus display_on();
    // The orderly end: backlight off, DISPOFF, SLPIN.
    PanelStatus stop();
    // After a failure: every step that may still work to leave the panel dark (backlight off,
    // DISPOFF, RESET held low), errors ignored; pixels still held are dropped.
    void force_off();

private:
    // bus_.command, which also ends the open window's pixels.
    PanelStatus command(std::uint8_t code, std::span<const std::uint8_t> parameters = {});

    DcsBus bus_;
    PanelSpec spec_;
    Geometry geometry_;
    std::size_t window_pixels_left_ = 0;  // of the open window
};

}  // namespace fxr::panel
