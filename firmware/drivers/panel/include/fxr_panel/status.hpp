// What a display driver's call reports: ok, or why it stopped. Every call of the drivers returns
// one, the ST7789 / ILI9341's and the SSD0323's (firmware/drivers/oled/) alike (no exceptions, no messages
// built at run time); status_text() names it for a log.
#pragma once

#include <cstdint>

namespace fxr::panel {

enum class [[nodiscard]] PanelStatus : std::uint8_t{
    ok = 0,
    write_failed,           // Transport::write returned false (the transport knows why)
    line_failed,            // Transport::set_line returned false
    bad_rotation,           // PanelSpec::rotation outside 0..3
    glass_too_large,        // PanelSpec's glass larger than the controller's 240x320 memory
    offset_outside_memory,  // the offset puts the frame outside the controller's memory
    storage_too_small,      // a buffer the caller provides is shorter than its header says
    window_outside_frame,   // a window empty, or not inside the frame (the SSD0323: or not on byte bounds)
    pixels_beyond_window,   // pixels given with no window open, or more than it holds
    rows_out_of_order,      // a band that is not the frame's next rows, or rows the source does not hold
};

// "SPI write failed", "rotation must be 0, 1, 2 or 3", ...: a static string. In the header, so a
// header-only driver's program (the SSD0323's) needs no library.
constexpr const char* status_text(PanelStatus status) {
    switch (status) {
    case PanelStatus::ok: return "ok";
    case PanelStatus::write_failed: return "SPI write failed";
    case PanelStatus::line_failed: return "cannot set a control line";
    case PanelStatus::bad_rotation: return "rotation must be 0, 1, 2 or 3";
    case PanelStatus::glass_too_large: return "the glass does not fit the controller's 240x320 memory";
    case PanelStatus::offset_outside_memory: return "the offset puts the frame outside the controller's memory";
    case PanelStatus::storage_too_small: return "a buffer is shorter than needed";
    case PanelStatus::window_outside_frame: return "a window outside the frame";
    case PanelStatus::pixels_beyond_window: return "pixels beyond the open window";
    case PanelStatus::rows_out_of_order: return "band rows out of order";
    }
    return "unknown status";
}

}  // namespace fxr::panel
