#include "reference/raster.hpp"

#include <cmath>

#include <fxr/detail/line.hpp>

namespace fxr::host {

namespace {

// E(p) for the edge a -> b: positive inside a triangle of positive signed area.
double edge_function(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) { return signed_area2(a, b, p); }

// Top-left rule: a centre exactly on the edge a -> b is inside only for a left edge (dy > 0) or a
// top edge (dy == 0, dx < 0).
bool inside_edge(double e, const glm::dvec2& a, const glm::dvec2& b) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    return e > 0 || (e == 0 && (dy > 0 || (dy == 0 && dx < 0)));
}

// First and last pixel whose centre (i + 0.5) lies in [lo, hi], clipped to [0, size).
std::pair<long, long> pixel_span(double lo, double hi, int size) {
    return {std::max(0L, std::lround(std::ceil(lo - 0.5))), std::min(size - 1L, std::lround(std::floor(hi - 0.5)))};
}

// A pixel's interpolation weights k_i over their sum: the edge functions w_i over twice the area
// (linear on the screen), or w_i / z_i over their sum (perspective-correct).
struct Weights {
    double a, b, c, sum;
};
Weights weights_at(double wa, double wb, double wc, double area2, const Corner& a, const Corner& b, const Corner& c,
                   bool perspective_correct) {
    if (!perspective_correct) return {wa, wb, wc, area2};
    const double ka = wa / a.view_z, kb = wb / b.view_z, kc = wc / c.view_z;
    return {ka, kb, kc, ka + kb + kc};
}

template <typename Value>
Value mix(const Weights& k, const Corner& a, const Corner& b, const Corner& c, Value Attributes::*member) {
    return (k.a * (a.attributes.*member) + k.b * (b.attributes.*member) + k.c * (c.attributes.*member)) / k.sum;
}

}  // namespace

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
            canvas.fields[i] = kNoFields;
            canvas.texel[i] = kNoTexel;
            if (shading.mode == ShadeMode::flat) {
                canvas.shade[i] = shading.flat;
            } else {
                const Weights k = weights_at(wa, wb, wc, area2, a, b, c, shading.perspective_correct);
                if (shading.mode == ShadeMode::gouraud) {
                    canvas.shade[i] = mix(k, a, b, c, &Attributes::shade);
                } else {
                    const glm::dvec3 normal = unit_or_zero(mix(k, a, b, c, &Attributes::normal)),
                                     position = mix(k, a, b, c, &Attributes::position);
                    canvas.shade[i] = ranged(shade(*shading.lighting, normal, position), shading.scale);
                    canvas.margin[i] = terminator_margin(*shading.lighting, normal, position);
                }
            }
            if (shading.texture == nullptr) continue;
            // The texel coordinates at the pixel, the sample there, times the pixel's level.
            const Weights k = weights_at(wa, wb, wc, area2, a, b, c, shading.perspective_texels);
            const glm::dvec2 st = texel_point(*shading.texture, mix(k, a, b, c, &Attributes::uv));
            const glm::dvec3 level = shading.one_level ? glm::dvec3(canvas.shade[i].x) : canvas.shade[i];
            canvas.fields[i] = modulated(sample_fields(*shading.texture, st), level);
            canvas.texel[i] = nearest_texel(*shading.texture, st);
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
    detail::draw_line_px(target, pixel(p.x), pixel(p.y), pixel(q.x), pixel(q.y), 255);
}

}  // namespace fxr::host
