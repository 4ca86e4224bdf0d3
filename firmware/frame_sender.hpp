// Sends frames to the panel: the first one whole, then only the changed windows
// (plan_changed_windows) against the copy of what the panel shows, or the whole frame again every
// K frames or whenever that is cheaper.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "panel_driver.hpp"

namespace fxr::panel {

struct SendStats {
    std::vector<Window> windows;  // the windows opened for the frame, in the order sent
    bool full = false;        // the whole frame was sent
};

class FrameSender {
public:
    // full_refresh_every: send every K-th frame whole (0: only the first).
    FrameSender(PanelDriver& driver, int full_refresh_every)
        : driver_(driver), full_refresh_every_(full_refresh_every) {}

    Problem send(std::span<const std::uint16_t> frame, SendStats& stats);

private:
    PanelDriver& driver_;
    int full_refresh_every_;
    std::uint64_t frames_sent_ = 0;
    std::vector<std::uint16_t> shown_;  // what the panel's GRAM holds; empty when unknown
};

} // namespace fxr::panel
