// libFuzzer target: the panel emulator (firmware/panel_emulator.hpp) fed an arbitrary sequence of
// line changes, delays and command/data bytes, on either controller's usual module with a glass of
// any size up to GRAM's, with or without chip select. Checks, after the sequence: the glass the module's size and black unless lit(); the
// recorded parameter and pixel bytes no more than the bytes written; then, whatever state the
// sequence left, the driver's start (which resets the controller), one window of a frame and
// display_on must show that window (at most 16 x 16)'s pixels on the glass (rotation 0: frame = glass).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include <fuzzer/FuzzedDataProvider.h>

#include <fxr_panel/driver.hpp>

#include "panel_emulator.hpp"

namespace {

using namespace fxr::panel;

// The glass the module's size, and black unless lit().
std::vector<std::uint16_t> checked_glass(const PanelEmulator& emulator, const Module& module) {
    std::vector<std::uint16_t> glass = emulator.visible();
    if (glass.size() != static_cast<std::size_t>(module.glass_width * module.glass_height)) std::abort();
    if (!emulator.lit() && glass != std::vector<std::uint16_t>(glass.size(), 0)) std::abort();
    return glass;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    FuzzedDataProvider input(data, size);
    PanelSpec spec = default_spec(input.ConsumeBool() ? Controller::ili9341 : Controller::st7789);
    spec.glass_width = input.ConsumeIntegralInRange(1, kGramColumns);
    spec.glass_height = input.ConsumeIntegralInRange(1, kGramRows);
    if (check_spec(spec) != PanelStatus::ok) std::abort();
    Module module = module_for(spec);
    module.chip_select = input.ConsumeBool();
    PanelEmulator emulator(module);
    std::size_t written = 0;
    for (int step = 0; step < 256 && input.remaining_bytes() > 0; ++step) {
        switch (input.ConsumeIntegralInRange(0, 2)) {
        case 0:
            (void)emulator.set_line(static_cast<Line>(input.ConsumeIntegralInRange(0, 2)), input.ConsumeBool());
            break;
        case 1: emulator.delay_us(input.ConsumeIntegralInRange<std::uint32_t>(0, 200'000)); break;
        default: {
            const std::vector<std::uint8_t> bytes = input.ConsumeBytes<std::uint8_t>(input.ConsumeIntegralInRange<std::size_t>(1, 64));
            written += bytes.size();
            (void)emulator.write(bytes);
        }
        }
    }
    checked_glass(emulator, module);
    std::size_t recorded = 0;
    for (const PanelEmulator::CommandRecord& c : emulator.commands()) recorded += 1 + c.parameters.size() + c.pixel_bytes;
    if (recorded > written) std::abort();

    std::vector<std::uint8_t> bus(64);  // a board's size: windows of 256 pixels take several writes
    PanelDriver driver(emulator, spec, bus);
    const Geometry& g = driver.geometry();
    const int x0 = input.ConsumeIntegralInRange(0, g.width - 1), y0 = input.ConsumeIntegralInRange(0, g.height - 1);
    const Window window{x0, y0, input.ConsumeIntegralInRange(x0, std::min(x0 + 15, g.width - 1)),
                        input.ConsumeIntegralInRange(y0, std::min(y0 + 15, g.height - 1))};
    std::vector<std::uint16_t> frame(static_cast<std::size_t>(g.width * g.height));  // the window's pixels set
    std::uint32_t state = input.ConsumeIntegral<std::uint32_t>() | 1;
    for (int y = window.y0; y <= window.y1; ++y) {
        for (int x = window.x0; x <= window.x1; ++x) {
            state ^= state << 13;
            state ^= state >> 17;
            state ^= state << 5;
            frame[static_cast<std::size_t>(y * g.width + x)] = static_cast<std::uint16_t>(state);
        }
    }
    if (driver.start() != PanelStatus::ok || driver.write_window(window, frame) != PanelStatus::ok ||
        driver.display_on() != PanelStatus::ok) {
        std::abort();
    }
    if (!emulator.lit()) std::abort();
    const std::vector<std::uint16_t> glass = checked_glass(emulator, module);
    for (int y = window.y0; y <= window.y1; ++y) {
        for (int x = window.x0; x <= window.x1; ++x) {
            const std::size_t i = static_cast<std::size_t>(y * g.width + x);
            if (glass[i] != frame[i]) std::abort();
        }
    }
    return 0;
}
