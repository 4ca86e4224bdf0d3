// Sends frames to the ST7789 / ILI9341 panel: the first one whole, then only the changed windows
// (changed_spans.hpp) against the copy of what the panel shows, or the whole frame again every K
// frames or whenever that is cheaper. A frame comes whole (send) or in bands of rows as they are
// rendered (begin_frame, send_band..., end_frame; band_sink.hpp hands the core's render_bands
// bands over), so that it never has to exist in RAM.
//
// The copy of what the panel shows is a whole frame (width x height RGB565, the caller's). Without
// it every frame goes whole: in bands, one window opened by begin_frame that each band's rows
// continue, the same bytes as sending the frame whole.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include <fxr_panel/changed_spans.hpp>
#include <fxr_panel/driver.hpp>
#include <fxr_panel/status.hpp>

namespace fxr::panel {

struct SendStats {
    std::size_t windows = 0;  // windows opened for the frame
    bool full = false;        // the whole frame was sent
};

// The caller's storage for changed windows: `shown` width x height entries (or empty: every frame
// whole), the planner's scratch changed_span_entries(width) each (unused without `shown`).
struct SenderStorage {
    std::span<std::uint16_t> shown;
    ChangedSpanScratch planner;
};

class FrameSender {
public:
    // full_refresh_every: send every K-th frame whole (0: only the first, and after a failure).
    FrameSender(PanelDriver& driver, int full_refresh_every, const SenderStorage& storage = {})
        : driver_(driver), full_refresh_every_(full_refresh_every), storage_(storage) {}

    // The whole frame, geometry().width x height, row-major: begin_frame, one band, end_frame. With
    // `shown`, changed windows are sent when they cost less than the whole frame.
    PanelStatus send(std::span<const std::uint16_t> frame, SendStats& stats);

    // A frame in bands. begin_frame decides whether the frame goes whole (the first, a refresh
    // due, or no `shown`) and then opens the whole frame's window. storage_too_small: `shown` or the
    // scratch shorter than above.
    PanelStatus begin_frame();
    // The frame's next rows (first_row must follow the last band's: rows_out_of_order otherwise),
    // whole rows of geometry().width pixels. A frame sent whole takes them as they come; otherwise
    // the band's changed windows go out, or the band as one window when that costs no more.
    PanelStatus send_band(int first_row, std::span<const std::uint16_t> rows);
    // After the last row: the frame's stats. rows_out_of_order if rows are missing.
    PanelStatus end_frame(SendStats& stats);

    // Tells `observer` (the caller's, or null for none) of every window the sender opens, as it
    // opens it: fxr-panel's --show-glass outlines them. An observer's failure stops the frame.
    void observe_windows(const WindowSink* observer) { observer_ = observer; }

private:
    PanelStatus send_changed(const Window& band, std::span<const std::uint16_t> rows);
    PanelStatus opened(const Window& window);
    PanelStatus failed(PanelStatus status);

    PanelDriver& driver_;
    int full_refresh_every_;
    SenderStorage storage_;
    int frames_to_refresh_ = 0;  // frames before the next refresh is due (0: this one)
    bool shown_valid_ = false;   // storage_.shown holds what GRAM holds
    bool in_frame_ = false;
    bool full_ = false;  // this frame goes whole
    int next_row_ = 0;   // the frame's next band starts here
    SendStats stats_;
    const WindowSink* observer_ = nullptr;
};

}  // namespace fxr::panel
