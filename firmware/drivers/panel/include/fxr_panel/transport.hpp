// The bus layer every display driver of this library talks to, which the board provides: bytes on
// the SPI bus, the level of the control lines and waiting. One contract in two forms: the concept
// BusTransport, which a driver chosen at compile time takes as a template parameter (the SSD0323,
// firmware/drivers/oled/ssd0323.hpp: the LM3S6965's SSI0 inlined, no call through a table), and the
// virtual class Transport, which the compiled drivers take (the ST7789 / ILI9341, driver.hpp), so
// that fxr-panel chooses spidev + libgpiod or the panel emulator (firmware/fxr-panel/) at run time; a
// Transport is a BusTransport too. On a microcontroller: its SPI peripheral and GPIO pins.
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
//
// Writes that complete later (DMA into one of two band buffers) are not part of the contract yet:
// they would add a call that waits until the bus is ready, which a driver makes before it changes
// a line or refills the bytes it gave to write (DcsBus::flush and command in dcs.hpp, Ssd0323::send).
#pragma once

#include <concepts>
#include <cstdint>
#include <span>

namespace fxr::panel {

enum class Line : std::uint8_t {
    dc,         // data/command: low while a command byte is on the bus, high for its parameters and pixels
    reset,      // the controller's reset input, active low: low holds it in reset
    backlight,  // high lights the backlight
};

template <typename T>
concept BusTransport = requires(T& transport, std::span<const std::uint8_t> bytes, Line line, bool high,
                                std::uint32_t microseconds) {
    { transport.write(bytes) } -> std::same_as<bool>;
    { transport.set_line(line, high) } -> std::same_as<bool>;
    transport.delay_us(microseconds);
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
static_assert(BusTransport<Transport>);

}  // namespace fxr::panel
