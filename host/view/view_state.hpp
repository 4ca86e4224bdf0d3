// fxr view's state and what an event does to it, apart from SDL and the window: the scene as
// `fxr render` would be given it (the render command's options), and how the viewer's mouse and
// keys change it. A pure function, "state + event -> new state and what to do", so that the
// controls are tested without a window (tests/unit/view_state_test.cpp).
//
// Angles are the viewer's (host double arithmetic); every eye and light position is rounded to
// Q16.16 when it is made, so that the command line `p` prints (exact decimals) renders the same
// bits as the window shows.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "render_command.hpp"
#include "result.hpp"

namespace fxr::host {

struct ViewState {
    RenderOptions options;     // the scene, the size, the bands: what the window shows
    Camera home_camera{};      // `r` returns the eye here
    bool turning = false;      // the eye turns about the vertical axis, a step each tick
    bool light_moved = false;  // the lights differ from the command line's: `p` prints them all
    // The arguments of `fxr view` that `p` passes on as given: all but the view's own and those
    // the view controls (--eye, --mode, --cull, --band-rows, and the lights once moved).
    std::vector<std::string> passed_on;
    std::vector<std::string> lights_given;  // the --light / --sun arguments, as given
};

inline constexpr int kViewBandRows = 16;             // `b`: bands of this many rows
inline constexpr double kDragDegreesPerPixel = 0.5;  // of the window's pixels
inline constexpr double kWheelStep = 0.9;            // the eye's distance is multiplied by this per notch nearer
inline constexpr double kKeyDegrees = 10;            // arrow keys: the light's turn
inline constexpr double kTurnDegrees = 2;            // space: the eye's turn per tick
inline constexpr double kMaxElevation = 89;          // degrees above or below the target's horizontal plane

enum class ViewKey {
    wire,
    flat,
    gouraud,
    phong,
    next_mode,  // 1 2 3 4, m
    next_cull,  // c
    bands,      // b
    turn,       // space: turn / pause
    nearer,
    farther,  // + -
    light_left,
    light_right,
    light_up,
    light_down,  // arrows
    home,        // r
    save,
    print,
    quit,  // s p q (Escape)
};

struct ViewEvent {
    enum class Kind { drag, light_drag, wheel, key, tick } kind;
    int dx = 0, dy = 0;  // drag: window pixels moved
    int notches = 0;     // wheel: positive away from the user (nearer)
    ViewKey key = ViewKey::quit;
};

enum class ViewAction { none, save, print, quit };

struct ViewUpdate {
    ViewState state;
    bool changed = false;  // the frame must be rendered again
    ViewAction action = ViewAction::none;
};

// The state of `fxr view ARGS`: parses them as fxr render's scene options (apply_scene_argument,
// finish_scene_options), plus --zoom and --band-rows. Fails with the message of bad usage.
Result<> parse_view_args(std::span<const std::string_view> args, ViewState& state, int& zoom);

ViewUpdate apply_view_event(const ViewState& state, const ViewEvent& event);

// `p`: the fxr render command line of what the window shows, for `program` (e.g. "fxr").
std::string render_command_line(const ViewState& state, std::string_view program);

// `point` turned about the vertical line through `centre` by `azimuth` degrees and raised by
// `elevation` degrees (the result kept within kMaxElevation of the horizontal plane), its distance
// from `centre` multiplied by `scale`; rounded to Q16.16 within the scene's +-1024.
Vec3q16 orbit_point(const Vec3q16& point, const Vec3q16& centre, double azimuth, double elevation, double scale);

std::string view_usage();

}  // namespace fxr::host
