// Which windows to send to bring the panel from the frame it shows to the next one (ST7789 /
// ILI9341: RGB565 windows, window_bytes()).
//
// Per row, the runs of changed pixels; two runs are merged when resending the unchanged pixels
// between them costs less than opening another window (2 bytes per pixel against
// kWindowOpenBytes = 11: gaps of up to 5 pixels). A window of the rows above is extended down by a
// row when the row's runs lie within its columns and resending that whole row of the window costs
// no more than sending the runs in windows of their own; identical runs in adjacent rows thus
// always become one window.
//
// The planner keeps only the windows still growing and one row's runs (caller storage,
// changed_span_entries()) and hands each window over as it is finished, so a plan needs no list:
// run it once without a sink to learn its cost, and again to send it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include <fxr_panel/driver.hpp>
#include <fxr_panel/status.hpp>

namespace fxr::panel {

// The rows compared: `next` and `shown` (what the panel shows) each hold the same frame rows,
// `width` pixels each (RGB565, row-major), the first of them frame row `first_row`: the windows'
// y are frame rows.
struct ChangedRows {
    std::span<const std::uint16_t> shown;
    std::span<const std::uint16_t> next;
    int width;
    int first_row = 0;
};

// One row's run of changed pixels, x0..x1 inclusive; taken: a growing window holds it.
struct SpanRun {
    int x0, x1;
    bool taken;
};

// Runs of one row never touch: between two there are at least kSeparatingGap unchanged pixels
// (a smaller gap is merged), so a row of `width` pixels holds at most changed_span_entries(width)
// runs, and as many windows are growing at a time (each holds one of the row's runs at least).
inline constexpr int kSeparatingGap = static_cast<int>((kWindowOpenBytes + kBytesPerPixel - 1) / kBytesPerPixel);
constexpr std::size_t changed_span_entries(int width) {
    return width < 1 ? 0 : static_cast<std::size_t>((width + kSeparatingGap) / (kSeparatingGap + 1));
}

// The planner's working storage, changed_span_entries(width) entries each (about 1.5 KB at 240 wide).
struct ChangedSpanScratch {
    std::span<Window> growing;
    std::span<Window> still_growing;
    std::span<SpanRun> runs;
};

// Receives each window of the plan when it is finished, in the order they finish: a status other
// than ok stops the plan and is returned.
struct WindowSink {
    void* context;
    PanelStatus (*take)(void* context, const Window& window);
};

struct PlanTotals {
    std::size_t windows = 0;
    std::size_t bytes = 0;  // on the bus for all of them: window_bytes() summed
};

// Plans `rows` (nothing when they are equal), giving each window to `sink` (none: only counted) and
// the counts to `totals`. storage_too_small: scratch shorter than changed_span_entries(width), or
// `shown` not as long as `next`.
PanelStatus plan_changed_windows(const ChangedRows& rows, const ChangedSpanScratch& scratch, const WindowSink* sink,
                                 PlanTotals& totals);

}  // namespace fxr::panel
