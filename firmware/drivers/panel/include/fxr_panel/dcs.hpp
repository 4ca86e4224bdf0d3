// The shared MIPI-DCS command layer: commands and their parameters over the 4-line serial bus
// (MIPI DBI type C: SCL, SDA, D/C, CS), and RGB565 pixels for RAMWR through the caller's bus
// buffer. Every MIPI-DCS controller of this library (controller.hpp) is driven through it; what a
// controller adds is its descriptor, not code.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include <fxr_panel/status.hpp>
#include <fxr_panel/transport.hpp>

namespace fxr::panel {

class DcsBus {
public:
    // `bus_buffer` (the caller's, for the bus's lifetime) holds pixels in wire order until it is full
    // or flush() is called; each fill is one Transport::write. Empty: no pixels can be sent.
    DcsBus(Transport& transport, std::span<std::uint8_t> bus_buffer) : transport_(transport), bus_buffer_(bus_buffer) {}

    // After any pixels still held: D/C low, the command byte, D/C high, then its parameters (if
    // any) in one write.
    PanelStatus command(std::uint8_t code, std::span<const std::uint8_t> parameters = {});
    // A command with two 16-bit addresses, high byte first (CASET, RASET): first, last.
    PanelStatus address_range(std::uint8_t code, int first, int last);
    // RGB565 pixels (COLMOD 0x55) high byte first into the bus buffer, written whenever it is full.
    PanelStatus pixels(std::span<const std::uint16_t> pixels);
    // Writes the pixels the bus buffer holds.
    PanelStatus flush();
    // Drops the pixels the bus buffer holds (after a failure).
    void drop() { buffered_ = 0; }
    bool has_buffer() const { return !bus_buffer_.empty(); }

    PanelStatus set_line(Line line, bool high) {
        return transport_.set_line(line, high) ? PanelStatus::ok : PanelStatus::line_failed;
    }
    void delay_us(std::uint32_t microseconds) { transport_.delay_us(microseconds); }

private:
    Transport& transport_;
    std::span<std::uint8_t> bus_buffer_;
    std::size_t buffered_ = 0;  // bytes of bus_buffer_ waiting to be written
};

}  // namespace fxr::panel
