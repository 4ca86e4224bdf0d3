#include "render.hpp"

#include "cull.hpp"
#include "line.hpp"
#include "raster.hpp"
#include "target.hpp"

namespace fxr {
namespace {

bool lighting_in_range(const Lighting& l) {
    const auto level = [](std::int32_t v) { return v >= 0 && v <= 255; };
    const auto k = [](std::int32_t v) { return v >= 0 && v <= kOneQ15; };
    const auto coordinate = [](std::int32_t c) { return c >= -kMaxSceneQ16 && c <= kMaxSceneQ16; };
    return level(l.ambient_level) && level(l.diffuse_level) && k(l.ambient_k_q15) && k(l.diffuse_k_q15) &&
           coordinate(l.light_position.x) && coordinate(l.light_position.y) && coordinate(l.light_position.z);
}

RasterVertex raster_vertex(const ScreenVertex& s, std::uint16_t intensity_q8) {
    return {s.x_q8, s.y_q8, s.depth_q30, std::int32_t{intensity_q8} << 14};  // Q8.8 -> Q8.22
}

Vec3q16 centroid(const Vec3q16& a, const Vec3q16& b, const Vec3q16& c) {
    const auto mean = [](std::int32_t p, std::int32_t q, std::int32_t r) {
        return static_cast<std::int32_t>(div_round(std::int64_t{p} + q + r, 3));
    };
    return {mean(a.x, b.x, c.x), mean(a.y, b.y, c.y), mean(a.z, b.z, c.z)};
}

} // namespace

template <typename Target>
Status render(const Body& body, const Scene& scene, const FrameScratch& scratch, Target& target, RenderStats& stats) {
    stats = {static_cast<std::uint32_t>(body.triangles.size()), 0, 0, 0};
    const std::size_t vertices = body.positions.size();
    if (scratch.screen.size() < vertices || scratch.intensity_q8.size() < vertices) return Status::storage_too_small;
    if (!lighting_in_range(scene.lighting)) return Status::out_of_range;
    View view;
    const Status status = make_view(scene.camera, {target.width, target.height}, kWorkSpaceBounds, view);
    if (status != Status::ok) return status;
    if (target.depth_buffer.depth.size() < static_cast<std::size_t>(target.width) * static_cast<std::size_t>(target.height)) {
        return Status::storage_too_small;
    }

    const LightTerms light = light_terms(scene.lighting);
    const bool gouraud = scene.mode == ShadeMode::gouraud;
    for (std::size_t v = 0; v < vertices; ++v) {
        scratch.screen[v] = project(view, body.positions[v]);
        // Vertex intensities (6.7) with L from each vertex and its normal (6.4).
        if (gouraud) scratch.intensity_q8[v] = intensity_q8(light, body.vertex_normals[v], body.positions[v]);
    }

    for (std::size_t i = 0; i < body.triangles.size(); ++i) {
        const Triangle& t = body.triangles[i];
        if (scene.cull == CullMode::scene && !faces_eye(body.face_normals[i], body.positions[t.a], scene.camera.eye)) {
            ++stats.culled;
            continue;
        }
        const ScreenVertex& sa = scratch.screen[t.a];
        const ScreenVertex& sb = scratch.screen[t.b];
        const ScreenVertex& sc = scratch.screen[t.c];
        if (!sa.drawable || !sb.drawable || !sc.drawable) {
            ++stats.rejected;
            continue;
        }
        const auto shade = [&](std::uint32_t v) { return gouraud ? scratch.intensity_q8[v] : std::uint16_t{0}; };
        RasterVertex a = raster_vertex(sa, shade(t.a));
        RasterVertex b = raster_vertex(sb, shade(t.b));
        RasterVertex c = raster_vertex(sc, shade(t.c));
        if (scene.cull == CullMode::none) {
            if (!faces_viewer(a, b, c)) {
                const RasterVertex swap = b;
                b = c;
                c = swap;
            }
        } else if (!faces_viewer(a, b, c)) {
            // The screen test (6.3); after the scene test only faces seen edge-on can land here.
            ++stats.culled;
            continue;
        }
        ++stats.drawn;
        target.begin_face(static_cast<std::uint32_t>(i));
        switch (scene.mode) {
        case ShadeMode::wire:
            draw_line(target, a.x_q8, a.y_q8, b.x_q8, b.y_q8, 255);
            draw_line(target, b.x_q8, b.y_q8, c.x_q8, c.y_q8, 255);
            draw_line(target, c.x_q8, c.y_q8, a.x_q8, a.y_q8, 255);
            break;
        case ShadeMode::flat: {
            // Constant shading: (6.7) once per face, L from the face's centre.
            const Vec3q16 centre = centroid(body.positions[t.a], body.positions[t.b], body.positions[t.c]);
            fill_triangle<false>(target, a, b, c, level_of(intensity_q8(light, body.face_normals[i], centre)));
            break;
        }
        case ShadeMode::gouraud:
            fill_triangle<true>(target, a, b, c, 0);
            break;
        }
    }
    return Status::ok;
}

template Status render(const Body&, const Scene&, const FrameScratch&, Rgb565Target&, RenderStats&);
template Status render(const Body&, const Scene&, const FrameScratch&, Intensity8Target&, RenderStats&);
template Status render(const Body&, const Scene&, const FrameScratch&, FaceIdTarget&, RenderStats&);

} // namespace fxr
