// Settings from the config file and the command line: values, precedence, and the errors (exit 2).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "panel_options.hpp"
#include "panel_program.hpp"

namespace fxr::panel {
namespace {

host::Result<> parse(std::vector<std::string_view> args, PanelOptions& options, host::SceneOptions& scene) {
    return parse_panel_args(args, options, scene);
}

TEST(PanelConfig, FileSettingsAndComments) {
    PanelOptions o;
    const host::Result<> p = apply_config_text(
        "# a module on SPI1\n"
        "panel = ili9341\n"
        "  rotation=1   # landscape\n"
        "\n"
        "spidev = /dev/spidev1.0\r\n"
        "speed = 62.5M\n"
        "gpiochip = gpiochip4\ngpiochip-label = pinctrl-rp1\n"
        "dc = 24\nreset = none\nbacklight = 18\n"
        "bgr = no\ninvert = yes\noffset = 0,0\nspi-mode = 3\n"
        "full-refresh-every = 30\nturn = -1.5\n",
        "panel.conf", o);
    ASSERT_TRUE(p) << p.error();
    EXPECT_EQ(o.controller, Controller::ili9341);
    EXPECT_EQ(o.rotation, 1);
    EXPECT_EQ(o.spidev, "/dev/spidev1.0");
    EXPECT_EQ(o.speed_hz, 62'500'000u);
    EXPECT_EQ(o.gpiochip.device, "/dev/gpiochip4");
    EXPECT_EQ(o.gpiochip.label, "pinctrl-rp1");
    EXPECT_EQ(o.dc_line, 24u);
    EXPECT_EQ(o.reset_line, std::nullopt);
    EXPECT_EQ(o.backlight_line, 18u);
    EXPECT_EQ(o.spi_mode, 3);
    EXPECT_EQ(o.full_refresh_every, 30);
    EXPECT_EQ(o.turn_deg_q16, -3 << 15);
    const PanelSpec spec = o.spec();
    EXPECT_FALSE(spec.bgr);
    EXPECT_TRUE(spec.invert);
    EXPECT_EQ(spec.glass_height, 320);  // the ILI9341 default size
}

// OBJ's line rules: a byte-order mark (one or more) before the first line, CR-only and CRLF line
// ends; the line numbers count them.
TEST(PanelConfig, ByteOrderMarkAndLineEnds) {
    for (const std::string_view text :
         {"\xEF\xBB\xBFpanel = ili9341\nrotation = 1\n", "\xEF\xBB\xBF\xEF\xBB\xBFpanel = ili9341\nrotation = 1\n",
          "panel = ili9341\rrotation = 1\r", "panel = ili9341\r\nrotation = 1\r\n"}) {
        PanelOptions o;
        const host::Result<> p = apply_config_text(text, "p.conf", o);
        ASSERT_TRUE(p) << p.error();
        EXPECT_EQ(o.controller, Controller::ili9341);
        EXPECT_EQ(o.rotation, 1);
    }
    PanelOptions o;
    EXPECT_EQ(apply_config_text("\xEF\xBB\xBFpanel = st7789\rrotation = 4\r", "p.conf", o).error(),
              "p.conf:2: bad value for rotation: '4' (0, 1, 2 or 3)");
}

TEST(PanelConfig, FileErrorsNameFileAndLine) {
    PanelOptions o;
    EXPECT_EQ(apply_config_text("panel = st7789\nrotation = 4\n", "p.conf", o).error(),
              "p.conf:2: bad value for rotation: '4' (0, 1, 2 or 3)");
    EXPECT_EQ(apply_config_text("\n\ncolour = red\n", "p.conf", o).error(), "p.conf:3: unknown setting 'colour'");
    EXPECT_EQ(apply_config_text("rotaton = 1\n", "p.conf", o).error(),
              "p.conf:1: unknown setting 'rotaton' (did you mean rotation?)");
    EXPECT_EQ(apply_config_text("speed 32M\n", "p.conf", o).error(), "p.conf:1: expected NAME = VALUE");
    EXPECT_EQ(apply_config_text("speed = 200M\n", "p.conf", o).error(),
              "p.conf:1: bad value for speed: '200M' (1000 to 125000000 Hz, e.g. 32000000 or 62.5M)");
    EXPECT_FALSE(apply_config_text("dc = none\n", "p.conf", o));
    EXPECT_FALSE(apply_config_text("bgr = maybe\n", "p.conf", o));
    EXPECT_FALSE(apply_config_text("panel-size = 240\n", "p.conf", o));
    EXPECT_FALSE(apply_config_text("speed = 1.2345M\n", "p.conf", o));
}

TEST(PanelConfig, CommandLineOverridesTheFileWhereverConfigStands) {
    char path[] = "/tmp/fxr_panel_configXXXXXX";
    const int fd = mkstemp(path);
    ASSERT_GE(fd, 0);
    close(fd);
    std::ofstream(path) << "rotation = 2\nspeed = 16M\ndc = 5\n";
    PanelOptions o;
    host::SceneOptions scene;
    const host::Result<> p =
        parse({"--rotation", "1", "model.obj", "--config", path, "--mode", "flat", "--stats"}, o, scene);
    std::remove(path);
    ASSERT_TRUE(p) << p.error();
    EXPECT_EQ(o.rotation, 1);
    EXPECT_EQ(o.speed_hz, 16'000'000u);
    EXPECT_EQ(o.dc_line, 5u);
    EXPECT_TRUE(o.stats);
    EXPECT_EQ(scene.model_path, "model.obj");
    EXPECT_EQ(scene.scene.mode, ShadeMode::flat);
}

TEST(PanelConfig, CommandLineErrors) {
    host::SceneOptions scene;
    PanelOptions o;
    EXPECT_EQ(parse({"--config", "/nonexistent/panel.conf"}, o, scene).error().rfind("cannot read config: ", 0), 0u);
    EXPECT_EQ(parse({"--frames", "0"}, o, scene).error(), "bad value for --frames: '0' (1 or more)");
    EXPECT_EQ(parse({"--rotation"}, o, scene).error(), "option --rotation needs a value");
    EXPECT_NE(parse({"--size", "100x100"}, o, scene).error().find("not for fxr-panel"), std::string::npos);
    EXPECT_EQ(parse({"--panel", "ssd1306"}, o, scene).error(), "bad value for panel: 'ssd1306' (st7789 or ili9341)");
    EXPECT_EQ(parse({"--rotaton", "1"}, o, scene).error(), "unknown option --rotaton (did you mean --rotation?)");
    EXPECT_EQ(parse({"--stats=yes"}, o, scene).error(), "option --stats takes no value");
}

TEST(PanelConfig, OptionEqualsValue) {
    PanelOptions o;
    host::SceneOptions scene;
    const host::Result<> p =
        parse({"--rotation=1", "--speed=62.5M", "--mode=flat", "--emulate=x.ppm", "--frames=3"}, o, scene);
    ASSERT_TRUE(p) << p.error();
    EXPECT_EQ(o.rotation, 1);
    EXPECT_EQ(o.speed_hz, 62'500'000u);
    EXPECT_EQ(scene.scene.mode, ShadeMode::flat);
    EXPECT_EQ(o.emulate, "x.ppm");
    EXPECT_EQ(o.frames, 3);
}

int run(std::vector<std::string_view> args, std::string& err) {
    std::ostringstream out, errors;
    const std::atomic<bool> stop{false};
    const int status = run_panel(args, out, errors, stop);
    err = errors.str();
    return status;
}

TEST(PanelConfig, BadValuesExitWith2AndAMessage) {
    std::string err;
    EXPECT_EQ(run({"--speed", "fast"}, err), 2);
    EXPECT_EQ(err.rfind("fxr-panel: bad value for speed: 'fast'", 0), 0u) << err;
    EXPECT_EQ(run({"--mode", "shiny", "--emulate", "x.ppm"}, err), 2);
    EXPECT_EQ(err.rfind("fxr-panel: bad value for --mode: 'shiny'", 0), 0u) << err;
    EXPECT_EQ(run({"--panel-size", "320x240", "--panel", "ili9341"}, err), 2);
    EXPECT_NE(err.find("does not fit the controller's 240x320 memory"), std::string::npos) << err;
    EXPECT_EQ(run({"--offset", "0,81", "--rotation", "2"}, err), 2);
    EXPECT_NE(err.find("outside the controller's memory"), std::string::npos) << err;
    EXPECT_EQ(run({"--bogus", "1"}, err), 2);
    EXPECT_EQ(err, "fxr-panel: unknown option --bogus\nTry 'fxr-panel --help' for more information.\n");
}

TEST(PanelConfig, GpiochipNames) {
    EXPECT_EQ(gpiochip_path("gpiochip0"), "/dev/gpiochip0");
    EXPECT_EQ(gpiochip_path("4"), "/dev/gpiochip4");
    EXPECT_EQ(gpiochip_path("/dev/gpiochip1"), "/dev/gpiochip1");
    PanelOptions o;
    EXPECT_EQ(o.gpiochip.device, std::nullopt);  // by default found by its label
    EXPECT_EQ(o.gpiochip.label, "pinctrl-*");
    ASSERT_TRUE(apply_setting("gpiochip", "0", o));
    EXPECT_EQ(o.gpiochip.device, "/dev/gpiochip0");
    ASSERT_TRUE(apply_setting("gpiochip", "auto", o));
    EXPECT_EQ(o.gpiochip.device, std::nullopt);
}

}  // namespace
}  // namespace fxr::panel
