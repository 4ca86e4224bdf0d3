// Triangle filling with integer edge functions and the top-left rule.
//
// Screen coordinates are 24.8 (1/256 pixel), y down; pixel (x, y) covers [x, x+1) x [y, y+1) and is
// sampled at its centre (256x + 128, 256y + 128). Inputs come from project(), so every coordinate
// lies within the guard band (|c| < 2^22 in 24.8, differences < 2^23): edge-function values stay
// below 2^47 and their per-pixel steps below 2^31, in int64.
//
// Per triangle: three edge functions, where each crosses the first row (one division each, exact
// and library-free on 32-bit CPUs), the reciprocal of the area and the attributes' gradients.
// Per row: the span's ends, carried down the rows by DDAs (exactly the pixels whose centres pass
// all three edge functions), and the attributes at its first pixel. Per pixel: the depth test and
// the write, the attributes stepped by their gradients.
#pragma once

#include <array>
#include <cstdint>
#include <initializer_list>

#include "band.hpp"
#include "color.hpp"
#include "fixed.hpp"

namespace fxr {

// Margins that keep interpolated values inside their formats without a clamp per pixel: values at
// pixels inside a triangle are convex combinations of its corners' values, off by far less than
// the margins (at most a few 2^-30 of the range after rounding and stepping).
// Intensities at the corners are at most level 255 (light.hpp's ranged_q8), half a level below
// where rounding would give 256.
inline constexpr std::int32_t kDepthMarginQ30 = 1 << 15;                // 2 steps of the Q0.16 buffer

// Attributes interpolated over a triangle besides depth: what the shader needs (Gouraud: one or
// three intensities, Q8.22 in 0 .. 255 << 22, which round to 255 at most; Phong: the
// normal and the position; perspective-correct shading adds a weight, see shading.hpp). Each
// within [-2^29, 2^29] or [0, 2^30): differences below 2^30.
inline constexpr int kMaxRasterAttributes = 7;

struct RasterVertex {
    std::int32_t x_q8, y_q8;     // 24.8
    std::int32_t depth_q30;      // kDepthMarginQ30 (near) .. 2^30 - kDepthMarginQ30 (far), linear on the screen
    std::array<std::int32_t, kMaxRasterAttributes> attribute;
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

// Where one sloped edge crosses each row, exactly. With M(y) = E(0, y) = origin + step_y y, the
// pixels of row y inside the edge are x >= -floor(M / step_x) for a left edge (step_x > 0: E grows
// with x) and x <= floor(M / -step_x) for a right edge (step_x < 0). floor(M / |step_x|) is carried
// from row to row as a quotient and a remainder (a DDA): no division after the first row.
struct EdgeCrossing {
    std::int64_t quotient;        // floor(M(y) / den)
    std::int64_t remainder;       // M(y) - quotient * den, in [0, den)
    std::int64_t den;             // |step_x| = |dy| * 256, in [256, 2^31)
    std::int64_t row_quotient;    // floor(step_y / den)
    std::int64_t row_remainder;   // step_y - row_quotient * den, in [0, den)

    [[gnu::always_inline]] static constexpr EdgeCrossing make(const Edge& e, std::int64_t y) {
        const std::int64_t den = e.step_x < 0 ? -e.step_x : e.step_x;
        const std::int64_t m = e.origin + e.step_y * y;  // |.| < 2^48
        const std::int64_t quotient = floor_div(m, den);  // |m| < 2^48, den < 2^31
        // step_y / den = -dx / |dy|: 24-bit operands, a 32-bit division.
        const std::int32_t dx = static_cast<std::int32_t>(-(e.step_y >> kSubpixelBits));
        const std::int32_t dy = static_cast<std::int32_t>(den >> kSubpixelBits);
        std::int32_t row_quotient = -dx / dy;
        if (row_quotient * dy > -dx) --row_quotient;  // towards minus infinity
        return {quotient, m - quotient * den, den, row_quotient,
                e.step_y - std::int64_t{row_quotient} * den};
    }

    constexpr void next_row() {
        quotient += row_quotient;
        remainder += row_remainder;
        const bool carry = remainder >= den;
        remainder -= carry ? den : 0;
        quotient += carry ? 1 : 0;
    }
};

// The accumulator format of interpolated attributes: the Q30 attribute (depth Q0.30, intensity
// Q8.22) times 2^8, |value| <= 2^38, so that stepping a span of 4096 pixels by a gradient rounded
// to 2^-38 drifts by less than 2^-14 of the attribute's unit.
inline constexpr int kAttributeExtraBits = 8;

// An attribute interpolated linearly over the triangle (6.4's shading, the depth):
//   a(p) = a0 + (w1 (a1 - a0) + w2 (a2 - a0)) / area2
// with w1, w2 the edge functions opposite v1 and v2 (w1, w2 >= 0, w1 + w2 <= area2 inside). Its
// gradients are formed once; where they are moderate it is extrapolated to the bounding box's
// corner and carried from there down the rows and along each span, else (slivers) it is evaluated
// exactly at each row's first pixel, so that no value leaves the int64 range.
struct Attribute {
    std::int64_t base;    // a0 in the accumulator format
    std::int64_t delta1;  // a1 - a0, Q30, |.| <= 2^30
    std::int64_t delta2;  // a2 - a0
    std::int64_t step_x;  // per-pixel gradients in the accumulator format, saturated at 2^62
    std::int64_t step_y;

    [[gnu::always_inline]] static constexpr Attribute make(std::int32_t a0, std::int32_t a1, std::int32_t a2, const Edge& e1,
                                    const Edge& e2, Reciprocal inverse_area) {
        const std::int64_t d1 = a1 - a0, d2 = a2 - a0;
        // |step| < 2^31 and |d| <= 2^30: the sums stay below 2^62.
        const int shift = inverse_area.shift - kAttributeExtraBits;
        return {std::int64_t{a0} << kAttributeExtraBits, d1, d2,
                mul_shift(e1.step_x * d1 + e2.step_x * d2, inverse_area.mantissa, shift),
                mul_shift(e1.step_y * d1 + e2.step_y * d2, inverse_area.mantissa, shift)};
    }

    // Gradients below 2^39 acc units (two whole ranges) per pixel: extrapolating from a corner to
    // the bounding box (offsets below 2^23 in 24.8) stays below 2^62. Steeper ones belong to slivers
    // less than half a pixel thick, which are evaluated exactly in every row instead.
    constexpr bool steppable() const {
        constexpr std::int64_t kMaxStep = std::int64_t{1} << 39;
        const auto small = [](std::int64_t v) { return static_cast<std::uint64_t>(v + kMaxStep) < 2 * kMaxStep; };
        return small(step_x) && small(step_y);
    }

    // The plane's value at the centre of pixel (x, y), extrapolated from corner 0 at (x0, y0) (24.8)
    // by the gradients; for steppable attributes.
    constexpr std::int64_t at_pixel(std::int64_t x, std::int64_t y, std::int32_t x0_q8, std::int32_t y0_q8) const {
        const std::int64_t half = 1 << (kSubpixelBits - 1);
        const std::int64_t dx_q8 = x * (1 << kSubpixelBits) + half - x0_q8;
        const std::int64_t dy_q8 = y * (1 << kSubpixelBits) + half - y0_q8;
        return base + ((step_x * dx_q8 + step_y * dy_q8 + (1 << (kSubpixelBits - 1))) >> kSubpixelBits);
    }

    // The value at a pixel of weights w1, w2 (inside the triangle), with `inverse` the reciprocal
    // of area2 >> shift, which is below 2^31: the products stay below 2^61.
    constexpr std::int64_t value(std::int64_t w1, std::int64_t w2, int shift, Reciprocal inverse) const {
        const std::int64_t numerator = (w1 >> shift) * delta1 + (w2 >> shift) * delta2;
        return base + mul_shift(numerator, inverse.mantissa, inverse.shift - kAttributeExtraBits);
    }
};

// Boxes of at most this many pixel centres are filled by testing each (see fill_triangle).
inline constexpr std::int64_t kSmallBoxPixels = 16;

// Exact evaluation of attributes from the weights: area2 scaled below 2^31 and its reciprocal.
struct ExactAttributes {
    int shift = 0;
    Reciprocal inverse{0, 0};
    constexpr ExactAttributes() = default;  // unused: the triangle steps its attributes
    explicit constexpr ExactAttributes(std::int64_t area2)
        : shift(bit_length(static_cast<std::uint64_t>(area2)) > 31 ? bit_length(static_cast<std::uint64_t>(area2)) - 31 : 0),
          inverse(reciprocal(static_cast<std::uint64_t>(area2 >> shift))) {}
    constexpr std::int64_t value(const Attribute& a, std::int64_t w1, std::int64_t w2) const {
        return a.value(w1, w2, shift, inverse);
    }
};

// Depth in the accumulator format to the depth buffer's Q0.16. Within the margins of RasterVertex
// the result lies in [2, 0xFFFE].
constexpr std::uint16_t depth16_of(std::int64_t z) {
    return static_cast<std::uint16_t>(z >> (kQ30 + kAttributeExtraBits - 16));
}

// Intensity in the accumulator format (Q8.30) to the nearest 0-255 level: below 255.5, so at most 255.
constexpr std::uint8_t level_of_accumulator(std::int64_t shade) {
    constexpr int kFraction = 22 + kAttributeExtraBits;
    return static_cast<std::uint8_t>((shade + (std::int64_t{1} << (kFraction - 1))) >> kFraction);
}

// The target's writer() where it has one (target.hpp), else the target itself.
template <typename Target>
constexpr decltype(auto) writer_of(Target& target) {
    if constexpr (requires { target.writer(); }) {
        return target.writer();
    } else {
        return (target);
    }
}

} // namespace detail

// Shaders: what each covered pixel that passes the depth test gets, from the triangle's
// interpolated attributes (RasterVertex::attribute[0 .. kAttributes), in the accumulator format).
// A shader has `static constexpr std::size_t kAttributes` and `void shade(Writer&, index, attributes)`.

// Constant shading: one level for the whole face.
struct FlatShader {
    static constexpr std::size_t kAttributes = 0;
    std::uint8_t level;
    template <typename Writer>
    void shade(Writer& out, std::size_t index, const std::array<std::int64_t, 0>&) const { out.put(index, level); }
};

// Gouraud shading of one channel: attribute 0 is the intensity, Q8.22 at the corners.
struct GouraudShader {
    static constexpr std::size_t kAttributes = 1;
    template <typename Writer>
    void shade(Writer& out, std::size_t index, const std::array<std::int64_t, 1>& a) const {
        out.put(index, detail::level_of_accumulator(a[0]));
    }
};

// Gouraud shading of three channels: attributes 0-2 are the R, G, B intensities, Q8.22.
struct GouraudRgbShader {
    static constexpr std::size_t kAttributes = 3;
    template <typename Writer>
    void shade(Writer& out, std::size_t index, const std::array<std::int64_t, 3>& a) const {
        using detail::level_of_accumulator;
        out.put_color(index, {level_of_accumulator(a[0]), level_of_accumulator(a[1]), level_of_accumulator(a[2])});
    }
};

// Fills the triangle v0 v1 v2 if its signed_area2 is positive (callers orient or cull first), in
// the rows the target holds (see band.hpp): a band gets exactly the pixels of the whole frame's.
// Each pixel passes the target's depth test first; then `shader` colours it from the attributes
// interpolated linearly on the screen (6.4's shading).
template <typename Shader, typename Target>
void fill_triangle(Target& target, const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2,
                   const Shader& shader) {
    using namespace detail;
    constexpr std::size_t kCount = Shader::kAttributes;
    static_assert(kCount <= kMaxRasterAttributes);
    const std::int64_t area2 = signed_area2(v0, v1, v2);
    if (area2 <= 0) return;

    const RowRange rows = rows_held(target);
    const auto min3 = [](std::int64_t a, std::int64_t b, std::int64_t c) { return a < b ? (a < c ? a : c) : (b < c ? b : c); };
    const auto max3 = [](std::int64_t a, std::int64_t b, std::int64_t c) { return a > b ? (a > c ? a : c) : (b > c ? b : c); };
    std::int64_t x_begin = first_pixel(min3(v0.x_q8, v1.x_q8, v2.x_q8));
    std::int64_t x_end = first_pixel(max3(v0.x_q8, v1.x_q8, v2.x_q8) + 1);
    std::int64_t y_begin = first_pixel(min3(v0.y_q8, v1.y_q8, v2.y_q8));
    std::int64_t y_end = first_pixel(max3(v0.y_q8, v1.y_q8, v2.y_q8) + 1);
    // Small triangles (a box of at most kSmallBoxPixels pixel centres, the common case in dense
    // meshes) test every centre of the box and evaluate the attributes exactly where one is inside:
    // cheaper than setting up the rows' DDAs and gradients. Decided on the unclipped box, so that a
    // band takes the same path as the whole frame.
    const bool small = (x_end - x_begin) * (y_end - y_begin) <= kSmallBoxPixels;
    if (x_begin < 0) x_begin = 0;
    if (y_begin < rows.begin) y_begin = rows.begin;
    if (x_end > target.width) x_end = target.width;
    if (y_end > rows.end) y_end = rows.end;
    if (x_begin >= x_end || y_begin >= y_end) return;

    const Edge e0 = make_edge(v1, v2);  // w0: weight of v0
    const Edge e1 = make_edge(v2, v0);  // w1: weight of v1
    const Edge e2 = make_edge(v0, v1);  // w2: weight of v2
    if (small) {
        const ExactAttributes exact(area2);
        auto&& out = writer_of(target);
        const auto exact_attribute = [&](std::int32_t a0, std::int32_t a1, std::int32_t a2) {
            return Attribute{std::int64_t{a0} << kAttributeExtraBits, a1 - a0, a2 - a0, 0, 0};
        };
        const Attribute depth = exact_attribute(v0.depth_q30, v1.depth_q30, v2.depth_q30);
        std::array<Attribute, kCount> attributes;
        for (std::size_t k = 0; k < kCount; ++k) {
            attributes[k] = exact_attribute(v0.attribute[k], v1.attribute[k], v2.attribute[k]);
        }
        std::int64_t w0_row = at(e0, x_begin, y_begin), w1_row = at(e1, x_begin, y_begin), w2_row = at(e2, x_begin, y_begin);
        std::size_t row_index = static_cast<std::size_t>((y_begin - rows.begin) * target.width);
        for (std::int64_t y = y_begin; y < y_end; ++y, row_index += static_cast<std::size_t>(target.width),
                          w0_row += e0.step_y, w1_row += e1.step_y, w2_row += e2.step_y) {
            std::int64_t w0 = w0_row, w1 = w1_row, w2 = w2_row;
            for (std::int64_t x = x_begin; x < x_end; ++x, w0 += e0.step_x, w1 += e1.step_x, w2 += e2.step_x) {
                if ((w0 | w1 | w2) < 0) continue;
                const std::size_t index = row_index + static_cast<std::size_t>(x);
                if (!out.depth_closer(index, depth16_of(exact.value(depth, w1, w2)))) continue;
                std::array<std::int64_t, kCount> values;
                for (std::size_t k = 0; k < kCount; ++k) values[k] = exact.value(attributes[k], w1, w2);
                shader.shade(out, index, values);
            }
        }
        return;
    }
    const Reciprocal inverse_area = reciprocal(static_cast<std::uint64_t>(area2));
    const Attribute depth = Attribute::make(v0.depth_q30, v1.depth_q30, v2.depth_q30, e1, e2, inverse_area);
    std::array<Attribute, kCount> attributes;
    bool stepping = depth.steppable();
    for (std::size_t k = 0; k < kCount; ++k) {
        attributes[k] = Attribute::make(v0.attribute[k], v1.attribute[k], v2.attribute[k], e1, e2, inverse_area);
        stepping = stepping && attributes[k].steppable();
    }

    // A horizontal edge (at most one) lies at the top or the bottom of the bounding box, so it can
    // only exclude the box's first or last row.
    for (const Edge* e : {&e0, &e1, &e2}) {
        if (e->step_x != 0) continue;
        if (at(*e, 0, y_begin) < 0) ++y_begin;
        if (at(*e, 0, y_end - 1) < 0) --y_end;
    }

    // Each row's span is [left, right). The corners by height: the long edge, from the top corner
    // to the bottom one, bounds every row on its side; on the other side the upper short edge bounds
    // the rows above the middle corner and the lower one those below, and a row level with the
    // middle corner takes both. (Inside a convex polygon's horizontal strip between two corners only
    // the two edges crossing the strip can exclude a point, so this is the three-edge test.)
    const std::int32_t corner_y[3] = {v0.y_q8, v1.y_q8, v2.y_q8};
    const Edge* const opposite[3] = {&e0, &e1, &e2};
    int top = 0, bottom = 0;
    for (int k = 1; k < 3; ++k) {
        if (corner_y[k] < corner_y[top]) top = k;
        if (corner_y[k] >= corner_y[bottom]) bottom = k;
    }
    const int middle = 3 - top - bottom;
    const Edge& long_edge = *opposite[middle];
    const Edge& upper_edge = *opposite[bottom];
    const Edge& lower_edge = *opposite[top];
    const bool long_on_left = long_edge.step_x > 0;
    const std::int64_t split = first_pixel(corner_y[middle]);  // first row at or below the middle corner
    const bool level_row = split * (1 << kSubpixelBits) + (1 << (kSubpixelBits - 1)) == corner_y[middle];

    auto&& out = writer_of(target);
    // The attributes at the left end of each row (x_begin): carried down the rows by the gradients,
    // or, for slivers, nothing: their rows are evaluated exactly at the span's first pixel.
    std::int64_t z_row = stepping ? depth.at_pixel(x_begin, y_begin, v0.x_q8, v0.y_q8) : 0;
    std::array<std::int64_t, kCount> rows_start;
    for (std::size_t k = 0; k < kCount; ++k) rows_start[k] = stepping ? attributes[k].at_pixel(x_begin, y_begin, v0.x_q8, v0.y_q8) : 0;
    const ExactAttributes exact = stepping ? ExactAttributes{} : ExactAttributes(area2);
    const auto fill_row = [&](std::int64_t y, std::size_t row_index, std::int64_t left, std::int64_t right) __attribute__((always_inline)) {
        if (left < x_begin) left = x_begin;
        if (right > x_end) right = x_end;
        if (left < right) {
            std::int64_t z;
            std::array<std::int64_t, kCount> values;
            if (stepping) {
                z = z_row + depth.step_x * (left - x_begin);
                for (std::size_t k = 0; k < kCount; ++k) values[k] = rows_start[k] + attributes[k].step_x * (left - x_begin);
            } else {  // a sliver: exactly, from the weights
                const std::int64_t w1 = at(e1, left, y), w2 = at(e2, left, y);
                z = exact.value(depth, w1, w2);
                for (std::size_t k = 0; k < kCount; ++k) values[k] = exact.value(attributes[k], w1, w2);
            }
            const std::size_t end = row_index + static_cast<std::size_t>(right);
            for (std::size_t index = row_index + static_cast<std::size_t>(left); index < end; ++index) {
                if (out.depth_closer(index, depth16_of(z))) shader.shade(out, index, values);
                z += depth.step_x;
                for (std::size_t k = 0; k < kCount; ++k) values[k] += attributes[k].step_x;
            }
        }
        z_row += depth.step_y;
        for (std::size_t k = 0; k < kCount; ++k) rows_start[k] += attributes[k].step_y;
    };
    // Bounds: a left edge admits x >= -quotient, a right edge x < quotient + 1.
    const auto left_bound = [](const EdgeCrossing& c) { return -c.quotient; };
    const auto right_bound = [](const EdgeCrossing& c) { return c.quotient + 1; };

    std::int64_t y = y_begin;
    std::size_t row_index = static_cast<std::size_t>((y_begin - rows.begin) * target.width);
    EdgeCrossing along = EdgeCrossing::make(long_edge, y);
    const std::int64_t upper_end = split < y_end ? split : y_end;
    if (y < upper_end) {
        EdgeCrossing upper = EdgeCrossing::make(upper_edge, y);
        for (; y < upper_end; ++y, row_index += static_cast<std::size_t>(target.width)) {
            fill_row(y, row_index, long_on_left ? left_bound(along) : left_bound(upper),
                     long_on_left ? right_bound(upper) : right_bound(along));
            along.next_row(), upper.next_row();
        }
        if (level_row && y == split && y < y_end) {
            // Level with the middle corner: the upper edge ends here, the lower one begins.
            const EdgeCrossing lower = EdgeCrossing::make(lower_edge, y);
            const auto tighter_left = [&](const EdgeCrossing& a, const EdgeCrossing& b) {
                return left_bound(a) > left_bound(b) ? left_bound(a) : left_bound(b);
            };
            const auto tighter_right = [&](const EdgeCrossing& a, const EdgeCrossing& b) {
                return right_bound(a) < right_bound(b) ? right_bound(a) : right_bound(b);
            };
            // A horizontal short edge has no crossing; it was applied to the bounding box above.
            const bool upper_sloped = upper_edge.step_x != 0, lower_sloped = lower_edge.step_x != 0;
            std::int64_t left = 0, right = 0;
            if (long_on_left) {
                left = left_bound(along);
                right = upper_sloped && lower_sloped ? tighter_right(upper, lower) : right_bound(upper_sloped ? upper : lower);
            } else {
                right = right_bound(along);
                left = upper_sloped && lower_sloped ? tighter_left(upper, lower) : left_bound(upper_sloped ? upper : lower);
            }
            fill_row(y, row_index, left, right);
            along.next_row();
            ++y, row_index += static_cast<std::size_t>(target.width);
        }
    }
    if (y < y_end && lower_edge.step_x != 0) {
        EdgeCrossing lower = EdgeCrossing::make(lower_edge, y);
        for (; y < y_end; ++y, row_index += static_cast<std::size_t>(target.width)) {
            fill_row(y, row_index, long_on_left ? left_bound(along) : left_bound(lower),
                     long_on_left ? right_bound(lower) : right_bound(along));
            along.next_row(), lower.next_row();
        }
    }
}

} // namespace fxr
