#include "reference/frame.hpp"

#include <algorithm>
#include <cmath>

#include "measure/measure_targets.hpp"
#include "reference/camera.hpp"
#include "reference/clip.hpp"
#include "reference/light.hpp"
#include "reference/raster.hpp"
#include "render_command.hpp"

namespace fxr::host {

namespace {

// The largest channel value of the model over the body (see ReferenceFrame::peak).
double frame_peak(const ReferenceBody& body, const ReferenceLighting& lighting, ShadeMode mode) {
    double peak = 0;
    const auto take = [&peak](const glm::dvec3& s) { peak = std::max({peak, s.x, s.y, s.z}); };
    if (mode == ShadeMode::flat) {
        for (std::size_t i = 0; i < body.triangles.size(); ++i) {
            const Triangle& t = body.triangles[i];
            take(shade(lighting, body.face_normals[i],
                       (body.positions[t.a] + body.positions[t.b] + body.positions[t.c]) / 3.0));
        }
    } else if (mode == ShadeMode::gouraud || mode == ShadeMode::phong) {
        for (std::size_t v = 0; v < body.positions.size(); ++v) {
            take(shade(lighting, body.vertex_normals[v], body.positions[v]));
        }
    }
    return peak;
}

std::uint8_t nearest_level(double intensity) {
    return static_cast<std::uint8_t>(std::clamp(std::floor(intensity + 0.5), 0.0, 255.0));
}

// One channel (and wire): the surface colour's palette at the nearest level of channel 0, and
// colour * I / 255 rounded once; `levels_are_colour` (rgb lighting): each channel's nearest level.
void write_colours(const Canvas& canvas, Rgb888 color, Rgb888 background, bool levels_are_colour,
                   ReferenceFrame& frame) {
    const Palette palette = make_palette(color);
    const std::size_t pixels = canvas.shade.size();
    frame.intensity.resize(pixels);
    frame.channels.resize(3 * pixels);
    frame.depth.resize(pixels);
    frame.terminator.assign(canvas.margin.begin(), canvas.margin.end());
    frame.rgb888.resize(3 * pixels);
    frame.rgb565.resize(pixels);
    frame.face = canvas.face;
    for (std::size_t i = 0; i < pixels; ++i) {
        const glm::dvec3& shade = canvas.shade[i];
        const double level = shade.x;
        frame.intensity[i] = static_cast<float>(level);
        for (int k = 0; k < 3; ++k) frame.channels[3 * i + static_cast<std::size_t>(k)] = static_cast<float>(shade[k]);
        frame.depth[i] = static_cast<float>(canvas.depth[i]);
        const bool covered = !std::isnan(level);
        if (covered && levels_are_colour) {
            const Rgb888 levels{nearest_level(shade.x), nearest_level(shade.y), nearest_level(shade.z)};
            frame.rgb888[3 * i] = levels.r;
            frame.rgb888[3 * i + 1] = levels.g;
            frame.rgb888[3 * i + 2] = levels.b;
            frame.rgb565[i] = pack_rgb565(levels);
            continue;
        }
        const auto channel = [&](std::uint8_t surface, std::uint8_t back) {
            return covered ? static_cast<std::uint8_t>(std::lround(surface * level / 255)) : back;
        };
        frame.rgb888[3 * i] = channel(color.r, background.r);
        frame.rgb888[3 * i + 1] = channel(color.g, background.g);
        frame.rgb888[3 * i + 2] = channel(color.b, background.b);
        frame.rgb565[i] = covered ? palette.entries[nearest_level(level)] : pack_rgb565(background);
    }
}

} // namespace

Status render_reference(const ReferenceBody& body, const Scene& scene, int width, int height, Rgb888 color,
                        Rgb888 background, ReferenceFrame& frame) {
    ReferenceCameraSpec spec = to_reference(scene.camera);
    // The scene's sphere or the body's (as render() takes it); the work space keeps its exact radius sqrt 3.
    const Bounds b = scene.bounds.value_or(body.bounds);
    if (b.radius_q16 != kWorkSpaceBounds.radius_q16 || !(b.centre == kWorkSpaceBounds.centre)) {
        const auto q16 = [](std::int32_t v) { return v / 65536.0; };
        spec.bounds_centre = {q16(b.centre.x), q16(b.centre.y), q16(b.centre.z)};
        spec.bounds_radius = q16(b.radius_q16);
    }
    ReferenceCamera camera{};
    const Status status = make_reference_camera(spec, width, height, camera);
    if (status != Status::ok) return status;
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    Canvas canvas{width, height, std::vector<double>(pixels, 1.0), std::vector<glm::dvec3>(pixels, kBackgroundShade),
                  std::vector<std::uint32_t>(pixels, kNoFace), std::vector<double>(pixels, kInfinity)};
    frame.width = width;
    frame.height = height;
    frame.rgb = scene.lighting.rgb;
    frame.stats = {static_cast<std::uint32_t>(body.triangles.size()), 0, 0, 0, 0};

    const ReferenceLighting lighting = to_reference(scene.lighting, spec.eye, spec.target);
    frame.peak = frame_peak(body, lighting, scene.mode);
    frame.range_scale = range_scale(lighting.range, frame.peak);
    // What each vertex carries: Gouraud its ranged intensities (with its normal, 6.4), Phong its
    // normal and position.
    std::vector<ReferenceVertex> screen;
    std::vector<Attributes> attributes(body.positions.size());
    frame.projected.clear();
    for (std::size_t v = 0; v < body.positions.size(); ++v) {
        screen.push_back(project(camera, body.positions[v]));
        frame.projected.push_back(screen.back().screen);
        if (scene.mode == ShadeMode::gouraud) {
            attributes[v].shade = ranged(shade(lighting, body.vertex_normals[v], body.positions[v]), frame.range_scale);
            attributes[v].margin = terminator_margin(lighting, body.vertex_normals[v], body.positions[v]);
        } else if (scene.mode == ShadeMode::phong) {
            attributes[v].normal = body.vertex_normals[v];
            attributes[v].position = body.positions[v];
        }
    }

    // A two-sided face seen from behind is lit with its normals turned: its corners' attributes.
    const auto back_attributes = [&](std::uint32_t v) {
        Attributes a = attributes[v];
        if (scene.mode == ShadeMode::gouraud) {
            a.shade = ranged(shade(lighting, -body.vertex_normals[v], body.positions[v]), frame.range_scale);
            a.margin = terminator_margin(lighting, -body.vertex_normals[v], body.positions[v]);
        } else if (scene.mode == ShadeMode::phong) {
            a.normal = -body.vertex_normals[v];
        }
        return a;
    };
    for (std::size_t i = 0; i < body.triangles.size(); ++i) {
        const Triangle& t = body.triangles[i];
        const bool two_sided = !body.two_sided.empty() && body.two_sided[i] != 0;
        // The scene test (6.1): N.(O - V1) > 0; a two-sided face failing it is drawn from behind.
        const bool behind = scene.cull == CullMode::scene && !(glm::dot(body.face_normals[i], spec.eye - body.positions[t.a]) > 0);
        if (behind && !two_sided) {
            ++frame.stats.culled;
            continue;
        }
        const auto attributes_of = [&](std::uint32_t v, bool lit_back) { return lit_back ? back_attributes(v) : attributes[v]; };
        Polygon polygon;
        const bool clipped = !screen[t.a].drawable || !screen[t.b].drawable || !screen[t.c].drawable;
        // The face's polygon with its corners lit from the front or the back; false: rejected.
        const auto build = [&](bool lit_back) {
            if (clipped) {
                // A corner behind the near plane: the part in front (clip.hpp); a corner only outside
                // the guard band, or a clipped corner outside it: rejected.
                const ViewPoint view[3] = {{to_view_space(camera, body.positions[t.a]), attributes_of(t.a, lit_back)},
                                           {to_view_space(camera, body.positions[t.b]), attributes_of(t.b, lit_back)},
                                           {to_view_space(camera, body.positions[t.c]), attributes_of(t.c, lit_back)}};
                if (view[0].v.z >= kNearMin && view[1].v.z >= kNearMin && view[2].v.z >= kNearMin) return false;
                ViewPoint front[4];
                polygon.count = clip_to_near(view, kNearMin, front);
                bool drawable = true;
                for (int k = 0; k < polygon.count; ++k) {
                    const ReferenceVertex s = project_view_point(camera, front[k].v);
                    drawable = drawable && s.drawable;
                    polygon.corners[k] = Corner{s.screen, s.depth, s.view_z, front[k].attributes};
                }
                return drawable || polygon.count < 3;
            }
            const auto corner = [&](std::uint32_t v) {
                return Corner{screen[v].screen, screen[v].depth, screen[v].view_z, attributes_of(v, lit_back)};
            };
            polygon.corners[0] = corner(t.a);
            polygon.corners[1] = corner(t.b);
            polygon.corners[2] = corner(t.c);
            polygon.count = 3;
            return true;
        };
        if (!build(behind)) {
            ++frame.stats.rejected;
            continue;
        }
        if (polygon.count < 3) {
            ++frame.stats.culled;  // nothing in front of the eye
            continue;
        }
        const bool from_behind = behind || !(polygon_area2(polygon) > 0);
        if (from_behind) {
            // The screen test (6.3): culled, unless two-sided or culling is off.
            const bool drawn = behind || scene.cull == CullMode::none || (scene.cull == CullMode::screen && two_sided);
            if (!drawn) {
                ++frame.stats.culled;
                continue;
            }
            if (!behind && two_sided) build(true);  // found facing away on the screen: lit from behind
            reverse_polygon(polygon);  // corners[0] kept, the rest reversed
        }
        const bool lit_back = from_behind && two_sided;
        ++frame.stats.drawn;
        if (clipped) ++frame.stats.clipped;
        const auto face = static_cast<std::uint32_t>(i);
        const Corner* const v = polygon.corners;
        if (scene.mode == ShadeMode::wire) {
            for (int k = 0; k < polygon.count; ++k) draw_line(canvas, face, v[k].p, v[(k + 1) % polygon.count].p);
            continue;
        }
        Shading shading{scene.mode, glm::dvec3(0), kInfinity, scene.perspective_correct, &lighting, frame.range_scale};
        if (scene.mode == ShadeMode::flat) {
            // Constant shading: the model once per face, at the face's centroid.
            const glm::dvec3 centroid = (body.positions[t.a] + body.positions[t.b] + body.positions[t.c]) / 3.0;
            const glm::dvec3 normal = lit_back ? -body.face_normals[i] : body.face_normals[i];
            shading.flat = ranged(shade(lighting, normal, centroid), frame.range_scale);
            shading.margin = terminator_margin(lighting, normal, centroid);
        } else if (scene.mode == ShadeMode::gouraud) {
            for (int k = 0; k < polygon.count; ++k) shading.margin = std::min(shading.margin, v[k].attributes.margin);
        }
        for (int k = 1; k + 1 < polygon.count; ++k) fill_triangle(canvas, face, v[0], v[k], v[k + 1], shading);
    }
    write_colours(canvas, color, background, scene.lighting.rgb && scene.mode != ShadeMode::wire, frame);
    return Status::ok;
}

Status render_reference(const ReferenceBody& body, const RenderOptions& options, ReferenceFrame& frame) {
    return render_reference(body, options.scene, options.width, options.height, options.color, options.background,
                            frame);
}

} // namespace fxr::host
