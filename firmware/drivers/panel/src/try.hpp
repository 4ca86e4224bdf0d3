// Inside the library: return the status of `call` unless it is ok.
#pragma once

#include <fxr_panel/status.hpp>

#define FXR_PANEL_TRY(call)                                                                             \
    do {                                                                                                \
        if (const ::fxr::panel::PanelStatus status_ = (call); status_ != ::fxr::panel::PanelStatus::ok) \
            return status_;                                                                             \
    } while (false)
