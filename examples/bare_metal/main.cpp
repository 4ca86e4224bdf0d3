// fxr on a microcontroller with 64 KB of RAM and no operating system: the baked teapot turning in
// front of the eye, each frame rendered in 16-row bands (Gouraud into RGB565) and each band pushed
// to a display's data register as it is finished: the frame never exists in RAM. With startup.cpp
// (vector table and reset handler) and cortex_m.ld a whole program for any Cortex-M; built by
// the top-level CMakeLists.txt on a bare-metal toolchain (toolchain/arm-none-eabi-*.cmake), where
// `arm-none-eabi-size -A` gives the code size of the configuration (README: the size table).
//
// Built as fxr_bare_metal_qemu.elf (FXR_EXAMPLE_SEMIHOSTING) the same program writes its first
// frame, band by band, to teapot.ppm on the host over semihosting and ends: under qemu
// (examples/bare_metal/README.md) the picture a display would have shown.
#include <cstdint>

#include <fxr/fxr.hpp>

#include "teapot.hpp"  // examples/smallest/teapot.hpp
#if FXR_EXAMPLE_SEMIHOSTING
#include "semihosting.hpp"
#endif

namespace {

namespace teapot = fxr::baked::teapot;
constexpr int kWidth = 240, kHeight = 240, kBandRows = 16;

// RAM: one band, the bins, the per-vertex scratch: 42 KB.
std::uint16_t band_pixels[kWidth * kBandRows], band_depth[kWidth * kBandRows];
fxr::BandScratchArrays<teapot::vertex_count, teapot::triangle_count, kHeight, kBandRows> scratch;

#if !FXR_EXAMPLE_SEMIHOSTING
// The display's data register (a real board's SPI or parallel bus FIFO).
volatile std::uint16_t display_data;

fxr::Status send_band(void*, const fxr::Rgb565Target& band) {
    const std::size_t pixels = static_cast<std::size_t>(band.band.end - band.band.begin) *
                               static_cast<std::size_t>(band.width);
    for (std::size_t i = 0; i < pixels; ++i) display_data = band.pixels[i];
    return fxr::Status::ok;
}
#else
// The band's rows appended to the host's PPM, each pixel's RGB565 fields widened to 8 bits by bit
// replication (fxr::expand_rgb565), as fxr render writes its PPM: the two files are equal.
fxr::Status send_band(void* context, const fxr::Rgb565Target& band) {
    const std::int32_t file = *static_cast<const std::int32_t*>(context);
    std::uint8_t row[kWidth * 3];
    for (int y = band.band.begin; y < band.band.end; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            const fxr::Rgb888 c =
                fxr::expand_rgb565(band.pixels[static_cast<std::size_t>((y - band.band.begin) * kWidth + x)]);
            row[3 * x] = c.r, row[3 * x + 1] = c.g, row[3 * x + 2] = c.b;
        }
        if (!semihosting::write(file, row, sizeof row)) return fxr::Status::storage_too_small;
    }
    return fxr::Status::ok;
}
#endif

}  // namespace

int main() {
    using namespace fxr::literals;
    fxr::Rgb565Target band{.pixels = band_pixels, .depth = band_depth, .width = kWidth, .height = kHeight};
    const fxr::Scene start;
#if FXR_EXAMPLE_SEMIHOSTING
    // Frame 0 to teapot.ppm, then the run ends (status 0 when the whole file was written).
    constexpr char kName[] = "teapot.ppm", kHeader[] = "P6\n240 240\n255\n";
    std::int32_t file = semihosting::open_for_writing(kName, sizeof kName - 1);
    fxr::RenderStats stats;
    const bool written = file >= 0 && semihosting::write(file, kHeader, sizeof kHeader - 1) &&
                         fxr::render_bands(teapot::body, start, scratch, band, kBandRows, {&file, send_band}, stats) ==
                             fxr::Status::ok;
    semihosting::exit(file >= 0 && semihosting::close(file) && written);
#else
    for (std::int32_t frame = 0;; ++frame) {
        // The teapot turning under the scene's light, 3 degrees a frame (the eye and the light
        // turned the other way: no storage for turned positions).
        const fxr::Scene scene = fxr::turned_body(start, fxr::Q16{(frame % 120) * (3 << 16)});
        fxr::RenderStats stats;
        if (fxr::render_bands(teapot::body, scene, scratch, band, kBandRows, {nullptr, send_band}, stats) !=
            fxr::Status::ok) {
            return 1;
        }
    }
#endif
}
