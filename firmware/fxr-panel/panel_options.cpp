#include "panel_options.hpp"

#include <algorithm>
#include <charconv>

#include "file_io.hpp"
#include "text_lines.hpp"
#include "options.hpp"

namespace fxr::panel {

namespace {

// The settings: `--NAME VALUE` on the command line, `NAME = VALUE` in a config file.
constexpr host::OptionSpec kPanelSettings[] = {
    {"--panel", "st7789|ili9341", "controller (default st7789)"},
    {"--panel-size", "WxH",
     "glass in its native portrait orientation (default 240x240 for st7789,\n"
     "240x320 for ili9341)"},
    {"--rotation", "0..3", "quarter turns clockwise on the glass (default 0; 1 is landscape)"},
    {"--bgr", "yes|no", "colour filter B,G,R (default no for st7789, yes for ili9341)"},
    {"--invert", "yes|no", "INVON for IPS glass (default yes for st7789, no for ili9341)"},
    {"--offset", "X,Y", "CASET/RASET offset (default: where the glass sits in GRAM)"},
    {"--spidev", "PATH", "SPI device (default /dev/spidev0.0)"},
    {"--speed", "HZ", "SPI clock, e.g. 32000000 or 62.5M (default 32M)"},
    {"--spi-mode", "0..3", "SPI mode (default 0; 3 for modules without chip select)"},
    {"--gpiochip", "NAME|auto", "GPIO chip, e.g. gpiochip0 (default auto: the one labelled as below)"},
    {"--gpiochip-label", "PATTERN",
     "its label must match (default pinctrl-*: a Raspberry Pi's header;\n"
     "any: no check)"},
    {"--dc", "N", "the DC line's offset (default 25)"},
    {"--reset", "N|none", "the RESET line's offset, or none: not wired (default 27)"},
    {"--backlight", "N|none", "the backlight line's offset, or none: not wired (default 24)"},
    {"--full-refresh-every", "K", "send every K-th frame whole (default 0: only the first)"},
    {"--turn", "DEG", "the eye's turn about the vertical axis per frame (default 2)"},
};

constexpr host::OptionSpec kPanelRunOptions[] = {
    {"--config", "FILE", "settings file"},
    {"--emulate", "OUT.ppm", "drive an emulated panel instead and write what it shows"},
    {"--frames", "N", "stop after N frames (default: at SIGINT / SIGTERM / SIGHUP)"},
    {"--stats", "", "print bytes, windows and transfers per frame at the end"},
    {"--show-glass", "",
     "drive an emulated panel and show its glass in a window while the program\n"
     "runs (and after the last of --frames, until the window is closed)"},
    {"--outline-updates", "", "with --show-glass: outline the windows each frame's update sent"},
    {"--zoom", "N", "with --show-glass: N x N screen pixels a panel pixel (default: fit the screen)"},
};
constexpr int kMaxZoom = 64;

// What fxr render takes and the panel sets itself.
constexpr std::string_view kPanelSetsIt =
    "is not for fxr-panel: the panel sets the size and is the output (--emulate OUT.ppm writes what it shows)";
constexpr host::RefusedOption kRenderOnly[] = {
    {"--size", kPanelSetsIt}, {"-o", kPanelSetsIt}, {"--output", kPanelSetsIt}, {"--png", kPanelSetsIt}};

constexpr std::size_t kHelpColumn = 28;

}  // namespace

std::string panel_options_help() {
    return "Panel (also as NAME = VALUE lines in --config FILE; the command line wins):\n" +
           host::option_help(kPanelSettings, kHelpColumn) + "Run:\n" + host::option_help(kPanelRunOptions, kHelpColumn);
}

PanelSpec PanelOptions::spec() const {
    PanelSpec spec = default_spec(controller);
    if (panel_size) {
        spec.glass_width = (*panel_size)[0];
        spec.glass_height = (*panel_size)[1];
    }
    spec.rotation = rotation;
    if (bgr) spec.bgr = *bgr;
    if (invert) spec.invert = *invert;
    spec.offset = offset;
    return spec;
}

namespace {

std::optional<bool> parse_yes_no(std::string_view v) {
    if (v == "yes" || v == "on" || v == "true" || v == "1") return true;
    if (v == "no" || v == "off" || v == "false" || v == "0") return false;
    return std::nullopt;
}

std::optional<unsigned> parse_unsigned(std::string_view v, unsigned max) {
    const auto n = host::parse_count(v);
    if (!n || static_cast<unsigned>(*n) > max) return std::nullopt;
    return static_cast<unsigned>(*n);
}

// "32000000", "32M", "62.5M", "400k" -> Hz.
std::optional<std::uint32_t> parse_hz(std::string_view v) {
    std::uint64_t scale = 1;
    if (!v.empty() && (v.back() == 'M' || v.back() == 'k')) {
        scale = v.back() == 'M' ? 1'000'000 : 1'000;
        v.remove_suffix(1);
    }
    const std::size_t dot = v.find('.');
    const auto whole = host::parse_count(v.substr(0, dot));
    if (!whole) return std::nullopt;
    std::uint64_t hz = static_cast<std::uint64_t>(*whole) * scale;
    if (dot != std::string_view::npos) {
        const std::string_view fraction = v.substr(dot + 1);
        if (fraction.empty() || fraction.size() > 3 || !host::parse_count(fraction)) return std::nullopt;
        std::uint64_t digits = static_cast<std::uint64_t>(*host::parse_count(fraction)), divisor = 1;
        for (std::size_t i = 0; i < fraction.size(); ++i) divisor *= 10;
        if (scale % divisor != 0) return std::nullopt;
        hz += digits * (scale / divisor);
    }
    if (hz < 1'000 || hz > 125'000'000) return std::nullopt;
    return static_cast<std::uint32_t>(hz);
}

std::optional<std::array<int, 2>> parse_two(std::string_view v, char separator) {
    const std::size_t at = v.find(separator);
    if (at == std::string_view::npos) return std::nullopt;
    const auto a = host::parse_count(v.substr(0, at)), b = host::parse_count(v.substr(at + 1));
    if (!a || !b || *a > 4096 || *b > 4096) return std::nullopt;
    return std::array<int, 2>{*a, *b};
}

// A setting's name in a config file: its option's without the dashes.
std::string_view setting_name(const host::OptionSpec& option) { return option.name.substr(2); }

}  // namespace

host::Result<> apply_setting(std::string_view name, std::string_view value, PanelOptions& o) {
    const auto bad = [&](const char* expected) {
        return "bad value for " + std::string(name) + ": '" + std::string(value) + "' (" + expected + ")";
    };
    if (name == "panel") {
        const auto it = std::find(kControllerNames.begin(), kControllerNames.end(), value);
        if (it == kControllerNames.end()) return host::fail(bad("st7789 or ili9341"));
        o.controller = static_cast<Controller>(it - kControllerNames.begin());
    } else if (name == "panel-size") {
        const auto size = parse_two(value, 'x');
        if (!size || (*size)[0] < 1 || (*size)[1] < 1) return host::fail(bad("WxH, e.g. 240x240"));
        o.panel_size = size;
    } else if (name == "rotation") {
        const auto r = parse_unsigned(value, 3);
        if (!r) return host::fail(bad("0, 1, 2 or 3"));
        o.rotation = static_cast<int>(*r);
    } else if (name == "bgr" || name == "invert") {
        const auto yes = parse_yes_no(value);
        if (!yes) return host::fail(bad("yes or no"));
        (name == "bgr" ? o.bgr : o.invert) = yes;
    } else if (name == "offset") {
        const auto offset = parse_two(value, ',');
        if (!offset) return host::fail(bad("X,Y, non-negative"));
        o.offset = offset;
    } else if (name == "spidev") {
        if (value.empty()) return host::fail(bad("a device path such as /dev/spidev0.0"));
        o.spidev = std::string(value);
    } else if (name == "speed") {
        const auto hz = parse_hz(value);
        if (!hz) return host::fail(bad("1000 to 125000000 Hz, e.g. 32000000 or 62.5M"));
        o.speed_hz = *hz;
    } else if (name == "spi-mode") {
        const auto mode = parse_unsigned(value, 3);
        if (!mode) return host::fail(bad("0, 1, 2 or 3"));
        o.spi_mode = static_cast<std::uint8_t>(*mode);
    } else if (name == "gpiochip") {
        if (value.empty()) return host::fail(bad("a chip such as gpiochip0, or auto"));
        o.gpiochip.device = value == "auto" ? std::nullopt : std::optional(gpiochip_path(value));
    } else if (name == "gpiochip-label") {
        if (value.empty()) return host::fail(bad("a label pattern such as pinctrl-*, or any"));
        o.gpiochip.label = std::string(value);
    } else if (name == "dc" || name == "reset" || name == "backlight") {
        const auto line = parse_unsigned(value, 1023);
        if (name == "dc") {
            if (!line) return host::fail(bad("a line offset 0-1023"));
            o.dc_line = *line;
        } else {
            if (!line && value != "none") return host::fail(bad("a line offset 0-1023 or none"));
            (name == "reset" ? o.reset_line : o.backlight_line) = line;
        }
    } else if (name == "full-refresh-every") {
        const auto k = parse_unsigned(value, 1'000'000);
        if (!k) return host::fail(bad("0 to 1000000 frames"));
        o.full_refresh_every = static_cast<int>(*k);
    } else if (name == "turn") {
        const auto deg = host::parse_q16(value);
        if (!deg || *deg < -360 * (1 << 16) || *deg > 360 * (1 << 16)) return host::fail(bad("degrees, -360 to 360"));
        o.turn_deg_q16 = *deg;
    } else {
        std::vector<std::string_view> names;
        for (const host::OptionSpec& setting : kPanelSettings) names.push_back(setting_name(setting));
        return host::fail("unknown setting '" + std::string(name) + "'" + host::did_you_mean(name, names));
    }
    return {};
}

host::Result<> apply_config_text(std::string_view text, const std::string& source, PanelOptions& options) {
    for (const host::TextLine& text_line : host::text_lines(text)) {
        const std::uint32_t line_number = text_line.number;
        const std::string_view line = host::trimmed(text_line.text);
        if (line.empty()) continue;
        const auto where = source + ":" + std::to_string(line_number) + ": ";
        const std::size_t equals = line.find('=');
        if (equals == std::string_view::npos) return host::fail(where + "expected NAME = VALUE");
        if (auto r =
                apply_setting(host::trimmed(line.substr(0, equals)), host::trimmed(line.substr(equals + 1)), options);
            !r) {
            return host::fail(where + r.error());
        }
    }
    return {};
}

host::Result<> parse_panel_args(std::span<const std::string_view> args, PanelOptions& options,
                                host::SceneOptions& scene) {
    std::vector<host::Argument> arguments;
    if (auto r =
            host::read_arguments(args, {kPanelSettings, kPanelRunOptions, host::kSceneOptions}, arguments, kRenderOnly);
        !r) {
        return r;
    }
    // The files first, so that every command-line setting overrides them.
    for (const host::Argument& a : arguments) {
        if (!a.is("--config")) continue;
        const std::string path(a.value);
        const host::Result<std::string> text = host::read_file(path);
        if (!text) return host::fail("cannot read config: " + text.error());
        options.config_files.push_back(path);
        if (auto r = apply_config_text(*text, path, options); !r) return r;
    }
    for (const host::Argument& a : arguments) {
        if (a.is("--config")) continue;
        if (a.is("--stats")) {
            options.stats = true;
        } else if (a.is("--show-glass")) {
            options.show_glass = true;
        } else if (a.is("--outline-updates")) {
            options.outline_updates = true;
        } else if (a.is("--zoom")) {
            const auto n = host::parse_count(a.value);
            if (!n || *n < 1 || *n > kMaxZoom)
                return host::fail(a.bad_value() + " (1.." + std::to_string(kMaxZoom) + ")");
            options.glass_zoom = *n;
        } else if (a.is("--emulate")) {
            if (host::image_format(a.value) != host::ImageFormat::ppm) {
                return host::fail("bad value for --emulate: '" + std::string(a.value) +
                                  "' (a PPM file name, ending in .ppm)");
            }
            options.emulate = std::string(a.value);
        } else if (a.is("--frames")) {
            const auto n = host::parse_count(a.value);
            if (!n || *n < 1) return host::fail("bad value for --frames: '" + std::string(a.value) + "' (1 or more)");
            options.frames = *n;
        } else if (a.in(kPanelSettings)) {
            if (auto r = apply_setting(setting_name(*a.option), a.value, options); !r) return r;
        } else if (auto r = host::apply_scene_argument(a, scene); !r) {
            return r;
        }
    }
    if (!options.show_glass && (options.outline_updates || options.glass_zoom > 0)) {
        return host::fail(std::string(options.outline_updates ? "--outline-updates" : "--zoom") +
                          " needs --show-glass");
    }
    host::finish_scene_options(scene);
    return {};
}

}  // namespace fxr::panel
