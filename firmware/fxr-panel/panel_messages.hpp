// The drivers' statuses (fxr_panel/status.hpp) as fxr-panel's messages.
#pragma once

#include <fxr_panel/geometry.hpp>
#include <fxr_panel/status.hpp>

#include "host_transport.hpp"
#include "problem.hpp"

namespace fxr::panel {

// nullopt for ok; the transport's own message for a failed write or line; else status_text().
Problem problem_of(PanelStatus status, const HostTransport& transport);

// check_spec()'s verdict, with the spec's numbers and a hint.
Problem spec_problem(const PanelSpec& spec);

}  // namespace fxr::panel
