// fxr-panel as a function: options, the body, the transport (spidev + libgpiod, or the emulator
// with --emulate), the frame loop, the orderly stop.
#pragma once

#include <atomic>
#include <cstdint>
#include <iosfwd>
#include <span>
#include <string_view>

#include <fxr_panel/driver.hpp>
#include <fxr_panel/frame_sender.hpp>

#include "counting_transport.hpp"
#include "panel_options.hpp"
#include "turning_body.hpp"

namespace fxr::panel {

struct RunTotals {
    std::uint64_t frames = 0;
    BusCounts later;  // every frame after the first (which is sent whole), summed
    std::uint64_t later_windows = 0;
    std::uint64_t later_full_frames = 0;
};

// Told of each frame once it is on the panel (fxr-panel --show-glass: glass_window.hpp).
class FrameObserver {
public:
    virtual ~FrameObserver() = default;
    // Frame `index` was sent as `sent` says, in `windows` (in the order sent). Sets `stop` to end
    // the run there; a failure carries the message.
    virtual host::Result<> frame_shown(std::uint64_t index, const SendStats& sent, std::span<const Window> windows,
                                       bool& stop) = 0;
};

// Starts the panel, sends frames of `body` until options.frames are shown or `stop` is set (or
// `observer`, if any, stops it), and leaves the panel showing the last one. `counter` must be the
// driver's transport. On failure the panel is forced off (PanelDriver::force_off) and the message
// returned.
host::Result<> show_frames(PanelDriver& driver, const CountingTransport& counter, TurningBody& body,
                           const PanelOptions& options, const std::atomic<bool>& stop, std::ostream& progress,
                           RunTotals& totals, FrameObserver* observer = nullptr);

// The whole program: exit status 0 on success (also when stopped by `stop`), 1 on a runtime
// failure, 2 on bad usage.
int run_panel(std::span<const std::string_view> args, std::ostream& out, std::ostream& err,
              const std::atomic<bool>& stop);

std::string panel_usage();

}  // namespace fxr::panel
