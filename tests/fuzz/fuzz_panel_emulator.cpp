// libFuzzer target: the panel emulator (firmware/fxr-panel/panel_emulator.hpp) fed an arbitrary sequence of
// line changes, delays and command/data bytes, then driven by fxr-panel's own driver and frame
// sender. The module and the driver's settings are drawn from the input as fxr-panel's panel
// options give them: the controller (--panel), any glass up to GRAM's (--panel-size), the rotation
// (--rotation 0-3), the colour order (--bgr) and inversion (--invert), the offset (--offset: none,
// the default one given explicitly, or any), with or without chip select, and the full-refresh
// period (--full-refresh-every).
// Checks, after the arbitrary sequence: the glass the module's size and black unless lit(); the
// recorded parameter and pixel bytes no more than the bytes written. Then, whatever state the
// sequence left, the driver's start (which resets the controller), 1-3 frames through FrameSender
// (the first whole, then the changed windows or the whole frame as due) and display_on: the driver
// breaks no datasheet rule the emulator checks (no new violation), and, where the offset is the
// module's own, the glass turned back by the rotation shows each frame exactly; finally stop()
// leaves it dark. The library's vectors are bounds-checked here (_GLIBCXX_ASSERTIONS), so a GRAM
// write outside GRAM is a finding too.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <fuzzer/FuzzedDataProvider.h>

#include <fxr_panel/commands.hpp>
#include <fxr_panel/driver.hpp>
#include <fxr_panel/frame_sender.hpp>

#include "panel_emulator.hpp"
#include "sender_buffers.hpp"

namespace {

using namespace fxr::panel;

// A broken check names its line, then aborts (a crash libFuzzer reports).
void check(bool holds, int line = __builtin_LINE()) {
    if (holds) return;
    std::fprintf(stderr, "check failed: %s:%d\n", __FILE__, line);
    std::abort();
}

// The glass the module's size, and black unless lit().
std::vector<std::uint16_t> checked_glass(const PanelEmulator& emulator, const Module& module) {
    std::vector<std::uint16_t> glass = emulator.visible();
    check(glass.size() == static_cast<std::size_t>(module.glass_width * module.glass_height));
    check(emulator.lit() || glass == std::vector<std::uint16_t>(glass.size(), 0));
    return glass;
}

struct XorShift {
    std::uint32_t state;
    std::uint16_t next() {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        return static_cast<std::uint16_t>(state);
    }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    FuzzedDataProvider input(data, size);
    PanelSpec spec = default_spec(input.ConsumeBool() ? Controller::ili9341 : Controller::st7789);
    // Mostly a small glass (each frame is sent and compared whole), else any up to GRAM's.
    const bool small = input.ConsumeIntegralInRange(0, 31) != 0;
    spec.glass_width = input.ConsumeIntegralInRange(1, small ? 24 : kGramColumns);
    spec.glass_height = input.ConsumeIntegralInRange(1, small ? 24 : kGramRows);
    spec.rotation = input.ConsumeIntegralInRange(0, 3);
    spec.bgr = input.ConsumeBool();
    spec.invert = input.ConsumeBool();
    const Geometry own = geometry(spec);  // where the glass sits in GRAM: the default offset
    const std::array<int, 2> own_offset{own.column_offset, own.row_offset};
    switch (input.ConsumeIntegralInRange(0, 2)) {
    case 0: break;
    case 1: spec.offset = own_offset; break;
    default:
        spec.offset = std::array<int, 2>{input.ConsumeIntegralInRange(0, 4096), input.ConsumeIntegralInRange(0, 4096)};
    }
    // Without an offset, or with the module's own, every glass and rotation works.
    const bool own_place = !spec.offset || *spec.offset == own_offset;
    if (check_spec(spec) != PanelStatus::ok) {
        check(!own_place);
        return 0;
    }
    Module module = module_for(spec);
    module.chip_select = input.ConsumeBool();
    const int full_refresh_every = input.ConsumeIntegralInRange(0, 3);
    PanelEmulator emulator(module);
    std::size_t written = 0;
    for (int step = 0; step < 256 && input.remaining_bytes() > 0 && input.ConsumeBool(); ++step) {
        switch (input.ConsumeIntegralInRange(0, 2)) {
        case 0:
            (void)emulator.set_line(static_cast<Line>(input.ConsumeIntegralInRange(0, 2)), input.ConsumeBool());
            break;
        case 1: emulator.delay_us(input.ConsumeIntegralInRange<std::uint32_t>(0, 200'000)); break;
        default: {
            const std::vector<std::uint8_t> bytes =
                input.ConsumeBytes<std::uint8_t>(input.ConsumeIntegralInRange<std::size_t>(1, 64));
            written += bytes.size();
            (void)emulator.write(bytes);
        }
        }
    }
    checked_glass(emulator, module);
    std::size_t recorded = 0;
    for (const PanelEmulator::CommandRecord& c : emulator.commands())
        recorded += 1 + c.parameters.size() + c.pixel_bytes;
    check(recorded <= written);

    std::vector<std::uint8_t> bus(64);  // a board's size: windows of 256 pixels take several writes
    PanelDriver driver(emulator, spec, bus);
    const Geometry& g = driver.geometry();
    check(g.width == ((spec.rotation & 1) != 0 ? spec.glass_height : spec.glass_width));
    check(g.height == ((spec.rotation & 1) != 0 ? spec.glass_width : spec.glass_height));
    // fxr-panel requests its lines with RESX and DC high (gpio_lines), some time after any earlier
    // reset: the state start() begins from, reached after a valid reset pulse if the sequence left
    // RESX low.
    emulator.delay_us(cmd::kResetPulseMinUs);
    (void)emulator.set_line(Line::reset, true);
    (void)emulator.set_line(Line::dc, true);
    emulator.delay_us(cmd::kSleepOutAfterResetUs);
    const std::size_t violations_before = emulator.violations().size();
    const std::string start_time = "t=" + std::to_string(emulator.now_us()) + " us: ";
    check(driver.start() == PanelStatus::ok);
    SenderBuffers buffers(g);
    FrameSender sender(driver, full_refresh_every, buffers.storage());
    XorShift random{input.ConsumeIntegral<std::uint32_t>() | 1};
    std::vector<std::uint16_t> frame(static_cast<std::size_t>(g.width * g.height));
    for (std::uint16_t& p : frame) p = random.next();
    const int frames = input.ConsumeIntegralInRange(1, 3);
    for (int k = 0; k < frames; ++k) {
        // After the first: up to three rectangles of the frame changed.
        for (int changes = k == 0 ? 0 : input.ConsumeIntegralInRange(0, 3); changes > 0; --changes) {
            const int x0 = input.ConsumeIntegralInRange(0, g.width - 1),
                      y0 = input.ConsumeIntegralInRange(0, g.height - 1);
            const int x1 = input.ConsumeIntegralInRange(x0, g.width - 1),
                      y1 = input.ConsumeIntegralInRange(y0, g.height - 1);
            for (int y = y0; y <= y1; ++y) {
                for (int x = x0; x <= x1; ++x) frame[static_cast<std::size_t>(y * g.width + x)] = random.next();
            }
        }
        SendStats sent;
        check(sender.send(frame, sent) == PanelStatus::ok);
        check(sent.windows >= 1 || k > 0);
        if (k == 0) check(driver.display_on() == PanelStatus::ok);
        check(emulator.lit());
        const std::vector<std::uint16_t> glass = checked_glass(emulator, module);
        if (own_place) check(turn_clockwise(glass, spec.glass_width, spec.glass_height, 4 - spec.rotation) == frame);
    }
    // No rule broken from the start on, but for the NOP sent before the reset pulse on a module
    // without chip select: a shift register the sequence left out of step garbles it, and the pulse
    // that follows at once restarts the byte (PanelDriver::start).
    for (std::size_t v = violations_before; v < emulator.violations().size(); ++v) {
        const std::string& violation = emulator.violations()[v];
        if (module.chip_select || violation.rfind(start_time, 0) != 0) {
            std::fprintf(stderr, "%s\n", violation.c_str());
            check(false);
        }
    }
    check(driver.stop() == PanelStatus::ok);
    check(!emulator.lit());
    return 0;
}
