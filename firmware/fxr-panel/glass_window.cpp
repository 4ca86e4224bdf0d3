#include "glass_window.hpp"

#include <vector>

namespace fxr::panel {

namespace {

// The upright picture's size: the glass turned by the rotation.
std::pair<int, int> upright_size(const PanelSpec& spec) {
    return spec.rotation % 2 == 0 ? std::pair{spec.glass_width, spec.glass_height}
                                  : std::pair{spec.glass_height, spec.glass_width};
}

}  // namespace

host::Result<> GlassWindow::open(const PanelEmulator& emulator, const PanelSpec& spec, int zoom, bool outline_updates,
                                 std::optional<int> frames, std::unique_ptr<GlassWindow>& window) {
    std::unique_ptr<GlassWindow> w(new GlassWindow(emulator, spec, outline_updates, frames));
    const auto [width, height] = upright_size(spec);
    if (auto r = host::FrameWindow::open("fxr-panel: starting", width, height, zoom, w->window_); !r) return r;
    window = std::move(w);
    return {};
}

host::Result<> GlassWindow::frame_shown(std::uint64_t index, const SendStats& sent, std::span<const Window> windows,
                                        bool& stop) {
    // What the viewer sees, upright: the image --emulate writes.
    const std::vector<std::uint16_t> upright =
        turn_clockwise(emulator_.visible(), spec_.glass_width, spec_.glass_height, 4 - spec_.rotation);
    std::vector<host::FrameRect> outlines;
    if (outline_updates_ && index > 0) {  // the first frame is sent whole
        for (const Window& w : windows) outlines.push_back({w.x0, w.y0, w.x1, w.y1});
    }
    if (auto r = window_->show(upright, outlines); !r) return r;
    shown_ = index + 1;
    std::string title = "fxr-panel: frame " + std::to_string(shown_);
    if (frames_) title += " of " + std::to_string(*frames_);
    title += ", " + std::to_string(sent.windows) + (sent.full ? " window (whole)" : " windows");
    window_->set_title(title);
    closed_ = window_->close_requested();
    stop = closed_;
    return {};
}

void GlassWindow::hold(const std::atomic<bool>& stop) {
    if (closed_) return;
    window_->set_title("fxr-panel: frame " + std::to_string(shown_) +
                       (frames_ ? " of " + std::to_string(*frames_) : "") + ", the last: close the window to end");
    window_->wait_for_close(stop);
}

}  // namespace fxr::panel
