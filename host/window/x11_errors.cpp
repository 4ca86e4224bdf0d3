#include "x11_errors.hpp"

#include <atomic>

#include <X11/Xlib.h>

namespace fxr::host {
namespace {

std::atomic<bool> window_lost{false};
XErrorHandler previous_handler = nullptr;

int on_x11_error(Display* display, XErrorEvent* error) {
    if (error->error_code == BadWindow || error->error_code == BadDrawable) {
        window_lost = true;
        return 0;
    }
    return previous_handler != nullptr ? previous_handler(display, error) : 0;
}

}  // namespace

void watch_x11_errors() {
    const XErrorHandler replaced = XSetErrorHandler(on_x11_error);
    if (replaced != on_x11_error) previous_handler = replaced;
}

bool x11_window_lost() { return window_lost; }

}  // namespace fxr::host
