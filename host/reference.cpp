#include "reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include <fxr/detail/line.hpp>
#include "mesh/normals.hpp"
#include "mesh/obj_parse.hpp"
#include "render_command.hpp"

namespace fxr::host {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kNearMin = 1.0 / 64;           // the core's kNearMinQ16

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

// ---- rasterisation ----

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// What a corner carries to the pixels, interpolated over the face: Gouraud's intensities (after the
// range policy) and terminator margin, Phong's normal and scene position.
struct Attributes {
    glm::dvec3 shade{0};
    glm::dvec3 normal{0};
    glm::dvec3 position{0};
    double margin = kInfinity;  // Gouraud: terminator_margin at the vertex; a mix of two: the smaller
};

// from + (to - from) t, member by member.
Attributes lerp(const Attributes& from, const Attributes& to, double t) {
    return {from.shade + (to.shade - from.shade) * t, from.normal + (to.normal - from.normal) * t,
            from.position + (to.position - from.position) * t, std::min(from.margin, to.margin)};
}

struct Corner {
    glm::dvec2 p;
    double depth;
    double view_z;  // for perspective-correct weights
    Attributes attributes;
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

// A view-space corner and its attributes.
struct ViewPoint {
    glm::dvec3 v;
    Attributes attributes;
};

// clip.hpp's clip_to_near in double: Sutherland-Hodgman against z = near, corners on the plane
// kept, new corners where an edge crosses it strictly, interpolated from the corner in front.
int clip_to_near(const ViewPoint (&in)[3], double near, ViewPoint (&out)[4]) {
    int count = 0;
    const auto cross = [near](const ViewPoint& front, const ViewPoint& behind) {
        const double t = (front.v.z - near) / (front.v.z - behind.v.z);
        glm::dvec3 v = front.v + (behind.v - front.v) * t;
        v.z = near;
        return ViewPoint{v, lerp(front.attributes, behind.attributes, t)};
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

const glm::dvec3 kBackgroundShade(kNaN);

struct Canvas {
    int width, height;
    std::vector<double> depth;        // cleared to far (1)
    std::vector<glm::dvec3> shade;    // per channel, after the range policy; NaN: background
    std::vector<std::uint32_t> face;  // kNoFace: background
    std::vector<double> margin;       // ReferenceFrame::terminator

    std::size_t index(long x, long y) const { return static_cast<std::size_t>(y * width + x); }
};

// How a face's pixels get their shade.
struct Shading {
    ShadeMode mode;                     // flat, gouraud or phong
    glm::dvec3 flat;                    // flat: the face's shade
    double margin;                      // flat: the face's terminator margin; Gouraud: its corners'
    bool perspective_correct;
    const ReferenceLighting* lighting;  // phong: the model per pixel
    double scale;                       // phong: the range policy's
};

// First and last pixel whose centre (i + 0.5) lies in [lo, hi], clipped to [0, size).
std::pair<long, long> pixel_span(double lo, double hi, int size) {
    return {std::max(0L, std::lround(std::ceil(lo - 0.5))), std::min(size - 1L, std::lround(std::floor(hi - 0.5)))};
}

// Fills a triangle of positive signed area: edge functions at pixel centres, depth test LESS,
// depth interpolated linearly on the screen, the attributes linearly on the screen (weights w_i
// over their sum, twice the area) or perspective-correct (w_i / z_i over their sum).
void fill_triangle(Canvas& canvas, std::uint32_t face, const Corner& a, const Corner& b, const Corner& c,
                   const Shading& shading) {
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
            canvas.face[i] = face;
            canvas.margin[i] = shading.margin;
            if (shading.mode == ShadeMode::flat) {
                canvas.shade[i] = shading.flat;
                continue;
            }
            double ka = wa, kb = wb, kc = wc, sum = area2;
            if (shading.perspective_correct) {
                ka = wa / a.view_z;
                kb = wb / b.view_z;
                kc = wc / c.view_z;
                sum = ka + kb + kc;
            }
            const auto mix = [&](glm::dvec3 Attributes::*member) {
                return (ka * (a.attributes.*member) + kb * (b.attributes.*member) + kc * (c.attributes.*member)) / sum;
            };
            if (shading.mode == ShadeMode::gouraud) {
                canvas.shade[i] = mix(&Attributes::shade);
            } else {
                const glm::dvec3 normal = unit_or_zero(mix(&Attributes::normal)), position = mix(&Attributes::position);
                canvas.shade[i] = ranged(shade(*shading.lighting, normal, position), shading.scale);
                canvas.margin[i] = terminator_margin(*shading.lighting, normal, position);
            }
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
            canvas.shade[i] = glm::dvec3(level);
            canvas.face[i] = face;
        }
    } target{canvas, face, canvas.width, canvas.height};
    const auto pixel = [](double c) { return static_cast<std::int64_t>(std::floor(c)); };
    draw_line_px(target, pixel(p.x), pixel(p.y), pixel(q.x), pixel(q.y), 255);
}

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

// ---- the final colours ----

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
                         const BodyOptions& options) {
    LoadedBody core;  // the core's own preparation: the same triangles, wound and two-sided as it draws them
    if (!core.load(text, source, error, options)) return false;
    const Status status = make_reference_body({core.raw_positions(), core.body().triangles}, body);
    body.two_sided.assign(core.body().two_sided.begin(), core.body().two_sided.end());
    if (status == Status::ok) return true;
    error = source + ": " + status_text(status);
    return false;
}

// ---- the camera ----

ReferenceCameraSpec to_reference(const Camera& camera) {
    const bool lab = camera.projection.kind == Projection::Kind::lab;
    return {from_q16(camera.eye), from_q16(camera.target), from_q16(camera.up),
            lab ? 0.0 : from_q16(camera.projection.vertical_degrees.raw)};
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
    // The depth range: the bounding sphere's extent along the view direction, near >= 1/64.
    const double centre_z = to_view_space(camera, spec.bounds_centre).z;
    camera.near_z = std::max(centre_z - spec.bounds_radius, kNearMin);
    camera.far_z = std::max(centre_z + spec.bounds_radius, camera.near_z + kNearMin);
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

// ---- the lighting model ----

ReferenceLighting to_reference(const Lighting& lighting, const glm::dvec3& eye, const glm::dvec3& view_point) {
    // A one-channel scene: channel 0 in all three.
    const auto channels = [&](const ChannelLevels& levels, const ChannelK& k_q15) {
        const auto product = [&](std::size_t c) {
            const std::size_t from = lighting.rgb ? c : 0;
            return levels[from] * from_q15(k_q15[from].raw);
        };
        return glm::dvec3(product(0), product(1), product(2));
    };
    ReferenceLighting out{channels(lighting.ambient_level, lighting.ambient_k), {}, lighting.shininess, eye,
                          std::nullopt, glm::length(eye - view_point), lighting.rgb, lighting.range};
    for (int l = 0; l < lighting.light_count; ++l) {
        const LightSource& source = lighting.lights[static_cast<std::size_t>(l)];
        out.lights.push_back({from_q16(source.position), source.kind == LightSource::Kind::directional,
                              channels(source.level, lighting.diffuse_k), channels(source.level, lighting.specular_k)});
    }
    if (lighting.distance_k) out.distance_k = from_q16(lighting.distance_k->raw);
    return out;
}

double distance_factor(const ReferenceLighting& lighting, const glm::dvec3& point) {
    if (!lighting.distance_k) return 1;
    const double k = *lighting.distance_k;
    // r + k = 0 (the eye on the point, k = 0) divides to infinity: the bound.
    return std::min(static_cast<double>(kMaxDistanceFactor), (lighting.r0 + k) / (glm::length(lighting.eye - point) + k));
}

glm::dvec3 shade(const ReferenceLighting& lighting, const glm::dvec3& normal, const glm::dvec3& point) {
    const glm::dvec3 to_eye = unit_or_zero(lighting.eye - point);  // V
    glm::dvec3 lit(0);
    for (const ReferenceLight& light : lighting.lights) {
        const glm::dvec3 to_light = unit_or_zero(light.directional ? light.position : light.position - point);  // L
        const double cosine = glm::dot(to_light, normal);  // L.N
        if (!(cosine > 0)) continue;
        lit += light.diffuse * cosine;
        // (6.9): R = 2 (L.N) N - L; max(0, R.V)^n (0^0 = 1, as power_q30).
        const glm::dvec3 reflected = 2 * cosine * normal - to_light;
        lit += light.specular * std::pow(std::max(0.0, glm::dot(reflected, to_eye)), lighting.shininess);
    }
    return lighting.ambient + lit * distance_factor(lighting, point);
}

double terminator_margin(const ReferenceLighting& lighting, const glm::dvec3& normal, const glm::dvec3& point) {
    double margin = kInfinity;
    const auto positive = [](const glm::dvec3& v) { return v.x > 0 || v.y > 0 || v.z > 0; };
    for (const ReferenceLight& light : lighting.lights) {
        if (!positive(light.specular)) continue;
        const glm::dvec3 to_light = unit_or_zero(light.directional ? light.position : light.position - point);
        margin = std::min(margin, std::abs(glm::dot(to_light, normal)));
    }
    return margin;
}

double range_scale(RangePolicy range, double peak) {
    return range == RangePolicy::frame_max && peak > 255 ? 255 / peak : 1;
}

glm::dvec3 ranged(const glm::dvec3& shade, double scale) { return glm::min(shade * scale, glm::dvec3(255)); }

// ---- the frame (render.cpp's order) ----

Status render_reference(const ReferenceBody& body, const Scene& scene, int width, int height, Rgb888 color,
                        Rgb888 background, ReferenceFrame& frame) {
    ReferenceCameraSpec spec = to_reference(scene.camera);
    // A scene's own sphere (scene_render.hpp); the work space keeps its exact radius sqrt 3.
    const Bounds& b = scene.bounds;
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
