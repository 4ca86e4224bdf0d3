// Triangle filling with integer edge functions and the top-left rule.
//
// Screen coordinates are 24.8 (1/256 pixel), y down; pixel (x, y) covers [x, x+1) x [y, y+1) and is
// sampled at its centre (256x + 128, 256y + 128). Inputs come from project(), so every coordinate
// lies within the guard band (|c| < 2^22 in 24.8, differences < 2^23): edge-function values stay
// below 2^47, their per-pixel steps below 2^31, and attribute products below 2^62, all in int64.
#pragma once

#include <cstdint>

#include "fixed.hpp"

namespace fxr {

struct RasterVertex {
    std::int32_t x_q8, y_q8;     // 24.8
    std::int32_t depth_q30;      // 0 (near) .. 2^30 (far), linear on the screen
    std::int32_t intensity_q22;  // Gouraud intensity, Q8.22 (0 .. 255 * 2^22 < 2^30)
};

// Twice the signed area, in 2^-16 pixel^2: positive when the corners run counter-clockwise as
// the viewer sees them (y down on the screen), which is the orientation of a front face (6.3).
constexpr std::int64_t signed_area2(const RasterVertex& a, const RasterVertex& b, const RasterVertex& c) {
    return std::int64_t{c.x_q8 - a.x_q8} * (b.y_q8 - a.y_q8) - std::int64_t{c.y_q8 - a.y_q8} * (b.x_q8 - a.x_q8);
}

namespace detail {

// E(p) = (p.x - a.x)(b.y - a.y) - (p.y - a.y)(b.x - a.x) for the edge a -> b: positive inside a
// triangle of positive signed_area2, zero on the edge.
struct Edge {
    std::int64_t step_x;  // change of E from one pixel to the next in x
    std::int64_t step_y;  // ... in y
    std::int64_t origin;  // E at the centre of pixel (0, 0), minus 1 unless the edge is top or left
};

constexpr Edge make_edge(const RasterVertex& a, const RasterVertex& b) {
    const std::int64_t dx = b.x_q8 - a.x_q8;
    const std::int64_t dy = b.y_q8 - a.y_q8;
    // Top-left rule: a pixel centre exactly on an edge belongs to the triangle only if the edge is
    // a left edge (going down, dy > 0, for this orientation) or a top edge (horizontal, going left).
    // Triangles that share an edge see it with opposite directions, so exactly one of them owns it.
    const bool top_left = dy > 0 || (dy == 0 && dx < 0);
    const std::int64_t centre = 1 << (kSubpixelBits - 1);
    const std::int64_t at_origin = (centre - a.x_q8) * dy - (centre - a.y_q8) * dx;
    return {dy << kSubpixelBits, -(dx << kSubpixelBits), top_left ? at_origin : at_origin - 1};
}

constexpr std::int64_t at(const Edge& e, std::int64_t x, std::int64_t y) {
    return e.origin + e.step_x * x + e.step_y * y;
}

// First pixel whose centre is at or right of / below `q8`: ceil((q8 - 128) / 256).
constexpr std::int64_t first_pixel(std::int64_t q8) {
    const std::int64_t v = q8 - (1 << (kSubpixelBits - 1)) + (1 << kSubpixelBits) - 1;
    return v >> kSubpixelBits;  // arithmetic shift: floor division
}

// An attribute interpolated linearly over the triangle: a = a0 + (w1 (a1 - a0) + w2 (a2 - a0)) / area,
// with w1, w2 the edge functions opposite v1 and v2. It is evaluated exactly at the first pixel of
// each row's span and stepped along the span by its x gradient.
struct Attribute {
    std::int64_t base;      // a0
    std::int64_t delta1;    // a1 - a0, |.| <= 2^30
    std::int64_t delta2;    // a2 - a0
    std::int64_t step_x;    // per-pixel gradient, rounded

    static constexpr Attribute make(std::int32_t a0, std::int32_t a1, std::int32_t a2, const Edge& e1,
                                    const Edge& e2, std::int64_t area2) {
        const std::int64_t d1 = a1 - a0, d2 = a2 - a0;
        // |step| < 2^31 and |d| <= 2^30: the sum stays below 2^62.
        return {a0, d1, d2, div_round(e1.step_x * d1 + e2.step_x * d2, area2)};
    }

    // w1, w2 >= 0 and w1 + w2 <= area2 inside the triangle; area2 < 2^47, reduced below 2^32 so the
    // products stay below 2^62.
    constexpr std::int64_t value(std::int64_t w1, std::int64_t w2, std::int64_t area2, int shift) const {
        return base + div_round((w1 >> shift) * delta1 + (w2 >> shift) * delta2, area2 >> shift);
    }
};

} // namespace detail

// Fills the triangle v0 v1 v2 if its signed_area2 is positive (callers orient or cull first).
// With kGouraud the intensity is interpolated from the corners (6.4's shading), otherwise every
// pixel gets `flat_level`. Each pixel passes the target's depth test first.
template <bool kGouraud, typename Target>
void fill_triangle(Target& target, const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2,
                   std::uint8_t flat_level) {
    using namespace detail;
    const std::int64_t area2 = signed_area2(v0, v1, v2);
    if (area2 <= 0) return;

    const auto min3 = [](std::int64_t a, std::int64_t b, std::int64_t c) { return a < b ? (a < c ? a : c) : (b < c ? b : c); };
    const auto max3 = [](std::int64_t a, std::int64_t b, std::int64_t c) { return a > b ? (a > c ? a : c) : (b > c ? b : c); };
    std::int64_t x_begin = first_pixel(min3(v0.x_q8, v1.x_q8, v2.x_q8));
    std::int64_t x_end = first_pixel(max3(v0.x_q8, v1.x_q8, v2.x_q8) + 1);
    std::int64_t y_begin = first_pixel(min3(v0.y_q8, v1.y_q8, v2.y_q8));
    std::int64_t y_end = first_pixel(max3(v0.y_q8, v1.y_q8, v2.y_q8) + 1);
    if (x_begin < 0) x_begin = 0;
    if (y_begin < 0) y_begin = 0;
    if (x_end > target.width) x_end = target.width;
    if (y_end > target.height) y_end = target.height;
    if (x_begin >= x_end || y_begin >= y_end) return;

    const Edge e0 = make_edge(v1, v2);  // w0: weight of v0
    const Edge e1 = make_edge(v2, v0);  // w1: weight of v1
    const Edge e2 = make_edge(v0, v1);  // w2: weight of v2
    const int shift = bit_length(static_cast<std::uint64_t>(area2)) > 32 ? bit_length(static_cast<std::uint64_t>(area2)) - 32 : 0;
    const Attribute depth = Attribute::make(v0.depth_q30, v1.depth_q30, v2.depth_q30, e1, e2, area2);
    const Attribute intensity = Attribute::make(v0.intensity_q22, v1.intensity_q22, v2.intensity_q22, e1, e2, area2);

    for (std::int64_t y = y_begin; y < y_end; ++y) {
        std::int64_t w0 = at(e0, x_begin, y), w1 = at(e1, x_begin, y), w2 = at(e2, x_begin, y);
        std::int64_t x = x_begin;
        while (x < x_end && (w0 | w1 | w2) < 0) {  // skip to the span: all three non-negative
            w0 += e0.step_x;
            w1 += e1.step_x;
            w2 += e2.step_x;
            ++x;
        }
        if (x == x_end) continue;
        std::int64_t z = depth.value(w1, w2, area2, shift);
        std::int64_t shade = kGouraud ? intensity.value(w1, w2, area2, shift) : 0;
        std::size_t index = static_cast<std::size_t>(y * target.width + x);
        for (; x < x_end && (w0 | w1 | w2) >= 0; ++x, ++index) {
            const std::int64_t z_clamped = z < 0 ? 0 : (z > kOneQ30 ? kOneQ30 : z);
            const std::int64_t depth16 = z_clamped >> (kQ30 - 16);
            if (target.depth_closer(index, static_cast<std::uint16_t>(depth16 > 0xFFFF ? 0xFFFF : depth16))) {
                if constexpr (kGouraud) {
                    const std::int64_t level = (shade + (1 << 21)) >> 22;
                    target.put(index, static_cast<std::uint8_t>(level < 0 ? 0 : (level > 255 ? 255 : level)));
                } else {
                    target.put(index, flat_level);
                }
            }
            w0 += e0.step_x;
            w1 += e1.step_x;
            w2 += e2.step_x;
            z += depth.step_x;
            if constexpr (kGouraud) shade += intensity.step_x;
        }
    }
}

} // namespace fxr
