#include "panel_messages.hpp"

namespace fxr::panel {

host::Result<> result_of(PanelStatus status, const HostTransport& transport) {
    if (status == PanelStatus::ok) return {};
    if ((status == PanelStatus::write_failed || status == PanelStatus::line_failed) && !transport.failure().empty()) {
        return host::fail(transport.failure());
    }
    return host::fail(std::string(status_text(status)));
}

host::Result<> check_panel_spec(const PanelSpec& spec) {
    const PanelStatus status = check_spec(spec);
    if (status == PanelStatus::glass_too_large) {
        return host::fail(
            "panel size " + std::to_string(spec.glass_width) + "x" + std::to_string(spec.glass_height) +
            " does not fit the controller's 240x320 memory (give the native portrait size, e.g. 240x320, and "
            "--rotation 1 for landscape)");
    }
    if (status == PanelStatus::offset_outside_memory) {
        const Geometry g = geometry(spec);
        const auto [column_limit, row_limit] = gram_extent(spec);
        return host::fail("offset " + std::to_string(g.column_offset) + "," + std::to_string(g.row_offset) +
                          " puts the " + std::to_string(g.width) + "x" + std::to_string(g.height) +
                          " frame outside the controller's memory (" + std::to_string(column_limit) + "x" +
                          std::to_string(row_limit) + " in this rotation)");
    }
    if (status != PanelStatus::ok) return host::fail(std::string(status_text(status)));
    return {};
}

}  // namespace fxr::panel
