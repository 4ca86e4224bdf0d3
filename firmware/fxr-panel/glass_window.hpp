// fxr-panel --show-glass: what the emulated panel's glass shows, in a window (host/window) while
// the program runs, upright as the viewer holds the module (the image --emulate writes), wrong
// --bgr, --invert or --rotation included; with --outline-updates each frame's changed-span windows
// outlined. After the last of --frames the window stays until it is closed. Only with SDL2.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>

#include "frame_window.hpp"
#include "panel_emulator.hpp"
#include "panel_program.hpp"

namespace fxr::panel {

class GlassWindow final : public FrameObserver {
public:
    // A window on `emulator`'s glass (the module of `spec`), `zoom` window pixels a panel pixel
    // (0: fit the screen); `frames` the run's length, if set, for the title.
    static host::Result<> open(const PanelEmulator& emulator, const PanelSpec& spec, int zoom, bool outline_updates,
                               std::optional<int> frames, std::unique_ptr<GlassWindow>& window);

    // Shows the glass; stops the run when the window was closed (or q / Escape).
    host::Result<> frame_shown(std::uint64_t index, const SendStats& sent, std::span<const Window> windows,
                               bool& stop) override;
    // After the last frame: keeps the glass on screen until the window is closed or `stop` is set
    // (at once when it was closed during the run).
    void hold(const std::atomic<bool>& stop);

private:
    GlassWindow(const PanelEmulator& emulator, const PanelSpec& spec, bool outline_updates, std::optional<int> frames)
        : emulator_(emulator), spec_(spec), outline_updates_(outline_updates), frames_(frames) {}

    const PanelEmulator& emulator_;
    PanelSpec spec_;
    bool outline_updates_;
    std::optional<int> frames_;
    std::uint64_t shown_ = 0;  // frames shown so far
    bool closed_ = false;      // the window was closed during the run
    std::unique_ptr<host::FrameWindow> window_;
};

}  // namespace fxr::panel
