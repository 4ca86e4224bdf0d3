// A driver for the Solomon SSD0323 (128x64 pixels of 4-bit grey, the OLED of TI's Stellaris
// LM3S6965 evaluation board): its start-up sequence, the window commands and the pixel stream,
// over the bus layer the ST7789 / ILI9341 driver uses too (<fxr_panel/transport.hpp>: write,
// set_line, delay_us; errors as <fxr_panel/status.hpp>'s PanelStatus). Portable as the core is:
// no heap, no exceptions, no OS; the caller owns every buffer. A template over the transport
// (panel::BusTransport), header only, so a board program compiles it with its own transport
// inlined; fxr::panel::Transport, chosen at run time, fits it as well.
//
// The controller's memory: 64 columns of bytes x 80 rows, each byte two pixels, the left one in
// the high nibble (Gray4Target's format: a 128-pixel row is 64 bytes). Commands go with D/C low,
// pixel bytes with D/C high (Line::dc). `0x15 a b` sets the column window (bytes a..b), `0x75 a b`
// the row window (a..b); pixel bytes then fill the window row by row (horizontal increment, set by
// the start-up's remap 0x52), wrapping at its end. The controller's reset input is the board's
// (the driver sets no line but D/C). Errors: write_failed and line_failed (what the display holds
// is then unknown), window_outside_frame (a window outside the 128x64 pixels, empty, or starting
// or ending mid-byte).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include <fxr_panel/status.hpp>
#include <fxr_panel/transport.hpp>

namespace fxr::oled {

using panel::PanelStatus;

inline constexpr int kSsd0323Width = 128;
inline constexpr int kSsd0323Height = 64;
inline constexpr int kSsd0323RowBytes = kSsd0323Width / 2;

// The start-up commands, each opcode followed by its parameters. Only commands the SSD0323 data
// sheet defines and QEMU's model (hw/display/ssd0323.c) accepts: an unknown one desynchronises the
// model's stream (TI's StellarisWare sequence for the RIT panel has such). Display off; remap 0x52
// (horizontal increment, nibble and COM remaps of the Pictiva panel); start line 0; offset 0; normal
// display; multiplex 64 rows; contrast 0x33; full current; row period 0x23; clock 0xF1; DC-DC
// on; display on; the window the whole panel.
inline constexpr std::uint8_t kSsd0323Start[] = {
    0xAE,              // display off
    0xA0, 0x52,        // remap
    0xA1, 0x00,        // display start line
    0xA2, 0x00,        // display offset
    0xA4,              // normal display
    0xA8, 0x3F,        // multiplex ratio: 64 rows
    0x81, 0x33,        // contrast
    0x86,              // full current range
    0xB2, 0x23,        // row period
    0xB3, 0xF1,        // display clock
    0xAD, 0x02,        // DC-DC converter on
    0xAF,              // display on
    0x15, 0x00, 0x3F,  // columns: bytes 0-63
    0x75, 0x00, 0x3F,  // rows 0-63
};

// A rectangle of the panel in pixels: columns [x_begin, x_end), rows [y_begin, y_end). The columns
// must start and end on a byte (x_begin, x_end even).
struct Ssd0323Window {
    int x_begin, x_end, y_begin, y_end;
};

// The six command bytes that set `window`, into `out`; false (nothing written) for a bad window.
constexpr bool encode_window(const Ssd0323Window& w, std::uint8_t (&out)[6]) {
    if (w.x_begin < 0 || w.x_end > kSsd0323Width || w.x_begin >= w.x_end || w.x_begin % 2 != 0 || w.x_end % 2 != 0 ||
        w.y_begin < 0 || w.y_end > kSsd0323Height || w.y_begin >= w.y_end) {
        return false;
    }
    const std::uint8_t bytes[6] = {
        0x15, static_cast<std::uint8_t>(w.x_begin / 2), static_cast<std::uint8_t>(w.x_end / 2 - 1),
        0x75, static_cast<std::uint8_t>(w.y_begin),     static_cast<std::uint8_t>(w.y_end - 1)};
    for (int i = 0; i < 6; ++i) out[i] = bytes[i];
    return true;
}

// Bytes sent, for the figures: command bytes (D/C low) and pixel bytes (D/C high).
struct Ssd0323Counts {
    std::uint32_t command_bytes = 0;
    std::uint32_t data_bytes = 0;
};

template <panel::BusTransport Transport>
class Ssd0323 {
public:
    explicit Ssd0323(Transport& transport) : transport_(transport) {}

    // The start-up sequence; afterwards the window is the whole panel. The panel's RAM is not
    // cleared: send a frame (or clear()) before it shows anything meaningful.
    PanelStatus start() {
        transport_.delay_us(kPowerUpUs);
        return commands(kSsd0323Start);
    }

    // Pixel bytes into the window set last, row by row from its top left.
    PanelStatus set_window(const Ssd0323Window& window) {
        std::uint8_t bytes[6];
        if (!encode_window(window, bytes)) return PanelStatus::window_outside_frame;
        return commands(bytes);
    }

    // Packed 4-bit pixels (two a byte, left one high) into the window.
    PanelStatus write_pixels(std::span<const std::uint8_t> packed) { return send(true, packed, counts_.data_bytes); }

    // Every pixel of the panel set to `nibble` (0-15), 64 bytes at a time from `row` storage the
    // caller gives (kSsd0323RowBytes bytes); the window is then the whole panel.
    PanelStatus clear(std::uint8_t nibble, std::span<std::uint8_t, kSsd0323RowBytes> row) {
        for (std::uint8_t& b : row) b = static_cast<std::uint8_t>((nibble & 0x0Fu) * 0x11u);
        PanelStatus status = set_window({0, kSsd0323Width, 0, kSsd0323Height});
        for (int y = 0; y < kSsd0323Height && status == PanelStatus::ok; ++y) status = write_pixels(row);
        return status;
    }

    const Ssd0323Counts& counts() const { return counts_; }
    void reset_counts() { counts_ = {}; }

private:
    // The data sheet's wait after VDD before the first command (the reset pulse is the board's).
    static constexpr std::uint32_t kPowerUpUs = 1000;

    PanelStatus commands(std::span<const std::uint8_t> bytes) { return send(false, bytes, counts_.command_bytes); }

    PanelStatus send(bool data, std::span<const std::uint8_t> bytes, std::uint32_t& counter) {
        if (bytes.empty()) return PanelStatus::ok;
        if (data != data_mode_ || !dc_known_) {
            if (!transport_.set_line(panel::Line::dc, data)) {
                dc_known_ = false;
                return PanelStatus::line_failed;
            }
            data_mode_ = data;
            dc_known_ = true;
        }
        if (!transport_.write(bytes)) {
            dc_known_ = false;
            return PanelStatus::write_failed;
        }
        counter += static_cast<std::uint32_t>(bytes.size());
        return PanelStatus::ok;
    }

    Transport& transport_;
    Ssd0323Counts counts_{};
    bool data_mode_ = false;
    bool dc_known_ = false;
};

}  // namespace fxr::oled
