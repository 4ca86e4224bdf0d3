// The drivers' statuses (fxr_panel/status.hpp) as fxr-panel's messages.
#pragma once

#include <fxr_panel/geometry.hpp>
#include <fxr_panel/status.hpp>

#include "host_transport.hpp"
#include "result.hpp"

namespace fxr::panel {

// A success for ok; a failure with the transport's own message for a failed write or line, else
// with status_text().
host::Result<> result_of(PanelStatus status, const HostTransport& transport);

// check_spec()'s verdict, with the spec's numbers and a hint.
host::Result<> check_panel_spec(const PanelSpec& spec);

}  // namespace fxr::panel
