// The byte stream pinned to the datasheets' description: what the library's driver and frame
// sender ask of the transport (every write with its bytes, every DC / RESET / backlight change,
// every delay) against a stream written out here from the ST7789V / ILI9341 command descriptions
// and the spidev transfers fxr-panel made before the drivers became a library (one write per
// window's pixels, split by spidev into bufsiz transfers: here, writes of the bus buffer's size).
#include <gtest/gtest.h>

#include <random>

#include <fxr_panel/commands.hpp>
#include <fxr_panel/driver.hpp>
#include <fxr_panel/frame_sender.hpp>

#include "loaded_body.hpp"
#include "panel_emulator.hpp"
#include "panel_test_support.hpp"
#include "sender_buffers.hpp"
#include "turning_body.hpp"

namespace fxr::panel {
namespace {

using test::BusEvent;
using Bytes = std::vector<std::uint8_t>;

// The stream as the datasheets describe it.
class Expected {
public:
    explicit Expected(std::size_t bus_bytes) : bus_bytes_(bus_bytes) {}

    void line(Line line, bool high) { events.push_back({BusEvent::Kind::line, {}, line, high}); }
    void delay(std::uint32_t us) { events.push_back({BusEvent::Kind::delay, {}, Line::dc, false, us}); }
    // A command: its code with D/C low, its parameters (if any) with D/C high.
    void command(std::uint8_t code, Bytes parameters = {}) {
        line(Line::dc, false);
        events.push_back({BusEvent::Kind::write, {code}});
        line(Line::dc, true);
        if (!parameters.empty()) events.push_back({BusEvent::Kind::write, parameters});
    }
    // Reset, sleep out and the pixel format (ST7789V 9.1.2, 9.1.12, 9.1.32; ILI9341 8.2.2, 8.2.12, 8.2.33).
    void start(Controller controller, std::uint8_t madctl, bool invert) {
        line(Line::backlight, false);
        command(0x00);  // NOP
        line(Line::reset, false);
        delay(20);  // RESX low: tRW 10 us, twice
        line(Line::reset, true);
        delay(120000);  // 120 ms before SLPOUT
        command(0x01);  // SWRESET
        delay(120000);
        if (controller == Controller::ili9341) {
            for (const cmd::RegisterWrite& r : cmd::kIli9341PowerBlock)
                command(r.code, Bytes(r.parameters, r.parameters + r.count));
        }
        command(0x11);  // SLPOUT
        delay(120000);
        command(0x3A, {0x55});  // COLMOD: 16 bits per pixel
        command(0x36, {madctl});
        command(invert ? 0x21 : 0x20);
        command(0x13);  // NORON
    }
    // CASET and RASET with 16-bit addresses high byte first (GRAM = frame + offset), RAMWR, and the
    // pixels high byte first, in writes of the bus buffer's size.
    void window(const Window& w, int column_offset, int row_offset, const std::vector<std::uint16_t>& frame,
                int width) {
        const auto range = [](int first, int last) {
            return Bytes{static_cast<std::uint8_t>(first >> 8), static_cast<std::uint8_t>(first & 0xFF),
                         static_cast<std::uint8_t>(last >> 8), static_cast<std::uint8_t>(last & 0xFF)};
        };
        command(0x2A, range(w.x0 + column_offset, w.x1 + column_offset));
        command(0x2B, range(w.y0 + row_offset, w.y1 + row_offset));
        command(0x2C);
        Bytes pixels;
        for (int y = w.y0; y <= w.y1; ++y) {
            for (int x = w.x0; x <= w.x1; ++x) {
                const std::uint16_t p = frame[static_cast<std::size_t>(y * width + x)];
                pixels.push_back(static_cast<std::uint8_t>(p >> 8));
                pixels.push_back(static_cast<std::uint8_t>(p & 0xFF));
            }
        }
        for (std::size_t at = 0; at < pixels.size(); at += bus_bytes_) {
            const auto first = pixels.begin() + static_cast<std::ptrdiff_t>(at);
            events.push_back({BusEvent::Kind::write, Bytes(first, first + static_cast<std::ptrdiff_t>(std::min(
                                                                              bus_bytes_, pixels.size() - at)))});
        }
    }
    void display_on() {
        command(0x29);  // DISPON
        line(Line::backlight, true);
    }

    std::vector<BusEvent> events;

private:
    std::size_t bus_bytes_;
};

void expect_same_stream(const std::vector<BusEvent>& actual, const std::vector<BusEvent>& expected) {
    ASSERT_EQ(actual.size(), expected.size());
    for (std::size_t i = 0; i < actual.size(); ++i) ASSERT_EQ(actual[i], expected[i]) << "event " << i;
}

struct StreamCase {
    Controller controller;
    int rotation;
    std::uint8_t madctl;            // the known drivers' value (emulator_stream_test: MadctlIsWhatTheKnownDriversSend)
    int column_offset, row_offset;  // where the 240x240 / 240x320 glass sits in GRAM in this rotation
    std::size_t bus_bytes;          // 999: a pixel's two bytes in two writes
};
constexpr StreamCase kStreamCases[] = {
    {Controller::st7789, 0, 0x00, 0, 0, 4096},
    {Controller::st7789, 2, 0xC0, 0, 80, 4096},
    {Controller::st7789, 3, 0xA0, 80, 0, 999},
    {Controller::ili9341, 1, 0x28, 0, 0, 65536},
};

TEST(ByteStream, StartFirstFrameAndDisplayOnAreTheDatasheetSequence) {
    for (const StreamCase& c : kStreamCases) {
        const PanelSpec spec = [&] {
            PanelSpec s = default_spec(c.controller);
            s.rotation = c.rotation;
            return s;
        }();
        PanelEmulator emulator(module_for(spec));
        test::RecordingTransport recorder(emulator);
        std::vector<std::uint8_t> bus(c.bus_bytes);
        PanelDriver driver(recorder, spec, bus);
        const Geometry& g = driver.geometry();
        TurningBody frames(test::builtin_body(), host::SceneOptions{}, g.width, g.height, 5 << 16);
        ASSERT_TRUE(frames.render(1));
        const std::vector<std::uint16_t> frame(frames.pixels().begin(), frames.pixels().end());
        ASSERT_EQ(driver.start(), PanelStatus::ok);
        ASSERT_EQ(driver.write_window({0, 0, g.width - 1, g.height - 1}, frame), PanelStatus::ok);
        ASSERT_EQ(driver.display_on(), PanelStatus::ok);

        Expected expected(c.bus_bytes);
        expected.start(c.controller, c.madctl, spec.invert);
        expected.window({0, 0, g.width - 1, g.height - 1}, c.column_offset, c.row_offset, frame, g.width);
        expected.display_on();
        SCOPED_TRACE(std::string(kControllerNames[static_cast<int>(c.controller)]) + " rotation " +
                     std::to_string(c.rotation));
        expect_same_stream(recorder.events, expected.events);
        EXPECT_EQ(emulator.visible(), test::expected_glass(frame, spec.glass_width, spec.glass_height, c.rotation));
    }
}

// Frames after the first: the changed windows the planner finds (their rules: changed_spans_test),
// each as CASET, RASET, RAMWR and its pixels; the whole frame when that costs no more, or every
// K-th frame.
TEST(ByteStream, LaterFramesAreThePlansWindowsOrTheWholeFrame) {
    for (const int refresh_every : {0, 4}) {
        PanelSpec spec = default_spec(Controller::st7789);
        spec.rotation = 2;
        test::EmulatedPanel<test::RecordingTransport> rig(spec, refresh_every);
        const Geometry& g = rig.geometry();
        const Window whole{0, 0, g.width - 1, g.height - 1};
        TurningBody frames(test::builtin_body(), host::SceneOptions{}, g.width, g.height, 7 << 16);
        ASSERT_EQ(rig.driver.start(), PanelStatus::ok);
        std::vector<std::uint16_t> shown;
        std::size_t changed_frames = 0;
        std::mt19937 noise(5);
        for (std::uint64_t k = 0; k < 8; ++k) {
            ASSERT_TRUE(frames.render(k));
            std::vector<std::uint16_t> frame(frames.pixels().begin(), frames.pixels().end());
            if (k == 5) {
                for (std::uint16_t& p : frame) p = static_cast<std::uint16_t>(noise());  // changed everywhere: whole
            }
            rig.bus.events.clear();
            SendStats sent;
            ASSERT_EQ(rig.sender.send(frame, sent), PanelStatus::ok);
            Expected expected(test::kBusBytes);
            const test::UpdatePlan plan = shown.empty() ? test::UpdatePlan{} : test::plan_of(shown, frame, g.width);
            const bool whole_frame = shown.empty() ||
                                     (refresh_every > 0 && k % static_cast<std::uint64_t>(refresh_every) == 0) ||
                                     plan.bytes >= window_bytes(whole);
            for (const Window& w : whole_frame ? std::vector<Window>{whole} : plan.windows)
                expected.window(w, 0, 80, frame, g.width);
            SCOPED_TRACE("refresh every " + std::to_string(refresh_every) + ", frame " + std::to_string(k));
            expect_same_stream(rig.bus.events, expected.events);
            EXPECT_EQ(sent.full, whole_frame);
            EXPECT_EQ(sent.windows, whole_frame ? 1 : plan.windows.size());
            changed_frames += whole_frame ? 0 : 1;
            shown = frame;
        }
        // Not the first, the noise, the frame after it (changed everywhere too) or a refresh.
        EXPECT_EQ(changed_frames, refresh_every == 0 ? 5u : 4u);
        EXPECT_EQ(rig.emulator.violations(), std::vector<std::string>{});
    }
}

}  // namespace
}  // namespace fxr::panel
