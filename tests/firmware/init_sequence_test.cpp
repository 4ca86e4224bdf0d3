// The init sequence against the datasheets: the reset pulse, the command order, the parameters and
// the delays (on the emulator's virtual clock), and the emulator's own timing checks.
#include <gtest/gtest.h>

#include <fxr_panel/commands.hpp>
#include <fxr_panel/driver.hpp>
#include "panel_emulator.hpp"
#include "panel_test_support.hpp"

namespace fxr::panel {
namespace {

std::vector<std::uint8_t> codes(const PanelEmulator& emulator) {
    std::vector<std::uint8_t> out;
    for (const auto& c : emulator.commands()) out.push_back(c.code);
    return out;
}

std::uint64_t time_of(const PanelEmulator& emulator, std::uint8_t code) {
    for (const auto& c : emulator.commands()) {
        if (c.code == code) return c.time_us;
    }
    ADD_FAILURE() << "no command " << int{code};
    return 0;
}

TEST(InitSequence, St7789CommandsParametersAndDelays) {
    PanelSpec spec = default_spec(Controller::st7789);
    spec.rotation = 3;
    test::DrivenPanel panel(spec);
    ASSERT_EQ(panel.driver.start(), PanelStatus::ok);
    ASSERT_EQ(panel.driver.display_on(), PanelStatus::ok);
    using namespace cmd;
    EXPECT_EQ(codes(panel.emulator), (std::vector<std::uint8_t>{kNop, kSwReset, kSleepOut, kColmod, kMadctl, kInvertOn,
                                                                kNormalOn, kDisplayOn}));
    const auto& commands = panel.emulator.commands();
    EXPECT_EQ(commands[3].parameters, std::vector<std::uint8_t>{0x55});
    EXPECT_EQ(commands[4].parameters, std::vector<std::uint8_t>{0xA0});  // MY | MV, RGB
    // Reset pulse: backlight off first, then RESX low for at least 10 us, high again.
    const auto& lines = panel.emulator.line_changes();
    std::vector<std::pair<Line, bool>> line_order;
    for (const auto& l : lines) line_order.emplace_back(l.line, l.high);
    ASSERT_GE(lines.size(), 4u);
    EXPECT_EQ(line_order[0], std::pair(Line::backlight, false));
    std::size_t low = 0;
    while (low < lines.size() && !(lines[low].line == Line::reset && !lines[low].high)) ++low;
    ASSERT_LT(low + 1, lines.size());
    EXPECT_EQ(lines[low + 1].line, Line::reset);
    EXPECT_TRUE(lines[low + 1].high);
    EXPECT_GE(lines[low + 1].time_us - lines[low].time_us, kResetPulseMinUs);
    const std::uint64_t reset_done = lines[low + 1].time_us;
    // 120 ms from the reset to SWRESET, from SWRESET to SLPOUT and from SLPOUT to the next command.
    EXPECT_GE(time_of(panel.emulator, kSwReset) - reset_done, 120000u);
    EXPECT_GE(time_of(panel.emulator, kSleepOut) - time_of(panel.emulator, kSwReset), 120000u);
    EXPECT_GE(time_of(panel.emulator, kColmod) - time_of(panel.emulator, kSleepOut), 120000u);
    // The backlight comes on after DISPON, last.
    EXPECT_EQ(line_order.back(), std::pair(Line::backlight, true));
    EXPECT_EQ(panel.emulator.violations(), std::vector<std::string>{});
    EXPECT_TRUE(panel.emulator.lit());
}

TEST(InitSequence, Ili9341HasNoInversionAndSetsBgr) {
    const PanelSpec spec = default_spec(Controller::ili9341);
    test::DrivenPanel panel(spec);
    ASSERT_EQ(panel.driver.start(), PanelStatus::ok);
    using namespace cmd;
    std::vector<std::uint8_t> expected{kNop, kSwReset};
    for (const RegisterWrite& r : kIli9341PowerBlock) expected.push_back(r.code);
    expected.insert(expected.end(), {kSleepOut, kColmod, kMadctl, kInvertOff, kNormalOn});
    EXPECT_EQ(codes(panel.emulator), expected);
    const auto& commands = panel.emulator.commands();
    EXPECT_EQ(commands[commands.size() - 3].parameters, std::vector<std::uint8_t>{kMadctlMX | kMadctlBGR});  // 0x48
    EXPECT_FALSE(panel.emulator.lit());  // display stays off until display_on()
    EXPECT_EQ(panel.emulator.violations(), std::vector<std::string>{});
}

// The power, VCOM, frame-rate and gamma registers hold the values every other ILI9341 driver sends
// (the kernel's drm/tiny/ili9341.c), written after the reset and before SLPOUT.
TEST(InitSequence, Ili9341PowerBlockIsTheKernelDriversValues) {
    const PanelSpec spec = default_spec(Controller::ili9341);
    test::DrivenPanel panel(spec);
    ASSERT_EQ(panel.driver.start(), PanelStatus::ok);
    using V = std::vector<std::uint8_t>;
    EXPECT_EQ(panel.emulator.register_value(0xC0), V{0x23});          // power control 1
    EXPECT_EQ(panel.emulator.register_value(0xC1), V{0x10});          // power control 2
    EXPECT_EQ(panel.emulator.register_value(0xC5), (V{0x3E, 0x28}));  // VCOM control 1
    EXPECT_EQ(panel.emulator.register_value(0xC7), V{0x86});          // VCOM control 2
    EXPECT_EQ(panel.emulator.register_value(0xB1), (V{0x00, 0x1B}));  // frame rate
    EXPECT_EQ(panel.emulator.register_value(0x26), V{0x01});          // gamma curve 1
    EXPECT_EQ(panel.emulator.register_value(0xE0),
              (V{0x0F, 0x31, 0x2B, 0x0C, 0x0E, 0x08, 0x4E, 0xF1, 0x37, 0x07, 0x10, 0x03, 0x0E, 0x09, 0x00}));
    EXPECT_EQ(panel.emulator.register_value(0xE1),
              (V{0x00, 0x0E, 0x14, 0x03, 0x11, 0x07, 0x31, 0xC1, 0x48, 0x08, 0x0F, 0x0C, 0x31, 0x36, 0x0F}));
    EXPECT_EQ(panel.emulator.register_value(0xB6), (V{0x08, 0x82, 0x27, 0x00}));  // display function control
    const auto order = codes(panel.emulator);
    const auto at = [&](std::uint8_t code) { return std::find(order.begin(), order.end(), code) - order.begin(); };
    EXPECT_LT(at(cmd::kSwReset), at(0xCF));
    EXPECT_LT(at(0xB6), at(cmd::kSleepOut));
    EXPECT_EQ(panel.emulator.violations(), std::vector<std::string>{});
}

// The ST7789 gets none of them: its registers of those codes mean other things.
TEST(InitSequence, St7789GetsNoIli9341Registers) {
    const PanelSpec spec = default_spec(Controller::st7789);
    test::DrivenPanel panel(spec);
    ASSERT_EQ(panel.driver.start(), PanelStatus::ok);
    for (const auto& c : panel.emulator.commands()) EXPECT_NE(c.code, 0xC0);
    EXPECT_EQ(panel.emulator.violations(), std::vector<std::string>{});
}

TEST(InitSequence, StopIsBacklightOffDisplayOffSleepIn) {
    const PanelSpec spec = default_spec(Controller::st7789);
    test::DrivenPanel panel(spec);
    ASSERT_EQ(panel.driver.start(), PanelStatus::ok);
    ASSERT_EQ(panel.driver.display_on(), PanelStatus::ok);
    const std::size_t before = panel.emulator.commands().size();
    ASSERT_EQ(panel.driver.stop(), PanelStatus::ok);
    const auto all = codes(panel.emulator);
    EXPECT_EQ(std::vector<std::uint8_t>(all.begin() + static_cast<std::ptrdiff_t>(before), all.end()),
              (std::vector<std::uint8_t>{cmd::kDisplayOff, cmd::kSleepIn}));
    EXPECT_FALSE(panel.emulator.backlight_on());
    EXPECT_FALSE(panel.emulator.lit());
    EXPECT_EQ(panel.emulator.violations(), std::vector<std::string>{});
}

// The emulator catches a sequence without the datasheet delays.
TEST(EmulatorTiming, ReportsMissingDelays) {
    PanelEmulator emulator(module_for(default_spec(Controller::st7789)));
    ASSERT_TRUE(emulator.set_line(Line::reset, false));
    emulator.delay_us(2);
    ASSERT_TRUE(emulator.set_line(Line::reset, true));
    test::send_command(emulator, cmd::kSwReset);
    emulator.delay_us(6000);
    test::send_command(emulator, cmd::kSleepOut);
    test::send_command(emulator, cmd::kSleepIn);
    const std::vector<std::string>& v = emulator.violations();
    const auto has = [&](const char* text) {
        return std::any_of(v.begin(), v.end(), [&](const std::string& s) { return s.find(text) != std::string::npos; });
    };
    EXPECT_TRUE(has("reset pulse shorter than tRW"));
    EXPECT_TRUE(has("command within 5 ms of the reset"));
    EXPECT_TRUE(has("SLPOUT within 120 ms of SWRESET"));
    EXPECT_TRUE(has("command within 5 ms of SLPOUT"));
    EXPECT_TRUE(has("SLPIN within 120 ms of SLPOUT"));
}

TEST(EmulatorTiming, BytesDuringResetAndUnknownCommandsAreReported) {
    PanelEmulator emulator(module_for(default_spec(Controller::st7789)));
    ASSERT_TRUE(emulator.set_line(Line::reset, false));
    ASSERT_TRUE(emulator.write(std::vector<std::uint8_t>{0x00}));
    emulator.delay_us(200000);
    ASSERT_TRUE(emulator.set_line(Line::reset, true));
    emulator.delay_us(200000);
    ASSERT_TRUE(emulator.set_line(Line::dc, false));
    ASSERT_TRUE(emulator.write(std::vector<std::uint8_t>{0xB2}));
    ASSERT_EQ(emulator.violations().size(), 2u);
    EXPECT_NE(emulator.violations()[0].find("while RESX is low"), std::string::npos);
    EXPECT_NE(emulator.violations()[1].find("unsupported command 0xB2"), std::string::npos);
}

}  // namespace
}  // namespace fxr::panel
