#include "frame_sender.hpp"

#include "changed_spans.hpp"

namespace fxr::panel {

Problem FrameSender::send(std::span<const std::uint16_t> frame, SendStats& stats) {
    const Geometry& g = driver_.geometry();
    const Window whole{0, 0, g.width - 1, g.height - 1};
    const bool refresh_due = full_refresh_every_ > 0 &&
                             frames_sent_ % static_cast<std::uint64_t>(full_refresh_every_) == 0;
    UpdatePlan plan;
    if (!shown_.empty() && !refresh_due) plan = plan_changed_windows(shown_, frame, g.width, g.height);
    if (shown_.empty() || refresh_due || plan.bytes >= window_bytes(whole)) plan = {{whole}, window_bytes(whole)};
    ++frames_sent_;
    stats = {plan.windows, plan.windows.size() == 1 && plan.windows[0] == whole};
    for (const Window& w : plan.windows) {
        if (auto problem = driver_.write_window(w, frame)) {
            shown_.clear();  // GRAM holds part of the frame: unknown
            return problem;
        }
    }
    shown_.assign(frame.begin(), frame.end());
    return std::nullopt;
}

} // namespace fxr::panel
