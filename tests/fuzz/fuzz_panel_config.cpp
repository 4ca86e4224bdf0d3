// libFuzzer target: fxr-panel's config file (firmware/fxr-panel/panel_options.hpp, apply_config_text) on
// arbitrary text, and the command lines of fxr-panel (parse_panel_args) and fxr render
// (parse_render_options) made from the same text. The config must fail with "SOURCE:LINE: ..."
// (LINE within the text) or succeed with every setting inside the range its help states; the text
// applied line by line must give the same result as the whole text.
// The command lines: each config line NAME = VALUE becomes --NAME=VALUE, and a line starting with
// '-' is taken as command-line words (split at blanks; --config, which reads a file, left out, and
// words beyond 64 characters).
// Where the config succeeds and no line is such words, fxr-panel's command line must give the same
// settings (one name for both, panel_options.hpp). Whatever the words, a command line either fails
// with a message or gives settings in range and a scene the core takes: lighting in range
// (lighting_in_range), and a view make_view builds or refuses only as bad_camera.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <fxr/detail/shade.hpp>
#include <fxr/detail/view.hpp>

#include "panel_options.hpp"
#include "render_command.hpp"
#include "text_lines.hpp"

namespace {

const std::string kSource = "fuzz.conf";

bool in_range(unsigned line) { return line <= 1023; }

void check_ranges(const fxr::panel::PanelOptions& o) {
    if (o.rotation < 0 || o.rotation > 3 || o.spi_mode > 3) std::abort();
    if (o.speed_hz < 1'000 || o.speed_hz > 125'000'000) std::abort();
    if (!in_range(o.dc_line) || (o.reset_line && !in_range(*o.reset_line)) ||
        (o.backlight_line && !in_range(*o.backlight_line))) {
        std::abort();
    }
    if (o.full_refresh_every < 0 || o.full_refresh_every > 1'000'000) std::abort();
    if (o.turn_deg_q16 < -360 * 65536 || o.turn_deg_q16 > 360 * 65536) std::abort();
    if (o.panel_size &&
        ((*o.panel_size)[0] < 1 || (*o.panel_size)[1] < 1 || (*o.panel_size)[0] > 4096 || (*o.panel_size)[1] > 4096)) {
        std::abort();
    }
    if (o.offset && ((*o.offset)[0] < 0 || (*o.offset)[1] < 0 || (*o.offset)[0] > 4096 || (*o.offset)[1] > 4096)) {
        std::abort();
    }
    if (o.spidev.empty() || (o.gpiochip.device && o.gpiochip.device->empty())) std::abort();
}

bool same(const fxr::panel::PanelOptions& a, const fxr::panel::PanelOptions& b) {
    return a.controller == b.controller && a.panel_size == b.panel_size && a.rotation == b.rotation && a.bgr == b.bgr &&
           a.invert == b.invert && a.offset == b.offset && a.spidev == b.spidev && a.speed_hz == b.speed_hz &&
           a.spi_mode == b.spi_mode && a.gpiochip.device == b.gpiochip.device && a.gpiochip.label == b.gpiochip.label &&
           a.dc_line == b.dc_line && a.reset_line == b.reset_line && a.backlight_line == b.backlight_line &&
           a.full_refresh_every == b.full_refresh_every && a.turn_deg_q16 == b.turn_deg_q16;
}

// The words of the command lines the text makes (see the top), and whether a line gave raw words.
struct CommandLine {
    std::vector<std::string> words;
    bool raw = false;
};

CommandLine command_line_of(std::string_view text) {
    CommandLine c;
    for (const fxr::host::TextLine& text_line : fxr::host::text_lines(text)) {
        std::string_view line = text_line.text;
        if (!line.empty() && line[0] == '-') {
            c.raw = true;
            for (std::size_t at = 0; at < line.size();) {
                const std::size_t blank = std::min(line.find(' ', at), line.size());
                if (blank > at) c.words.emplace_back(line.substr(at, blank - at));
                at = blank + 1;
            }
            continue;
        }
        line = fxr::host::trimmed(line);
        if (line.empty()) continue;
        const std::size_t equals = line.find('=');
        c.words.push_back(
            "--" + std::string(fxr::host::trimmed(line.substr(0, equals))) +
            (equals == std::string_view::npos ? "" : "=" + std::string(fxr::host::trimmed(line.substr(equals + 1)))));
    }
    return c;
}

// The scene the options give is one the core renders (or refuses only for the camera's geometry).
void check_scene(const fxr::host::SceneOptions& o) {
    if (o.width < 1 || o.height < 1 || o.width > fxr::kMaxFrameSide || o.height > fxr::kMaxFrameSide) std::abort();
    if (!fxr::detail::lighting_in_range(o.scene.lighting)) std::abort();
    fxr::detail::View view{};
    const fxr::Status status = fxr::detail::make_view(o.scene.camera, {o.width, o.height}, fxr::kWorkSpaceBounds, view);
    if (status != fxr::Status::ok && status != fxr::Status::bad_camera) std::abort();
}

void check_command_lines(std::string_view text, const fxr::host::Result<>& config_read,
                         const fxr::panel::PanelOptions& config) {
    const CommandLine line = command_line_of(text);
    std::vector<std::string_view> args;
    for (const std::string& w : line.words) {
        // (A word beyond 64 characters: its "did you mean" costs an edit distance to every option,
        // 0.1 s a run under the fuzzer's instrumentation; not worth the time here.)
        if (w == "--config" || w.starts_with("--config=") || w.size() > 64) return;
        args.push_back(w);
    }
    fxr::panel::PanelOptions panel;
    fxr::host::SceneOptions scene;
    const fxr::host::Result<> panel_read = fxr::panel::parse_panel_args(args, panel, scene);
    if (config_read && !line.raw && (!panel_read || !same(panel, config))) std::abort();
    if (panel_read) {
        check_ranges(panel);
        if (panel.frames && *panel.frames < 1) std::abort();
        check_scene(scene);
    }
    fxr::host::RenderOptions render;
    if (fxr::host::parse_render_options(args, render)) {
        if (render.frames < 1 || render.frames > 1000000 || render.band_rows < 0 ||
            render.band_rows > fxr::kMaxFrameSide)
            std::abort();
        if (render.scene_stats && !render.scene_file) std::abort();
        check_scene(render);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    fxr::panel::PanelOptions whole;
    const fxr::host::Result<> read = fxr::panel::apply_config_text(text, kSource, whole);
    // Each logical line (text_lines: LF, CRLF or CR; a continuation joins two) applied on its own:
    // after a blank line where it is not the first, so that a byte-order mark starting it stays
    // part of it (the reader skips marks at the text's start alone), and it is line 2 there.
    std::uint32_t bad_line = 0, alone_line = 1;
    fxr::panel::PanelOptions by_line;
    fxr::host::Result<> line_read;
    for (const fxr::host::TextLine& line : fxr::host::text_lines(text)) {
        alone_line = line.number == 1 ? 1 : 2;
        const std::string alone = (alone_line == 1 ? "" : "\n") + std::string(line.text);
        line_read = fxr::panel::apply_config_text(alone, kSource, by_line);
        if (!line_read) {
            bad_line = line.number;
            break;
        }
    }
    if (!read) {
        // The first bad line, found again on its own (there as line alone_line).
        const std::string& problem = read.error();
        if (line_read || problem.rfind(kSource + ":", 0) != 0) std::abort();
        const long line = std::atol(problem.c_str() + kSource.size() + 1);
        if (line != static_cast<long>(bad_line)) std::abort();
        const std::string message = problem.substr(problem.find(": ") + 2);
        if (line_read.error() != kSource + ":" + std::to_string(alone_line) + ": " + message) std::abort();
        check_command_lines(text, read, whole);
        return 0;
    }
    if (!line_read || !same(whole, by_line)) std::abort();
    check_ranges(whole);
    check_command_lines(text, read, whole);
    return 0;
}
