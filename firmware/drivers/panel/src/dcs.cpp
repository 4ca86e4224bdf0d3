#include <fxr_panel/dcs.hpp>

#include "try.hpp"

namespace fxr::panel {

PanelStatus DcsBus::flush() {
    if (buffered_ == 0) return PanelStatus::ok;
    const std::size_t count = buffered_;
    buffered_ = 0;
    return transport_.write(bus_buffer_.first(count)) ? PanelStatus::ok : PanelStatus::write_failed;
}

PanelStatus DcsBus::command(std::uint8_t code, std::span<const std::uint8_t> parameters) {
    FXR_PANEL_TRY(flush());  // the pixels before it, in order
    FXR_PANEL_TRY(set_line(Line::dc, false));
    const std::uint8_t bytes[1] = {code};
    if (!transport_.write(bytes)) return PanelStatus::write_failed;
    FXR_PANEL_TRY(set_line(Line::dc, true));
    if (parameters.empty()) return PanelStatus::ok;
    return transport_.write(parameters) ? PanelStatus::ok : PanelStatus::write_failed;
}

PanelStatus DcsBus::address_range(std::uint8_t code, int first, int last) {
    const auto high = [](int v) { return static_cast<std::uint8_t>(v >> 8); };
    const auto low = [](int v) { return static_cast<std::uint8_t>(v & 0xFF); };
    const std::uint8_t range[4] = {high(first), low(first), high(last), low(last)};
    return command(code, range);
}

PanelStatus DcsBus::pixels(std::span<const std::uint16_t> pixels) {
    for (const std::uint16_t pixel : pixels) {
        for (const std::uint8_t byte :
             {static_cast<std::uint8_t>(pixel >> 8), static_cast<std::uint8_t>(pixel & 0xFF)}) {
            bus_buffer_[buffered_++] = byte;
            if (buffered_ == bus_buffer_.size()) FXR_PANEL_TRY(flush());
        }
    }
    return PanelStatus::ok;
}

}  // namespace fxr::panel
