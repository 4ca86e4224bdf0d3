#include "view_state.hpp"

#include <algorithm>
#include <cmath>

#include "options.hpp"

namespace fxr::host {

namespace {

// The view's own options, beside kSizeOptions and kSceneOptions.
constexpr OptionSpec kViewOptions[] = {
    {"--zoom", "N", "each frame pixel as N x N window pixels, 1..64 (default: the largest that fits the screen)"},
    {"--band-rows", "N", "start with bands of N rows (fxr render --band-rows; `b` toggles bands of 16)"},
};

constexpr std::string_view kRenderOnly =
    "is not for fxr view: `s` saves the frame shown, `p` prints its fxr render command";
constexpr RefusedOption kRefused[] = {{"--output", kRenderOnly},
                                      {"-o", kRenderOnly},
                                      {"--png", kRenderOnly},
                                      {"--frames", kRenderOnly},
                                      {"--stats", kRenderOnly},
                                      {"--turntable", kRenderOnly},
                                      {"--scene", "is not for fxr view: it shows one model"}};
constexpr int kMaxZoom = 64;

constexpr double kOneQ16 = 65536.0;
constexpr double kMinDistance = 1.0 / 64;  // units: the eye never reaches the view point
constexpr double kMaxDistance = 512;       // units: the eye stays within the scene's +-1024

// The tokens of an argument as read: the operand, the flag, or the option and its value.
void append_tokens(const Argument& a, std::vector<std::string>& tokens) {
    if (a.option == nullptr) {
        tokens.emplace_back(a.value);
        return;
    }
    tokens.emplace_back(a.option->name);
    if (!a.option->value_name.empty()) tokens.emplace_back(a.value);
}

// A shell word: as it is when it holds only characters no shell treats specially, else quoted.
std::string shell_word(std::string_view word) {
    const bool plain = !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               std::string_view("_./,:=+-%@").find(c) != std::string_view::npos;
    });
    if (plain) return std::string(word);
    std::string quoted = "'";
    for (const char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

std::string vec3_text(const Vec3q16& v) { return q16_decimal(v.x) + "," + q16_decimal(v.y) + "," + q16_decimal(v.z); }

std::string hex_color(Rgb888 c) {
    constexpr char kDigits[] = "0123456789abcdef";
    std::string text;
    for (const std::uint8_t channel : {c.r, c.g, c.b}) {
        text += kDigits[channel >> 4];
        text += kDigits[channel & 0xF];
    }
    return text;
}

template <typename Enum, std::size_t N>
Enum next_of(Enum value) {
    return static_cast<Enum>((static_cast<std::size_t>(value) + 1) % N);
}

// Light 0 turned: a point light about the vertical line through the view point, a directional
// light's direction about the origin.
void turn_light(ViewState& s, double azimuth, double elevation) {
    LightSource& light = s.options.scene.lighting.lights[0];
    const Vec3q16 centre = light.kind == LightSource::Kind::point ? s.options.scene.camera.target : Vec3q16{};
    light.position = orbit_point(light.position, centre, azimuth, elevation, 1);
    s.light_moved = true;
}

void move_eye(ViewState& s, double azimuth, double elevation, double scale) {
    Camera& camera = s.options.scene.camera;
    camera.eye = orbit_point(camera.eye, camera.target, azimuth, elevation, scale);
}

ViewUpdate apply_key(ViewState s, ViewKey key) {
    ShadeMode& mode = s.options.scene.mode;
    ViewAction action = ViewAction::none;
    switch (key) {
    case ViewKey::wire: mode = ShadeMode::wire; break;
    case ViewKey::flat: mode = ShadeMode::flat; break;
    case ViewKey::gouraud: mode = ShadeMode::gouraud; break;
    case ViewKey::phong: mode = ShadeMode::phong; break;
    case ViewKey::next_mode: mode = next_of<ShadeMode, kModeNames.size()>(mode); break;
    case ViewKey::next_cull: s.options.scene.cull = next_of<CullMode, kCullNames.size()>(s.options.scene.cull); break;
    case ViewKey::bands: s.options.band_rows = s.options.band_rows > 0 ? 0 : kViewBandRows; break;
    case ViewKey::turn: s.turning = !s.turning; break;
    case ViewKey::nearer: move_eye(s, 0, 0, kWheelStep); break;
    case ViewKey::farther: move_eye(s, 0, 0, 1 / kWheelStep); break;
    case ViewKey::light_left: turn_light(s, -kKeyDegrees, 0); break;
    case ViewKey::light_right: turn_light(s, kKeyDegrees, 0); break;
    case ViewKey::light_up: turn_light(s, 0, kKeyDegrees); break;
    case ViewKey::light_down: turn_light(s, 0, -kKeyDegrees); break;
    case ViewKey::home: s.options.scene.camera = s.home_camera; break;
    case ViewKey::save: action = ViewAction::save; break;
    case ViewKey::print: action = ViewAction::print; break;
    case ViewKey::quit: action = ViewAction::quit; break;
    }
    const bool changed = action == ViewAction::none;  // (turn too: the title says whether it turns)
    return {std::move(s), changed, action};
}

}  // namespace

std::string view_usage() {
    return "usage: fxr view [MODEL.obj] [options]\n"
           "Shows MODEL.obj (default: a built-in cow) in a window, rendered by the core as fxr render does.\n"
           "Mouse: drag turns the eye about the view point (with Shift: the light), the wheel moves it nearer\n"
           "or farther. Keys: 1 2 3 4 wire / flat / gouraud / phong (m: the next), c the next cull mode,\n"
           "arrows turn the light, b bands on / off, space turn / pause, + - nearer / farther, r the first\n"
           "eye, s save the frame as PNG, p print the fxr render command of what is shown, q or Escape quit.\n" +
           option_help(kViewOptions) + size_help() + scene_help();
}

Result<> parse_view_args(std::span<const std::string_view> args, ViewState& state, int& zoom) {
    std::vector<Argument> arguments;
    if (auto r = read_arguments(args, {kViewOptions, kSizeOptions, kSceneOptions}, arguments, kRefused); !r) return r;
    zoom = 0;
    for (const Argument& a : arguments) {
        if (a.is("--zoom")) {
            const auto n = parse_count(a.value);
            if (!n || *n < 1 || *n > kMaxZoom) return fail(a.bad_value() + " (1.." + std::to_string(kMaxZoom) + ")");
            zoom = *n;
            continue;
        }
        if (a.is("--band-rows")) {
            const auto rows = parse_count(a.value);
            if (!rows || *rows < 1 || *rows > kMaxFrameSide)
                return fail(a.bad_value() + " (1.." + std::to_string(kMaxFrameSide) + ")");
            state.options.band_rows = *rows;
            continue;
        }
        if (auto r = apply_scene_argument(a, state.options); !r) return r;
        if (a.is("--light") || a.is("--sun")) {
            append_tokens(a, state.lights_given);
        } else if (!a.is("--eye") && !a.is("--mode") && !a.is("--cull")) {
            append_tokens(a, state.passed_on);
        }
    }
    finish_scene_options(state.options);
    state.home_camera = state.options.scene.camera;
    return {};
}

Vec3q16 orbit_point(const Vec3q16& point, const Vec3q16& centre, double azimuth, double elevation, double scale) {
    constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180;
    const double dx = (point.x - centre.x) / kOneQ16, dy = (point.y - centre.y) / kOneQ16,
                 dz = (point.z - centre.z) / kOneQ16;
    const double distance = std::clamp(std::sqrt(dx * dx + dy * dy + dz * dz) * scale, kMinDistance, kMaxDistance);
    const double around = std::atan2(dx, dz) + azimuth * kRadiansPerDegree;
    const double limit = kMaxElevation * kRadiansPerDegree;
    const double up =
        std::clamp(std::atan2(dy, std::sqrt(dx * dx + dz * dz)) + elevation * kRadiansPerDegree, -limit, limit);
    const auto q16 = [](double centre_q16, double offset) {
        const double v = std::round(centre_q16 + offset * kOneQ16);
        return static_cast<std::int32_t>(std::clamp(v, -double{kMaxSceneQ16}, double{kMaxSceneQ16}));
    };
    return {q16(centre.x, distance * std::cos(up) * std::sin(around)), q16(centre.y, distance * std::sin(up)),
            q16(centre.z, distance * std::cos(up) * std::cos(around))};
}

ViewUpdate apply_view_event(const ViewState& state, const ViewEvent& event) {
    ViewState s = state;
    switch (event.kind) {
    case ViewEvent::Kind::drag:
        // Dragging right turns the body right (the eye left); dragging down shows it from above.
        move_eye(s, -event.dx * kDragDegreesPerPixel, event.dy * kDragDegreesPerPixel, 1);
        return {std::move(s), event.dx != 0 || event.dy != 0};
    case ViewEvent::Kind::light_drag:
        turn_light(s, event.dx * kDragDegreesPerPixel, -event.dy * kDragDegreesPerPixel);
        return {std::move(s), event.dx != 0 || event.dy != 0};
    case ViewEvent::Kind::wheel:
        move_eye(s, 0, 0, std::pow(kWheelStep, event.notches));
        return {std::move(s), event.notches != 0};
    case ViewEvent::Kind::tick:
        if (!s.turning) return {std::move(s), false};
        move_eye(s, kTurnDegrees, 0, 1);
        return {std::move(s), true};
    case ViewEvent::Kind::key: return apply_key(std::move(s), event.key);
    }
    return {std::move(s), false};
}

std::string render_command_line(const ViewState& state, std::string_view program) {
    const Scene& scene = state.options.scene;
    std::vector<std::string> words{std::string(program), "render"};
    words.insert(words.end(), state.passed_on.begin(), state.passed_on.end());
    if (state.light_moved) {
        const Lighting& l = scene.lighting;
        const auto& given = state.options.given.lights;
        for (std::int32_t i = 0; i < l.light_count; ++i) {
            const LightSource& light = l.lights[static_cast<std::size_t>(i)];
            const std::size_t index = static_cast<std::size_t>(i);
            std::string color;  // a given light's colour; the others are white at --diffuse's level
            if (index < given.size() && given[index].color) color = ":" + hex_color(*given[index].color);
            words.emplace_back(light.kind == LightSource::Kind::point ? "--light" : "--sun");
            words.push_back(vec3_text(light.position) + color);
        }
    } else {
        words.insert(words.end(), state.lights_given.begin(), state.lights_given.end());
    }
    words.insert(words.end(), {"--eye", vec3_text(scene.camera.eye), "--mode",
                               std::string(kModeNames[static_cast<std::size_t>(scene.mode)]), "--cull",
                               std::string(kCullNames[static_cast<std::size_t>(scene.cull)])});
    if (state.options.band_rows > 0)
        words.insert(words.end(), {"--band-rows", std::to_string(state.options.band_rows)});
    std::string line;
    for (const std::string& word : words) line += (line.empty() ? "" : " ") + shell_word(word);
    return line;
}

}  // namespace fxr::host
