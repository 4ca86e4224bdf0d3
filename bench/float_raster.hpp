// The twin's triangle filler: integer edge functions on 24.8 positions with the core's top-left
// rule and pixel ranges (include/fxr/detail/raster.hpp), so both cover the same pixels; depth and intensity are
// floats, evaluated at the first pixel of each row's span and stepped along it.
#pragma once

#include <cmath>
#include <cstdint>

#include "float_renderer.hpp"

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

inline std::int64_t min3(std::int64_t a, std::int64_t b, std::int64_t c) {
    return a < b ? (a < c ? a : c) : (b < c ? b : c);
}
inline std::int64_t max3(std::int64_t a, std::int64_t b, std::int64_t c) {
    return a > b ? (a > c ? a : c) : (b > c ? b : c);
}

// The pixels of a triangle's box within the target: [x_begin, x_end) x [y_begin, y_end).
struct PixelBox {
    std::int64_t x_begin, x_end, y_begin, y_end;
};
// False where the box holds none of the target's pixels.
template <typename Target>
bool box_in_target(const Target& target, const FloatCorner& v0, const FloatCorner& v1, const FloatCorner& v2,
                   PixelBox& box) {
    box = {first_pixel(min3(v0.x_q8, v1.x_q8, v2.x_q8)), first_pixel(max3(v0.x_q8, v1.x_q8, v2.x_q8) + 1),
           first_pixel(min3(v0.y_q8, v1.y_q8, v2.y_q8)), first_pixel(max3(v0.y_q8, v1.y_q8, v2.y_q8) + 1)};
    if (box.x_begin < 0) box.x_begin = 0;
    if (box.y_begin < 0) box.y_begin = 0;
    if (box.x_end > target.width) box.x_end = target.width;
    if (box.y_end > target.height) box.y_end = target.height;
    return box.x_begin < box.x_end && box.y_begin < box.y_end;
}

// Row y's first covered pixel from the box's first column, with the edge functions there (the
// weights of v0, v1, v2); x is the box's end where the row has none.
struct RowStart {
    std::int64_t x, w0, w1, w2;
};
inline RowStart row_start(const Edge& e0, const Edge& e1, const Edge& e2, const PixelBox& box, std::int64_t y) {
    RowStart r{box.x_begin, e0.origin + e0.step_x * box.x_begin + e0.step_y * y,
               e1.origin + e1.step_x * box.x_begin + e1.step_y * y,
               e2.origin + e2.step_x * box.x_begin + e2.step_y * y};
    while (r.x < box.x_end && (r.w0 | r.w1 | r.w2) < 0) {
        r.w0 += e0.step_x;
        r.w1 += e1.step_x;
        r.w2 += e2.step_x;
        ++r.x;
    }
    return r;
}

}  // namespace float_detail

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
    PixelBox box;
    if (area2 <= 0 || !box_in_target(target, v0, v1, v2, box)) return;
    const std::int64_t x_end = box.x_end;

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

    for (std::int64_t y = box.y_begin; y < box.y_end; ++y) {
        auto [x, w0, w1, w2] = row_start(e0, e1, e2, box, y);
        if (x == x_end) continue;
        const float b1 = static_cast<float>(w1) * inv_area, b2 = static_cast<float>(w2) * inv_area;
        float depth_2_16 = z0 + b1 * dz1 + b2 * dz2;
        float shade = s0 + b1 * ds1 + b2 * ds2;
        std::size_t index = static_cast<std::size_t>(y * target.width + x);
        for (; x < x_end && (w0 | w1 | w2) >= 0; ++x, ++index) {
            // Both stay within a step's rounding of their corners' range: converting is safe, and
            // the clamps catch the rounding.
            const auto depth = static_cast<std::int32_t>(depth_2_16);
            if (target.depth_closer(index,
                                    static_cast<std::uint16_t>(depth < 0 ? 0 : (depth > 0xFFFF ? 0xFFFF : depth)))) {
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

// A textured corner: the texture coordinates in texels over z (s / z = u W / z, t / z = (1 - v) H
// / z) and 1 / z, linear on the screen.
struct FloatTexturedCorner {
    FloatCorner corner;
    float s_z, t_z, inv_z;
};

namespace float_detail {

inline int wrap_texel(int i, int size, bool clamp) {
    if (clamp) return i < 0 ? 0 : (i >= size ? size - 1 : i);
    if ((size & (size - 1)) == 0) return i & (size - 1);
    const int r = i % size;
    return r < 0 ? r + size : r;
}

// The texel at (s, t) texels (nearest), or the four around (s - 1/2, t - 1/2) weighted (bilinear),
// as 5/6/5-bit channels in float.
struct FloatTexel {
    float r, g, b;
};
inline FloatTexel sample(const FloatTexture& texture, float s, float t) {
    const auto channels = [](std::uint16_t c) {
        return FloatTexel{static_cast<float>(c >> 11), static_cast<float>((c >> 5) & 63), static_cast<float>(c & 31)};
    };
    const auto at = [&](int i, int j) {
        return texture.texels[static_cast<std::size_t>(wrap_texel(j, texture.height, texture.clamp)) *
                                  static_cast<std::size_t>(texture.width) +
                              static_cast<std::size_t>(wrap_texel(i, texture.width, texture.clamp))];
    };
    if (!texture.bilinear) return channels(at(static_cast<int>(std::floor(s)), static_cast<int>(std::floor(t))));
    const float sc = s - 0.5f, tc = t - 0.5f;
    const float i0 = std::floor(sc), j0 = std::floor(tc);
    const float fx = sc - i0, fy = tc - j0;
    const int i = static_cast<int>(i0), j = static_cast<int>(j0);
    const FloatTexel c00 = channels(at(i, j)), c10 = channels(at(i + 1, j)), c01 = channels(at(i, j + 1)),
                     c11 = channels(at(i + 1, j + 1));
    const auto mix = [&](float a, float b, float c, float d) {
        return (a + (b - a) * fx) + ((c + (d - c) * fx) - (a + (b - a) * fx)) * fy;
    };
    return {mix(c00.r, c10.r, c01.r, c11.r), mix(c00.g, c10.g, c01.g, c11.g), mix(c00.b, c10.b, c01.b, c11.b)};
}

// The texel times a shade 0..255 (unlit: 255), rounded to RGB565.
inline std::uint16_t shaded(const FloatTexel& texel, float shade) {
    const float k = shade * (1.0f / 255.0f);
    const auto field = [k](float c, int max) {
        const int v = static_cast<int>(c * k + 0.5f);
        return v < 0 ? 0 : (v > max ? max : v);
    };
    return static_cast<std::uint16_t>(field(texel.r, 31) << 11 | field(texel.g, 63) << 5 | field(texel.b, 31));
}

}  // namespace float_detail

// A textured triangle, as tgx's textured shader draws one: s / z, t / z and 1 / z stepped along each
// row's span, one division a pixel for s and t; the texel times the Gouraud shade (kGouraud) or
// `flat_shade`. The same coverage and depth as fill_float_triangle.
template <bool kGouraud, typename Target>
void fill_float_textured_triangle(Target& frame_target, const FloatTexturedCorner& t0, const FloatTexturedCorner& t1,
                                  const FloatTexturedCorner& t2, const FloatTexture& texture, float flat_shade) {
    using namespace float_detail;
    Target target = frame_target;
    const FloatCorner &v0 = t0.corner, &v1 = t1.corner, &v2 = t2.corner;
    const std::int64_t area2 = signed_area2(v0, v1, v2);
    PixelBox box;
    if (area2 <= 0 || !box_in_target(target, v0, v1, v2, box)) return;
    const std::int64_t x_end = box.x_end;

    const Edge e0 = make_edge(v1, v2), e1 = make_edge(v2, v0), e2 = make_edge(v0, v1);
    const float inv_area = 1.0f / static_cast<float>(area2);
    const float e1x = static_cast<float>(e1.step_x), e2x = static_cast<float>(e2.step_x);
    // A value a0 + b1 (a1 - a0) + b2 (a2 - a0) at the row's first covered pixel, and its step in x.
    struct Plane {
        float a0, d1, d2, dx;
    };
    const auto plane = [&](float a0, float a1, float a2) {
        const float d1 = a1 - a0, d2 = a2 - a0;
        return Plane{a0, d1, d2, (e1x * d1 + e2x * d2) * inv_area};
    };
    const Plane depth = plane(v0.depth * 65536.0f, v1.depth * 65536.0f, v2.depth * 65536.0f);
    const Plane shade = plane(v0.shade, v1.shade, v2.shade);
    const Plane s = plane(t0.s_z, t1.s_z, t2.s_z), t = plane(t0.t_z, t1.t_z, t2.t_z),
                iz = plane(t0.inv_z, t1.inv_z, t2.inv_z);

    for (std::int64_t y = box.y_begin; y < box.y_end; ++y) {
        auto [x, w0, w1, w2] = row_start(e0, e1, e2, box, y);
        if (x == x_end) continue;
        const float b1 = static_cast<float>(w1) * inv_area, b2 = static_cast<float>(w2) * inv_area;
        const auto at = [&](const Plane& p) { return p.a0 + b1 * p.d1 + b2 * p.d2; };
        float z = at(depth), sh = at(shade), sz = at(s), tz = at(t), wz = at(iz);
        std::size_t index = static_cast<std::size_t>(y * target.width + x);
        for (; x < x_end && (w0 | w1 | w2) >= 0; ++x, ++index) {
            const auto d = static_cast<std::int32_t>(z);
            if (target.depth_closer(index, static_cast<std::uint16_t>(d < 0 ? 0 : (d > 0xFFFF ? 0xFFFF : d)))) {
                const float inverse = 1.0f / wz;
                target.put_rgb565(index,
                                  shaded(sample(texture, sz * inverse, tz * inverse), kGouraud ? sh : flat_shade));
            }
            w0 += e0.step_x;
            w1 += e1.step_x;
            w2 += e2.step_x;
            z += depth.dx;
            sz += s.dx;
            tz += t.dx;
            wz += iz.dx;
            if constexpr (kGouraud) sh += shade.dx;
        }
    }
}

}  // namespace fxr::bench
