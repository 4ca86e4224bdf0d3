// The smallest program: a body baked into the program (`fxr bake teapot.obj -o teapot.hpp`),
// rendered with the default scene into an RGB565 frame of your own, written as PPM to stdout.
#include <cstdio>

#include <fxr/fxr.hpp>

#include "teapot.hpp"

namespace teapot = fxr::baked::teapot;
constexpr int kWidth = 240, kHeight = 240;
std::uint16_t pixels[kWidth * kHeight], depth[kWidth * kHeight];
fxr::FrameScratchArrays<teapot::vertex_count, teapot::triangle_count> scratch;

int main() {
    fxr::Rgb565Target frame{.pixels = pixels, .depth = depth, .width = kWidth, .height = kHeight};
    frame.clear();
    if (fxr::render(teapot::body, fxr::Scene{}, scratch, frame) != fxr::Status::ok) return 1;
    std::printf("P6\n%d %d\n255\n", kWidth, kHeight);
    for (const std::uint16_t p : pixels) {
        const fxr::Rgb888 c = fxr::expand_rgb565(p);
        std::printf("%c%c%c", c.r, c.g, c.b);
    }
}
