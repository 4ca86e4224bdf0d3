// What a panel call reports: ok, or why it stopped. Every call of the library returns one (no
// exceptions, no messages built at run time); status_text() names it for a log.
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
    window_outside_frame,   // a window empty, or not inside the frame
    pixels_beyond_window,   // pixels given with no window open, or more than it holds
    rows_out_of_order,      // a band that is not the frame's next rows, or rows the source does not hold
};

// "write failed", "bad rotation", ...: a static string.
const char* status_text(PanelStatus status);

}  // namespace fxr::panel
