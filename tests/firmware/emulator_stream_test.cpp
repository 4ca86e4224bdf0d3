// A frame streamed through the driver appears on the emulated glass bit-identical to the core's
// framebuffer, for every panel type, size and rotation (with the 240x240 offsets).
#include <gtest/gtest.h>

#include <random>

#include <fxr_panel/commands.hpp>
#include "loaded_body.hpp"
#include <fxr_panel/driver.hpp>
#include "panel_emulator.hpp"
#include "panel_messages.hpp"
#include "panel_test_support.hpp"
#include "turning_body.hpp"

namespace fxr::panel {
namespace {

std::vector<std::uint16_t> stream_full_frame(const PanelSpec& spec, const std::vector<std::uint16_t>& frame,
                                             PanelEmulator& emulator) {
    std::vector<std::uint8_t> bus(test::kBusBytes);
    PanelDriver driver(emulator, spec, bus);
    const Geometry& g = driver.geometry();
    EXPECT_EQ(driver.start(), PanelStatus::ok);
    EXPECT_EQ(driver.write_window({0, 0, g.width - 1, g.height - 1}, frame), PanelStatus::ok);
    EXPECT_EQ(driver.display_on(), PanelStatus::ok);
    return emulator.visible();
}

class EveryPanel : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(EveryPanel, RenderedFrameIsBitIdenticalOnTheGlass) {
    const auto& [panel, rotation] = GetParam();
    const test::PanelCase& c = test::kPanelCases[panel];
    const PanelSpec spec = test::spec_for(c, rotation);
    ASSERT_EQ(check_spec(spec), PanelStatus::ok);
    const Geometry g = geometry(spec);
    host::LoadedBody body;
    const auto loaded = body.load(host::default_body_text(), "cow");
    ASSERT_TRUE(loaded) << loaded.error();
    TurningBody frames(body, host::SceneOptions{}, g.width, g.height, 7 << 16);
    ASSERT_TRUE(frames.render(3));
    const std::vector<std::uint16_t> frame(frames.pixels().begin(), frames.pixels().end());

    PanelEmulator emulator(module_for(spec));
    const auto glass = stream_full_frame(spec, frame, emulator);
    EXPECT_EQ(glass, test::expected_glass(frame, c.glass_width, c.glass_height, rotation));
    EXPECT_TRUE(emulator.lit());
    EXPECT_EQ(emulator.violations(), std::vector<std::string>{});
}

TEST_P(EveryPanel, EveryPixelValueSurvivesTheWire) {
    const auto& [panel, rotation] = GetParam();
    const test::PanelCase& c = test::kPanelCases[panel];
    const PanelSpec spec = test::spec_for(c, rotation);
    std::vector<std::uint16_t> frame(static_cast<std::size_t>(c.glass_width * c.glass_height));
    std::mt19937 random(static_cast<unsigned>(panel * 4 + rotation));
    for (std::uint16_t& p : frame) p = static_cast<std::uint16_t>(random());
    PanelEmulator emulator(module_for(spec));
    EXPECT_EQ(stream_full_frame(spec, frame, emulator),
              test::expected_glass(frame, c.glass_width, c.glass_height, rotation));
}

INSTANTIATE_TEST_SUITE_P(Panels, EveryPanel, ::testing::Combine(::testing::Range(0, 3), ::testing::Range(0, 4)),
                         [](const auto& test_info) {
                             const test::PanelCase& c = test::kPanelCases[std::get<0>(test_info.param)];
                             return std::string(kControllerNames[static_cast<int>(c.controller)]) + "_" +
                                    std::to_string(c.glass_width) + "x" + std::to_string(c.glass_height) + "_rotation" +
                                    std::to_string(std::get<1>(test_info.param));
                         });

TEST(PanelGeometry, OffsetsOf240x240GlassInRotations2And3) {
    PanelSpec spec = default_spec(Controller::st7789);
    const int expected[4][2] = {{0, 0}, {0, 0}, {0, 80}, {80, 0}};
    for (int r = 0; r < 4; ++r) {
        spec.rotation = r;
        EXPECT_EQ(geometry(spec).column_offset, expected[r][0]) << r;
        EXPECT_EQ(geometry(spec).row_offset, expected[r][1]) << r;
    }
}

// check_spec's verdicts, and fxr-panel's messages for them (with the spec's numbers).
TEST(PanelGeometry, SpecsThatCannotWorkAreNamed) {
    PanelSpec spec = default_spec(Controller::st7789);
    EXPECT_EQ(check_spec(spec), PanelStatus::ok);
    EXPECT_TRUE(check_panel_spec(spec));
    spec.rotation = 4;
    EXPECT_EQ(check_spec(spec), PanelStatus::bad_rotation);
    spec.rotation = 2;
    spec.offset = std::array{0, 81};  // 81 + 240 rows > GRAM's 320
    EXPECT_EQ(check_spec(spec), PanelStatus::offset_outside_memory);
    EXPECT_EQ(check_panel_spec(spec).error(),
              "offset 0,81 puts the 240x240 frame outside the controller's memory (240x320 in this rotation)");
    spec.offset = std::array{0, 80};
    EXPECT_EQ(check_spec(spec), PanelStatus::ok);
    spec.glass_width = 241;
    EXPECT_EQ(check_spec(spec), PanelStatus::glass_too_large);
    EXPECT_NE(check_panel_spec(spec).error().find("panel size 241x240 does not fit"), std::string::npos);
    spec.glass_width = 0;
    EXPECT_EQ(check_spec(spec), PanelStatus::glass_too_large);
    for (int s = 0; s <= static_cast<int>(PanelStatus::rows_out_of_order); ++s) {
        EXPECT_STRNE(status_text(static_cast<PanelStatus>(s)), "unknown status") << s;
    }
}

TEST(PanelGeometry, IliLandscapeIs320x240) {
    PanelSpec spec = default_spec(Controller::ili9341);
    spec.rotation = 1;
    const Geometry g = geometry(spec);
    EXPECT_EQ(g.width, 320);
    EXPECT_EQ(g.height, 240);
    EXPECT_EQ(g.madctl, kMadctlMV | kMadctlBGR);
}

// The MADCTL bytes the drivers people run send for each rotation (the kernel's drm/tiny/ili9341.c
// and fbtft fb_ili9341.c, Adafruit's rgb_display, TFT_eSPI's ST7789_Rotation.h and
// ILI9341_Rotation.h): ILI9341 portrait 0x48, landscape 0x28 with BGR.
TEST(PanelGeometry, MadctlIsWhatTheKnownDriversSend) {
    const std::uint8_t st7789_rgb[4] = {0x00, 0x60, 0xC0, 0xA0};
    const std::uint8_t ili9341_bgr[4] = {0x48, 0x28, 0x88, 0xE8};
    for (int r = 0; r < 4; ++r) {
        PanelSpec st = default_spec(Controller::st7789), ili = default_spec(Controller::ili9341);
        st.rotation = ili.rotation = r;
        EXPECT_EQ(geometry(st).madctl, st7789_rgb[r]) << r;
        EXPECT_EQ(geometry(ili).madctl, ili9341_bgr[r]) << r;
    }
}

// One pixel at GRAM address (0, 0) with MADCTL 0 (what fxr once sent for the ILI9341's rotation 0):
// the ST7789 module shows it top left, the ILI9341 module, whose glass is mounted the other way,
// top right: MADCTL 0 mirrors an ILI9341 picture.
TEST(PanelEmulator, Ili9341ModulesShowGramColumnZeroAtTheRight) {
    for (const Controller controller : {Controller::st7789, Controller::ili9341}) {
        const PanelSpec spec = default_spec(controller);
        test::DrivenPanel panel(spec);
        ASSERT_EQ(panel.driver.start(), PanelStatus::ok);
        ASSERT_EQ(panel.driver.display_on(), PanelStatus::ok);
        test::send_command(panel.emulator, cmd::kMadctl, {spec.bgr ? kMadctlBGR : std::uint8_t{0}});
        test::send_command(panel.emulator, cmd::kColumnSet, {0, 0, 0, 0});
        test::send_command(panel.emulator, cmd::kRowSet, {0, 0, 0, 0});
        test::send_command(panel.emulator, cmd::kMemoryWrite, {0x12, 0x34});
        const auto glass = panel.emulator.visible();
        const std::size_t top_right = static_cast<std::size_t>(spec.glass_width - 1);
        const std::uint16_t shown = 0x1234;  // the colour order and inversion the module needs
        EXPECT_EQ(controller == Controller::ili9341 ? glass[top_right] : glass[0], shown);
        EXPECT_NE(controller == Controller::ili9341 ? glass[0] : glass[top_right], shown);
    }
}

// A module with CS tied low (SPI mode 3): the driver's NOP before the reset takes the clock's
// first edge, so the picture arrives whole in every rotation.
TEST(PanelEmulator, ChipSelectLessModuleGetsEveryByteWhole) {
    for (int r = 0; r < 4; ++r) {
        PanelSpec spec = default_spec(Controller::st7789);
        spec.rotation = r;
        std::vector<std::uint16_t> frame(240 * 240);
        std::mt19937 random(static_cast<unsigned>(r));
        for (std::uint16_t& p : frame) p = static_cast<std::uint16_t>(random());
        Module module = module_for(spec);
        module.chip_select = false;
        PanelEmulator emulator(module);
        EXPECT_EQ(stream_full_frame(spec, frame, emulator), test::expected_glass(frame, 240, 240, r)) << r;
        EXPECT_EQ(emulator.violations(), std::vector<std::string>{}) << r;
    }
}

// Without that NOP, the first transfer's edge shifts every byte by a bit: SWRESET (0x01) arrives
// as a NOP and CASET (0x2A) as 0x95, an unknown command (reports: TFT_eSPI #1758, fbcp-ili9341 #178).
TEST(PanelEmulator, ChipSelectLessModuleShiftsBytesAfterTheFirstEdge) {
    Module module = module_for(default_spec(Controller::st7789));
    module.chip_select = false;
    PanelEmulator emulator(module);
    ASSERT_TRUE(emulator.set_line(Line::dc, false));
    ASSERT_TRUE(emulator.write(std::vector<std::uint8_t>{cmd::kSwReset}));
    emulator.delay_us(200000);
    ASSERT_TRUE(emulator.write(std::vector<std::uint8_t>{cmd::kColumnSet}));
    ASSERT_EQ(emulator.commands().size(), 2u);
    EXPECT_EQ(emulator.commands()[0].code, cmd::kNop);
    EXPECT_EQ(emulator.commands()[1].code, 0x95);
    EXPECT_NE(emulator.violations().back().find("unsupported command 0x95"), std::string::npos);
    // A reset pulse restarts the byte: the next command arrives whole.
    ASSERT_TRUE(emulator.set_line(Line::reset, false));
    emulator.delay_us(20);
    ASSERT_TRUE(emulator.set_line(Line::reset, true));
    emulator.delay_us(200000);
    ASSERT_TRUE(emulator.write(std::vector<std::uint8_t>{cmd::kSwReset}));
    EXPECT_EQ(emulator.commands().back().code, cmd::kSwReset);
}

TEST(PanelEmulator, WrongColourOrderOrInversionShowsOnTheGlass) {
    const PanelSpec spec = default_spec(Controller::st7789);
    const std::vector<std::uint16_t> frame(240 * 240, 0xF800);  // pure red
    Module bgr_module = module_for(spec);
    bgr_module.bgr_filter = true;
    PanelEmulator bgr(bgr_module);
    EXPECT_EQ(stream_full_frame(spec, frame, bgr)[0], 0x001F);  // shows blue
    Module plain_module = module_for(spec);
    plain_module.inverted_glass = false;
    PanelEmulator plain(plain_module);
    EXPECT_EQ(stream_full_frame(spec, frame, plain)[0], static_cast<std::uint16_t>(~0xF800));
}

TEST(PanelEmulator, MemoryWriteWrapsInsideTheWindow) {
    PanelSpec spec = default_spec(Controller::st7789);
    test::DrivenPanel panel(spec);
    ASSERT_EQ(panel.driver.start(), PanelStatus::ok);
    ASSERT_EQ(panel.driver.display_on(), PanelStatus::ok);
    // A 2x2 window at (10, 20) gets 5 pixels: the fifth wraps to the window's first pixel.
    test::send_command(panel.emulator, cmd::kColumnSet, {0, 10, 0, 11});
    test::send_command(panel.emulator, cmd::kRowSet, {0, 20, 0, 21});
    test::send_command(panel.emulator, cmd::kMemoryWrite, {0x11, 0x11, 0x22, 0x22, 0x33, 0x33, 0x44, 0x44, 0x55, 0x55});
    const auto glass = panel.emulator.visible();
    // INVON on inverted glass: levels as sent.
    EXPECT_EQ(glass[20 * 240 + 10], 0x5555);
    EXPECT_EQ(glass[20 * 240 + 11], 0x2222);
    EXPECT_EQ(glass[21 * 240 + 10], 0x3333);
    EXPECT_EQ(glass[21 * 240 + 11], 0x4444);
}

TEST(PanelEmulator, UprightViewUndoesTheRotation) {
    const std::vector<std::uint16_t> frame{1, 2, 3, 4, 5, 6};  // 3x2
    for (int r = 0; r < 4; ++r) {
        const int gw = r % 2 == 0 ? 3 : 2, gh = r % 2 == 0 ? 2 : 3;
        const auto glass = test::expected_glass(frame, gw, gh, r);
        EXPECT_EQ(turn_clockwise(glass, gw, gh, 4 - r), frame) << r;
        EXPECT_EQ(turn_clockwise(frame, 3, 2, r), glass) << r;
    }
}

}  // namespace
}  // namespace fxr::panel
