// Changed spans: the planner's merging rules, and a sequence of frames of the turning bunny after
// which the emulated display always equals the frame.
#include <gtest/gtest.h>

#include <fxr_panel/changed_spans.hpp>
#include "file_io.hpp"
#include <fxr_panel/frame_sender.hpp>
#include "loaded_body.hpp"
#include "panel_emulator.hpp"
#include "panel_test_support.hpp"
#include "sender_buffers.hpp"
#include "turning_body.hpp"

namespace fxr::panel {
namespace {

constexpr int kW = 40, kH = 10;

struct Frames {
    std::vector<std::uint16_t> shown = std::vector<std::uint16_t>(kW * kH, 0), next = shown;
    void change(int x, int y) { next[static_cast<std::size_t>(y * kW + x)] = 0xFFFF; }
    test::UpdatePlan plan() const { return test::plan_of(shown, next, kW); }
};

TEST(ChangedSpans, NothingChangedNothingSent) {
    Frames f;
    EXPECT_TRUE(f.plan().windows.empty());
    EXPECT_EQ(f.plan().bytes, 0u);
}

TEST(ChangedSpans, GapsUpToFivePixelsAreResent) {
    Frames f;
    f.change(2, 1);
    f.change(8, 1);   // gap of 5: 10 bytes < 11 for a new window
    f.change(15, 1);  // gap of 6: 12 bytes > 11
    const test::UpdatePlan p = f.plan();
    EXPECT_EQ(p.windows, (std::vector<Window>{{2, 1, 8, 1}, {15, 1, 15, 1}}));
    EXPECT_EQ(p.bytes, (11u + 2 * 7) + (11u + 2));
}

TEST(ChangedSpans, SameSpanInAdjacentRowsIsOneWindow) {
    Frames f;
    for (int y = 3; y <= 6; ++y) {
        for (int x = 10; x <= 20; ++x) f.change(x, y);
    }
    const test::UpdatePlan p = f.plan();
    EXPECT_EQ(p.windows, (std::vector<Window>{{10, 3, 20, 6}}));
    EXPECT_EQ(p.bytes, 11u + 2 * 11 * 4);
}

TEST(ChangedSpans, NarrowerRowJoinsOnlyWhenCheaper) {
    Frames f;
    for (int x = 0; x <= 9; ++x) f.change(x, 0);  // 10 wide
    for (int x = 1; x <= 8; ++x) f.change(x, 1);  // 8 inside: 20 bytes in the window < 11 + 16 alone
    f.change(0, 2);                               // 1 inside: 20 bytes > 11 + 2 alone
    const test::UpdatePlan p = f.plan();
    EXPECT_EQ(p.windows, (std::vector<Window>{{0, 0, 9, 1}, {0, 2, 0, 2}}));
}

TEST(ChangedSpans, PlanCoversEveryChangedPixel) {
    Frames f;
    const int pixels[][2] = {{0, 0}, {39, 0}, {5, 5}, {6, 6}, {30, 9}, {31, 9}, {0, 9}, {20, 4}, {26, 4}};
    for (const auto& p : pixels) f.change(p[0], p[1]);
    const test::UpdatePlan plan = f.plan();
    std::vector<std::uint16_t> panel = f.shown;
    std::size_t bytes = 0;
    for (const Window& w : plan.windows) {
        bytes += window_bytes(w);
        for (int y = w.y0; y <= w.y1; ++y) {
            for (int x = w.x0; x <= w.x1; ++x)
                panel[static_cast<std::size_t>(y * kW + x)] = f.next[static_cast<std::size_t>(y * kW + x)];
        }
    }
    EXPECT_EQ(panel, f.next);
    EXPECT_EQ(bytes, plan.bytes);
}

::testing::AssertionResult load_bunny(host::LoadedBody& body) {
    const host::Result<std::string> text = host::read_file(FXR_TEST_DATA "/models/real/bunny.obj");
    const host::Result<> loaded = text ? body.load(*text, "bunny") : host::fail(text.error());
    if (!loaded) return ::testing::AssertionFailure() << loaded.error();
    return ::testing::AssertionSuccess();
}

// The turning bunny over 40 frames on two panels: after every update the glass shows the frame.
class TurningBunny : public ::testing::TestWithParam<std::tuple<int, int, int>> {};

TEST_P(TurningBunny, DisplayEqualsTheFrameAfterEveryUpdate) {
    const auto& [panel, rotation, refresh_every] = GetParam();
    const test::PanelCase& c = test::kPanelCases[panel];
    const PanelSpec spec = test::spec_for(c, rotation);
    host::LoadedBody body;
    ASSERT_TRUE(load_bunny(body));
    test::EmulatedPanel rig(spec, refresh_every);
    const Geometry g = rig.driver.geometry();
    TurningBody frames(body, host::SceneOptions{}, g.width, g.height, 3 << 16);
    ASSERT_EQ(rig.driver.start(), PanelStatus::ok);
    std::size_t partial_updates = 0;
    for (std::uint64_t k = 0; k < 40; ++k) {
        ASSERT_TRUE(frames.render(k));
        const std::vector<std::uint16_t> frame(frames.pixels().begin(), frames.pixels().end());
        SendStats sent;
        ASSERT_EQ(rig.sender.send(frame, sent), PanelStatus::ok);
        if (k == 0) {
            ASSERT_EQ(rig.driver.display_on(), PanelStatus::ok);
        }
        EXPECT_EQ(sent.full, k == 0 || (refresh_every > 0 && k % static_cast<std::uint64_t>(refresh_every) == 0)) << k;
        partial_updates += sent.full ? 0 : 1;
        ASSERT_EQ(rig.emulator.visible(), test::expected_glass(frame, c.glass_width, c.glass_height, rotation))
            << "frame " << k;
    }
    EXPECT_GT(partial_updates, 30u);
    EXPECT_EQ(rig.emulator.violations(), std::vector<std::string>{});
}

// The sender's window observer (fxr-panel --show-glass outlines what it hears): each frame's
// windows as the sender opened them: the whole frame first, then windows that together carry
// every changed pixel, as many as the stats count.
TEST(FrameSenderObserver, HearsEveryWindowSent) {
    const PanelSpec spec = test::spec_for(test::kPanelCases[0], 0);
    host::LoadedBody body;
    ASSERT_TRUE(load_bunny(body));
    test::EmulatedPanel rig(spec);
    const Geometry g = rig.driver.geometry();
    TurningBody frames(body, host::SceneOptions{}, g.width, g.height, 3 << 16);
    std::vector<Window> heard;
    const WindowSink observer{&heard, [](void* context, const Window& w) {
                                  static_cast<std::vector<Window>*>(context)->push_back(w);
                                  return PanelStatus::ok;
                              }};
    rig.sender.observe_windows(&observer);
    ASSERT_EQ(rig.driver.start(), PanelStatus::ok);
    std::vector<std::uint16_t> previous;
    for (std::uint64_t k = 0; k < 6; ++k) {
        ASSERT_TRUE(frames.render(k));
        const std::vector<std::uint16_t> frame(frames.pixels().begin(), frames.pixels().end());
        heard.clear();
        SendStats sent;
        ASSERT_EQ(rig.sender.send(frame, sent), PanelStatus::ok);
        ASSERT_EQ(heard.size(), sent.windows) << k;
        if (k == 0) {
            EXPECT_EQ(heard, (std::vector<Window>{{0, 0, g.width - 1, g.height - 1}}));
        } else {
            std::vector<std::uint16_t> updated = previous;
            for (const Window& w : heard) {
                for (int y = w.y0; y <= w.y1; ++y) {
                    for (int x = w.x0; x <= w.x1; ++x) {
                        const auto i = static_cast<std::size_t>(y * g.width + x);
                        updated[i] = frame[i];
                    }
                }
            }
            EXPECT_EQ(updated, frame) << "frame " << k;
            EXPECT_GT(heard.size(), 0u) << "frame " << k;
        }
        previous = frame;
    }
}

INSTANTIATE_TEST_SUITE_P(Panels, TurningBunny,
                         ::testing::Values(std::tuple{0, 0, 0}, std::tuple{0, 3, 0}, std::tuple{2, 1, 7}));

}  // namespace
}  // namespace fxr::panel
