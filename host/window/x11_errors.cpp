#include "x11_errors.hpp"

#include <atomic>
#include <utility>

#include <X11/Xlib.h>

#include "shared_library.hpp"

namespace fxr::host {
namespace {

constexpr OptionalLibrary kXlib{"libX11.so.6", "libx11-6", "FXR_LOAD_X11"};

std::atomic<bool> window_lost{false};
XErrorHandler previous_handler = nullptr;

int on_x11_error(Display* display, XErrorEvent* error) {
    if (error->error_code == BadWindow || error->error_code == BadDrawable) {
        window_lost = true;
        return 0;
    }
    return previous_handler != nullptr ? previous_handler(display, error) : 0;
}

// The library, open for as long as the function taken from it is used.
struct LoadedXlib {
    SharedLibrary library;
    decltype(&XSetErrorHandler) set_error_handler;
};

Result<LoadedXlib> load() {
    Result<SharedLibrary> library = kXlib.open();
    if (!library) return fail(library.error());
    decltype(&XSetErrorHandler) set_error_handler = nullptr;
    if (auto r = kXlib.take(*library, "XSetErrorHandler", set_error_handler); !r) return fail(r.error());
    return LoadedXlib{std::move(*library), set_error_handler};
}

}  // namespace

Result<> watch_x11_errors() {
    static const Result<LoadedXlib> xlib = load();
    if (!xlib) return fail(xlib.error());
    const XErrorHandler replaced = xlib->set_error_handler(on_x11_error);
    if (replaced != on_x11_error) previous_handler = replaced;
    return {};
}

bool x11_window_lost() { return window_lost; }

}  // namespace fxr::host
