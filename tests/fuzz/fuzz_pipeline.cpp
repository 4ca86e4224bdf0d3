// libFuzzer target: the whole pipeline. The first 52 bytes choose the scene: 4 control bytes (mode
// and culling, field of view, width, height), then eye, view point, up and light as 12 little-endian
// int32 Q16.16 coordinates; the rest is OBJ text. Checks: every stage returns a
// status instead of misbehaving (the sanitizers watch memory and arithmetic), and the frame's
// depth buffer holds only depths of drawn pixels.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <vector>

#include "body.hpp"
#include "obj_parse.hpp"
#include "render.hpp"
#include "target.hpp"
#include "winding.hpp"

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
    const fxr::ObjCounts counts = fxr::count_obj(text);
    std::vector<fxr::Vec3q32> raw(counts.vertices);
    std::vector<fxr::Triangle> triangles(counts.triangles);
    const fxr::ObjResult parsed = fxr::parse_obj(text, {raw, triangles});
    if (parsed.status != fxr::Status::ok) return 0;
    raw.resize(parsed.vertex_count);
    triangles.resize(parsed.triangle_count);

    // The winding repair, as fxr render does by default (bit 6 of the choice byte: trust the file).
    if ((data[0] & 0x40) == 0) {
        const fxr::WindingSizes sizes = fxr::winding_scratch_sizes(triangles.size());
        std::vector<fxr::WindingHalfEdge> half_edges(sizes.half_edges);
        std::vector<fxr::WindingFace> faces(sizes.faces);
        std::vector<fxr::WindingPartSums> part_sums(sizes.part_sums);
        std::vector<fxr::WindingPart> parts(sizes.parts);
        fxr::WindingReport report{};
        if (fxr::repair_winding(raw, triangles, {half_edges, faces, part_sums}, parts, report) != fxr::Status::ok) std::abort();
    }

    std::vector<fxr::Vec3q16> positions(raw.size());
    std::vector<fxr::Vec3q14> face_normals(triangles.size()), vertex_normals(raw.size());
    std::vector<fxr::Vec3<std::int64_t>> sums(raw.size());
    fxr::Body body{};
    if (fxr::prepare_body({raw, triangles}, {positions, face_normals, vertex_normals, sums}, body) != fxr::Status::ok) {
        return 0;
    }

    fxr::Scene scene{};
    const auto point = [data](std::size_t k) {
        const std::uint8_t* p = data + 4 + 12 * k;
        return fxr::Vec3q16{coordinate(p), coordinate(p + 4), coordinate(p + 8)};
    };
    scene.camera.eye = point(0);
    scene.camera.target = point(1);
    scene.camera.up = point(2);
    scene.lighting = monochrome_lighting(point(3), false, 255, 6554, 255, 26214);
    const std::uint8_t choice = data[0];
    scene.camera.fov_deg_q16 = (choice & 0x80) != 0 ? (data[1] % 180) << 16 : 0;
    scene.mode = static_cast<fxr::ShadeMode>(choice % 3);
    scene.cull = static_cast<fxr::CullMode>((choice / 3) % 3);
    const int width = 1 + data[2] % 48, height = 1 + data[3] % 48;

    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<std::uint8_t> levels(pixels);
    std::vector<std::uint16_t> depth(pixels);
    std::vector<fxr::ScreenVertex> screen(raw.size());
    std::vector<std::uint16_t> intensities(raw.size());
    fxr::Intensity8Target target{levels, {depth}, width, height};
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
