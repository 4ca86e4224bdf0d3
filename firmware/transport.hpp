// The transport a panel driver talks to: bytes on the SPI bus, the level of the three control lines
// and waiting. Implemented by the Linux spidev + libgpiod transport (spidev_transport.hpp) and by
// the panel emulator (panel_emulator.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace fxr::panel {

// A failure, as a message for the user; nullopt is success.
using Problem = std::optional<std::string>;

enum class Line : std::uint8_t {
    dc,         // data/command: low while a command byte is on the bus, high for its parameters and pixels
    reset,      // RESX, active low: low holds the controller in reset
    backlight,  // high lights the backlight
};

class Transport {
public:
    virtual ~Transport() = default;
    // Clocks `bytes` out on MOSI with chip select active, DC as last set.
    virtual Problem write(std::span<const std::uint8_t> bytes) = 0;
    // Drives `line` high or low. A line the board does not wire (no reset, no backlight) is ignored.
    virtual Problem set_line(Line line, bool high) = 0;
    // Waits at least `microseconds`.
    virtual void delay_us(std::uint32_t microseconds) = 0;
};

} // namespace fxr::panel
