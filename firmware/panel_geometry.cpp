#include "panel_geometry.hpp"

#include <string>

namespace fxr::panel {

PanelSpec default_spec(Controller controller) {
    PanelSpec spec;
    spec.controller = controller;
    if (controller == Controller::ili9341) {
        spec.glass_width = 240;
        spec.glass_height = 320;
        spec.bgr = true;
        spec.invert = false;
    }
    return spec;
}

Geometry geometry(const PanelSpec& spec) {
    constexpr std::uint8_t kMadctlForRotation[4] = {0, kMadctlMX | kMadctlMV, kMadctlMX | kMadctlMY,
                                                    kMadctlMY | kMadctlMV};
    const int rotation = spec.rotation & 3;
    const bool turned = (rotation & 1) != 0;
    const int spare_columns = kGramColumns - spec.glass_width;  // beyond the glass's right edge
    const int spare_rows = kGramRows - spec.glass_height;       // below the glass's bottom edge
    // Frame x runs along GRAM columns (rotations 0, 2) or rows (1, 3); frame y the other one.
    const int offsets[4][2] = {{0, 0}, {0, spare_columns}, {spare_columns, spare_rows}, {spare_rows, 0}};
    Geometry g{};
    g.width = turned ? spec.glass_height : spec.glass_width;
    g.height = turned ? spec.glass_width : spec.glass_height;
    g.column_offset = spec.offset ? (*spec.offset)[0] : offsets[rotation][0];
    g.row_offset = spec.offset ? (*spec.offset)[1] : offsets[rotation][1];
    g.madctl = static_cast<std::uint8_t>(kMadctlForRotation[rotation] | (spec.bgr ? kMadctlBGR : 0));
    return g;
}

Problem check_spec(const PanelSpec& spec) {
    if (spec.rotation < 0 || spec.rotation > 3) return "rotation must be 0, 1, 2 or 3";
    if (spec.glass_width < 1 || spec.glass_width > kGramColumns || spec.glass_height < 1 ||
        spec.glass_height > kGramRows) {
        return "panel size " + std::to_string(spec.glass_width) + "x" + std::to_string(spec.glass_height) +
               " does not fit the controller's 240x320 memory (give the native portrait size, e.g. 240x320, and "
               "--rotation 1 for landscape)";
    }
    const Geometry g = geometry(spec);
    const bool turned = (spec.rotation & 1) != 0;
    const int column_limit = turned ? kGramRows : kGramColumns;  // logical address ranges after MV
    const int row_limit = turned ? kGramColumns : kGramRows;
    if (g.column_offset < 0 || g.row_offset < 0 || g.column_offset + g.width > column_limit ||
        g.row_offset + g.height > row_limit) {
        return "offset " + std::to_string(g.column_offset) + "," + std::to_string(g.row_offset) +
               " puts the " + std::to_string(g.width) + "x" + std::to_string(g.height) +
               " frame outside the controller's memory (" + std::to_string(column_limit) + "x" +
               std::to_string(row_limit) + " in this rotation)";
    }
    return std::nullopt;
}

} // namespace fxr::panel
