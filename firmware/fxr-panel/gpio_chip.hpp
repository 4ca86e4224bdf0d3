// Which GPIO chip carries the panel's lines. A board has several chips, and the number of the one
// on the header is not fixed (a Raspberry Pi 5 with a kernel before 6.6.45 has the header's
// pinctrl-rp1 as gpiochip4, and gpiochip0 is the SoC's gpio-brcmstb, whose lines 24, 25, 27 are
// Bluetooth's: a request there succeeds and the panel stays black). So the chip is found, or
// checked, by its label: every Raspberry Pi's header chip is labelled pinctrl-* (pinctrl-bcm2835,
// pinctrl-bcm2711, pinctrl-rp1).
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "result.hpp"

namespace fxr::panel {

inline constexpr const char* kHeaderChipLabel = "pinctrl-*";
inline constexpr const char* kAnyChipLabel = "any";

struct ChipRequest {
    std::optional<std::string> device;     // /dev/gpiochipN; none: the one chip whose label matches
    std::string label = kHeaderChipLabel;  // a shell pattern the label must match, or "any"
};

struct FoundChip {
    std::string path;                  // /dev/gpiochipN
    std::optional<std::string> label;  // none: the chip could not be opened (see error)
    std::string error;
};

// Reads a chip's label (GpioLines::read_label, or a stand-in in the tests).
using LabelReader = std::function<host::Result<>(const std::string& path, std::string& label)>;

// The chips in `dev_dir` (entries named gpiochipN), in the order of N, with their labels.
std::vector<FoundChip> list_gpio_chips(const std::string& dev_dir, const LabelReader& read_label);

// The path to open: the requested device if its label matches (or the label is "any", or the
// label cannot be read: opening it will say why), else the one chip whose label matches. Fails
// naming the chip asked for, its label and the chips present.
host::Result<> choose_gpio_chip(std::span<const FoundChip> chips, const ChipRequest& request, std::string& path);

// "gpiochip0", "0" or "/dev/gpiochip0" -> "/dev/gpiochip0".
std::string gpiochip_path(std::string_view name);

}  // namespace fxr::panel
