// A transport that fails at any step of a run (start, first frame, display on, later frames):
// a clean error comes back and the panel is left dark (backlight off, display off or in reset).
#include <gtest/gtest.h>

#include <sstream>

#include "counting_transport.hpp"
#include "loaded_body.hpp"
#include "panel_emulator.hpp"
#include "panel_program.hpp"
#include "panel_test_support.hpp"
#include "spidev_transport.hpp"

namespace fxr::panel {
namespace {

struct RunOutcome {
    host::Result<> shown;
    int calls = 0;
};

RunOutcome run_with_failure(PanelEmulator& emulator, const PanelSpec& spec, int fail_at, bool stays_broken) {
    const host::LoadedBody& body = test::builtin_body();
    test::FailingTransport failing(emulator, fail_at, stays_broken);
    CountingTransport counter(failing, kDefaultSpidevBufsiz);
    std::vector<std::uint8_t> bus(test::kBusBytes);
    PanelDriver driver(counter, spec, bus);
    TurningBody frames(body, host::SceneOptions{}, driver.geometry().width, driver.geometry().height, 5 << 16);
    PanelOptions options;
    options.frames = 2;
    const std::atomic<bool> stop{false};
    std::ostringstream progress;
    RunTotals totals;
    RunOutcome run;
    run.shown = show_frames(driver, counter, frames, options, stop, progress, totals);
    run.calls = failing.calls();
    return run;
}

constexpr int kEveryStepUpTo = 60;

TEST(FailingTransport, EveryStepFailsCleanlyAndLeavesThePanelDark) {
    const PanelSpec spec = default_spec(Controller::st7789);
    PanelEmulator healthy(module_for(spec));
    const RunOutcome clean = run_with_failure(healthy, spec, 0, false);
    ASSERT_TRUE(clean.shown) << clean.shown.error();
    ASSERT_TRUE(healthy.lit());
    ASSERT_GT(clean.calls, kEveryStepUpTo);
    for (const bool stays_broken : {true, false}) {
        // Every call of the start, the first frame and display on; then every 37th (a frame
        // of changed spans is thousands of calls, each a run of its own here).
        for (int step = 1; step <= clean.calls; step += step < kEveryStepUpTo ? 1 : 37) {
            PanelEmulator emulator(module_for(spec));
            const RunOutcome run = run_with_failure(emulator, spec, step, stays_broken);
            ASSERT_FALSE(run.shown) << "step " << step;
            EXPECT_NE(run.shown.error().find("injected at call " + std::to_string(step)), std::string::npos)
                << run.shown.error();
            EXPECT_FALSE(emulator.lit()) << "step " << step << (stays_broken ? " (broken bus)" : " (one failure)");
            EXPECT_FALSE(emulator.backlight_on()) << "step " << step;
            EXPECT_TRUE(emulator.in_reset() || !emulator.display_on()) << "step " << step;
        }
    }
}

}  // namespace
}  // namespace fxr::panel
