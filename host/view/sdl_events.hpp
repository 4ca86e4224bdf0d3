// SDL's events as fxr view's (view_state.hpp): the mouse and the keys of the window, the window's
// closing and exposure. Nothing here changes the view; apply_view_event does.
#pragma once

#include <SDL.h>

#include "view_state.hpp"

namespace fxr::host {

struct ViewInput {
    enum class Kind { ignored, view_event, redraw, quit } kind = Kind::ignored;
    ViewEvent event{ViewEvent::Kind::tick};  // view_event only
};

// A drag with the left button turns the eye; with Shift (or the right button) the light.
ViewInput view_input_of(const SDL_Event& e);

} // namespace fxr::host
