// fxr on a microcontroller with 64 KB of RAM and no operating system: the baked teapot turning in
// front of the eye, each frame rendered in 16-row bands (Gouraud into RGB565) and each band pushed
// to a display's data register as it is finished: the frame never exists in RAM. With startup.cpp
// (vector table and reset handler) and cortex_m.ld a whole program for any Cortex-M; built by
// the top-level CMakeLists.txt on a bare-metal toolchain (toolchain/arm-none-eabi-*.cmake), where
// `arm-none-eabi-size -A` gives the code size of the configuration (README: the size table).
#include <cstdint>

#include <fxr/fxr.hpp>

#include "teapot.hpp"  // examples/smallest/teapot.hpp

namespace {

namespace teapot = fxr::baked::teapot;
constexpr int kWidth = 240, kHeight = 240, kBandRows = 16;

// RAM: one band, the bins, the per-vertex scratch: 42 KB.
std::uint16_t band_pixels[kWidth * kBandRows], band_depth[kWidth * kBandRows];
std::uint32_t bins[fxr::band_bin_entries(teapot::triangle_count, kHeight, kBandRows)];
fxr::FrameScratchArrays<teapot::vertex_count, teapot::triangle_count> scratch;

// The display's data register (a real board's SPI or parallel bus FIFO).
volatile std::uint16_t display_data;

fxr::Status send_band(void*, const fxr::Rgb565Target& band) {
    const std::size_t pixels = static_cast<std::size_t>(band.band.end - band.band.begin) * static_cast<std::size_t>(band.width);
    for (std::size_t i = 0; i < pixels; ++i) display_data = band.pixels[i];
    return fxr::Status::ok;
}

} // namespace

int main() {
    using namespace fxr::literals;
    fxr::Rgb565Target band{.pixels = band_pixels, .depth = band_depth, .width = kWidth, .height = kHeight};
    const fxr::Scene start;
    fxr::Scene scene = start;
    for (std::int32_t frame = 0;; ++frame) {
        scene.camera = fxr::orbited(start.camera, fxr::Q16{(frame % 120) * (3 << 16)});  // 3 degrees a frame
        fxr::RenderStats stats;
        if (fxr::render_bands(teapot::body, scene, scratch, band, {kBandRows, bins}, {nullptr, send_band}, stats) !=
            fxr::Status::ok) {
            return 1;
        }
    }
}
