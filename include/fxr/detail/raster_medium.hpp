// Medium triangles: everything in 32-bit words, from one reciprocal of the area; the rows' ends by
// division where the CPU divides in one instruction, else by DDAs.
#pragma once

#include <array>
#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/detail/arithmetic.hpp>
#include <fxr/detail/raster_grid.hpp>
#include <fxr/detail/raster_planes.hpp>
#include <fxr/detail/raster_shaders.hpp>
#include <fxr/detail/wide_multiply.hpp>
#include <fxr/detail/writer.hpp>

FXR_BEGIN_NAMESPACE

namespace detail {

// Medium triangles: unclipped boxes of at most kMediumBoxSide pixels each way and area2 of at
// least kMediumMinArea2 (half a pixel). Every corner then lies within (kMediumBoxSide + 1) 256 <
// 2^15 of each pixel centre of the box in 24.8 and so does each edge's extent: the edge functions
// over the box stay below 2^30 and their steps below 2^23, area2 below 2^30. 32-bit words.
inline constexpr std::int32_t kMediumBoxSide = 64;
inline constexpr std::int64_t kMediumMinArea2 = std::int64_t{1} << 16;

// A sloped edge over a medium box as one bound of each row, in columns k from the box's first.
// With E (edge_at) at the row's pixel in that column and den = 256 |dy| (E's step along the row):
//   a left edge (dy > 0) admits k >= ceil(-E / den) = floor((den - 1 - E) / den),
//   a right edge (dy < 0) admits k < floor(E / den) + 1 = floor((E + den) / den).
// A horizontal edge bounds no row's ends (the box's rows took it): numerator 0 for a left bound,
// kUnbounded for a right one, den 1.
inline constexpr std::int32_t kUnbounded = 1 << 30;
struct MediumBound {
    std::int32_t numerator, step, den;  // at the first row; the numerator's step down a row
};

// The edge a -> b as a left (kLeft) or right bound from the centre of the box's pixel (x, y).
template <bool kLeft>
FXR_FORCE_INLINE constexpr MediumBound medium_bound(std::int32_t ax, std::int32_t ay, std::int32_t bx, std::int32_t by,
                                                    std::int32_t x_q8, std::int32_t y_q8) {
    const std::int32_t dx = bx - ax, dy = by - ay;
    if (dy == 0) return {kLeft ? 0 : kUnbounded, 0, 1};
    const std::int32_t e = (x_q8 - ax) * dy - (y_q8 - ay) * dx;  // E, plus 1 for a right edge (not top-left)
    // A left edge runs down (dy > 0), a right one up.
    if constexpr (kLeft) {
        const std::int32_t den = dy * (1 << kSubpixelBits);
        return {den - 1 - e, dx * (1 << kSubpixelBits), den};
    } else {
        const std::int32_t den = -dy * (1 << kSubpixelBits);
        return {e - 1 + den, -dx * (1 << kSubpixelBits), den};
    }
}

// The bounds row by row. Where the CPU divides in one instruction (kDivide), numerator / den in
// each row: C++'s division truncates, the floor only for numerator >= 0, but where the numerator
// is negative both are at most 0, and with the begin clamped to 0 the row's span is the same
// (docs/raster.md). Else (Armv6-M: __aeabi_idiv is a library call) the floor carried down the
// rows as a quotient and a remainder, a DDA from two divisions an edge.
template <bool kDivide>
struct MediumEdgeOf {
    std::int32_t numerator, step, den;
    explicit constexpr MediumEdgeOf(MediumBound b) : numerator(b.numerator), step(b.step), den(b.den) {}
    FXR_FORCE_INLINE constexpr std::int32_t bound() const { return numerator / den; }
    constexpr void next_row() { numerator += step; }
    constexpr void skip_rows(std::int32_t rows) { numerator += rows * step; }
};
template <>
struct MediumEdgeOf<false> {
    std::int32_t quotient;       // floor(numerator / den)
    std::int32_t remainder;      // in [0, den)
    std::int32_t den;            // in [1, 2^23)
    std::int32_t row_quotient;   // floor(step / den)
    std::int32_t row_remainder;  // in [0, den)
    FXR_FORCE_INLINE explicit constexpr MediumEdgeOf(MediumBound b) : den(b.den) {
        const FloorDivision32 first = floor_divmod32(b.numerator, b.den), row = floor_divmod32(b.step, b.den);
        quotient = first.quotient, remainder = first.remainder;
        row_quotient = row.quotient, row_remainder = row.remainder;
    }
    constexpr std::int32_t bound() const { return quotient; }
    constexpr void next_row() {
        quotient += row_quotient, remainder += row_remainder;  // below 2^24
        if (remainder >= den) ++quotient, remainder -= den;
    }
    constexpr void skip_rows(std::int32_t rows) {
        for (; rows > 0; --rows) next_row();
    }
};
// A medium triangle's planes in 32-bit words, anchored at its top corner p: with (X1, Y1) = q - p
// and (X2, Y2) = r - p in 24.8 (|.| < 2^15), area2 = X2 Y1 - Y2 X1 in [2^16, 2^30), an
// attribute of deltas d1 = a_q - a_p, d2 = a_r - a_p (|.| < 2^30) has the per-pixel gradients
//   step_x = 2^(8 + extra) (d2 Y1 - d1 Y2) / area2,  step_y = 2^(8 + extra) (d1 X2 - d2 X1) / area2
// in the pixel format of `extra` bits beyond Q30. With b = bit_length(area2) and R =
// reciprocal_digits_estimate(area2 << (32 - b)) (1 / area2 = R / 2^(31 + b), R at most 3 below),
// each corner's coefficient c = floor(Y R / 2^16) (|c| < 2^31) makes a gradient
//   floor((d2 c_Y1 - d1 c_Y2) / 2^(b + 7 - extra))
// from two 32 x 32-bit products. Its error, from R and the floors, is below 2.5 (|d1| + |d2|) /
// 2^(b + 7 - extra) + 1 units a pixel (docs/raster.md): for the depth (extra 2, |d| < 2^30) and a
// triangle of 8 pixels or more (b >= 21) under 81 units of Q0.32, under a quarter of the depth
// buffer's step across the 130 pixels a box's pixel may lie from p; at the smallest area (b = 17)
// 2.6 steps, for a sliver of a pixel's area 64 pixels long.
struct MediumPlanes {
    std::int32_t c_y1, c_y2, c_x1, c_x2;    // the corners' coefficients
    int shift;                              // b + 7
    std::int32_t offset_x_q8, offset_y_q8;  // the reference pixel's centre minus p, 24.8, |.| < 2^15

    FXR_FORCE_INLINE static constexpr MediumPlanes make(std::int32_t x1, std::int32_t y1, std::int32_t x2,
                                                        std::int32_t y2, std::uint32_t area2, std::int32_t offset_x_q8,
                                                        std::int32_t offset_y_q8) {
        const int bits = bit_length(area2);
        // R in [2^31, 2^32): v R = v (R - 2^32) + v 2^32, the first a signed 32 x 32-bit product.
        const auto reciprocal_less_2_32 = static_cast<std::int32_t>(reciprocal_digits_estimate(area2 << (32 - bits)));
        // |v| < 2^15 (a corner's offset from p): two 32-bit products on the M0+.
        const auto coefficient = [reciprocal_less_2_32](std::int32_t v) {
            const std::int64_t product = mul_wide_short(reciprocal_less_2_32, v);
            const auto low = static_cast<std::uint32_t>(product);
            const auto high = static_cast<std::uint32_t>(product >> 32) + static_cast<std::uint32_t>(v);
            return static_cast<std::int32_t>((low >> 16) | (high << 16));
        };
        return {coefficient(y1), coefficient(y2), coefficient(x1), coefficient(x2), bits + 7, offset_x_q8, offset_y_q8};
    }

    // A plane of corner values a_p, a_q, a_r in the pixel format of `extra`: its steps and its value
    // at the box's first pixel, if the gradients are below 2^31 (else a sliver: false).
    struct Plane {
        std::uint32_t at_box, step_x, step_y;
    };
    FXR_FORCE_INLINE constexpr bool plane(std::int32_t a_p, std::int32_t a_q, std::int32_t a_r, int extra,
                                          Plane& out) const {
        const std::int32_t d1 = a_q - a_p, d2 = a_r - a_p;
        const int s = shift - extra;
        const std::int64_t step_x = (mul_wide(d2, c_y1) - mul_wide(d1, c_y2)) >> s;
        const std::int64_t step_y = (mul_wide(d1, c_x2) - mul_wide(d2, c_x1)) >> s;
        const auto sx = static_cast<std::int32_t>(step_x), sy = static_cast<std::int32_t>(step_y);
        // |offset| < 2^15 (the reference pixel is one of the box's): the products below 2^46.
        const std::int64_t moved = mul_wide_short(sx, offset_x_q8) + mul_wide_short(sy, offset_y_q8);
        out = {(static_cast<std::uint32_t>(a_p) << extra) +
                   static_cast<std::uint32_t>((moved + (1 << (kSubpixelBits - 1))) >> kSubpixelBits),
               static_cast<std::uint32_t>(sx), static_cast<std::uint32_t>(sy)};
        return sx == step_x && sy == step_y;
    }
};

// The rows of a medium triangle p q r (as fill_rows) from the box's first row (the edges there), its
// planes' values at the box's first pixel: above the middle corner p -> q bounds the rows on the left and r -> p
// on the right, below it q -> r on its side (kMiddleIsQ: the left); the row level with the middle
// corner takes both edges that meet there.
template <bool kMiddleIsQ, typename MediumEdge, typename Paint, typename Out, std::size_t kCount>
FXR_FORCE_INLINE inline void fill_medium_rows(Out& out, const Paint& paint, MediumEdge upper, MediumEdge lower,
                                              MediumEdge along, MediumPlanes::Plane depth,
                                              std::array<MediumPlanes::Plane, kCount> attributes, std::size_t row_index,
                                              std::size_t row_step, std::int32_t rows_above, std::int32_t rows,
                                              bool level_row) {
    // The span [begin, end) of the current row, columns from the box's first, then the next row.
    const auto fill_row = [&](std::int32_t begin, std::int32_t end) FXR_FORCE_INLINE {
        if (begin < 0) begin = 0;
        if (begin < end) {
            std::uint32_t z = depth.at_box + depth.step_x * static_cast<std::uint32_t>(begin);
            std::array<std::int32_t, kCount> values;
            for (std::size_t k = 0; k < kCount; ++k) {
                values[k] = static_cast<std::int32_t>(attributes[k].at_box +
                                                      attributes[k].step_x * static_cast<std::uint32_t>(begin));
            }
            std::size_t index = row_index + static_cast<std::size_t>(begin);
            const std::size_t last = row_index + static_cast<std::size_t>(end);
            do {
                if (out.depth_closer(index, depth16_of_q32(z))) paint.shade(index, values);
                z += depth.step_x;
                for (std::size_t k = 0; k < kCount; ++k)
                    values[k] = static_cast<std::int32_t>(static_cast<std::uint32_t>(values[k]) + attributes[k].step_x);
            } while (++index != last);
        }
        depth.at_box += depth.step_y;
        for (std::size_t k = 0; k < kCount; ++k) attributes[k].at_box += attributes[k].step_y;
        row_index += row_step;
    };
    const auto sweep = [&](MediumEdge& left, MediumEdge& right, std::int32_t count) FXR_FORCE_INLINE {
        for (; count > 0; --count) {
            fill_row(left.bound(), right.bound());
            left.next_row(), right.next_row();
        }
    };
    if (rows_above > 0) {
        if constexpr (kMiddleIsQ)
            sweep(upper, along, rows_above);
        else
            sweep(along, upper, rows_above);
        lower.skip_rows(rows_above);
        rows -= rows_above;
    }
    if (rows > 0 && level_row) {
        const std::int32_t upper_bound = upper.bound(), lower_bound = lower.bound();
        if constexpr (kMiddleIsQ) {
            fill_row(upper_bound > lower_bound ? upper_bound : lower_bound, along.bound());
        } else {
            fill_row(along.bound(), upper_bound < lower_bound ? upper_bound : lower_bound);
        }
        along.next_row(), lower.next_row();
        --rows;
    }
    if constexpr (kMiddleIsQ)
        sweep(lower, along, rows);
    else
        sweep(along, lower, rows);
}

// Fills a medium triangle (see kMediumBoxSide) in the box's rows, if its planes' gradients fit 32
// bits; else returns false (a sliver: fill_large_triangle evaluates it exactly). kDivide: the bounds
// by division (MediumEdgeOf); tests choose, the frame is the same.
template <bool kDivide = kNativeDivision32, typename Shader, typename Target>
FXR_FORCE_INLINE inline bool fill_medium_triangle(Target& target, const RasterVertex& v0, const RasterVertex& v1,
                                                  const RasterVertex& v2, const Shader& shader, std::uint32_t area2,
                                                  PixelBox box, Pixel reference, int first_row) {
    constexpr std::size_t kCount = Shader::kAttributes;
    const auto [p, q, r] = corners_from_top(v0, v1, v2);
    const std::int32_t px = p.x_q8, py = p.y_q8, qx = q.x_q8, qy = q.y_q8, rx = r.x_q8, ry = r.y_q8;

    // The planes from the reference pixel (the same in every band), moved to the box's first pixel.
    constexpr std::int32_t kCentre = 1 << (kSubpixelBits - 1);
    const MediumPlanes planes = MediumPlanes::make(qx - px, qy - py, rx - px, ry - py, area2,
                                                   reference.x * (1 << kSubpixelBits) + kCentre - px,
                                                   reference.y * (1 << kSubpixelBits) + kCentre - py);
    MediumPlanes::Plane depth;
    std::array<MediumPlanes::Plane, kCount> attributes;
    bool fits = planes.plane(p.depth_q30, q.depth_q30, r.depth_q30, kDepthExtraBits, depth);
    for (std::size_t k = 0; k < kCount; ++k)
        fits &= planes.plane(p.attribute[k], q.attribute[k], r.attribute[k], 0, attributes[k]);
    if (!fits) return false;
    const auto to_box = [&](MediumPlanes::Plane& a) {
        a.at_box += a.step_x * static_cast<std::uint32_t>(box.x_begin - reference.x) +
                    a.step_y * static_cast<std::uint32_t>(box.y_begin - reference.y);
    };
    to_box(depth);
    for (std::size_t k = 0; k < kCount; ++k) to_box(attributes[k]);

    // A horizontal edge, at most one, lies at the top (p q or r p) or the bottom (q r) of the box.
    // At the top it runs left (dx < 0: area2 > 0 puts the third corner below it), a top edge by
    // the top-left rule, so it keeps every row. At the bottom it runs right, so it excludes the
    // box's last row where that row's centres lie on it: E there (edge_at) is -(y - a.y) dx - 1.
    const std::int32_t row_q8 = (1 << kSubpixelBits);
    if (qy == ry && -((box.y_end - 1) * row_q8 + kCentre - qy) * (rx - qx) - 1 < 0) --box.y_end;
    const std::int32_t rows = box.y_end - box.y_begin;
    if (rows <= 0) return true;

    // The edges at the box's first pixel.
    const std::int32_t x_q8 = box.x_begin * row_q8 + kCentre, y_q8 = box.y_begin * row_q8 + kCentre;
    const bool middle_is_q = qy <= ry;
    const std::int32_t middle_y = middle_is_q ? qy : ry;
    const std::int32_t split = first_pixel(middle_y);  // the first row at or below the middle corner
    const std::int32_t above = split - box.y_begin;
    const std::int32_t rows_above = above < 0 ? 0 : (above < rows ? above : rows);
    const bool level_row = above >= 0 && split * row_q8 + kCentre == middle_y;
    auto&& out = writer_of(target);
    const auto paint = bind_shader(shader, out);
    const std::size_t row_step = static_cast<std::size_t>(target.width);
    const std::size_t row_index = static_cast<std::size_t>((box.y_begin - first_row) * target.width + box.x_begin);
    using MediumEdge = MediumEdgeOf<kDivide>;
    const MediumEdge pq(medium_bound<true>(px, py, qx, qy, x_q8, y_q8)),
        rp(medium_bound<false>(rx, ry, px, py, x_q8, y_q8));
    if (middle_is_q) {
        fill_medium_rows<true>(out, paint, pq, MediumEdge(medium_bound<true>(qx, qy, rx, ry, x_q8, y_q8)), rp, depth,
                               attributes, row_index, row_step, rows_above, rows, level_row);
    } else {
        fill_medium_rows<false>(out, paint, rp, MediumEdge(medium_bound<false>(qx, qy, rx, ry, x_q8, y_q8)), pq, depth,
                                attributes, row_index, row_step, rows_above, rows, level_row);
    }
    return true;
}

}  // namespace detail

FXR_END_NAMESPACE
