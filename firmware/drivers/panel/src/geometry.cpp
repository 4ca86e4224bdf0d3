#include <fxr_panel/geometry.hpp>

namespace fxr::panel {

PanelSpec default_spec(Controller controller) {
    const ControllerDescriptor& c = descriptor(controller);
    PanelSpec spec;
    spec.controller = controller;
    spec.glass_width = c.glass_width;
    spec.glass_height = c.glass_height;
    spec.bgr = c.bgr;
    spec.invert = c.invert;
    return spec;
}

Geometry geometry(const PanelSpec& spec) {
    const ControllerDescriptor& c = descriptor(spec.controller);
    const std::uint8_t order = c.madctl_order[static_cast<std::size_t>(spec.rotation & 3)];
    const bool exchanged = (order & kMadctlMV) != 0;
    const int spare_columns = c.gram_columns - spec.glass_width;  // beyond the glass's right edge
    const int spare_rows = c.gram_rows - spec.glass_height;       // below the glass's bottom edge
    // CASET addresses GRAM columns (rows after MV), RASET the other axis; a mirrored axis starts
    // counting at the far end of GRAM, past the spare part.
    const int column_axis_spare = (order & kMadctlMX) != 0 ? spare_columns : 0;
    const int row_axis_spare = (order & kMadctlMY) != 0 ? spare_rows : 0;
    Geometry g{};
    g.width = exchanged ? spec.glass_height : spec.glass_width;
    g.height = exchanged ? spec.glass_width : spec.glass_height;
    g.column_offset = spec.offset ? (*spec.offset)[0] : exchanged ? row_axis_spare : column_axis_spare;
    g.row_offset = spec.offset ? (*spec.offset)[1] : exchanged ? column_axis_spare : row_axis_spare;
    g.madctl = static_cast<std::uint8_t>(order | (spec.bgr ? kMadctlBGR : 0));
    return g;
}

std::array<int, 2> gram_extent(const PanelSpec& spec) {
    const ControllerDescriptor& c = descriptor(spec.controller);
    const bool turned = (spec.rotation & 1) != 0;
    return turned ? std::array{c.gram_rows, c.gram_columns} : std::array{c.gram_columns, c.gram_rows};
}

PanelStatus check_spec(const PanelSpec& spec) {
    const ControllerDescriptor& c = descriptor(spec.controller);
    if (spec.rotation < 0 || spec.rotation > 3) return PanelStatus::bad_rotation;
    if (spec.glass_width < 1 || spec.glass_width > c.gram_columns || spec.glass_height < 1 ||
        spec.glass_height > c.gram_rows) {
        return PanelStatus::glass_too_large;
    }
    const Geometry g = geometry(spec);
    const auto [column_limit, row_limit] = gram_extent(spec);
    if (g.column_offset < 0 || g.row_offset < 0 || g.column_offset + g.width > column_limit ||
        g.row_offset + g.height > row_limit) {
        return PanelStatus::offset_outside_memory;
    }
    return PanelStatus::ok;
}

}  // namespace fxr::panel
