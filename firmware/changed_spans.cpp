#include "changed_spans.hpp"

namespace fxr::panel {

namespace {

struct Run {
    int x0, x1;  // inclusive
};

std::size_t run_bytes(const Run& run) {
    return kWindowOpenBytes + kBytesPerPixel * static_cast<std::size_t>(run.x1 - run.x0 + 1);
}

// The changed runs of row y, with gaps merged where resending them is cheaper than a new window.
void changed_runs(std::span<const std::uint16_t> shown, std::span<const std::uint16_t> next, int width, int y,
                  std::vector<Run>& runs) {
    runs.clear();
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
    for (int x = 0; x < width; ++x) {
        if (shown[row + static_cast<std::size_t>(x)] == next[row + static_cast<std::size_t>(x)]) continue;
        const int gap = runs.empty() ? 0 : x - runs.back().x1 - 1;
        if (!runs.empty() && kBytesPerPixel * static_cast<std::size_t>(gap) < kWindowOpenBytes) {
            runs.back().x1 = x;
        } else {
            runs.push_back({x, x});
        }
    }
}

} // namespace

UpdatePlan plan_changed_windows(std::span<const std::uint16_t> shown, std::span<const std::uint16_t> next, int width,
                                int height) {
    UpdatePlan plan;
    std::vector<Window> open, still_open;  // windows whose last row is the row above
    std::vector<Run> runs;
    std::vector<bool> taken;
    const auto close = [&plan](const Window& w) {
        plan.windows.push_back(w);
        plan.bytes += window_bytes(w);
    };
    for (int y = 0; y < height; ++y) {
        changed_runs(shown, next, width, y, runs);
        taken.assign(runs.size(), false);
        still_open.clear();
        for (Window w : open) {
            std::size_t alone = 0;  // the inside runs, each in a window of its own
            for (std::size_t i = 0; i < runs.size(); ++i) {
                if (!taken[i] && runs[i].x0 >= w.x0 && runs[i].x1 <= w.x1) alone += run_bytes(runs[i]);
            }
            const std::size_t extended = kBytesPerPixel * static_cast<std::size_t>(w.width());
            if (alone == 0 || extended > alone) {
                close(w);
                continue;
            }
            for (std::size_t i = 0; i < runs.size(); ++i) {
                if (runs[i].x0 >= w.x0 && runs[i].x1 <= w.x1) taken[i] = true;
            }
            w.y1 = y;
            still_open.push_back(w);
        }
        for (std::size_t i = 0; i < runs.size(); ++i) {
            if (!taken[i]) still_open.push_back({runs[i].x0, y, runs[i].x1, y});
        }
        open.swap(still_open);
    }
    for (const Window& w : open) close(w);
    return plan;
}

} // namespace fxr::panel
