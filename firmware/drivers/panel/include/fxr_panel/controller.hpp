// The MIPI-DCS controllers the driver knows, each a descriptor: what differs between them is data
// (frame memory size, MADCTL address order per rotation, the usual module's glass, its own init
// commands); the sequence around it (driver.hpp) and the commands (commands.hpp, dcs.hpp) are shared.
// A controller more is one entry here and one name in kControllerNames.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include <fxr_panel/commands.hpp>

namespace fxr::panel {

enum class Controller : std::uint8_t { st7789, ili9341 };
// Indexed by Controller: the names fxr-panel's --controller takes.
inline constexpr std::array<std::string_view, 2> kControllerNames{"st7789", "ili9341"};

// Both controllers hold a frame memory (GRAM) of 240 columns x 320 rows in their native portrait
// orientation. A smaller glass (the 240x240 ST7789 modules) shows GRAM rows 0..239.
inline constexpr int kGramColumns = 240;
inline constexpr int kGramRows = 320;

// MADCTL (0x36) bits, the same on both controllers.
inline constexpr std::uint8_t kMadctlMY = 0x80;   // row address order: bottom to top
inline constexpr std::uint8_t kMadctlMX = 0x40;   // column address order: right to left
inline constexpr std::uint8_t kMadctlMV = 0x20;   // row/column exchange
inline constexpr std::uint8_t kMadctlBGR = 0x08;  // colour filter order B,G,R

struct ControllerDescriptor {
    int gram_columns;  // frame memory columns in the native orientation (CASET's range at rotation 0)
    int gram_rows;     // frame memory rows (RASET's range at rotation 0)
    // MADCTL's address order (MY, MX, MV) for rotation 0..3, as the drivers people run send it (the
    // Linux kernel's panel drivers, Adafruit's, TFT_eSPI). The modules mount their glass
    // differently: an ST7789 module shows GRAM column 0 at the viewer's left, the common ILI9341
    // modules at the right, so their upright portrait has MX set.
    std::array<std::uint8_t, 4> madctl_order;
    // The usual module: its visible glass (native orientation), colour filter order (MADCTL BGR)
    // and whether the glass shows inverted levels (INVON: normally-black IPS).
    int glass_width, glass_height;
    bool bgr, invert;
    // The controller's own register writes, sent after SWRESET and before SLPOUT (none: the
    // controller's reset defaults are right).
    std::span<const cmd::RegisterWrite> init;
};

// Indexed by Controller.
inline constexpr ControllerDescriptor kControllerDescriptors[] = {
    // ST7789: a 240x240 IPS module, RGB, inverted.
    {.gram_columns = kGramColumns,
     .gram_rows = kGramRows,
     .madctl_order = {0, kMadctlMX | kMadctlMV, kMadctlMX | kMadctlMY, kMadctlMY | kMadctlMV},
     .glass_width = 240,
     .glass_height = 240,
     .bgr = false,
     .invert = true,
     .init = {}},
    // ILI9341: a 240x320 TN module, BGR, not inverted; the module vendors' power block.
    {.gram_columns = kGramColumns,
     .gram_rows = kGramRows,
     .madctl_order = {kMadctlMX, kMadctlMV, kMadctlMY, kMadctlMX | kMadctlMY | kMadctlMV},
     .glass_width = 240,
     .glass_height = 320,
     .bgr = true,
     .invert = false,
     .init = cmd::kIli9341PowerBlock},
};
static_assert(std::size(kControllerDescriptors) == kControllerNames.size());

// `controller` one of Controller's values.
constexpr const ControllerDescriptor& descriptor(Controller controller) {
    return kControllerDescriptors[static_cast<std::size_t>(controller)];
}

}  // namespace fxr::panel
