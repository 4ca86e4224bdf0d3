// fxr-panel's settings: the panel, the bus and lines, the run. Each setting has one name, used as
// `--NAME VALUE` on the command line and as `NAME = VALUE` in the config file (--config FILE:
// one setting a line, '#' starts a comment, blank lines ignored). The command line overrides the file.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fxr_panel/geometry.hpp>

#include "command_line.hpp"
#include "gpio_chip.hpp"
#include "scene_options.hpp"
#include "result.hpp"

namespace fxr::panel {

struct PanelOptions {
    // Panel: the controller's defaults (default_spec) unless set.
    Controller controller = Controller::st7789;
    std::optional<std::array<int, 2>> panel_size;  // native glass columns x rows
    int rotation = 0;
    std::optional<bool> bgr, invert;
    std::optional<std::array<int, 2>> offset;
    // Bus and lines (Raspberry Pi defaults: SPI0 CE0, DC on GPIO25, RESET on GPIO27, backlight on GPIO24).
    std::string spidev = "/dev/spidev0.0";
    std::uint32_t speed_hz = 32'000'000;
    std::uint8_t spi_mode = 0;
    ChipRequest gpiochip;  // default: the chip labelled pinctrl-* (the header's on every Raspberry Pi)
    unsigned dc_line = 25;
    std::optional<unsigned> reset_line = 27;      // none: not wired
    std::optional<unsigned> backlight_line = 24;  // none: not wired (always lit)
    // The run (command line only, except full-refresh-every and turn).
    std::optional<std::string> emulate;  // write what the emulated panel shows to this PPM
    std::optional<int> frames;           // stop after this many; none: until SIGINT/SIGTERM/SIGHUP
    int full_refresh_every = 0;
    std::int32_t turn_deg_q16 = 2 << 16;  // eye's turn per frame, degrees Q16.16
    bool stats = false;
    bool show_glass = false;                // the emulated glass in a window (glass_window.hpp)
    bool outline_updates = false;           // with show_glass: outline each frame's changed-span windows
    int glass_zoom = 0;                     // with show_glass: window pixels a panel pixel; 0: fit the screen
    std::vector<std::string> config_files;  // the --config files read

    PanelSpec spec() const;
};

// Applies one setting; fails, with the message, on an unknown name or a bad value.
host::Result<> apply_setting(std::string_view name, std::string_view value, PanelOptions& options);

// Applies the settings of a config file's text; a failure's message is "SOURCE:LINE: ...".
host::Result<> apply_config_text(std::string_view text, const std::string& source, PanelOptions& options);

// The help of the settings (as options: --NAME) and of the run's options (--config, --emulate,
// --frames, --stats).
std::string panel_options_help();

// Reads fxr-panel's arguments: panel settings, --config FILE (read first, whatever its position),
// --emulate, --frames, --stats, --show-glass, --outline-updates, --zoom go into `options`; the model and the scene options into `scene`
// (finished: finish_scene_options). Fails with the message of bad usage.
host::Result<> parse_panel_args(std::span<const std::string_view> args, PanelOptions& options,
                                host::SceneOptions& scene);

}  // namespace fxr::panel
