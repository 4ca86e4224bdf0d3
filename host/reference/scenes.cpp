#include "reference/scenes.hpp"

#include <cmath>
#include <limits>

#include <fxr/detail/minimax.hpp>

#include "compare_command.hpp"
#include "file_io.hpp"
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

namespace fxr::host {
namespace {

// The Q16.16 box around positions in double: within 2^-16 of the core's box of its rounded
// positions (SceneBody::box), so the spheres agree to far below a pixel.
Box3 q16_box(const std::vector<glm::dvec3>& positions) {
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (const glm::dvec3& p : positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const auto down = [](double v) { return static_cast<std::int32_t>(std::floor(std::ldexp(v, kQ16))); };
    const auto up = [](double v) { return static_cast<std::int32_t>(std::ceil(std::ldexp(v, kQ16))); };
    return {{down(lo.x), down(lo.y), down(lo.z)}, {up(hi.x), up(hi.y), up(hi.z)}};
}

}  // namespace

void arrange_reference(const ReferenceBody& placed, const Placement& placement, ReferenceBody& arranged) {
    const double s = std::ldexp(static_cast<double>(placement.scale.raw), -kQ16);
    const glm::dvec3 t{std::ldexp(static_cast<double>(placement.offset.x), -kQ16),
                       std::ldexp(static_cast<double>(placement.offset.y), -kQ16),
                       std::ldexp(static_cast<double>(placement.offset.z), -kQ16)};
    arranged = placed;
    for (glm::dvec3& p : arranged.positions) p = s * p + t;
    arranged.bounds = detail::bounding_sphere(q16_box(arranged.positions));
}

Result<> load_reference_scene(const std::vector<SceneFileBody>& lines, Rgb888 color, const BodyOptions& options,
                              std::vector<ReferenceSceneBody>& bodies) {
    bodies.clear();
    for (const SceneFileBody& line : lines) {
        const Result<std::string> text = read_file(line.model);
        if (!text) return fail(text.error());
        ReferenceBody placed;
        if (Result<> r = load_reference_body(*text, line.model, placed, options); !r) return r;
        ReferenceSceneBody body{{}, line.color.value_or(color)};
        arrange_reference(placed, line.placement, body.body);
        bodies.push_back(std::move(body));
    }
    return {};
}

Status render_reference_scene(const std::vector<ReferenceSceneBody>& bodies, const Scene& given, int width, int height,
                              Rgb888 background, ReferenceSceneFrame& out) {
    if (bodies.empty()) return Status::no_vertices;
    // The scene's sphere, as render_scene sets it (scene_bounds: about the union of the boxes).
    Scene scene = given;
    if (!scene.bounds) {
        Box3 box = q16_box(bodies[0].body.positions);
        for (const ReferenceSceneBody& body : bodies) box = detail::box_union(box, q16_box(body.body.positions));
        scene.bounds = detail::bounding_sphere(box);
    }
    ReferenceFrame& composite = out.frame;
    composite = {};
    out.thin_faces.clear();
    const bool wire = scene.mode == ShadeMode::wire;
    std::uint32_t first_face = 0;
    for (std::size_t k = 0; k < bodies.size(); ++k) {
        ReferenceFrame frame;
        const Status status =
            render_reference(bodies[k].body, scene, width, height, bodies[k].color, background, frame);
        if (status != Status::ok) return status;
        const std::vector<std::uint8_t> thin = thin_faces(bodies[k].body, frame);
        out.thin_faces.insert(out.thin_faces.end(), thin.begin(), thin.end());
        composite.projected.insert(composite.projected.end(), frame.projected.begin(), frame.projected.end());
        composite.stats.triangles += frame.stats.triangles;
        composite.stats.culled += frame.stats.culled;
        composite.stats.rejected += frame.stats.rejected;
        composite.stats.drawn += frame.stats.drawn;
        composite.stats.clipped += frame.stats.clipped;
        if (k == 0) {
            // The first body's frame as it is (its background where it draws nothing), faces renumbered below.
            const std::vector<glm::dvec2> projected = composite.projected;
            const RenderStats stats = composite.stats;
            composite = std::move(frame);
            composite.projected = projected;
            composite.stats = stats;
        } else {
            composite.face_textures.insert(composite.face_textures.end(), frame.face_textures.begin(),
                                           frame.face_textures.end());
            composite.surface = composite.surface || frame.surface;
            for (std::size_t i = 0; i < frame.intensity.size(); ++i) {
                if (std::isnan(frame.intensity[i])) continue;
                // Filled: depth below the composite's (1 where nothing is yet); wire: drawn last.
                if (!wire && !(frame.depth[i] < composite.depth[i])) continue;
                composite.intensity[i] = frame.intensity[i];
                composite.depth[i] = frame.depth[i];
                for (std::size_t c = 0; c < 3; ++c) {
                    composite.channels[3 * i + c] = frame.channels[3 * i + c];
                    composite.rgb888[3 * i + c] = frame.rgb888[3 * i + c];
                }
                for (std::size_t c = 0; c < 3; ++c) composite.fields[3 * i + c] = frame.fields[3 * i + c];
                composite.texels[2 * i] = frame.texels[2 * i];
                composite.texels[2 * i + 1] = frame.texels[2 * i + 1];
                composite.rgb565[i] = frame.rgb565[i];
                composite.face[i] = first_face + frame.face[i];
            }
        }
        first_face += static_cast<std::uint32_t>(bodies[k].body.triangles.size());
    }
    return Status::ok;
}

}  // namespace fxr::host
