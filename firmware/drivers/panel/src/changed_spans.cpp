#include <fxr_panel/changed_spans.hpp>

#include <utility>

#include "try.hpp"

namespace fxr::panel {

namespace {

std::size_t run_bytes(const SpanRun& run) {
    return kWindowOpenBytes + kBytesPerPixel * static_cast<std::size_t>(run.x1 - run.x0 + 1);
}

// The changed runs of row y (counted from the first row held), with gaps merged where resending
// them is cheaper than a new window. At most changed_span_entries(width) of them.
std::size_t changed_runs(const ChangedRows& rows, int y, std::span<SpanRun> runs) {
    std::size_t count = 0;
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(rows.width);
    for (int x = 0; x < rows.width; ++x) {
        const std::size_t i = row + static_cast<std::size_t>(x);
        if (rows.shown[i] == rows.next[i]) continue;
        const int gap = count == 0 ? 0 : x - runs[count - 1].x1 - 1;
        if (count > 0 && kBytesPerPixel * static_cast<std::size_t>(gap) < kWindowOpenBytes) {
            runs[count - 1].x1 = x;
        } else {
            runs[count++] = {x, x, false};
        }
    }
    return count;
}

}  // namespace

PanelStatus plan_changed_windows(const ChangedRows& rows, const ChangedSpanScratch& scratch, const WindowSink* sink,
                                 PlanTotals& totals) {
    totals = {};
    const std::size_t entries = changed_span_entries(rows.width);
    if (entries == 0 || rows.shown.size() != rows.next.size() || scratch.growing.size() < entries ||
        scratch.still_growing.size() < entries || scratch.runs.size() < entries) {
        return PanelStatus::storage_too_small;
    }
    const int height = static_cast<int>(rows.next.size() / static_cast<std::size_t>(rows.width));
    std::span<Window> growing = scratch.growing, still_growing = scratch.still_growing;  // last row: the row above
    std::size_t growing_count = 0;
    const auto finish = [&](const Window& w) {
        ++totals.windows;
        totals.bytes += window_bytes(w);
        return sink ? sink->take(sink->context, w) : PanelStatus::ok;
    };
    for (int y = 0; y < height; ++y) {
        const int frame_y = rows.first_row + y;
        const std::size_t run_count = changed_runs(rows, y, scratch.runs);
        const std::span<SpanRun> runs = scratch.runs.first(run_count);
        std::size_t still_count = 0;
        for (Window w : growing.first(growing_count)) {
            std::size_t alone = 0;  // the inside runs, each in a window of its own
            for (const SpanRun& r : runs) {
                if (!r.taken && r.x0 >= w.x0 && r.x1 <= w.x1) alone += run_bytes(r);
            }
            const std::size_t extended = kBytesPerPixel * static_cast<std::size_t>(w.width());
            if (alone == 0 || extended > alone) {
                FXR_PANEL_TRY(finish(w));
                continue;
            }
            for (SpanRun& r : runs) {
                if (r.x0 >= w.x0 && r.x1 <= w.x1) r.taken = true;
            }
            w.y1 = frame_y;
            still_growing[still_count++] = w;
        }
        for (const SpanRun& r : runs) {
            if (!r.taken) still_growing[still_count++] = {r.x0, frame_y, r.x1, frame_y};
        }
        std::swap(growing, still_growing);
        growing_count = still_count;
    }
    for (const Window& w : growing.first(growing_count)) FXR_PANEL_TRY(finish(w));
    return PanelStatus::ok;
}

}  // namespace fxr::panel
