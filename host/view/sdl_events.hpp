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

// The modifier as the events so far leave it: SDL's own (SDL_GetModState) is the keyboard's after
// all the events already queued, which a quick Shift-drag has released before its motion is read.
struct HeldKeys {
    bool shift = false;
};

// A drag with the left button turns the eye; with Shift (or the right button) the light.
ViewInput view_input_of(const SDL_Event& e, HeldKeys& held);

}  // namespace fxr::host
