// The panel's control lines (DC, RESET, backlight) as GPIO outputs through libgpiod. Two
// implementations of this header, chosen at configure time from libgpiod's pkg-config version:
// gpio_lines_v1.cpp (libgpiod 1.x: Debian 12, Raspberry Pi OS) and gpio_lines_v2.cpp (2.x: Debian 13).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <fxr_panel/transport.hpp>

#include "result.hpp"

namespace fxr::panel {

struct LineOffsets {
    unsigned dc;
    std::optional<unsigned> reset;      // none: not wired
    std::optional<unsigned> backlight;  // none: not wired
};

class GpioLines {
public:
    virtual ~GpioLines() = default;

    // Opens `chip_path` (/dev/gpiochipN) and requests the lines as outputs, consumer "fxr-panel":
    // DC high, RESET high (running), backlight low (off). The chip and every request are released
    // by the destructor. A failure's message names the chip or line and the reason.
    static host::Result<> open(const std::string& chip_path, const LineOffsets& offsets,
                               std::unique_ptr<GpioLines>& lines);
    // The chip's label (gpiodetect's middle column), for finding the header's chip (gpio_chip.hpp).
    static host::Result<> read_label(const std::string& chip_path, std::string& label);
    // "libgpiod 1.x" or "libgpiod 2.x": the API this build uses.
    static const char* api();

    // Drives a line; a line that is not wired is ignored.
    virtual host::Result<> set(Line line, bool high) = 0;
};

// "cannot open GPIO chip PATH: reason", with a hint for a missing device or a missing permission.
std::string gpio_error(const std::string& what, int error_number);

}  // namespace fxr::panel
