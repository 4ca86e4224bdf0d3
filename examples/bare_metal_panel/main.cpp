// The panel drivers on a microcontroller (64 KB of RAM, no operating system, no heap): the baked
// teapot turning, rendered in 16-row bands and streamed band by band to an ST7789 240x240 through
// fxr::panel (firmware/drivers/panel), so the frame never exists in RAM. The board's part is the
// Transport below: an SPI data register and three GPIO outputs, stand-ins here for a real chip's
// peripheral registers. Built by the top-level CMakeLists.txt on a bare-metal toolchain and linked
// without a C++ runtime, which tests/check_core_symbols.sh requires.
#include <cstdint>

#include <fxr/fxr.hpp>
#include <fxr_panel/band_sink.hpp>
#include <fxr_panel/driver.hpp>
#include <fxr_panel/frame_sender.hpp>

#include "teapot.hpp"  // examples/smallest/teapot.hpp

namespace {

namespace teapot = fxr::baked::teapot;
using fxr::panel::PanelStatus;
constexpr int kBandRows = 16;

// The board: a write to spi_data returns once the byte is out; bit n of gpio_out drives Line n.
volatile std::uint8_t spi_data;
volatile std::uint32_t gpio_out;
constexpr std::uint32_t kLoopsPerMicrosecond = 16;  // the delay loop's count at the core clock

class BoardTransport final : public fxr::panel::Transport {
public:
    bool write(std::span<const std::uint8_t> bytes) override {
        for (const std::uint8_t byte : bytes) spi_data = byte;
        return true;
    }
    bool set_line(fxr::panel::Line line, bool high) override {
        const std::uint32_t bit = 1u << static_cast<unsigned>(line);
        gpio_out = high ? (gpio_out | bit) : (gpio_out & ~bit);
        return true;
    }
    void delay_us(std::uint32_t microseconds) override {
        for (std::uint32_t i = 0; i < microseconds * kLoopsPerMicrosecond; ++i) __asm__ volatile("nop");
    }
};

// RAM: one band, the bins, the per-vertex scratch, 64 bytes of bus buffer.
std::uint16_t band_pixels[240 * kBandRows], band_depth[240 * kBandRows];
fxr::BandScratchArrays<teapot::vertex_count, teapot::triangle_count, 240, kBandRows> scratch;
std::uint8_t bus_buffer[64];
BoardTransport board;

}  // namespace

int main() {
    fxr::panel::PanelDriver panel(board, fxr::panel::default_spec(fxr::panel::Controller::st7789), bus_buffer);
    // No copy of the shown frame (it would take 113 KB): every frame goes whole.
    fxr::panel::FrameSender sender(panel, 0);
    if (panel.start() != PanelStatus::ok) return 1;
    fxr::Rgb565Target band{
        .pixels = band_pixels, .depth = band_depth, .width = panel.geometry().width, .height = panel.geometry().height};
    const fxr::Scene start;
    fxr::Scene scene = start;
    for (std::int32_t frame = 0;; ++frame) {
        scene.camera = fxr::orbited(start.camera, fxr::Q16{(frame % 120) * (3 << 16)});  // 3 degrees a frame
        fxr::panel::PanelBandSink to_panel(sender);
        fxr::panel::SendStats sent;
        fxr::RenderStats stats;
        if (sender.begin_frame() != PanelStatus::ok ||
            fxr::render_bands(teapot::body, scene, scratch, band, kBandRows, to_panel.sink(), stats) !=
                fxr::Status::ok ||
            sender.end_frame(sent) != PanelStatus::ok) {
            panel.force_off();
            return 1;
        }
        if (frame == 0 && panel.display_on() != PanelStatus::ok) return 1;
    }
}
