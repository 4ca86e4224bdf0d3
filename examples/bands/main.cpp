// Strip rendering for a board with little RAM: the frame drawn in bands of 16 rows into one
// band-sized colour and depth buffer (15 KiB at 240 wide instead of 225 KiB), each band handed to a
// sink as soon as it is finished; here the sink streams it as PPM rows to stdout, as a panel
// driver would stream it to the display. The image is bit for bit the whole frame's.
#include <cstdio>

#include <fxr/fxr.hpp>

#include "teapot.hpp"  // examples/smallest/teapot.hpp: `fxr bake teapot.obj -o teapot.hpp`

namespace teapot = fxr::baked::teapot;
constexpr int kWidth = 240, kHeight = 240, kBandRows = 16;

// One band's buffers; the per-vertex scratch with the bins that sort the triangles by band (4
// bytes per entry).
std::uint16_t band_pixels[kWidth * kBandRows], band_depth[kWidth * kBandRows];
fxr::BandScratchArrays<teapot::vertex_count, teapot::triangle_count, kHeight, kBandRows> scratch;

// The sink: the band's rows, top to bottom, as they arrive.
fxr::Status send_band(void*, const fxr::Rgb565Target& band) {
    const int rows = band.band.end - band.band.begin;
    for (int i = 0; i < rows * band.width; ++i) {
        const fxr::Rgb888 c = fxr::expand_rgb565(band.pixels[static_cast<std::size_t>(i)]);
        if (std::printf("%c%c%c", c.r, c.g, c.b) < 0) return fxr::Status::sink_failed;
    }
    return fxr::Status::ok;
}

int main() {
    fxr::Rgb565Target band{.pixels = band_pixels, .depth = band_depth, .width = kWidth, .height = kHeight};
    std::printf("P6\n%d %d\n255\n", kWidth, kHeight);
    fxr::RenderStats stats;
    const fxr::Status status =
        fxr::render_bands(teapot::body, fxr::Scene{}, scratch, band, kBandRows, {nullptr, send_band}, stats);
    std::fprintf(stderr, "%u of %u faces drawn in %d-row bands: %zu bytes of band buffers, %zu of bins\n", stats.drawn,
                 stats.triangles, kBandRows, sizeof band_pixels + sizeof band_depth, sizeof scratch.band_bins);
    return status == fxr::Status::ok ? 0 : 1;
}
