// libFuzzer target: the whole pipeline. The first 52 bytes choose the scene: 4 control bytes (mode
// and culling, field of view, width, height), then eye, view point, up and light as 12 little-endian
// int32 Q16.16 coordinates; the rest is OBJ text, prepared by prepare_body. Checks: every stage returns a
// status instead of misbehaving (the sanitizers watch memory and arithmetic), and the frame's
// depth buffer holds only depths of drawn pixels.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <vector>

#include <fxr/fxr.hpp>

namespace {

constexpr std::size_t kHeader = 52;

std::int32_t word(const std::uint8_t* p) {
    std::uint32_t v = 0;
    std::memcpy(&v, p, sizeof v);
    return static_cast<std::int32_t>(v);
}

// A scene coordinate: mostly small values near the body, sometimes anything the format holds.
std::int32_t coordinate(const std::uint8_t* p) {
    const std::int32_t raw = word(p);
    return (raw & 1) != 0 ? raw : raw % (8 << 16);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < kHeader) return 0;
    const std::string_view text(reinterpret_cast<const char*>(data + kHeader), size - kHeader);
    // The one body-preparation path, as fxr render takes it (bit 6 of the choice byte: trust the
    // file's winding; bit 5: open parts one-sided).
    const fxr::BodyOptions options{.winding = (data[0] & 0x40) != 0 ? fxr::Winding::trust : fxr::Winding::repair,
                                   .open = (data[0] & 0x20) != 0 ? fxr::OpenParts::one_sided : fxr::OpenParts::two_sided};
    const fxr::BodyNeeds needs = fxr::body_needs(text, options);
    if (needs.status != fxr::Status::ok) return 0;
    std::vector<std::byte> arena(needs.arena_bytes);
    fxr::Body body{};
    if (fxr::prepare_body(text, arena, body, options).status != fxr::Status::ok) return 0;

    fxr::Scene scene{};
    const auto point = [data](std::size_t k) {
        const std::uint8_t* p = data + 4 + 12 * k;
        return fxr::Vec3q16{coordinate(p), coordinate(p + 4), coordinate(p + 8)};
    };
    scene.camera.eye = point(0);
    scene.camera.target = point(1);
    scene.camera.up = point(2);
    scene.lighting.lights[0] = fxr::point_light(point(3));
    const std::uint8_t choice = data[0];
    if ((choice & 0x80) != 0) scene.camera.projection = fxr::Projection::field_of_view(fxr::Q16{(data[1] % 180) << 16});
    scene.mode = static_cast<fxr::ShadeMode>(choice % 3);
    scene.cull = static_cast<fxr::CullMode>((choice / 3) % 3);
    const int width = 1 + data[2] % 48, height = 1 + data[3] % 48;

    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<std::uint16_t> colour(pixels);
    std::vector<std::uint16_t> depth(pixels);
    std::vector<fxr::ScreenVertex> screen(body.positions.size());
    std::vector<std::uint16_t> intensities(body.positions.size());
    fxr::Rgb565Target target{colour, depth, width, height};
    target.clear();
    fxr::RenderStats stats{};
    const fxr::Status status = fxr::render(body, scene, {screen, intensities}, target, stats);
    if (status != fxr::Status::ok) return 0;
    if (stats.culled + stats.rejected + stats.drawn != stats.triangles) std::abort();
    if (stats.drawn == 0) {
        for (const std::uint16_t d : depth) {
            if (d != fxr::kDepthFar) std::abort();
        }
    }
    return 0;
}
