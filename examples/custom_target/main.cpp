// Rendering into a target of your own (gray4_target.hpp: 4-bit grey, two pixels a byte) at the
// 128x64 of a small grey-scale OLED, written as a PGM file (each level times 17).
//   custom_target OUT.pgm
#include <cstdio>

#include <fxr/custom_target.hpp>  // the pipeline's templates, compiled here for Gray4Target
#include <fxr/fxr.hpp>

#include "gray4_target.hpp"
#include "teapot.hpp"  // examples/smallest/teapot.hpp

using namespace fxr::literals;
namespace teapot = fxr::baked::teapot;
constexpr int kWidth = 128, kHeight = 64;
std::uint8_t frame_bytes[kWidth / 2 * kHeight];
std::uint16_t depth[kWidth * kHeight];
fxr::FrameScratchArrays<teapot::vertex_count, teapot::triangle_count> scratch;

int main(int argc, char** argv) {
    if (argc != 2) return std::fprintf(stderr, "usage: custom_target OUT.pgm\n"), 2;
    Gray4Target frame{.bytes = frame_bytes, .depth = depth, .width = kWidth, .height = kHeight};
    frame.clear();
    fxr::Scene scene;
    scene.camera.eye = {0.5_q16, 0.8_q16, 3_q16};
    if (fxr::render(teapot::body, scene, scratch, frame) != fxr::Status::ok) return 1;

    std::FILE* out = std::fopen(argv[1], "wb");
    if (out == nullptr) return std::fprintf(stderr, "cannot write %s\n", argv[1]), 1;
    std::fprintf(out, "P5\n%d %d\n255\n", kWidth, kHeight);
    for (const std::uint8_t pair : frame_bytes) std::fprintf(out, "%c%c", (pair >> 4) * 17, (pair & 0x0F) * 17);
    return std::fclose(out) == 0 ? 0 : 1;
}
