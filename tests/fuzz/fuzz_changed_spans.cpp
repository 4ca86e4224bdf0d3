// libFuzzer target: the panel's changed-window planner (fxr_panel/changed_spans.hpp) on a pair of
// small frames: the first from the input (1 to 32 pixels a side, few distinct colours), the second
// the first with the input's edits (rectangles and single pixels). Checks: every window inside the
// frame and holding a changed pixel in its first and last rows; `bytes` the windows' window_bytes
// summed; the windows' pixels of the next frame written over the shown one give the next frame; no
// plan dearer than the changed rows as whole-row windows; equal frames an empty plan; a single
// changed rectangle one window, the rectangle.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <vector>

#include <fuzzer/FuzzedDataProvider.h>

#include <fxr_panel/changed_spans.hpp>

namespace {

using fxr::panel::Window;

struct Frames {
    int width, height;
    std::vector<std::uint16_t> shown, next;
    std::size_t at(int x, int y) const { return static_cast<std::size_t>(y * width + x); }
    bool changed(int x, int y) const { return shown[at(x, y)] != next[at(x, y)]; }
};

bool row_changed(const Frames& f, int y, int x0, int x1) {
    for (int x = x0; x <= x1; ++x) {
        if (f.changed(x, y)) return true;
    }
    return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    FuzzedDataProvider input(data, size);
    Frames f{input.ConsumeIntegralInRange(1, 32), input.ConsumeIntegralInRange(1, 32), {}, {}};
    const std::size_t pixels = static_cast<std::size_t>(f.width * f.height);
    f.shown.resize(pixels);
    for (std::uint16_t& p : f.shown) p = input.ConsumeIntegralInRange<std::uint16_t>(0, 3);
    f.next = f.shown;
    int edits = 0;
    std::optional<Window> rectangle;  // the only edit, when it is one rectangle
    while (input.remaining_bytes() > 0 && edits < 16) {
        ++edits;
        const bool is_rectangle = input.ConsumeBool();
        const int x0 = input.ConsumeIntegralInRange(0, f.width - 1), y0 = input.ConsumeIntegralInRange(0, f.height - 1);
        if (!is_rectangle) {
            f.next[f.at(x0, y0)] = input.ConsumeIntegralInRange<std::uint16_t>(0, 3);
            rectangle.reset();
            continue;
        }
        const Window w{x0, y0, input.ConsumeIntegralInRange(x0, f.width - 1),
                       input.ConsumeIntegralInRange(y0, f.height - 1)};
        for (int y = w.y0; y <= w.y1; ++y) {
            for (int x = w.x0; x <= w.x1; ++x)
                f.next[f.at(x, y)] = static_cast<std::uint16_t>(f.shown[f.at(x, y)] | 0x8000);
        }
        rectangle = edits == 1 ? std::optional(w) : std::nullopt;
    }

    struct Plan {
        std::vector<Window> windows;
        std::size_t bytes = 0;
    } plan;
    std::vector<Window> growing(fxr::panel::changed_span_entries(f.width)), still_growing(growing.size());
    std::vector<fxr::panel::SpanRun> runs(growing.size());
    const fxr::panel::WindowSink sink{&plan.windows, [](void* windows, const Window& w) {
                                          static_cast<std::vector<Window>*>(windows)->push_back(w);
                                          return fxr::panel::PanelStatus::ok;
                                      }};
    fxr::panel::PlanTotals totals;
    if (fxr::panel::plan_changed_windows({f.shown, f.next, f.width}, {growing, still_growing, runs}, &sink, totals) !=
            fxr::panel::PanelStatus::ok ||
        totals.windows != plan.windows.size()) {
        std::abort();  // the scratch is sized by changed_span_entries: always enough
    }
    plan.bytes = totals.bytes;
    std::vector<std::uint16_t> updated = f.shown;
    std::size_t bytes = 0;
    for (const Window& w : plan.windows) {
        if (w.x0 < 0 || w.y0 < 0 || w.x0 > w.x1 || w.y0 > w.y1 || w.x1 >= f.width || w.y1 >= f.height) std::abort();
        if (!row_changed(f, w.y0, w.x0, w.x1) || !row_changed(f, w.y1, w.x0, w.x1)) std::abort();
        bytes += fxr::panel::window_bytes(w);
        for (int y = w.y0; y <= w.y1; ++y) {
            for (int x = w.x0; x <= w.x1; ++x) updated[f.at(x, y)] = f.next[f.at(x, y)];
        }
    }
    if (bytes != plan.bytes || updated != f.next) std::abort();
    std::size_t row_windows = 0;
    for (int y = 0; y < f.height; ++y) {
        if (row_changed(f, y, 0, f.width - 1)) row_windows += fxr::panel::window_bytes({0, y, f.width - 1, y});
    }
    if (plan.bytes > row_windows) std::abort();
    if (f.shown == f.next && !plan.windows.empty()) std::abort();
    if (rectangle && (plan.windows.size() != 1 || plan.windows[0] != *rectangle)) std::abort();
    return 0;
}
