// `fxr view`: a live window on the core's frames (view_state.hpp has the controls).
#pragma once

#include <iosfwd>
#include <span>
#include <string>
#include <string_view>

namespace fxr::host {

// The whole command: 0 when the window is closed (or q, Escape, Ctrl-C), 1 on a runtime failure
// (no display, a model that does not load), 2 on bad usage. `p` and `s` report on `out`.
int run_view(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

}  // namespace fxr::host
