// Which windows to send to bring the panel from the frame it shows to the next one.
//
// Per row, the runs of changed pixels; two runs are merged when resending the unchanged pixels
// between them costs less than opening another window (2 bytes per pixel against
// kWindowOpenBytes = 11: gaps of up to 5 pixels). A window of the rows above is extended down by a
// row when the row's runs lie within its columns and resending that whole row of the window costs
// no more than sending the runs in windows of their own; identical runs in adjacent rows thus
// always become one window.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "panel_driver.hpp"

namespace fxr::panel {

struct UpdatePlan {
    std::vector<Window> windows;
    std::size_t bytes = 0;  // on the bus for all of them: window_bytes() summed
};

// The plan from `shown` to `next` (both width x height RGB565, row-major). Empty when equal.
UpdatePlan plan_changed_windows(std::span<const std::uint16_t> shown, std::span<const std::uint16_t> next, int width,
                                int height);

} // namespace fxr::panel
