#include <fxr_panel/status.hpp>

namespace fxr::panel {

const char* status_text(PanelStatus status) {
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
