#include "reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "fixed.hpp"
#include "line.hpp"
#include "normals.hpp"
#include "obj_parse.hpp"
#include "render_command.hpp"

namespace fxr::host {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kNearMin = 1.0 / 64;           // the core's kNearMinQ16
const double kWorkSpaceRadius = std::sqrt(3.0);  // the placed body fits this sphere about the origin

double from_q16(std::int32_t v) { return std::ldexp(static_cast<double>(v), -kQ16); }
double from_q15(std::int32_t v) { return std::ldexp(static_cast<double>(v), -kQ15); }
glm::dvec3 from_q16(const Vec3q16& v) { return {from_q16(v.x), from_q16(v.y), from_q16(v.z)}; }
glm::dvec3 from_q32(const Vec3q32& v) {
    return {std::ldexp(static_cast<double>(v.x), -kQ32), std::ldexp(static_cast<double>(v.y), -kQ32),
            std::ldexp(static_cast<double>(v.z), -kQ32)};
}

// v / |v|, the zero vector staying zero (as the core's normalize).
glm::dvec3 unit_or_zero(const glm::dvec3& v) {
    const double length = glm::length(v);
    return length > 0 ? v / length : glm::dvec3(0);
}

// (6.2): centred on the bounding box, scaled by 2 / max extent.
Status place(const std::vector<glm::dvec3>& raw, std::vector<glm::dvec3>& placed) {
    glm::dvec3 lo = raw[0], hi = raw[0];
    for (const glm::dvec3& v : raw) {
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
    }
    const glm::dvec3 size = hi - lo;
    const double extent = std::max({size.x, size.y, size.z});
    if (extent == 0) return Status::zero_extent;
    const glm::dvec3 centre = (lo + hi) / 2.0;
    placed.clear();
    for (const glm::dvec3& v : raw) placed.push_back((v - centre) * (2 / extent));
    return Status::ok;
}

// (4.9): (V2 - V1) x (V3 - V1), normalised; zero for a degenerate face.
glm::dvec3 face_normal(const std::vector<glm::dvec3>& v, const Triangle& t) {
    return unit_or_zero(glm::cross(v[t.b] - v[t.a], v[t.c] - v[t.a]));
}

// ---- lighting (6.7) ----

struct Light {
    glm::dvec3 position;
    double ambient;  // Ia * ka
    double diffuse;  // Ii * kd
    bool directional;  // position is the direction towards the light
};

Light to_reference(const Lighting& l) {
    return {from_q16(l.light_position), l.ambient_level * from_q15(l.ambient_k_q15),
            l.diffuse_level * from_q15(l.diffuse_k_q15), l.directional};
}

// (6.7) I = Ia*ka + Ii*kd*max(0, L.N), L the unit vector from `point` to the light; saturated at 255.
double intensity(const Light& light, const glm::dvec3& normal, const glm::dvec3& point) {
    const glm::dvec3 to_light = unit_or_zero(light.directional ? light.position : light.position - point);
    return std::min(255.0, light.ambient + light.diffuse * std::max(0.0, glm::dot(to_light, normal)));
}

// ---- rasterisation ----

struct Corner {
    glm::dvec2 p;
    double depth;
    double shade;  // Gouraud intensity
};

// Twice the signed area, positive for a front face (raster.hpp's signed_area2, y down).
double signed_area2(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return (c.x - a.x) * (b.y - a.y) - (c.y - a.y) * (b.x - a.x);
}

// A face as it is filled: a convex polygon of 3 or 4 corners (clipped), a fan from corners[0].
struct Polygon {
    Corner corners[4];
    int count = 0;
};

double polygon_area2(const Polygon& polygon) {
    double area2 = 0;
    for (int k = 1; k + 1 < polygon.count; ++k) {
        area2 += signed_area2(polygon.corners[0].p, polygon.corners[k].p, polygon.corners[k + 1].p);
    }
    return area2;
}

// corners[0] kept, the rest in reverse order (a triangle: b and c swapped).
void reverse_polygon(Polygon& polygon) { std::reverse(polygon.corners + 1, polygon.corners + polygon.count); }

// A view-space corner and its Gouraud intensity.
struct ViewPoint {
    glm::dvec3 v;
    double shade;
};

// clip.hpp's clip_to_near in double: Sutherland-Hodgman against z = near, corners on the plane
// kept, new corners where an edge crosses it strictly, interpolated from the corner in front.
int clip_to_near(const ViewPoint (&in)[3], double near, ViewPoint (&out)[4]) {
    int count = 0;
    const auto cross = [near](const ViewPoint& front, const ViewPoint& behind) {
        const double t = (front.v.z - near) / (front.v.z - behind.v.z);
        glm::dvec3 v = front.v + (behind.v - front.v) * t;
        v.z = near;
        return ViewPoint{v, front.shade + (behind.shade - front.shade) * t};
    };
    for (int k = 0; k < 3; ++k) {
        const ViewPoint& p = in[k];
        const ViewPoint& q = in[(k + 1) % 3];
        if (p.v.z >= near) out[count++] = p;
        if (p.v.z > near && q.v.z < near) {
            out[count++] = cross(p, q);
        } else if (p.v.z < near && q.v.z > near) {
            out[count++] = cross(q, p);
        }
    }
    return count;
}

// E(p) for the edge a -> b: positive inside a triangle of positive signed area.
double edge_function(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) { return signed_area2(a, b, p); }

// Top-left rule: a centre exactly on the edge a -> b is inside only for a left edge (dy > 0) or a
// top edge (dy == 0, dx < 0).
bool inside_edge(double e, const glm::dvec2& a, const glm::dvec2& b) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    return e > 0 || (e == 0 && (dy > 0 || (dy == 0 && dx < 0)));
}

struct Canvas {
    int width, height;
    std::vector<double> depth;      // cleared to far (1)
    std::vector<double> intensity;  // NaN: background
    std::vector<std::uint32_t> face;  // kNoFace: background

    std::size_t index(long x, long y) const { return static_cast<std::size_t>(y * width + x); }
};

// First and last pixel whose centre (i + 0.5) lies in [lo, hi], clipped to [0, size).
std::pair<long, long> pixel_span(double lo, double hi, int size) {
    return {std::max(0L, std::lround(std::ceil(lo - 0.5))), std::min(size - 1L, std::lround(std::floor(hi - 0.5)))};
}

// Fills a triangle of positive signed area: edge functions at pixel centres, depth test LESS,
// depth and (without a flat intensity: Gouraud) intensity interpolated linearly on the screen.
void fill_triangle(Canvas& canvas, std::uint32_t face, const Corner& a, const Corner& b, const Corner& c,
                   std::optional<double> flat) {
    const double area2 = signed_area2(a.p, b.p, c.p);
    if (area2 <= 0) return;
    const auto [x0, x1] = pixel_span(std::min({a.p.x, b.p.x, c.p.x}), std::max({a.p.x, b.p.x, c.p.x}), canvas.width);
    const auto [y0, y1] = pixel_span(std::min({a.p.y, b.p.y, c.p.y}), std::max({a.p.y, b.p.y, c.p.y}), canvas.height);
    for (long y = y0; y <= y1; ++y) {
        for (long x = x0; x <= x1; ++x) {
            const glm::dvec2 centre{static_cast<double>(x) + 0.5, static_cast<double>(y) + 0.5};
            const double wa = edge_function(b.p, c.p, centre), wb = edge_function(c.p, a.p, centre),
                         wc = edge_function(a.p, b.p, centre);
            if (!inside_edge(wa, b.p, c.p) || !inside_edge(wb, c.p, a.p) || !inside_edge(wc, a.p, b.p)) continue;
            const double depth = std::clamp((wa * a.depth + wb * b.depth + wc * c.depth) / area2, 0.0, 1.0);
            const std::size_t i = canvas.index(x, y);
            if (!(depth < canvas.depth[i])) continue;
            canvas.depth[i] = depth;
            canvas.intensity[i] = flat ? *flat : (wa * a.shade + wb * b.shade + wc * c.shade) / area2;
            canvas.face[i] = face;
        }
    }
}

// The core's line rule (line.hpp) between the pixels holding the end points; no depth test.
void draw_line(Canvas& canvas, std::uint32_t face, const glm::dvec2& p, const glm::dvec2& q) {
    struct LineTarget {
        Canvas& canvas;
        std::uint32_t face;
        int width, height;
        void put(std::size_t i, std::uint8_t level) {
            canvas.intensity[i] = level;
            canvas.face[i] = face;
        }
    } target{canvas, face, canvas.width, canvas.height};
    const auto pixel = [](double c) { return static_cast<std::int64_t>(std::floor(c)); };
    draw_line_px(target, pixel(p.x), pixel(p.y), pixel(q.x), pixel(q.y), 255);
}

// ---- the final colours ----

std::uint8_t nearest_level(double intensity) {
    return static_cast<std::uint8_t>(std::clamp(std::floor(intensity + 0.5), 0.0, 255.0));
}

void write_colours(const Canvas& canvas, Rgb888 color, Rgb888 background, ReferenceFrame& frame) {
    const Palette palette = make_palette(color);
    const std::size_t pixels = canvas.intensity.size();
    frame.intensity.resize(pixels);
    frame.depth.resize(pixels);
    frame.rgb888.resize(3 * pixels);
    frame.rgb565.resize(pixels);
    frame.face = canvas.face;
    for (std::size_t i = 0; i < pixels; ++i) {
        const double level = canvas.intensity[i];
        frame.intensity[i] = static_cast<float>(level);
        frame.depth[i] = static_cast<float>(canvas.depth[i]);
        const bool covered = !std::isnan(level);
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

// ---- the body ----

Status make_reference_body(const RawMesh& raw, ReferenceBody& body) {
    if (raw.triangles.empty()) return Status::no_faces;
    for (const Triangle& t : raw.triangles) {
        if (t.a >= raw.vertices.size() || t.b >= raw.vertices.size() || t.c >= raw.vertices.size()) {
            return Status::bad_index;
        }
    }
    if (raw.vertices.empty()) return Status::no_vertices;
    std::vector<glm::dvec3> coordinates;
    for (const Vec3q32& v : raw.vertices) coordinates.push_back(from_q32(v));
    const Status placed = place(coordinates, body.positions);
    if (placed != Status::ok) return placed;

    body.triangles.assign(raw.triangles.begin(), raw.triangles.end());
    body.face_normals.clear();
    // (6.4): the sum of the unit normals of the faces around each vertex, normalised.
    std::vector<glm::dvec3> sums(coordinates.size(), glm::dvec3(0));
    for (const Triangle& t : body.triangles) {
        body.face_normals.push_back(face_normal(coordinates, t));
        for (std::uint32_t corner : {t.a, t.b, t.c}) sums[corner] += body.face_normals.back();
    }
    body.vertex_normals.clear();
    // As the core: a sum whose every component is below kMinNormalSumQ30 (2^-16) has no direction.
    const double min_sum = std::ldexp(static_cast<double>(kMinNormalSumQ30), -kQ30);
    for (const glm::dvec3& s : sums) {
        const bool cancels = std::abs(s.x) < min_sum && std::abs(s.y) < min_sum && std::abs(s.z) < min_sum;
        body.vertex_normals.push_back(cancels ? glm::dvec3(0) : unit_or_zero(s));
    }
    return Status::ok;
}

bool load_reference_body(std::string_view text, const std::string& source, ReferenceBody& body, std::string& error,
                         WindingPolicy winding) {
    const ObjCounts counts = count_obj(text);
    std::vector<Vec3q32> vertices(counts.vertices);
    std::vector<Triangle> triangles(counts.triangles);
    const ObjResult parsed = parse_obj(text, {vertices, triangles});
    Status status = parsed.status;
    if (status == Status::ok) {
        vertices.resize(parsed.vertex_count);
        triangles.resize(parsed.triangle_count);
        WindingAnalysis analysis;
        status = apply_winding(vertices, triangles, winding, analysis);
    }
    if (status == Status::ok) {
        status = make_reference_body({vertices, triangles}, body);
    }
    if (status == Status::ok) return true;
    error = source;
    if (parsed.line != 0) error += ':' + std::to_string(parsed.line);
    error += std::string(": ") + status_text(status);
    return false;
}

// ---- the camera ----

ReferenceCameraSpec to_reference(const Camera& camera) {
    return {from_q16(camera.eye), from_q16(camera.target), from_q16(camera.up), from_q16(camera.fov_deg_q16)};
}

glm::dmat4 lab_view_matrix(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up) {
    const glm::dmat4 identity(1.0);
    const glm::dvec3 y_axis(0, 1, 0), z_axis(0, 0, 1);
    const glm::dmat4 t1 = glm::translate(identity, -eye);
    // T2: about z by -alpha, so that G - O lies in the xz plane with x >= 0.
    const glm::dvec3 d = target - eye;
    const glm::dmat4 t2 = glm::rotate(identity, -std::atan2(d.y, d.x), z_axis);
    // T3: about y by -beta, so that G - O lies on +z at distance H.
    const glm::dvec4 d2 = t2 * glm::dvec4(d, 0);
    const glm::dmat4 t3 = glm::rotate(identity, -std::atan2(d2.x, d2.z), y_axis);
    // T4: about z, so that view-up (as T3 T2 leave it) points along +y.
    const glm::dvec4 up3 = t3 * t2 * glm::dvec4(up, 0);
    const glm::dmat4 t4 = glm::rotate(identity, std::acos(-1.0) / 2 - std::atan2(up3.y, up3.x), z_axis);
    // T5: x mirrored, so that x runs to the right of the screen as seen looking along +z.
    const glm::dmat4 t5 = glm::scale(identity, glm::dvec3(-1, 1, 1));
    return t5 * t4 * t3 * t2 * t1;
}

glm::dvec3 to_view_space(const ReferenceCamera& camera, const glm::dvec3& p) {
    const glm::dvec4 v = camera.view * glm::dvec4(p, 1);
    return camera.lab ? glm::dvec3(v) : glm::dvec3(v.x, v.y, -v.z);  // glm::lookAt looks down -z
}

Status make_reference_camera(const ReferenceCameraSpec& spec, int width, int height, ReferenceCamera& camera) {
    if (width < 1 || height < 1 || width > kMaxFrameSide || height > kMaxFrameSide) return Status::bad_frame_size;
    if (!(spec.fov_deg >= 0 && spec.fov_deg < 180)) return Status::out_of_range;
    const glm::dvec3 forward = unit_or_zero(spec.target - spec.eye);
    if (glm::length(glm::cross(forward, unit_or_zero(spec.up))) < std::ldexp(1.0, -16)) return Status::bad_camera;

    camera.lab = spec.fov_deg == 0;
    camera.width = width;
    camera.height = height;
    camera.h = glm::length(spec.target - spec.eye);
    camera.view = camera.lab ? lab_view_matrix(spec.eye, spec.target, spec.up) : glm::lookAt(spec.eye, spec.target, spec.up);
    // The depth range: the work-space sphere's extent along the view direction, near >= 1/64.
    const double centre_z = to_view_space(camera, glm::dvec3(0)).z;
    camera.near_z = std::max(centre_z - kWorkSpaceRadius, kNearMin);
    camera.far_z = std::max(centre_z + kWorkSpaceRadius, camera.near_z + kNearMin);
    camera.projection = camera.lab ? glm::dmat4(1.0)
                                   : glm::perspective(glm::radians(spec.fov_deg), double(width) / height,
                                                      camera.near_z, camera.far_z);
    return Status::ok;
}

ReferenceVertex project(const ReferenceCamera& camera, const glm::dvec3& p) {
    return project_view_point(camera, to_view_space(camera, p));
}

ReferenceVertex project_view_point(const ReferenceCamera& camera, const glm::dvec3& v) {
    ReferenceVertex out{{kNaN, kNaN}, v.z, kNaN, false};
    if (v.z < kNearMin) return out;
    const double cx = camera.width / 2.0, cy = camera.height / 2.0;
    if (camera.lab) {
        // Exercise 5: x' = x H / z, y' = y H / z on the plane through G; its square [-1.5, 1.5]^2
        // spans the shorter side: min(W, H) / 3 pixels per unit.
        const double pixels_per_unit = std::min(camera.width, camera.height) / 3.0;
        out.screen = {cx + v.x * camera.h / v.z * pixels_per_unit, cy - v.y * camera.h / v.z * pixels_per_unit};
        const double z = std::clamp(v.z, camera.near_z, camera.far_z);
        out.depth = (1 / camera.near_z - 1 / z) / (1 / camera.near_z - 1 / camera.far_z);
    } else {
        // gluPerspective, then the viewport with y flipped: NDC [-1, 1] onto [0, W] x [H, 0].
        // Back from the core's view space (z forward) to glm::lookAt's (z backward).
        const glm::dvec4 clip = camera.projection * glm::dvec4(v.x, v.y, -v.z, 1);
        const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
        out.screen = {(ndc.x + 1) * cx, (1 - ndc.y) * cy};
        out.depth = std::clamp((ndc.z + 1) / 2, 0.0, 1.0);  // glm's default depth range is [-1, 1]
    }
    const double guard = static_cast<double>(kGuardPx);
    out.drawable = std::abs(out.screen.x - cx) <= guard && std::abs(out.screen.y - cy) <= guard;
    if (!out.drawable) out.screen = {kNaN, kNaN};
    return out;
}

// ---- the frame (render.cpp's order) ----

Status render_reference(const ReferenceBody& body, const Scene& scene, int width, int height, Rgb888 color,
                        Rgb888 background, ReferenceFrame& frame) {
    const ReferenceCameraSpec spec = to_reference(scene.camera);
    ReferenceCamera camera{};
    const Status status = make_reference_camera(spec, width, height, camera);
    if (status != Status::ok) return status;
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    Canvas canvas{width, height, std::vector<double>(pixels, 1.0), std::vector<double>(pixels, kNaN),
                  std::vector<std::uint32_t>(pixels, kNoFace)};
    frame.width = width;
    frame.height = height;
    frame.stats = {static_cast<std::uint32_t>(body.triangles.size()), 0, 0, 0, 0};

    const Light light = to_reference(scene.lighting);
    const bool gouraud = scene.mode == ShadeMode::gouraud;
    std::vector<ReferenceVertex> screen;
    std::vector<double> shade(body.positions.size(), 0.0);
    frame.projected.clear();
    for (std::size_t v = 0; v < body.positions.size(); ++v) {
        screen.push_back(project(camera, body.positions[v]));
        frame.projected.push_back(screen.back().screen);
        // Vertex intensities (6.7) with L from each vertex and its normal (6.4).
        if (gouraud) shade[v] = intensity(light, body.vertex_normals[v], body.positions[v]);
    }

    for (std::size_t i = 0; i < body.triangles.size(); ++i) {
        const Triangle& t = body.triangles[i];
        // The scene test (6.1): N.(O - V1) > 0.
        if (scene.cull == CullMode::scene && !(glm::dot(body.face_normals[i], spec.eye - body.positions[t.a]) > 0)) {
            ++frame.stats.culled;
            continue;
        }
        Polygon polygon;
        const bool clipped = !screen[t.a].drawable || !screen[t.b].drawable || !screen[t.c].drawable;
        if (clipped) {
            // A corner behind the near plane: the part in front (clip.hpp); a corner only outside
            // the guard band, or a clipped corner outside it: rejected.
            const ViewPoint view[3] = {{to_view_space(camera, body.positions[t.a]), shade[t.a]},
                                       {to_view_space(camera, body.positions[t.b]), shade[t.b]},
                                       {to_view_space(camera, body.positions[t.c]), shade[t.c]}};
            if (view[0].v.z >= kNearMin && view[1].v.z >= kNearMin && view[2].v.z >= kNearMin) {
                ++frame.stats.rejected;
                continue;
            }
            ViewPoint front[4];
            polygon.count = clip_to_near(view, kNearMin, front);
            if (polygon.count < 3) {
                ++frame.stats.culled;  // nothing in front of the eye
                continue;
            }
            bool drawable = true;
            for (int k = 0; k < polygon.count; ++k) {
                const ReferenceVertex s = project_view_point(camera, front[k].v);
                drawable = drawable && s.drawable;
                polygon.corners[k] = Corner{s.screen, s.depth, front[k].shade};
            }
            if (!drawable) {
                ++frame.stats.rejected;
                continue;
            }
        } else {
            const auto corner = [&](std::uint32_t v) { return Corner{screen[v].screen, screen[v].depth, shade[v]}; };
            polygon.corners[0] = corner(t.a);
            polygon.corners[1] = corner(t.b);
            polygon.corners[2] = corner(t.c);
            polygon.count = 3;
        }
        if (!(polygon_area2(polygon) > 0)) {
            if (scene.cull != CullMode::none) {  // the screen test (6.3)
                ++frame.stats.culled;
                continue;
            }
            reverse_polygon(polygon);  // cull none: both orientations drawn
        }
        ++frame.stats.drawn;
        if (clipped) ++frame.stats.clipped;
        const auto face = static_cast<std::uint32_t>(i);
        const Corner* const v = polygon.corners;
        switch (scene.mode) {
        case ShadeMode::wire:
            for (int k = 0; k < polygon.count; ++k) draw_line(canvas, face, v[k].p, v[(k + 1) % polygon.count].p);
            break;
        case ShadeMode::flat: {
            // Constant shading: (6.7) once per face, L from the face's centroid.
            const glm::dvec3 centroid = (body.positions[t.a] + body.positions[t.b] + body.positions[t.c]) / 3.0;
            const double level = intensity(light, body.face_normals[i], centroid);
            for (int k = 1; k + 1 < polygon.count; ++k) fill_triangle(canvas, face, v[0], v[k], v[k + 1], level);
            break;
        }
        case ShadeMode::gouraud:
            for (int k = 1; k + 1 < polygon.count; ++k) fill_triangle(canvas, face, v[0], v[k], v[k + 1], std::nullopt);
            break;
        }
    }
    write_colours(canvas, color, background, frame);
    return Status::ok;
}

Status render_reference(const ReferenceBody& body, const RenderOptions& options, ReferenceFrame& frame) {
    return render_reference(body, options.scene, options.width, options.height, options.color, options.background,
                            frame);
}

} // namespace fxr::host
