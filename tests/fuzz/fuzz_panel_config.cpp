// libFuzzer target: fxr-panel's config file (firmware/panel_options.hpp, apply_config_text) on
// arbitrary text. It must fail with "SOURCE:LINE: ..." (LINE within the text) or succeed with
// every setting inside the range its help states; and the text applied line by line must give the
// same result as the whole text.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "panel_options.hpp"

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
    if (o.panel_size && ((*o.panel_size)[0] < 1 || (*o.panel_size)[1] < 1 || (*o.panel_size)[0] > 4096 ||
                         (*o.panel_size)[1] > 4096)) {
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

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    fxr::panel::PanelOptions whole;
    const fxr::panel::Problem problem = fxr::panel::apply_config_text(text, kSource, whole);
    int lines = 0;
    fxr::panel::PanelOptions by_line;
    fxr::panel::Problem line_problem;
    for (std::size_t at = 0; at < text.size() && !line_problem; ++lines) {
        const std::size_t end = text.find('\n', at);
        const std::size_t next = end == std::string_view::npos ? text.size() : end + 1;
        line_problem = fxr::panel::apply_config_text(text.substr(at, next - at), kSource, by_line);
        at = next;
    }
    if (problem) {
        // The first bad line, found again on its own (there as line 1).
        if (!line_problem || problem->rfind(kSource + ":", 0) != 0) std::abort();
        const int line = std::atoi(problem->c_str() + kSource.size() + 1);
        if (line != lines) std::abort();
        const std::string message = problem->substr(problem->find(": ") + 2);
        if (*line_problem != kSource + ":1: " + message) std::abort();
        return 0;
    }
    if (line_problem || !same(whole, by_line)) std::abort();
    check_ranges(whole);
    return 0;
}
