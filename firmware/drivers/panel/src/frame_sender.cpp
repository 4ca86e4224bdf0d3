#include <fxr_panel/frame_sender.hpp>

#include "try.hpp"

namespace fxr::panel {

PanelStatus FrameSender::failed(PanelStatus status) {
    shown_valid_ = false;  // GRAM holds part of a frame: unknown
    in_frame_ = false;
    return status;
}

PanelStatus FrameSender::opened(const Window& window) {
    return observer_ == nullptr ? PanelStatus::ok : observer_->take(observer_->context, window);
}

PanelStatus FrameSender::send(std::span<const std::uint16_t> frame, SendStats& stats) {
    FXR_PANEL_TRY(begin_frame());
    FXR_PANEL_TRY(send_band(0, frame));
    return end_frame(stats);
}

PanelStatus FrameSender::begin_frame() {
    const Geometry& g = driver_.geometry();
    const std::size_t pixels = static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height);
    const std::size_t entries = changed_span_entries(g.width);
    const ChangedSpanScratch& scratch = storage_.planner;
    if (!storage_.shown.empty() && (storage_.shown.size() < pixels || scratch.growing.size() < entries ||
                                    scratch.still_growing.size() < entries || scratch.runs.size() < entries)) {
        return failed(PanelStatus::storage_too_small);
    }
    // Frames 0, K, 2K, ...: counted down, no division (a 64-bit one is a library call on Cortex-M).
    const bool refresh_due = full_refresh_every_ > 0 && frames_to_refresh_ == 0;
    frames_to_refresh_ = frames_to_refresh_ == 0 ? full_refresh_every_ - 1 : frames_to_refresh_ - 1;
    full_ = !shown_valid_ || refresh_due;
    in_frame_ = true;
    next_row_ = 0;
    stats_ = {};
    if (!full_) return PanelStatus::ok;
    stats_ = {1, true};
    const Window whole{0, 0, g.width - 1, g.height - 1};
    if (const PanelStatus status = driver_.open_window(whole); status != PanelStatus::ok) return failed(status);
    if (const PanelStatus status = opened(whole); status != PanelStatus::ok) return failed(status);
    return PanelStatus::ok;
}

PanelStatus FrameSender::send_band(int first_row, std::span<const std::uint16_t> rows) {
    const Geometry& g = driver_.geometry();
    const std::size_t width = static_cast<std::size_t>(g.width);
    const int row_count = static_cast<int>(rows.size() / width);
    if (!in_frame_ || first_row != next_row_ || row_count == 0 || rows.size() % width != 0 ||
        row_count > g.height - first_row) {
        return failed(PanelStatus::rows_out_of_order);
    }
    next_row_ += row_count;
    const Window band{0, first_row, g.width - 1, first_row + row_count - 1};
    const PanelStatus status = full_ ? driver_.write_pixels(rows) : send_changed(band, rows);
    if (status != PanelStatus::ok) return failed(status);
    if (!storage_.shown.empty()) {
        std::span<std::uint16_t> shown =
            storage_.shown.subspan(static_cast<std::size_t>(first_row) * width, rows.size());
        for (std::size_t i = 0; i < rows.size(); ++i) shown[i] = rows[i];
    }
    return PanelStatus::ok;
}

PanelStatus FrameSender::send_changed(const Window& band, std::span<const std::uint16_t> rows) {
    const std::size_t width = static_cast<std::size_t>(band.width());
    const ChangedRows changed{storage_.shown.subspan(static_cast<std::size_t>(band.y0) * width, rows.size()), rows,
                              band.width(), band.y0};
    PlanTotals cost;
    FXR_PANEL_TRY(plan_changed_windows(changed, storage_.planner, nullptr, cost));
    if (cost.bytes >= window_bytes(band)) {
        ++stats_.windows;
        stats_.full = band.y0 == 0 && band.y1 == driver_.geometry().height - 1;  // the band is the frame
        FXR_PANEL_TRY(opened(band));
        return driver_.write_window(band, rows, band.y0);
    }
    struct Writer {
        FrameSender& sender;
        std::span<const std::uint16_t> rows;
        int first_row;
        static PanelStatus take(void* context, const Window& w) {
            const Writer& self = *static_cast<const Writer*>(context);
            FXR_PANEL_TRY(self.sender.opened(w));
            return self.sender.driver_.write_window(w, self.rows, self.first_row);
        }
    } writer{*this, rows, band.y0};
    const WindowSink sink{&writer, &Writer::take};
    PlanTotals sent;
    const PanelStatus status = plan_changed_windows(changed, storage_.planner, &sink, sent);
    stats_.windows += sent.windows;
    return status;
}

PanelStatus FrameSender::end_frame(SendStats& stats) {
    if (!in_frame_ || next_row_ != driver_.geometry().height) return failed(PanelStatus::rows_out_of_order);
    in_frame_ = false;
    shown_valid_ = !storage_.shown.empty();
    stats = stats_;
    return PanelStatus::ok;
}

}  // namespace fxr::panel
