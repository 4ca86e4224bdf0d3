// X11 errors of a window another client destroyed (`xdotool windowclose`, a window manager's kill):
// Xlib's default handler prints "X Error of failed request: BadWindow" and ends the process with
// status 1. Watched here instead, a destroyed window is a closed one (exit 0, as closing it is).
// Its own file: <X11/Xlib.h> defines macros (Status, None, Bool) that the core's names would meet.
#pragma once

#include "result.hpp"

namespace fxr::host {

// Puts the handler in place of the one SDL installed (call after the window is open, on X11): a
// BadWindow or BadDrawable error marks the window lost; any other goes to the previous handler.
// Xlib's XSetErrorHandler is taken from libX11.so.6 (SDL's X11 driver has it loaded already; fxr
// links no Xlib), kept for the process; a failure is the user's line naming the package to
// install, and FXR_LOAD_X11 names another file to load.
Result<> watch_x11_errors();
// Whether a BadWindow / BadDrawable error came since watch_x11_errors.
bool x11_window_lost();

}  // namespace fxr::host
