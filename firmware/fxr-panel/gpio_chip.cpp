#include "gpio_chip.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <filesystem>

namespace fxr::panel {

namespace {

bool all_digits(std::string_view text) {
    return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool label_matches(const FoundChip& chip, const std::string& pattern) {
    return pattern == kAnyChipLabel || (chip.label && ::fnmatch(pattern.c_str(), chip.label->c_str(), 0) == 0);
}

// "gpiochip0 'pinctrl-bcm2711', gpiochip1 'raspberrypi-exp-gpio'".
std::string describe(std::span<const FoundChip> chips) {
    if (chips.empty()) return "no GPIO chips at all";
    std::string text;
    for (const FoundChip& chip : chips) {
        if (!text.empty()) text += ", ";
        text += chip.path + (chip.label ? " '" + *chip.label + "'" : " (" + chip.error + ")");
    }
    return text;
}

}  // namespace

std::string gpiochip_path(std::string_view name) {
    if (!name.empty() && name.front() == '/') return std::string(name);
    if (all_digits(name)) {
        return "/dev/gpiochip" + std::string(name);
    }
    return "/dev/" + std::string(name);
}

std::vector<FoundChip> list_gpio_chips(const std::string& dev_dir, const LabelReader& read_label) {
    std::vector<std::pair<unsigned long, std::string>> numbered;
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(dev_dir, error)) {
        const std::string name = entry.path().filename().string();
        const std::string digits = name.starts_with("gpiochip") ? name.substr(8) : "";
        if (!all_digits(digits)) continue;
        numbered.emplace_back(std::stoul(digits), entry.path().string());
    }
    std::sort(numbered.begin(), numbered.end());
    std::vector<FoundChip> chips;
    for (const auto& [number, path] : numbered) {
        FoundChip chip{path, std::nullopt, ""};
        std::string label;
        if (auto r = read_label(path, label); !r) {
            chip.error = r.error();
        } else {
            chip.label = label;
        }
        chips.push_back(std::move(chip));
    }
    return chips;
}

host::Result<> choose_gpio_chip(std::span<const FoundChip> chips, const ChipRequest& request, std::string& path) {
    const std::string wanted = "'" + request.label + "'";
    if (request.device) {
        const auto it =
            std::find_if(chips.begin(), chips.end(), [&](const FoundChip& c) { return c.path == *request.device; });
        if (it == chips.end() || !it->label || label_matches(*it, request.label)) {
            path = *request.device;  // absent or unreadable: opening it reports why
            return {};
        }
        return host::fail("GPIO chip " + it->path + " is '" + *it->label + "', not the header's chip " + wanted +
                          " (chips: " + describe(chips) +
                          "). On a Raspberry Pi 5 with a kernel before 6.6.45 the header is "
                          "pinctrl-rp1 (gpiochip4): leave --gpiochip out to find the chip by its label, or give "
                          "--gpiochip-label with this chip's label ('any' checks none)");
    }
    std::vector<const FoundChip*> matching;
    for (const FoundChip& chip : chips) {
        if (label_matches(chip, request.label)) matching.push_back(&chip);
    }
    if (matching.size() == 1) {
        path = matching.front()->path;
        return {};
    }
    if (matching.empty()) {
        return host::fail(
            "no GPIO chip is labelled " + wanted + " (chips: " + describe(chips) +
            "): give --gpiochip /dev/gpiochipN, and --gpiochip-label with its label on a board other than a "
            "Raspberry Pi");
    }
    std::string names;
    for (const FoundChip* chip : matching) names += (names.empty() ? "" : ", ") + chip->path;
    return host::fail("several GPIO chips are labelled " + wanted + " (" + names +
                      "): give --gpiochip with the one on the header");
}

}  // namespace fxr::panel
