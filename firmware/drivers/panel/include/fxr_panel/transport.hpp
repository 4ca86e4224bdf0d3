// The transport a panel driver talks to, which the board provides: bytes on the SPI bus, the level
// of the control lines and waiting. Implemented on Linux by spidev + libgpiod and by the panel
// emulator (firmware/); on a microcontroller by its SPI peripheral and GPIO pins.
//
// The contract (what every driver of this library relies on, and all it asks of a board):
// - write(bytes): clocks the bytes out on MOSI in order, most significant bit first, with the
//   display's chip select active (a board without one, or with the select tied, does nothing for
//   it), and returns once the last bit has left the shift register: the driver may change DC
//   right after. Any length from 1 byte on; the driver never sends an empty write. The bytes are the
//   caller's and valid only during the call (copy them for DMA that outlives it). Returns false if
//   the bytes could not be sent; the driver then stops and reports PanelStatus::write_failed.
// - set_line(line, high): drives DC, RESET or the backlight. A line the board does not wire (no
//   reset, a backlight tied on) is ignored and returns true. Returns false if the line could not be
//   set (PanelStatus::line_failed).
// - delay_us(us): waits at least `us` microseconds (a board with a millisecond tick rounds up; more
//   is always allowed). The drivers wait 20 us to 120 ms.
// A transport is used by one driver at a time, from one thread; calls never overlap.
#pragma once

#include <cstdint>
#include <span>

namespace fxr::panel {

enum class Line : std::uint8_t {
    dc,         // data/command: low while a command byte is on the bus, high for its parameters and pixels
    reset,      // the controller's reset input, active low: low holds it in reset
    backlight,  // high lights the backlight
};

class Transport {
public:
    [[nodiscard]] virtual bool write(std::span<const std::uint8_t> bytes) = 0;
    [[nodiscard]] virtual bool set_line(Line line, bool high) = 0;
    virtual void delay_us(std::uint32_t microseconds) = 0;

protected:
    // Not virtual: a transport is never destroyed through this interface (a virtual destructor
    // would need operator delete on a board without a heap).
    ~Transport() = default;
};

}  // namespace fxr::panel
