// In a core built for Gouraud shading alone (one light, one channel): what it holds renders, what
// it leaves out is refused with Status::not_built, nothing drawn. Exit 0 when both hold.
#include <cstdio>

#include <fxr/fxr.hpp>

#include "teapot.hpp"

namespace teapot = fxr::baked::teapot;
std::uint16_t pixels[64 * 64], depth[64 * 64];
fxr::FrameScratchArrays<teapot::vertex_count, teapot::triangle_count> scratch;

int main() {
    static_assert(fxr::kWithGouraud && !fxr::kWithPhong && !fxr::kWithRgb && fxr::kMaxLights == 1);
    fxr::Rgb565Target frame{.pixels = pixels, .depth = depth, .width = 64, .height = 64, .background = 0x1234};
    frame.clear();
    fxr::Scene scene;
    if (fxr::render(teapot::body, scene, scratch, frame) != fxr::Status::ok) return std::puts("Gouraud failed"), 1;
    frame.clear();
    for (const fxr::ShadeMode mode : {fxr::ShadeMode::wire, fxr::ShadeMode::flat, fxr::ShadeMode::phong}) {
        scene.mode = mode;
        if (fxr::render(teapot::body, scene, scratch, frame) != fxr::Status::not_built)
            return std::puts("a mode left out rendered"), 1;
    }
    scene.mode = fxr::ShadeMode::gouraud;
    scene.lighting.rgb = true;
    if (fxr::render(teapot::body, scene, scratch, frame) != fxr::Status::not_built) return std::puts("RGB rendered"), 1;
    for (const std::uint16_t p : pixels) {
        if (p != 0x1234) return std::puts("a refused scene drew"), 1;
    }
    std::puts("config OK");
    return 0;
}
