// Triangle filling with integer edge functions and the top-left rule.
//
// Screen coordinates are 24.8 (1/256 pixel), y down; pixel (x, y) covers [x, x+1) x [y, y+1) and is
// sampled at its centre (256x + 128, 256y + 128). Inputs come from project(), so every coordinate
// lies within the guard band (|c| < 2^22 in 24.8, differences < 2^23): edge-function values stay
// below 2^47 and their per-pixel steps below 2^31, in int64.
//
// Three paths by the triangle's bounding box, decided on the unclipped box (a band takes the same
// path as the whole frame):
// - small (at most kSmallBoxPixels pixel centres, for shaders of fewer than three attributes or
//   where the medium path does not apply): each centre of the box tested by the three edge
//   functions, the attributes evaluated exactly where one passes;
// - medium (at most kMediumBoxSide pixels each way, inside the frame's columns; most triangles of a
//   dense mesh): everything in 32-bit words. Per triangle one reciprocal of the area, each
//   attribute a plane of two 32-bit gradients anchored at a pixel of the frame; per row the span's
//   ends, one division each where the CPU divides in one instruction (else a DDA);
// - large: per triangle three edge functions, where each crosses the first row (one division each,
//   exact and library-free on 32-bit CPUs), the reciprocal of the area and the attributes'
//   gradients in 64 bits, each attribute then a 32-bit plane anchored at a pixel of the frame
//   (SteppedPlane); per row the span's ends carried down the rows by DDAs.
// Every path covers exactly the pixels whose centres pass all three edge functions. Per pixel: the
// depth test and the write, the attributes stepped by one 32-bit addition each.
#pragma once

#include <array>
#include <cstdint>
#include <initializer_list>

#include <fxr/config.hpp>
#include <fxr/target.hpp>
#include <fxr/detail/writer.hpp>
#include <fxr/color.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include <fxr/detail/wide_multiply.hpp>

FXR_BEGIN_NAMESPACE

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

// signed_area2 in 32-bit words, for CPUs without a wide multiply (M0+): a triangle whose corner
// offsets lie in [-2^15, 2^15) (128 pixels: most faces) takes two 32-bit products, whose
// difference is below 2^31 in magnitude; the others mul_wide_words'. The same value as the 64-bit
// form.
template <typename Point>
constexpr std::int64_t signed_area2_words(const Point& a, const Point& b, const Point& c) {
    const std::int32_t x1 = b.x_q8 - a.x_q8, y1 = b.y_q8 - a.y_q8, x2 = c.x_q8 - a.x_q8, y2 = c.y_q8 - a.y_q8;
    const auto biased = [](std::int32_t v) { return static_cast<std::uint32_t>(v) + 0x8000u; };
    if (((biased(x1) | biased(y1) | biased(x2) | biased(y2)) >> 16) == 0) return x2 * y1 - y2 * x1;
    return mul_wide_words(x2, y1) - mul_wide_words(y2, x1);
}

// Twice the signed area, in 2^-16 pixel^2: positive when the corners run counter-clockwise as
// the viewer sees them (y down on the screen), which is the orientation of a front face (6.3).
// For any points with 24.8 members x_q8, y_q8 (RasterVertex, ScreenVertex).
template <typename Point>
constexpr std::int64_t signed_area2(const Point& a, const Point& b, const Point& c) {
    if (!kNativeWideMultiply) return signed_area2_words(a, b, c);
    return mul_wide(c.x_q8 - a.x_q8, b.y_q8 - a.y_q8) - mul_wide(c.y_q8 - a.y_q8, b.x_q8 - a.x_q8);
}

namespace detail {

// E(p) = (p.x - a.x)(b.y - a.y) - (p.y - a.y)(b.x - a.x) for the edge a -> b: positive inside a
// triangle of positive signed_area2, zero on the edge.
// Top-left rule: a pixel centre exactly on an edge belongs to the triangle only if the edge is a
// left edge (going down, dy > 0, for this orientation) or a top edge (horizontal, going left).
// Triangles that share an edge see it with opposite directions, so exactly one of them owns it.
constexpr bool is_top_left(std::int32_t dx, std::int32_t dy) { return dy > 0 || (dy == 0 && dx < 0); }

// E at the centre of pixel (x, y), minus 1 unless the edge is top or left, so that a centre belongs
// to the triangle where every edge's value is >= 0. Pixels within the guard band: the factors are
// below 2^23, the value below 2^47; two 32 x 32 -> 64-bit products.
constexpr std::int64_t edge_at(const RasterVertex& a, const RasterVertex& b, std::int32_t x, std::int32_t y) {
    const std::int32_t dx = b.x_q8 - a.x_q8, dy = b.y_q8 - a.y_q8;
    constexpr std::int32_t kCentre = 1 << (kSubpixelBits - 1);
    const std::int64_t e = mul_wide(x * (1 << kSubpixelBits) + kCentre - a.x_q8, dy) -
                           mul_wide(y * (1 << kSubpixelBits) + kCentre - a.y_q8, dx);
    return is_top_left(dx, dy) ? e : e - 1;
}

// How E changes from one pixel to the next: 256 dy in x, -256 dx in y (below 2^31).
struct EdgeSteps {
    std::int32_t step_x, step_y;
};
constexpr EdgeSteps edge_steps(const RasterVertex& a, const RasterVertex& b) {
    return {(b.y_q8 - a.y_q8) * (1 << kSubpixelBits), (a.x_q8 - b.x_q8) * (1 << kSubpixelBits)};
}

// First pixel whose centre is at or right of / below `q8`: ceil((q8 - 128) / 256).
constexpr std::int32_t first_pixel(std::int32_t q8) {
    const std::int32_t v = q8 - (1 << (kSubpixelBits - 1)) + (1 << kSubpixelBits) - 1;
    return v >> kSubpixelBits;  // arithmetic shift: floor division
}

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
    [[gnu::always_inline]] static constexpr EdgeCrossing make(const RasterVertex& a, const RasterVertex& b, std::int32_t y) {
        const std::int32_t dx = b.x_q8 - a.x_q8, dy = b.y_q8 - a.y_q8;  // |.| < 2^23
        const std::int32_t near_x = a.x_q8 >> kSubpixelBits;  // its centre within 128 of a.x
        const std::uint32_t abs_dx = abs_u32(dx), abs_dy = abs_u32(dy);
        const std::uint32_t den = abs_dy << kSubpixelBits;  // < 2^31
        std::int32_t quotient;
        std::uint32_t remainder;
        if ((abs_dx | abs_dy) < (1u << 15)) {
            constexpr std::int32_t kCentre = 1 << (kSubpixelBits - 1);
            const std::int32_t e = (near_x * (1 << kSubpixelBits) + kCentre - a.x_q8) * dy - (y * (1 << kSubpixelBits) + kCentre - a.y_q8) * dx;
            const std::int32_t n = is_top_left(dx, dy) ? e : e - 1, d = static_cast<std::int32_t>(den);
            std::int32_t q = n / d, r = n % d;
            if (r < 0) --q, r += d;  // towards minus infinity
            quotient = q;
            remainder = static_cast<std::uint32_t>(r);
        } else {
            const FloorDivision first = floor_divmod(edge_at(a, b, near_x, y), den);  // |N| < 2^47
            quotient = static_cast<std::int32_t>(first.quotient);
            remainder = static_cast<std::uint32_t>(first.remainder);
        }
        quotient = dy > 0 ? quotient - near_x : quotient + near_x;  // step_x = 256 dy
        // step_y / den = -dx / |dy|: a 32-bit division; the remainder times 256.
        const std::int32_t minus_dx = -dx, signed_abs_dy = static_cast<std::int32_t>(abs_dy);
        std::int32_t row_quotient = minus_dx / signed_abs_dy, row_remainder = minus_dx % signed_abs_dy;
        if (row_remainder < 0) --row_quotient, row_remainder += signed_abs_dy;  // towards minus infinity
        return {quotient, remainder, den, row_quotient, static_cast<std::uint32_t>(row_remainder) << kSubpixelBits};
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

// The accumulator format of a triangle's gradients: the Q30 attribute (depth Q0.30, intensity
// Q8.22) times 2^8, so that a gradient rounded to 2^-38 moves a value by less than 2^-14 of the
// attribute's unit across the guard band. Pixels get their values in 32 bits (SteppedPlane).
inline constexpr int kAttributeExtraBits = 8;

// An attribute interpolated linearly over the triangle (6.4's shading, the depth):
//   a(p) = a0 + (w1 (a1 - a0) + w2 (a2 - a0)) / area2
// with w1, w2 the edge functions opposite v1 and v2 (w1, w2 >= 0, w1 + w2 <= area2 inside). Its
// gradients are formed once; where they are moderate the pixels' values are stepped from them
// (SteppedPlane), else (slivers) evaluated exactly at each row's first pixel.
struct Attribute {
    std::int32_t a0;      // the value at corner 0, Q30
    std::int64_t delta1;  // a1 - a0, Q30, |.| <= 2^30
    std::int64_t delta2;  // a2 - a0
    std::int64_t step_x;  // per-pixel gradients in the accumulator format, saturated at 2^62
    std::int64_t step_y;

    // e1, e2: the steps of the edges opposite v1 and v2 (v2 -> v0, v0 -> v1).
    [[gnu::always_inline]] static constexpr Attribute make(std::int32_t a0, std::int32_t a1, std::int32_t a2, EdgeSteps e1,
                                                           EdgeSteps e2, Reciprocal inverse_area) {
        const std::int32_t d1 = a1 - a0, d2 = a2 - a0;
        // |step| < 2^31 and |d| <= 2^30: the sums stay below 2^62.
        const int shift = inverse_area.shift - kAttributeExtraBits;
        return {a0, d1, d2, mul_shift(mul_wide(e1.step_x, d1) + mul_wide(e2.step_x, d2), inverse_area.mantissa, shift),
                mul_shift(mul_wide(e1.step_y, d1) + mul_wide(e2.step_y, d2), inverse_area.mantissa, shift)};
    }

    // Gradients below 2^39 acc units (two whole ranges) per pixel: extrapolating from a corner
    // across the guard band (offsets below 2^23 in 24.8) stays below 2^62, and the gradients in
    // the attribute's own format fit 32 bits. Steeper ones belong to slivers less than half a pixel
    // thick, which are evaluated exactly in every row instead.
    constexpr bool steppable() const {
        constexpr std::int64_t kMaxStep = std::int64_t{1} << 39;
        const auto small = [](std::int64_t v) { return static_cast<std::uint64_t>(v + kMaxStep) < 2 * kMaxStep; };
        return small(step_x) && small(step_y);
    }

    // The plane's value at the centre of pixel (x, y) in the accumulator format, extrapolated from
    // corner 0 at (x0, y0) (24.8) by the gradients; for steppable attributes.
    constexpr std::int64_t at_pixel(std::int32_t x, std::int32_t y, std::int32_t x0_q8, std::int32_t y0_q8) const {
        const std::int32_t half = 1 << (kSubpixelBits - 1);
        const std::int32_t dx_q8 = x * (1 << kSubpixelBits) + half - x0_q8;  // |.| < 2^23
        const std::int32_t dy_q8 = y * (1 << kSubpixelBits) + half - y0_q8;
        return (std::int64_t{a0} << kAttributeExtraBits) +
               ((mul_64_by_32(step_x, dx_q8) + mul_64_by_32(step_y, dy_q8) + (1 << (kSubpixelBits - 1))) >> kSubpixelBits);
    }
};

// The formats pixels get their values in. The depth: Q0.32 (2^32 the far plane), whose upper half
// is the depth buffer's Q0.16. A shader's attributes: 32-bit values of their formats
// (RasterVertex::attribute), or, for a shader that declares kWideValues (the perspective
// correction: its a w keeps fewer bits the smaller w is), 64-bit ones with kAttributeExtraBits more.
inline constexpr int kDepthExtraBits = 2;
constexpr std::uint16_t depth16_of_q32(std::uint32_t z) { return static_cast<std::uint16_t>(z >> 16); }

template <typename Shader>
constexpr bool wants_wide_values() {
    if constexpr (requires { Shader::kWideValues; }) {
        return Shader::kWideValues;
    } else {
        return false;
    }
}
template <bool kWide>
struct ValueFormat {
    using Value = std::int32_t;
    using Word = std::uint32_t;  // the arithmetic, modulo 2^32
    static constexpr int kExtraBits = 0;
};
template <>
struct ValueFormat<true> {
    using Value = std::int64_t;
    using Word = std::uint64_t;
    static constexpr int kExtraBits = kAttributeExtraBits;
};

// A value or gradient of the accumulator format in a pixel format of `extra_bits` (at most
// kAttributeExtraBits) beyond Q30, rounded, modulo the word (a sliver's steep gradient only steps
// spans of one pixel).
template <typename Word>
constexpr Word in_pixel_format(std::int64_t step, int extra_bits) {
    const std::int64_t v = extra_bits == kAttributeExtraBits ? step : shift_round_bounded(step, kAttributeExtraBits - extra_bits);
    return static_cast<Word>(static_cast<std::uint64_t>(v));
}

// A frame pixel that anchors a triangle's stepped planes: its bounding box's first pixel clamped to
// the frame, the same in every band.
struct Pixel {
    std::int32_t x, y;
};

// A steppable attribute's pixel values as the lattice function
//   v(x, y) = at_origin + step_x x + step_y y  (modulo 2^32, or 2^64 for Word = uint64_t)
// that takes the plane's value (rounded) at the reference pixel, with the gradients rounded to the
// pixel format. A pixel of the frame lies less than width + height <= 2^13 pixels from the
// reference, so v is off the plane by less than 2^12 + 1 units of the format: far inside the
// margins (RasterVertex, kDepthMarginQ30), so at every pixel the triangle covers the true v fits
// the format and the modular sum is that value, however far pixel 0 extrapolates. The same in
// every band: the lattice is carried down the rows and along each span exactly.
template <typename Word>
struct SteppedPlane {
    Word at_origin, step_x, step_y;

    [[gnu::always_inline]] static constexpr SteppedPlane make(const Attribute& a, int extra_bits, Pixel reference,
                                                               std::int32_t x0_q8, std::int32_t y0_q8) {
        const Word step_x = in_pixel_format<Word>(a.step_x, extra_bits), step_y = in_pixel_format<Word>(a.step_y, extra_bits);
        const Word at_reference = in_pixel_format<Word>(a.at_pixel(reference.x, reference.y, x0_q8, y0_q8), extra_bits);
        return {static_cast<Word>(at_reference - step_x * static_cast<Word>(reference.x) - step_y * static_cast<Word>(reference.y)),
                step_x, step_y};
    }
    // A span's steps only: a sliver's first pixels are evaluated exactly.
    static constexpr SteppedPlane along_x(const Attribute& a, int extra_bits) { return {0, in_pixel_format<Word>(a.step_x, extra_bits), 0}; }
    constexpr Word at_row(std::int32_t y) const { return static_cast<Word>(at_origin + step_y * static_cast<Word>(y)); }
};

// What the exact evaluation of an attribute needs: Attribute's a0, delta1 and delta2.
struct ExactPlane {
    std::int32_t a0;
    std::int64_t delta1, delta2;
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
    // For area2 below 2^31 (small triangles): no scaling.
    static constexpr ExactAttributes below_2_31(std::int64_t area2) {
        ExactAttributes exact;
        exact.inverse = reciprocal(static_cast<std::uint64_t>(area2));
        return exact;
    }
    // The value of plane `a` (Attribute or ExactPlane) at a pixel of weights w1, w2 (inside the
    // triangle), in the format of kExtraBits beyond Q30 (at most kAttributeExtraBits): inverse is
    // the reciprocal of area2 >> shift, which is below 2^31, so the products stay below 2^61.
    template <int kExtraBits, typename Plane>
    constexpr std::int64_t value(const Plane& a, std::int64_t w1, std::int64_t w2) const {
        const std::int64_t numerator = (w1 >> shift) * a.delta1 + (w2 >> shift) * a.delta2;
        return (std::int64_t{a.a0} << kExtraBits) + mul_shift(numerator, inverse.mantissa, inverse.shift - kExtraBits);
    }
};

// Depth in the accumulator format to the depth buffer's Q0.16. Within the margins of RasterVertex
// the result lies in [2, 0xFFFE].
constexpr int kDepth16Shift = kQ30 + kAttributeExtraBits - 16;
constexpr std::uint16_t depth16_of(std::int64_t z) { return static_cast<std::uint16_t>(z >> kDepth16Shift); }

// An intensity, Q8.22, to the nearest 0-255 level: below 255.5, so at most 255.
constexpr std::uint8_t level_of_q22(std::int32_t intensity) {
    const std::uint32_t level = static_cast<std::uint32_t>(intensity + (1 << 21)) >> 22;
    if (level > 255) __builtin_unreachable();
    return static_cast<std::uint8_t>(level);
}

} // namespace detail

// Shaders: what each covered pixel that passes the depth test gets, from the triangle's
// interpolated attributes (RasterVertex::attribute[0 .. kAttributes), in their formats there, as
// int32; a shader with `static constexpr bool kWideValues = true` gets int64 values with
// kAttributeExtraBits more).
// A shader has `static constexpr std::size_t kAttributes` and `void shade(Writer&, index, attributes)`,
// and may have bind(Writer&): an object whose shade(index, attributes) does the same with what it
// writes prepared once per triangle.

// Constant shading: one level for the whole face.
struct FlatShader {
    static constexpr std::size_t kAttributes = 0;
    std::uint8_t level;
    template <typename Writer>
    void shade(Writer& out, std::size_t index, const std::array<std::int32_t, 0>&) const { out.put(index, level); }
    template <typename Writer>
    auto bind(Writer& out) const {
        struct Painter {
            decltype(pen_of(out, std::uint8_t{})) pen;  // the level's colour, looked up once
            void shade(std::size_t index, const std::array<std::int32_t, 0>&) const { pen.put(index); }
        };
        return Painter{pen_of(out, level)};
    }
};

// Gouraud shading of one channel: attribute 0 is the intensity, Q8.22 at the corners.
struct GouraudShader {
    static constexpr std::size_t kAttributes = 1;
    template <typename Writer>
    void shade(Writer& out, std::size_t index, const std::array<std::int32_t, 1>& a) const {
        out.put(index, detail::level_of_q22(a[0]));
    }
};

// Gouraud shading of three channels: attributes 0-2 are the R, G, B intensities, Q8.22.
struct GouraudRgbShader {
    static constexpr std::size_t kAttributes = 3;
    template <typename Writer>
    void shade(Writer& out, std::size_t index, const std::array<std::int32_t, 3>& a) const {
        using detail::level_of_q22;
        out.put_color(index, {level_of_q22(a[0]), level_of_q22(a[1]), level_of_q22(a[2])});
    }
};

namespace detail {

// `shader` bound to `out` for one triangle: its bind() where it has one, else a forwarder.
template <typename Shader, typename Out>
struct BoundShader {
    const Shader& shader;
    Out& out;
    template <typename Values>
    void shade(std::size_t index, const Values& values) const { shader.shade(out, index, values); }
};
template <typename Shader, typename Out>
constexpr auto bind_shader(const Shader& shader, Out& out) {
    if constexpr (requires { shader.bind(out); }) {
        return shader.bind(out);
    } else {
        return BoundShader<Shader, Out>{shader, out};
    }
}

// The pixels a triangle may cover: [x_begin, x_end) x [y_begin, y_end), within the target.
struct PixelBox {
    std::int32_t x_begin, x_end, y_begin, y_end;
};

// An edge function over a small triangle's box, in 32 bits: its value at the centre of the box's
// first pixel and its steps. A small box is at most kSmallBoxPixels pixels wide or high, so the
// triangle's corners lie within 17 * 256 < 2^13 of each centre of the box in 24.8 and the edge's
// extent is below that too: |E| < 2 * 2^13 * 2^13 = 2^27 over the box (the same value as Edge's,
// exactly), and the area below 2^27.
struct SmallEdge {
    std::int32_t at_box, step_x, step_y;
};
constexpr SmallEdge small_edge(const RasterVertex& a, const RasterVertex& b, std::int32_t x_q8, std::int32_t y_q8) {
    const std::int32_t dx = b.x_q8 - a.x_q8, dy = b.y_q8 - a.y_q8;
    const std::int32_t e = (x_q8 - a.x_q8) * dy - (y_q8 - a.y_q8) * dx;
    return {is_top_left(dx, dy) ? e : e - 1, dy * (1 << kSubpixelBits), -dx * (1 << kSubpixelBits)};
}

// Small triangles (a box of at most kSmallBoxPixels pixel centres, the common case in dense
// meshes) test every centre of the box and evaluate the attributes exactly where one is inside:
// cheaper than setting up the rows' DDAs and gradients.
template <typename Shader, typename Target>
void fill_small_triangle(Target& target, const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2,
                         const Shader& shader, std::int64_t area2, const PixelBox& box, int first_row) {
    constexpr std::size_t kCount = Shader::kAttributes;
    using Format = ValueFormat<wants_wide_values<Shader>()>;
    const std::int32_t x_q8 = static_cast<std::int32_t>(box.x_begin) * (1 << kSubpixelBits) + (1 << (kSubpixelBits - 1));
    const std::int32_t y_q8 = static_cast<std::int32_t>(box.y_begin) * (1 << kSubpixelBits) + (1 << (kSubpixelBits - 1));
    const SmallEdge e0 = small_edge(v1, v2, x_q8, y_q8);  // w0: weight of v0
    const SmallEdge e1 = small_edge(v2, v0, x_q8, y_q8);  // w1: weight of v1
    const SmallEdge e2 = small_edge(v0, v1, x_q8, y_q8);  // w2: weight of v2
    const ExactAttributes exact = ExactAttributes::below_2_31(area2);
    auto&& out = writer_of(target);
    const auto paint = bind_shader(shader, out);
    const auto exact_attribute = [&](std::int32_t a0, std::int32_t a1, std::int32_t a2) {
        return ExactPlane{a0, a1 - a0, a2 - a0};
    };
    const ExactPlane depth = exact_attribute(v0.depth_q30, v1.depth_q30, v2.depth_q30);
    std::array<ExactPlane, kCount> attributes;
    for (std::size_t k = 0; k < kCount; ++k) {
        attributes[k] = exact_attribute(v0.attribute[k], v1.attribute[k], v2.attribute[k]);
    }
    std::int32_t w0_row = e0.at_box, w1_row = e1.at_box, w2_row = e2.at_box;
    std::size_t row_index = static_cast<std::size_t>((box.y_begin - first_row) * target.width);
    for (std::int32_t y = box.y_begin; y < box.y_end; ++y, row_index += static_cast<std::size_t>(target.width),
                      w0_row += e0.step_y, w1_row += e1.step_y, w2_row += e2.step_y) {
        std::int32_t w0 = w0_row, w1 = w1_row, w2 = w2_row;
        // A row's covered centres are one run (each edge function is linear along it): the centres
        // before it are skipped by the three edge functions alone, the loop over the run evaluates
        // the attributes (stepped there by the compiler, not through the misses), the rest of the
        // row is outside.
        std::int32_t x = box.x_begin;
        for (; x < box.x_end && (w0 | w1 | w2) < 0; ++x) w0 += e0.step_x, w1 += e1.step_x, w2 += e2.step_x;
        for (; x < box.x_end && (w0 | w1 | w2) >= 0; ++x, w0 += e0.step_x, w1 += e1.step_x, w2 += e2.step_x) {
            const std::size_t index = row_index + static_cast<std::size_t>(x);
            if (!out.depth_closer(index, depth16_of(exact.value<kAttributeExtraBits>(depth, w1, w2)))) continue;
            std::array<typename Format::Value, kCount> values;
            for (std::size_t k = 0; k < kCount; ++k) {
                values[k] = static_cast<typename Format::Value>(exact.value<Format::kExtraBits>(attributes[k], w1, w2));
            }
            paint.shade(index, values);
        }
    }
}

// The interpolated values over a triangle: depth and the shader's attributes.
template <std::size_t kCount>
struct Planes {
    Attribute depth;
    std::array<Attribute, kCount> attributes;
};

// The planes as the pixels get them (SteppedPlane): anchored at the reference pixel where the
// triangle steps its attributes, else (slivers, whose rows start from exact values) the span steps.
template <typename Shader>
struct SteppedPlanes {
    using Word = typename ValueFormat<wants_wide_values<Shader>()>::Word;
    SteppedPlane<std::uint32_t> depth;
    std::array<SteppedPlane<Word>, Shader::kAttributes> attributes;

    [[gnu::always_inline]] static constexpr SteppedPlanes make(const Planes<Shader::kAttributes>& planes, bool stepping,
                                                                Pixel reference, const RasterVertex& v0) {
        constexpr int kExtraBits = ValueFormat<wants_wide_values<Shader>()>::kExtraBits;
        const auto plane = [&](const Attribute& a, int extra_bits, auto word) {
            using PlaneWord = decltype(word);
            return stepping ? SteppedPlane<PlaneWord>::make(a, extra_bits, reference, v0.x_q8, v0.y_q8)
                            : SteppedPlane<PlaneWord>::along_x(a, extra_bits);
        };
        SteppedPlanes out;
        out.depth = plane(planes.depth, kDepthExtraBits, std::uint32_t{});
        for (std::size_t k = 0; k < Shader::kAttributes; ++k) out.attributes[k] = plane(planes.attributes[k], kExtraBits, Word{});
        return out;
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
    const auto fill_row = [&](std::int32_t y, std::size_t row_index, std::int32_t left, std::int32_t right) __attribute__((always_inline)) {
        if (left < 0) left = 0;
        if (right > width) right = width;
        if (left < right) {
            std::uint32_t z;
            std::array<Word, kCount> values;
            if constexpr (kStepping) {
                z = z_row + depth.step_x * static_cast<std::uint32_t>(left);
                for (std::size_t k = 0; k < kCount; ++k) values[k] = static_cast<Word>(rows_start[k] + attributes[k].step_x * static_cast<Word>(left));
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
                for (std::size_t k = 0; k < kCount; ++k) values[k] = static_cast<Word>(values[k] + attributes[k].step_x);
            } while (++index != end);
        }
        if constexpr (kStepping) {
            z_row += depth.step_y;
            for (std::size_t k = 0; k < kCount; ++k) rows_start[k] = static_cast<Word>(rows_start[k] + attributes[k].step_y);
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
    const auto crossing = [&y](const RasterVertex& a, const RasterVertex& b) __attribute__((always_inline)) {
        return EdgeCrossing::make(a, b, y);
    };
    EdgeCrossing left{}, right{};
    if constexpr (kMiddleIsQ) {
        right = crossing(r, p);
    } else {
        left = crossing(p, q);
    }
    // Rows [y, end), end > y.
    const auto sweep = [&](std::int32_t end) __attribute__((always_inline)) {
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

// A triangle's corners from its top one: p the topmost (of two level at the top, the one whose
// edge to the other runs left, a top edge), q and r following it in the triangle's order.
struct CornersFromTop {
    const RasterVertex& p;
    const RasterVertex& q;
    const RasterVertex& r;
};
[[gnu::always_inline]] constexpr CornersFromTop corners_from_top(const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2) {
    const bool top_is_1 = v1.y_q8 < v0.y_q8 && v1.y_q8 <= v2.y_q8;
    const bool top_is_2 = !top_is_1 && v2.y_q8 < v0.y_q8 && v2.y_q8 < v1.y_q8;
    return {top_is_1 ? v1 : (top_is_2 ? v2 : v0), top_is_1 ? v2 : (top_is_2 ? v0 : v1), top_is_1 ? v0 : (top_is_2 ? v1 : v2)};
}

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
[[gnu::always_inline]] constexpr MediumBound medium_bound(std::int32_t ax, std::int32_t ay, std::int32_t bx, std::int32_t by,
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
    [[gnu::always_inline]] constexpr std::int32_t bound() const { return numerator / den; }
    constexpr void next_row() { numerator += step; }
    constexpr void skip_rows(std::int32_t rows) { numerator += rows * step; }
};
template <>
struct MediumEdgeOf<false> {
    std::int32_t quotient;        // floor(numerator / den)
    std::int32_t remainder;       // in [0, den)
    std::int32_t den;             // in [1, 2^23)
    std::int32_t row_quotient;    // floor(step / den)
    std::int32_t row_remainder;   // in [0, den)
    explicit constexpr MediumEdgeOf(MediumBound b) : den(b.den) {
        const auto floor_divmod = [d = b.den](std::int32_t n, std::int32_t& q, std::int32_t& r) {
            q = n / d, r = n % d;
            if (r < 0) --q, r += d;
        };
        floor_divmod(b.numerator, quotient, remainder);
        floor_divmod(b.step, row_quotient, row_remainder);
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
    std::int32_t c_y1, c_y2, c_x1, c_x2;  // the corners' coefficients
    int shift;                            // b + 7
    std::int32_t offset_x_q8, offset_y_q8;  // the reference pixel's centre minus p, 24.8, |.| < 2^15

    [[gnu::always_inline]] static constexpr MediumPlanes make(std::int32_t x1, std::int32_t y1, std::int32_t x2, std::int32_t y2,
                                                               std::uint32_t area2, std::int32_t offset_x_q8, std::int32_t offset_y_q8) {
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
    [[gnu::always_inline]] constexpr bool plane(std::int32_t a_p, std::int32_t a_q, std::int32_t a_r, int extra, Plane& out) const {
        const std::int32_t d1 = a_q - a_p, d2 = a_r - a_p;
        const int s = shift - extra;
        const std::int64_t step_x = (mul_wide(d2, c_y1) - mul_wide(d1, c_y2)) >> s;
        const std::int64_t step_y = (mul_wide(d1, c_x2) - mul_wide(d2, c_x1)) >> s;
        const auto sx = static_cast<std::int32_t>(step_x), sy = static_cast<std::int32_t>(step_y);
        // |offset| < 2^15 (the reference pixel is one of the box's): the products below 2^46.
        const std::int64_t moved = mul_wide_short(sx, offset_x_q8) + mul_wide_short(sy, offset_y_q8);
        out = {(static_cast<std::uint32_t>(a_p) << extra) + static_cast<std::uint32_t>((moved + (1 << (kSubpixelBits - 1))) >> kSubpixelBits),
               static_cast<std::uint32_t>(sx), static_cast<std::uint32_t>(sy)};
        return sx == step_x && sy == step_y;
    }
};

// The rows of a medium triangle p q r (as fill_rows) from the box's first row (the edges there), its
// planes' values at the box's first pixel: above the middle corner p -> q bounds the rows on the left and r -> p
// on the right, below it q -> r on its side (kMiddleIsQ: the left); the row level with the middle
// corner takes both edges that meet there.
template <bool kMiddleIsQ, typename MediumEdge, typename Paint, typename Out, std::size_t kCount>
[[gnu::always_inline]] inline void fill_medium_rows(Out& out, const Paint& paint, MediumEdge upper, MediumEdge lower, MediumEdge along,
                                                    MediumPlanes::Plane depth, std::array<MediumPlanes::Plane, kCount> attributes,
                                                    std::size_t row_index, std::size_t row_step,
                                                    std::int32_t rows_above, std::int32_t rows, bool level_row) {
    // The span [begin, end) of the current row, columns from the box's first, then the next row.
    const auto fill_row = [&](std::int32_t begin, std::int32_t end) __attribute__((always_inline)) {
        if (begin < 0) begin = 0;
        if (begin < end) {
            std::uint32_t z = depth.at_box + depth.step_x * static_cast<std::uint32_t>(begin);
            std::array<std::int32_t, kCount> values;
            for (std::size_t k = 0; k < kCount; ++k) {
                values[k] = static_cast<std::int32_t>(attributes[k].at_box + attributes[k].step_x * static_cast<std::uint32_t>(begin));
            }
            std::size_t index = row_index + static_cast<std::size_t>(begin);
            const std::size_t last = row_index + static_cast<std::size_t>(end);
            do {
                if (out.depth_closer(index, depth16_of_q32(z))) paint.shade(index, values);
                z += depth.step_x;
                for (std::size_t k = 0; k < kCount; ++k) values[k] = static_cast<std::int32_t>(static_cast<std::uint32_t>(values[k]) + attributes[k].step_x);
            } while (++index != last);
        }
        depth.at_box += depth.step_y;
        for (std::size_t k = 0; k < kCount; ++k) attributes[k].at_box += attributes[k].step_y;
        row_index += row_step;
    };
    const auto sweep = [&](MediumEdge& left, MediumEdge& right, std::int32_t count) __attribute__((always_inline)) {
        for (; count > 0; --count) {
            fill_row(left.bound(), right.bound());
            left.next_row(), right.next_row();
        }
    };
    if (rows_above > 0) {
        if constexpr (kMiddleIsQ) sweep(upper, along, rows_above); else sweep(along, upper, rows_above);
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
    if constexpr (kMiddleIsQ) sweep(lower, along, rows); else sweep(along, lower, rows);
}

// Fills a medium triangle (see kMediumBoxSide) in the box's rows, if its planes' gradients fit 32
// bits; else returns false (a sliver: fill_large_triangle evaluates it exactly). kDivide: the bounds
// by division (MediumEdgeOf); tests choose, the frame is the same.
template <bool kDivide = kNativeDivision32, typename Shader, typename Target>
[[gnu::always_inline]] inline bool fill_medium_triangle(Target& target, const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2,
                                                        const Shader& shader, std::uint32_t area2, PixelBox box, Pixel reference,
                                                        int first_row) {
    constexpr std::size_t kCount = Shader::kAttributes;
    const auto [p, q, r] = corners_from_top(v0, v1, v2);
    const std::int32_t px = p.x_q8, py = p.y_q8, qx = q.x_q8, qy = q.y_q8, rx = r.x_q8, ry = r.y_q8;

    // The planes from the reference pixel (the same in every band), moved to the box's first pixel.
    constexpr std::int32_t kCentre = 1 << (kSubpixelBits - 1);
    const MediumPlanes planes = MediumPlanes::make(qx - px, qy - py, rx - px, ry - py, area2, reference.x * (1 << kSubpixelBits) + kCentre - px,
                                                   reference.y * (1 << kSubpixelBits) + kCentre - py);
    MediumPlanes::Plane depth;
    std::array<MediumPlanes::Plane, kCount> attributes;
    bool fits = planes.plane(p.depth_q30, q.depth_q30, r.depth_q30, kDepthExtraBits, depth);
    for (std::size_t k = 0; k < kCount; ++k) fits &= planes.plane(p.attribute[k], q.attribute[k], r.attribute[k], 0, attributes[k]);
    if (!fits) return false;
    const auto to_box = [&](MediumPlanes::Plane& a) {
        a.at_box += a.step_x * static_cast<std::uint32_t>(box.x_begin - reference.x) + a.step_y * static_cast<std::uint32_t>(box.y_begin - reference.y);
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
    const MediumEdge pq(medium_bound<true>(px, py, qx, qy, x_q8, y_q8)), rp(medium_bound<false>(rx, ry, px, py, x_q8, y_q8));
    if (middle_is_q) {
        fill_medium_rows<true>(out, paint, pq, MediumEdge(medium_bound<true>(qx, qy, rx, ry, x_q8, y_q8)), rp, depth, attributes,
                               row_index, row_step, rows_above, rows, level_row);
    } else {
        fill_medium_rows<false>(out, paint, rp, MediumEdge(medium_bound<false>(qx, qy, rx, ry, x_q8, y_q8)), pq, depth, attributes,
                                row_index, row_step, rows_above, rows, level_row);
    }
    return true;
}

// Triangles larger than the small ones: spans bounded by the edges' crossings, attributes stepped.
template <typename Shader, typename Target>
[[gnu::always_inline]] inline void fill_large_triangle(Target& target, const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2,
                         const Shader& shader, std::int64_t area2, PixelBox box, Pixel reference, int first_row) {
    constexpr std::size_t kCount = Shader::kAttributes;
    const auto [p, q, r] = corners_from_top(v0, v1, v2);

    // A horizontal edge, at most one, lies at the top (p q or r p) or the bottom (q r) of the
    // bounding box, so it can only exclude the box's first or last row.
    if (p.y_q8 == q.y_q8 || p.y_q8 == r.y_q8) {
        if ((p.y_q8 == q.y_q8 ? edge_at(p, q, 0, box.y_begin) : edge_at(r, p, 0, box.y_begin)) < 0) ++box.y_begin;
    } else if (q.y_q8 == r.y_q8 && edge_at(q, r, 0, box.y_end - 1) < 0) {
        --box.y_end;
    }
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

} // namespace detail

// Fills the triangle v0 v1 v2 if its signed_area2 is positive (callers orient or cull first), in
// the rows the target holds (see band.hpp): a band gets exactly the pixels of the whole frame's.
// Each pixel passes the target's depth test first; then `shader` colours it from the attributes
// interpolated linearly on the screen (6.4's shading). `area2` must be signed_area2(v0, v1, v2)
// (the caller's orientation test has it already).
template <typename Shader, typename Target>
[[gnu::noinline]] void fill_triangle(Target& target, const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2,
                   const Shader& shader, std::int64_t area2) {
    using namespace detail;
    static_assert(Shader::kAttributes <= kMaxRasterAttributes);
    if (area2 <= 0) return;

    const RowRange rows = rows_held(target);
    const auto min3 = [](std::int32_t a, std::int32_t b, std::int32_t c) { return a < b ? (a < c ? a : c) : (b < c ? b : c); };
    const auto max3 = [](std::int32_t a, std::int32_t b, std::int32_t c) { return a > b ? (a > c ? a : c) : (b > c ? b : c); };
    PixelBox box{first_pixel(min3(v0.x_q8, v1.x_q8, v2.x_q8)), first_pixel(max3(v0.x_q8, v1.x_q8, v2.x_q8) + 1),
                 first_pixel(min3(v0.y_q8, v1.y_q8, v2.y_q8)), first_pixel(max3(v0.y_q8, v1.y_q8, v2.y_q8) + 1)};
    // Decided on the unclipped box, so that a band takes the same path as the whole frame.
    const std::int32_t box_width = box.x_end - box.x_begin, box_height = box.y_end - box.y_begin;
    const bool small = box_width * box_height <= kSmallBoxPixels;
    // Medium: the box within the frame's columns, so no row's span needs clipping; 32-bit values.
    const bool medium = !wants_wide_values<Shader>() && box_width <= kMediumBoxSide && box_height <= kMediumBoxSide && area2 >= kMediumMinArea2 &&
                        box.x_begin >= 0 && box.x_end <= target.width;
    if (box.x_begin < 0) box.x_begin = 0;
    // The frame pixel the planes are anchored to, before the band's rows clip the box.
    const Pixel reference{box.x_begin, box.y_begin < 0 ? 0 : box.y_begin};
    if (box.y_begin < rows.begin) box.y_begin = rows.begin;
    if (box.x_end > target.width) box.x_end = target.width;
    if (box.y_end > rows.end) box.y_end = rows.end;
    if (box.x_begin >= box.x_end || box.y_begin >= box.y_end) return;
    // Small boxes test every centre and evaluate each attribute exactly where one passes (64-bit
    // products); with three attributes or more (Phong) the medium path's planes cost less.
    if (small && (Shader::kAttributes < 3 || !medium)) {
        fill_small_triangle(target, v0, v1, v2, shader, area2, box, rows.begin);
        return;
    }
    if constexpr (!wants_wide_values<Shader>()) {
        if (medium && fill_medium_triangle(target, v0, v1, v2, shader, static_cast<std::uint32_t>(area2), box, reference, rows.begin)) return;
    }
    fill_large_triangle(target, v0, v1, v2, shader, area2, box, reference, rows.begin);
}

template <typename Shader, typename Target>
void fill_triangle(Target& target, const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2,
                   const Shader& shader) {
    fill_triangle(target, v0, v1, v2, shader, signed_area2(v0, v1, v2));
}

FXR_END_NAMESPACE
