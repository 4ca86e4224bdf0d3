#include "sdl_events.hpp"

#include <optional>

namespace fxr::host {

namespace {

std::optional<ViewKey> view_key_of(SDL_Keycode key) {
    switch (key) {
    case SDLK_1: return ViewKey::wire;
    case SDLK_2: return ViewKey::flat;
    case SDLK_3: return ViewKey::gouraud;
    case SDLK_4: return ViewKey::phong;
    case SDLK_m: return ViewKey::next_mode;
    case SDLK_c: return ViewKey::next_cull;
    case SDLK_b: return ViewKey::bands;
    case SDLK_SPACE: return ViewKey::turn;
    case SDLK_PLUS:
    case SDLK_EQUALS:
    case SDLK_KP_PLUS: return ViewKey::nearer;
    case SDLK_MINUS:
    case SDLK_KP_MINUS: return ViewKey::farther;
    case SDLK_LEFT: return ViewKey::light_left;
    case SDLK_RIGHT: return ViewKey::light_right;
    case SDLK_UP: return ViewKey::light_up;
    case SDLK_DOWN: return ViewKey::light_down;
    case SDLK_r: return ViewKey::home;
    case SDLK_s: return ViewKey::save;
    case SDLK_p: return ViewKey::print;
    case SDLK_q:
    case SDLK_ESCAPE: return ViewKey::quit;
    default: return std::nullopt;
    }
}

ViewInput of(ViewEvent event) { return {ViewInput::Kind::view_event, event}; }

}  // namespace

ViewInput view_input_of(const SDL_Event& e, HeldKeys& held) {
    switch (e.type) {
    case SDL_QUIT: return {ViewInput::Kind::quit};
    case SDL_WINDOWEVENT:
        if (e.window.event == SDL_WINDOWEVENT_CLOSE) return {ViewInput::Kind::quit};
        if (e.window.event == SDL_WINDOWEVENT_EXPOSED) return {ViewInput::Kind::redraw};
        return {};
    case SDL_MOUSEMOTION: {
        const bool left = (e.motion.state & SDL_BUTTON_LMASK) != 0, right = (e.motion.state & SDL_BUTTON_RMASK) != 0;
        if (!left && !right) return {};
        const bool light = right || held.shift;
        ViewEvent drag{light ? ViewEvent::Kind::light_drag : ViewEvent::Kind::drag};
        drag.dx = e.motion.xrel;
        drag.dy = e.motion.yrel;
        return of(drag);
    }
    case SDL_MOUSEWHEEL: {
        ViewEvent wheel{ViewEvent::Kind::wheel};
        wheel.notches = e.wheel.direction == SDL_MOUSEWHEEL_FLIPPED ? -e.wheel.y : e.wheel.y;
        return of(wheel);
    }
    case SDL_KEYUP:
        if (e.key.keysym.sym == SDLK_LSHIFT || e.key.keysym.sym == SDLK_RSHIFT) held.shift = false;
        return {};
    case SDL_KEYDOWN: {
        if (e.key.keysym.sym == SDLK_LSHIFT || e.key.keysym.sym == SDLK_RSHIFT) held.shift = true;
        const auto key = view_key_of(e.key.keysym.sym);
        if (!key) return {};
        ViewEvent pressed{ViewEvent::Kind::key};
        pressed.key = *key;
        return of(pressed);
    }
    default: return {};
    }
}

}  // namespace fxr::host
