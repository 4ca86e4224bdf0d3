#include "reference/frame.hpp"

#include <algorithm>
#include <cmath>

#include "measure/measure_targets.hpp"
#include "reference/camera.hpp"
#include "reference/clip.hpp"
#include "reference/light.hpp"
#include "reference/raster.hpp"
#include "reference/surface.hpp"
#include "reference/texture.hpp"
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

// 0-255 levels as RGB565 fields, unrounded.
glm::dvec3 fields_of_levels(const glm::dvec3& levels) { return levels * kFieldMax / 255.0; }

// The frame's arrays sized for the canvas's pixels, with its depth, faces and terminator margins.
void size_frame(const Canvas& canvas, ReferenceFrame& frame) {
    const std::size_t pixels = canvas.shade.size();
    frame.intensity.resize(pixels);
    frame.channels.resize(3 * pixels);
    frame.depth.resize(pixels);
    frame.terminator.assign(canvas.margin.begin(), canvas.margin.end());
    frame.rgb888.resize(3 * pixels);
    frame.rgb565.resize(pixels);
    frame.fields.resize(3 * pixels);
    frame.texels.assign(2 * pixels, -1);
    frame.face = canvas.face;
    for (std::size_t i = 0; i < pixels; ++i) frame.depth[i] = static_cast<float>(canvas.depth[i]);
}

// Pixel i's 8-bit values (channels, 3 a pixel: intensity takes channel 0), its rounded 8-bit colour
// and its unrounded RGB565 fields.
void put_pixel(ReferenceFrame& frame, std::size_t i, const glm::dvec3& channels, Rgb888 rgb888,
               const glm::dvec3& fields) {
    frame.intensity[i] = static_cast<float>(channels.x);
    for (std::size_t k = 0; k < 3; ++k) {
        frame.channels[3 * i + k] = static_cast<float>(channels[static_cast<int>(k)]);
        frame.fields[3 * i + k] = static_cast<float>(fields[static_cast<int>(k)]);
    }
    frame.rgb888[3 * i] = rgb888.r;
    frame.rgb888[3 * i + 1] = rgb888.g;
    frame.rgb888[3 * i + 2] = rgb888.b;
}

Rgb888 nearest_levels(const glm::dvec3& levels) {
    return {nearest_level(levels.x), nearest_level(levels.y), nearest_level(levels.z)};
}

// One channel (and wire): the surface colour's palette at the nearest level of channel 0, and
// colour * I / 255 rounded once; `levels_are_colour` (rgb lighting, a body with a surface): each
// channel's nearest level; a textured pixel: its sample's levels (texture.hpp).
void write_colours(const Canvas& canvas, Rgb888 color, Rgb888 background, bool levels_are_colour,
                   ReferenceFrame& frame) {
    const Palette palette = make_palette(color);
    size_frame(canvas, frame);
    const glm::dvec3 surface(color.r, color.g, color.b);
    for (std::size_t i = 0; i < canvas.shade.size(); ++i) {
        const glm::dvec3& shade = canvas.shade[i];
        const double level = shade.x;
        if (std::isnan(level)) {
            put_pixel(frame, i, shade, background, kNoFields);
            frame.rgb565[i] = pack_rgb565(background);
            continue;
        }
        if (!std::isnan(canvas.fields[i].x)) {
            const glm::dvec3 levels = expanded_levels(canvas.fields[i]);
            put_pixel(frame, i, levels, nearest_levels(levels), canvas.fields[i]);
            frame.rgb565[i] = packed_fields(canvas.fields[i]);
            frame.texels[2 * i] = canvas.texel[i].x;
            frame.texels[2 * i + 1] = canvas.texel[i].y;
            continue;
        }
        if (levels_are_colour) {
            const Rgb888 levels = nearest_levels(shade);
            put_pixel(frame, i, shade, levels, fields_of_levels(shade));
            frame.rgb565[i] = pack_rgb565(levels);
            continue;
        }
        const glm::dvec3 coloured = surface * level / 255.0;
        const auto channel = [&](double c) { return static_cast<std::uint8_t>(std::lround(c)); };
        // A one-channel frame has channel 0 in all three (wire: 255).
        put_pixel(frame, i, shade, {channel(coloured.x), channel(coloured.y), channel(coloured.z)},
                  fields_of_levels(coloured));
        frame.rgb565[i] = palette.entries[nearest_level(level)];
    }
}

// What each vertex carries to its faces' corners, lit from the front and from behind (a
// two-sided face seen from behind: its normals turned): Gouraud its ranged intensities tinted by
// its colour and its terminator margin, Phong its normal and position; its texture coordinates.
struct VertexAttributes {
    const ReferenceBody& body;
    ShadeMode mode;
    double scale;
    std::vector<const ReferenceLighting*> lighting;  // per vertex: its faces'

    Attributes at(std::uint32_t v, bool back) const {
        Attributes a;
        const glm::dvec3 normal = back ? -body.vertex_normals[v] : body.vertex_normals[v];
        const glm::dvec3& point = body.positions[v];
        if (mode == ShadeMode::gouraud && lighting[v] != nullptr) {
            a.shade = ranged(shade(*lighting[v], normal, point), scale);
            if (!body.colors.empty())
                a.shade *= glm::dvec3(body.colors[v].r, body.colors[v].g, body.colors[v].b) / 255.0;
            a.margin = terminator_margin(*lighting[v], normal, point);
        } else if (mode == ShadeMode::phong) {
            a.normal = normal;
            a.position = point;
        }
        if (!body.uvs.empty()) a.uv = body.uvs[v];
        return a;
    }
};

}  // namespace

Status render_reference(const ReferenceBody& body, const Scene& scene, int width, int height, Rgb888 color,
                        Rgb888 background, ReferenceFrame& frame) {
    // The scene's sphere or the body's, as render() takes it.
    const ReferenceCameraSpec spec = to_reference(scene, body.bounds);
    ReferenceCamera camera{};
    Status status = make_reference_camera(spec, width, height, camera);
    if (status != Status::ok) return status;
    const bool surface = has_surface(body);
    if (surface) {
        status = check_textures(body, scene);
        if (status != Status::ok) return status;
    }
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    Canvas canvas{width,
                  height,
                  std::vector<double>(pixels, 1.0),
                  std::vector<glm::dvec3>(pixels, kBackgroundShade),
                  std::vector<std::uint32_t>(pixels, kNoFace),
                  std::vector<double>(pixels, kInfinity),
                  std::vector<glm::dvec3>(pixels, kNoFields),
                  std::vector<glm::ivec2>(pixels, kNoTexel)};
    frame.width = width;
    frame.height = height;
    frame.surface = surface;
    frame.rgb = scene.lighting.rgb || surface;
    frame.stats = {static_cast<std::uint32_t>(body.triangles.size()), 0, 0, 0, 0};

    const ReferenceLighting lighting = to_reference(scene.lighting, spec.eye, spec.target);
    // A body with a surface: each face's lighting (its material and tint) and the frame_max peak of
    // them; else the scene's for every face.
    const std::vector<ReferenceLighting> lightings = surface ? face_lightings(body, scene, spec.eye, spec.target)
                                                             : std::vector<ReferenceLighting>{};
    const auto lighting_of = [&](std::size_t i) -> const ReferenceLighting& {
        return surface ? lightings[i] : lighting;
    };
    frame.peak = !surface                        ? frame_peak(body, lighting, scene.mode)
                 : scene.mode == ShadeMode::wire ? 0
                                                 : surface_peak(body, lightings, scene.mode);
    frame.range_scale = range_scale(lighting.range, frame.peak);
    const bool one_level = lit_channels(body, scene) == 1;
    frame.face_textures.assign(body.triangles.size(), -1);
    // What each vertex carries (6.4's normals): lit by its faces' material.
    const VertexAttributes vertex{body, scene.mode, frame.range_scale,
                                  surface ? vertex_lightings(body, lightings)
                                          : std::vector<const ReferenceLighting*>(body.positions.size(), &lighting)};
    std::vector<ReferenceVertex> screen;
    std::vector<Attributes> attributes(body.positions.size());
    frame.projected.clear();
    for (std::size_t v = 0; v < body.positions.size(); ++v) {
        screen.push_back(project(camera, body.positions[v]));
        frame.projected.push_back(screen.back().screen);
        attributes[v] = vertex.at(static_cast<std::uint32_t>(v), false);
    }

    // As the core (frame_setup.hpp): under a parallel projection the eye is at infinity, and the
    // orientation on the screen is the test; every attribute is linear on the screen.
    const CullMode cull = camera.orthographic && scene.cull == CullMode::scene ? CullMode::screen : scene.cull;
    const bool perspective = scene.perspective_correct && !camera.orthographic;
    const bool perspective_texels = scene.texturing.perspective && !camera.orthographic;
    for (std::size_t i = 0; i < body.triangles.size(); ++i) {
        const Triangle& t = body.triangles[i];
        const bool two_sided = !body.two_sided.empty() && body.two_sided[i] != 0;
        // The scene test (6.1): N.(O - V1) > 0; a two-sided face failing it is drawn from behind.
        const bool behind = cull == CullMode::scene &&
                            !(glm::dot(body.face_normals[i], spec.eye - body.positions[t.a]) > 0);
        if (behind && !two_sided) {
            ++frame.stats.culled;
            continue;
        }
        const auto attributes_of = [&](std::uint32_t v, bool lit_back) {
            return lit_back ? vertex.at(v, true) : attributes[v];
        };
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
            const bool drawn = behind || cull == CullMode::none || (cull == CullMode::screen && two_sided);
            if (!drawn) {
                ++frame.stats.culled;
                continue;
            }
            if (!behind && two_sided) build(true);  // found facing away on the screen: lit from behind
            reverse_polygon(polygon);               // corners[0] kept, the rest reversed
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
        const ReferenceLighting& face_lighting = lighting_of(i);
        Shading shading{scene.mode, glm::dvec3(0), kInfinity, perspective, &face_lighting, frame.range_scale};
        if (surface) {
            // A textured face: its texture coordinates as the scene maps them, its lighting on the screen.
            const Material& material = material_of(body, i);
            shading.texture = texture_of(body, scene, material);
            if (shading.texture != nullptr) {
                frame.face_textures[i] = static_cast<std::int32_t>(material.texture);
                shading.perspective_correct = false;
                shading.perspective_texels = perspective_texels;
                shading.one_level = one_level;
            }
        }
        if (scene.mode == ShadeMode::flat) {
            // Constant shading: the model once per face, at the face's centroid.
            const glm::dvec3 centroid = (body.positions[t.a] + body.positions[t.b] + body.positions[t.c]) / 3.0;
            const glm::dvec3 normal = lit_back ? -body.face_normals[i] : body.face_normals[i];
            shading.flat = ranged(shade(face_lighting, normal, centroid), frame.range_scale);
            shading.margin = terminator_margin(face_lighting, normal, centroid);
        } else if (scene.mode == ShadeMode::gouraud) {
            for (int k = 0; k < polygon.count; ++k) shading.margin = std::min(shading.margin, v[k].attributes.margin);
        }
        for (int k = 1; k + 1 < polygon.count; ++k) fill_triangle(canvas, face, v[0], v[k], v[k + 1], shading);
    }
    write_colours(canvas, color, background, frame.rgb && scene.mode != ShadeMode::wire, frame);
    return Status::ok;
}

Status render_reference(const ReferenceBody& body, const RenderOptions& options, ReferenceFrame& frame) {
    return render_reference(body, options.scene, options.width, options.height, options.color, options.background,
                            frame);
}

}  // namespace fxr::host
