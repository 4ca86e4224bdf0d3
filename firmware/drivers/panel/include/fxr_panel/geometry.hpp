// The ST7789 / ILI9341 module: what the driver needs to know about it: controller, visible glass, rotation, colour order
// and inversion; and what follows from it: the frame size, MADCTL and the GRAM offsets.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include <fxr_panel/controller.hpp>
#include <fxr_panel/status.hpp>

namespace fxr::panel {

// Unset, the usual ST7789 module: its descriptor's glass, colour order and inversion, as
// default_spec(Controller::st7789) gives them.
struct PanelSpec {
    Controller controller = Controller::st7789;
    // The visible columns and rows in the native orientation (rotation 0).
    int glass_width = descriptor(Controller::st7789).glass_width;
    int glass_height = descriptor(Controller::st7789).glass_height;
    int rotation = 0;  // quarter turns: the frame appears turned this many times clockwise on the glass
    // Set MADCTL BGR: the module's colour filter is B,G,R.
    bool bgr = descriptor(Controller::st7789).bgr;
    // Send INVON: the glass shows inverted levels (normally-black IPS).
    bool invert = descriptor(Controller::st7789).invert;
    // Column and row added to every CASET / RASET address; none: where the glass sits in GRAM for
    // this rotation (see geometry()).
    std::optional<std::array<int, 2>> offset;
};

// The usual module for each controller (its descriptor's glass, bgr and invert): a 240x240 IPS
// ST7789 (RGB, inverted) and a 240x320 TN ILI9341 (BGR, not inverted).
PanelSpec default_spec(Controller controller);

struct Geometry {
    int width;          // frame columns (the glass's, turned by the rotation)
    int height;         // frame rows
    int column_offset;  // added to frame x in CASET
    int row_offset;     // added to frame y in RASET
    std::uint8_t madctl;
};

// The frame's size, offsets and MADCTL (the controller's madctl_order and BGR). The glass sits at GRAM columns
// 0..glass_width-1, rows 0..glass_height-1; a mirrored address (MX, MY) runs from the far end of
// GRAM, so a mirrored axis needs the offset (GRAM extent - glass extent): on a 240x240 ST7789
// glass 80 rows in rotation 2 and 80 columns in rotation 3, none for 240x320.
Geometry geometry(const PanelSpec& spec);

// Whether the spec can work: bad_rotation (outside 0..3), glass_too_large (larger than GRAM, or
// empty), offset_outside_memory (the frame at its offset leaves GRAM's address range in this
// rotation: gram_extent()), or ok.
PanelStatus check_spec(const PanelSpec& spec);

// GRAM's logical columns x rows as CASET / RASET address them in the spec's rotation (MV exchanges them).
std::array<int, 2> gram_extent(const PanelSpec& spec);

}  // namespace fxr::panel
