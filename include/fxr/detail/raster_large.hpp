// Large triangles (and the medium path's slivers): spans bounded by the edges' exact crossings,
// carried down the rows by DDAs, the attributes' gradients in 64 bits.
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

// Where one sloped edge crosses each row, exactly. With M(y) = edge_at(0, y), the
// pixels of row y inside the edge are x >= -floor(M / step_x) for a left edge (step_x > 0: E grows
// with x) and x <= floor(M / -step_x) for a right edge (step_x < 0). floor(M / |step_x|) is carried
// from row to row as a quotient and a remainder (a DDA): no division after the first row. Every
// member fits 32 bits: the crossing of a row the edge spans lies between its ends, inside the
// guard band (|x| < 2^14 + 1 pixels), and the remainders below den < 2^31.
struct EdgeCrossing {
    std::int32_t quotient;        // floor(M(y) / den)
    std::uint32_t remainder;      // M(y) - quotient * den, in [0, den)
    std::uint32_t den;            // |step_x| = |dy| * 256, in [256, 2^31)
    std::int32_t row_quotient;    // floor(step_y / den)
    std::uint32_t row_remainder;  // step_y - row_quotient * den, in [0, den)

    // The edge a -> b (sloped: a.y != b.y) from row y on, a row it spans. With near_x a's column,
    // N = E(near_x, y) = M + step_x near_x is small: its factors are (near_x 256 + 128 - a.x) in
    // (-128, 128] times dy and (y 256 + 128 - a.y), within |dy| + 256, times dx. For edges of less
    // than 2^7 pixels each way (the common case) that is below 2^22 + 2^30 in 32 bits, and
    // floor(N / den) is one 32-bit division, from which floor(M / den) differs by near_x exactly
    // (the same remainder); else N in 64 bits and the 64-bit floor division.
    FXR_FORCE_INLINE static constexpr EdgeCrossing make(const RasterVertex& a, const RasterVertex& b, std::int32_t y) {
        const std::int32_t dx = b.x_q8 - a.x_q8, dy = b.y_q8 - a.y_q8;  // |.| < 2^23
        const std::int32_t near_x = a.x_q8 >> kSubpixelBits;            // its centre within 128 of a.x
        const std::uint32_t abs_dx = abs_u32(dx), abs_dy = abs_u32(dy);
        const std::uint32_t den = abs_dy << kSubpixelBits;  // < 2^31
        std::int32_t quotient;
        std::uint32_t remainder;
        if ((abs_dx | abs_dy) < (1u << 15)) {
            constexpr std::int32_t kCentre = 1 << (kSubpixelBits - 1);
            const std::int32_t e = (near_x * (1 << kSubpixelBits) + kCentre - a.x_q8) * dy -
                                   (y * (1 << kSubpixelBits) + kCentre - a.y_q8) * dx;
            const FloorDivision32 first =
                floor_divmod32(is_top_left(dx, dy) ? e : e - 1, static_cast<std::int32_t>(den));
            quotient = first.quotient;
            remainder = static_cast<std::uint32_t>(first.remainder);
        } else {
            const FloorDivision first = floor_divmod(edge_at(a, b, near_x, y), den);  // |N| < 2^47
            quotient = static_cast<std::int32_t>(first.quotient);
            remainder = static_cast<std::uint32_t>(first.remainder);
        }
        quotient = dy > 0 ? quotient - near_x : quotient + near_x;  // step_x = 256 dy
        // step_y / den = -dx / |dy|: a 32-bit division; the remainder times 256.
        const FloorDivision32 row = floor_divmod32(-dx, static_cast<std::int32_t>(abs_dy));
        return {quotient, remainder, den, row.quotient, static_cast<std::uint32_t>(row.remainder) << kSubpixelBits};
    }

    // The bounds of the row: a left edge admits x >= left(), a right edge x < right().
    constexpr std::int32_t left() const { return -quotient; }
    constexpr std::int32_t right() const { return quotient + 1; }

    constexpr void next_row() {
        quotient += row_quotient;
        remainder += row_remainder;  // below 2 den < 2^32
        const bool carry = remainder >= den;
        remainder -= carry ? den : 0;
        quotient += carry ? 1 : 0;
    }
};

// The rows of a triangle whose corners, from the top one p on in the triangle's order, are p q r
// (v0 v1 v2 rotated): counter-clockwise, so the edge p -> q bounds the rows above the middle corner
// on the left and r -> p on the right; q -> r takes over below the middle corner (q when
// kMiddleIsQ, else r) on its side. (Inside a convex polygon's horizontal strip between two corners
// only the two edges crossing the strip can exclude a point, so this is the three-edge test.)
// kStepping: the attributes are carried by their gradients, else (slivers) evaluated exactly at
// each row's first pixel.
template <bool kMiddleIsQ, bool kStepping, typename Shader, typename Target>
void fill_rows(Target& target, const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2,
               const RasterVertex& p, const RasterVertex& q, const RasterVertex& r, const Shader& shader_ref,
               const Planes<Shader::kAttributes>& planes, const SteppedPlanes<Shader>& stepped, std::int64_t area2,
               const PixelBox& box, int first_row) {
    constexpr std::size_t kCount = Shader::kAttributes;
    const Shader shader = shader_ref;  // a local: the pixel writes cannot change it
    auto&& out = writer_of(target);
    const auto paint = bind_shader(shader, out);
    using Format = ValueFormat<wants_wide_values<Shader>()>;
    using Value = typename Format::Value;
    using Word = typename Format::Word;
    const SteppedPlane<std::uint32_t>& depth = stepped.depth;
    const auto& attributes = stepped.attributes;
    std::uint32_t z_row = depth.at_row(box.y_begin);
    std::array<Word, kCount> rows_start;
    for (std::size_t k = 0; k < kCount; ++k) rows_start[k] = attributes[k].at_row(box.y_begin);
    const ExactAttributes exact = kStepping ? ExactAttributes{} : ExactAttributes(area2);
    const std::int32_t width = target.width;
    // The span [left, right) of row y (its pixels at row_index + x), clipped to the frame: the
    // exact span lies within the bounding box, so this is the clipped box's limit too.
    const auto fill_row = [&](std::int32_t y, std::size_t row_index, std::int32_t left,
                              std::int32_t right) FXR_FORCE_INLINE {
        if (left < 0) left = 0;
        if (right > width) right = width;
        if (left < right) {
            std::uint32_t z;
            std::array<Word, kCount> values;
            if constexpr (kStepping) {
                z = z_row + depth.step_x * static_cast<std::uint32_t>(left);
                for (std::size_t k = 0; k < kCount; ++k)
                    values[k] = static_cast<Word>(rows_start[k] + attributes[k].step_x * static_cast<Word>(left));
            } else {  // a sliver: exactly, from the weights
                const std::int64_t w1 = edge_at(v2, v0, left, y), w2 = edge_at(v0, v1, left, y);
                z = static_cast<std::uint32_t>(exact.value<kDepthExtraBits>(planes.depth, w1, w2));
                for (std::size_t k = 0; k < kCount; ++k) {
                    values[k] = static_cast<Word>(exact.value<Format::kExtraBits>(planes.attributes[k], w1, w2));
                }
            }
            std::size_t index = row_index + static_cast<std::size_t>(left);
            const std::size_t end = row_index + static_cast<std::size_t>(right);
            do {
                if (out.depth_closer(index, depth16_of_q32(z))) {
                    // The words as the signed values they hold (the true values fit: SteppedPlane).
                    std::array<Value, kCount> signed_values;
                    for (std::size_t k = 0; k < kCount; ++k) signed_values[k] = static_cast<Value>(values[k]);
                    paint.shade(index, signed_values);
                }
                z += depth.step_x;
                for (std::size_t k = 0; k < kCount; ++k)
                    values[k] = static_cast<Word>(values[k] + attributes[k].step_x);
            } while (++index != end);
        }
        if constexpr (kStepping) {
            z_row += depth.step_y;
            for (std::size_t k = 0; k < kCount; ++k)
                rows_start[k] = static_cast<Word>(rows_start[k] + attributes[k].step_y);
        }
    };

    std::int32_t y = box.y_begin;
    const std::int32_t y_end = box.y_end;
    std::size_t row_index = static_cast<std::size_t>((y - first_row) * target.width);
    const std::size_t row_step = static_cast<std::size_t>(target.width);
    const std::int32_t middle_y = kMiddleIsQ ? q.y_q8 : r.y_q8;
    // The rows' bounds: x >= left.left() and x < right.right(). The long edge (r p when the
    // middle corner is q, else p q) is sloped and bounds every row; the others only where used.
    // The crossings of the edge a -> b from row y on.
    const auto crossing = [&y](const RasterVertex& a, const RasterVertex& b)
                              FXR_FORCE_INLINE { return EdgeCrossing::make(a, b, y); };
    EdgeCrossing left{}, right{};
    if constexpr (kMiddleIsQ) {
        right = crossing(r, p);
    } else {
        left = crossing(p, q);
    }
    // Rows [y, end), end > y.
    const auto sweep = [&](std::int32_t end) FXR_FORCE_INLINE {
        const std::size_t end_index = row_index + static_cast<std::size_t>(end - y) * row_step;
        for (; row_index != end_index; row_index += row_step) {
            fill_row(y, row_index, left.left(), right.right());
            if constexpr (!kStepping) ++y;  // only slivers need the row
            left.next_row(), right.next_row();
        }
        y = end;
    };
    // Rows above the middle corner.
    const std::int32_t split = first_pixel(middle_y);  // first row at or below the middle corner
    if (y < split) {
        if constexpr (kMiddleIsQ) {
            left = crossing(p, q);
        } else {
            right = crossing(r, p);
        }
        sweep(split < y_end ? split : y_end);
        if (y == y_end) return;
    }
    const bool lower_sloped = q.y_q8 != r.y_q8;
    if (y == split && split * (1 << kSubpixelBits) + (1 << (kSubpixelBits - 1)) == middle_y) {
        // Level with the middle corner: both edges that meet there bound the row on its side,
        // the tighter wins (a horizontal one has no crossing; it was applied to the box).
        const RasterVertex& upper_from = kMiddleIsQ ? p : r;
        const RasterVertex& upper_to = kMiddleIsQ ? q : p;
        std::int32_t left_bound = kMiddleIsQ ? 0 : left.left(), right_bound = kMiddleIsQ ? right.right() : width;
        const auto tighten = [&](const RasterVertex& a, const RasterVertex& b) {
            if (a.y_q8 == b.y_q8) return;
            const EdgeCrossing c = crossing(a, b);
            if (kMiddleIsQ && c.left() > left_bound) left_bound = c.left();
            if (!kMiddleIsQ && c.right() < right_bound) right_bound = c.right();
        };
        tighten(upper_from, upper_to);
        tighten(q, r);
        fill_row(y, row_index, left_bound, right_bound);
        (kMiddleIsQ ? right : left).next_row();
        ++y, row_index += row_step;
    }
    // Rows below the middle corner: q -> r replaces the bound on its side.
    if (y < y_end && lower_sloped) {
        if constexpr (kMiddleIsQ) {
            left = crossing(q, r);
        } else {
            right = crossing(q, r);
        }
        sweep(y_end);
    }
}

// Triangles larger than the small ones: spans bounded by the edges' crossings, attributes stepped.
template <typename Shader, typename Target>
FXR_FORCE_INLINE inline void fill_large_triangle(Target& target, const RasterVertex& v0, const RasterVertex& v1,
                                                 const RasterVertex& v2, const Shader& shader, std::int64_t area2,
                                                 PixelBox box, Pixel reference, int first_row) {
    constexpr std::size_t kCount = Shader::kAttributes;
    const auto [p, q, r] = corners_from_top(v0, v1, v2);

    // A horizontal edge, at most one, lies at the top (p q or r p) or the bottom (q r) of the
    // bounding box. At the top it runs left (area2 > 0 puts the third corner below it), a top edge
    // by the top-left rule, so it keeps every row; at the bottom it runs right and excludes the
    // box's last row where that row's centres lie on it.
    if (q.y_q8 == r.y_q8 && edge_at(q, r, 0, box.y_end - 1) < 0) --box.y_end;
    if (box.y_begin >= box.y_end) return;
    const bool middle_is_q = q.y_q8 <= r.y_q8;

    const Reciprocal inverse_area = reciprocal(static_cast<std::uint64_t>(area2));
    const EdgeSteps e1 = edge_steps(v2, v0), e2 = edge_steps(v0, v1);
    Planes<kCount> planes;  // each member set below (an initialiser would clear the padding first)
    planes.depth = Attribute::make(v0.depth_q30, v1.depth_q30, v2.depth_q30, e1, e2, inverse_area);
    bool stepping = planes.depth.steppable();
    for (std::size_t k = 0; k < kCount; ++k) {
        planes.attributes[k] = Attribute::make(v0.attribute[k], v1.attribute[k], v2.attribute[k], e1, e2, inverse_area);
        stepping = stepping && planes.attributes[k].steppable();
    }

    const SteppedPlanes<Shader> stepped = SteppedPlanes<Shader>::make(planes, stepping, reference, v0);
    if (stepping) {
        if (middle_is_q) {
            fill_rows<true, true>(target, v0, v1, v2, p, q, r, shader, planes, stepped, area2, box, first_row);
        } else {
            fill_rows<false, true>(target, v0, v1, v2, p, q, r, shader, planes, stepped, area2, box, first_row);
        }
    } else if (middle_is_q) {
        fill_rows<true, false>(target, v0, v1, v2, p, q, r, shader, planes, stepped, area2, box, first_row);
    } else {
        fill_rows<false, false>(target, v0, v1, v2, p, q, r, shader, planes, stepped, area2, box, first_row);
    }
}

}  // namespace detail

FXR_END_NAMESPACE
