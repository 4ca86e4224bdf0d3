// Rendering into a target of your own (mono_pages_target.hpp: one bit a pixel in the page layout
// of SSD1306 OLEDs, ordered dither) at their 128x64, written as a PGM file (lit pixels white).
//   custom_target OUT.pgm
#include <cstdio>

#include <fxr/fxr.hpp>

#include "mono_pages_target.hpp"  // fxr::render for it: compiled in mono_pages_target.cpp
#include "teapot.hpp"             // examples/smallest/teapot.hpp

using namespace fxr::literals;
namespace teapot = fxr::baked::teapot;
constexpr int kWidth = 128, kHeight = 64;
std::uint8_t frame_pages[kWidth * kHeight / 8];  // 1 KiB: what an SSD1306 takes
std::uint16_t depth[kWidth * kHeight];
fxr::FrameScratchArrays<teapot::vertex_count, teapot::triangle_count> scratch;

int main(int argc, char** argv) {
    if (argc != 2) return std::fprintf(stderr, "usage: custom_target OUT.pgm\n"), 2;
    MonoPagesTarget frame{.pixels = frame_pages, .depth = depth, .width = kWidth, .height = kHeight};
    frame.clear();
    fxr::Scene scene;
    scene.camera.eye = {0.5_q16, 0.8_q16, 3_q16};
    if (fxr::render(teapot::body, scene, scratch, frame) != fxr::Status::ok) return 1;

    std::FILE* out = std::fopen(argv[1], "wb");
    if (out == nullptr) return std::fprintf(stderr, "cannot write %s\n", argv[1]), 1;
    std::fprintf(out, "P5\n%d %d\n255\n", kWidth, kHeight);
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) std::fputc((frame_pages[y / 8 * kWidth + x] >> (y % 8) & 1) * 255, out);
    }
    return std::fclose(out) == 0 ? 0 : 1;
}
