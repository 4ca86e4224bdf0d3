// The twin's triangle filler: integer edge functions on 24.8 positions with the core's top-left
// rule and pixel ranges (src/raster.hpp), so both cover the same pixels; depth and intensity are
// floats, evaluated at the first pixel of each row's span and stepped along it.
#pragma once

#include <cstdint>

namespace fxr::bench {

struct FloatCorner {
    std::int32_t x_q8, y_q8;  // 24.8 pixels, y down
    float depth;              // 0 near .. 1 far
    float shade;              // Gouraud intensity 0..255
};

// Twice the signed area in 2^-16 px^2, positive for a front face (y down), as raster.hpp's.
inline std::int64_t signed_area2(const FloatCorner& a, const FloatCorner& b, const FloatCorner& c) {
    return std::int64_t{c.x_q8 - a.x_q8} * (b.y_q8 - a.y_q8) - std::int64_t{c.y_q8 - a.y_q8} * (b.x_q8 - a.x_q8);
}

namespace float_detail {

// E(p) = (p.x - a.x)(b.y - a.y) - (p.y - a.y)(b.x - a.x) of the edge a -> b at pixel centres,
// minus 1 unless the edge is a left (dy > 0) or top (dy == 0, dx < 0) edge: E >= 0 means inside.
struct Edge {
    std::int64_t step_x, step_y, origin;  // per pixel in x, in y; at the centre of pixel (0, 0)
};

inline Edge make_edge(const FloatCorner& a, const FloatCorner& b) {
    const std::int64_t dx = b.x_q8 - a.x_q8, dy = b.y_q8 - a.y_q8;
    const bool top_left = dy > 0 || (dy == 0 && dx < 0);
    const std::int64_t at_origin = (128 - a.x_q8) * dy - (128 - a.y_q8) * dx;
    return {dy * 256, -dx * 256, top_left ? at_origin : at_origin - 1};
}

// First pixel whose centre is at or after the 24.8 coordinate: ceil((q8 - 128) / 256).
inline std::int64_t first_pixel(std::int64_t q8) { return (q8 + 127) >> 8; }

inline std::int64_t min3(std::int64_t a, std::int64_t b, std::int64_t c) { return a < b ? (a < c ? a : c) : (b < c ? b : c); }
inline std::int64_t max3(std::int64_t a, std::int64_t b, std::int64_t c) { return a > b ? (a > c ? a : c) : (b > c ? b : c); }

} // namespace float_detail

// Fills v0 v1 v2 if its signed area is positive; with kGouraud the corners' shades are
// interpolated, otherwise every pixel gets `flat_level`. Each pixel passes the depth test first.
template <bool kGouraud, typename Target>
void fill_float_triangle(Target& frame_target, const FloatCorner& v0, const FloatCorner& v1, const FloatCorner& v2,
                         std::uint8_t flat_level) {
    using namespace float_detail;
    // A local copy of the target (its spans and palette pointer, not the pixels): the compiler then
    // knows that no pixel write changes them and keeps them in registers along a span.
    Target target = frame_target;
    const std::int64_t area2 = signed_area2(v0, v1, v2);
    if (area2 <= 0) return;
    std::int64_t x_begin = first_pixel(min3(v0.x_q8, v1.x_q8, v2.x_q8));
    std::int64_t x_end = first_pixel(max3(v0.x_q8, v1.x_q8, v2.x_q8) + 1);
    std::int64_t y_begin = first_pixel(min3(v0.y_q8, v1.y_q8, v2.y_q8));
    std::int64_t y_end = first_pixel(max3(v0.y_q8, v1.y_q8, v2.y_q8) + 1);
    if (x_begin < 0) x_begin = 0;
    if (y_begin < 0) y_begin = 0;
    if (x_end > target.width) x_end = target.width;
    if (y_end > target.height) y_end = target.height;
    if (x_begin >= x_end || y_begin >= y_end) return;

    const Edge e0 = make_edge(v1, v2), e1 = make_edge(v2, v0), e2 = make_edge(v0, v1);  // weights of v0, v1, v2
    // a = a0 + (w1 (a1 - a0) + w2 (a2 - a0)) / area2, and its change per pixel in x. Depth is
    // carried as depth * 2^16 and the shade as shade + 1/2, so that a pixel's 16-bit depth and level
    // are its values truncated.
    const float inv_area = 1.0f / static_cast<float>(area2);
    const float z0 = v0.depth * 65536.0f, s0 = v0.shade + 0.5f;
    const float dz1 = (v1.depth - v0.depth) * 65536.0f, dz2 = (v2.depth - v0.depth) * 65536.0f;
    const float ds1 = v1.shade - v0.shade, ds2 = v2.shade - v0.shade;
    const float e1x = static_cast<float>(e1.step_x), e2x = static_cast<float>(e2.step_x);
    const float depth_dx = (e1x * dz1 + e2x * dz2) * inv_area;
    const float shade_dx = (e1x * ds1 + e2x * ds2) * inv_area;

    for (std::int64_t y = y_begin; y < y_end; ++y) {
        std::int64_t w0 = e0.origin + e0.step_x * x_begin + e0.step_y * y;
        std::int64_t w1 = e1.origin + e1.step_x * x_begin + e1.step_y * y;
        std::int64_t w2 = e2.origin + e2.step_x * x_begin + e2.step_y * y;
        std::int64_t x = x_begin;
        while (x < x_end && (w0 | w1 | w2) < 0) {
            w0 += e0.step_x;
            w1 += e1.step_x;
            w2 += e2.step_x;
            ++x;
        }
        if (x == x_end) continue;
        const float b1 = static_cast<float>(w1) * inv_area, b2 = static_cast<float>(w2) * inv_area;
        float depth_2_16 = z0 + b1 * dz1 + b2 * dz2;
        float shade = s0 + b1 * ds1 + b2 * ds2;
        std::size_t index = static_cast<std::size_t>(y * target.width + x);
        for (; x < x_end && (w0 | w1 | w2) >= 0; ++x, ++index) {
            // Both stay within a step's rounding of their corners' range: converting is safe, and
            // the clamps catch the rounding.
            const auto depth = static_cast<std::int32_t>(depth_2_16);
            if (target.depth_closer(index, static_cast<std::uint16_t>(depth < 0 ? 0 : (depth > 0xFFFF ? 0xFFFF : depth)))) {
                if constexpr (kGouraud) {
                    const auto level = static_cast<std::int32_t>(shade);
                    target.put(index, static_cast<std::uint8_t>(level < 0 ? 0 : (level > 255 ? 255 : level)));
                } else {
                    target.put(index, flat_level);
                }
            }
            w0 += e0.step_x;
            w1 += e1.step_x;
            w2 += e2.step_x;
            depth_2_16 += depth_dx;
            if constexpr (kGouraud) shade += shade_dx;
        }
    }
}

} // namespace fxr::bench
