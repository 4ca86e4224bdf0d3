// The attributes over a triangle as planes: their gradients in the accumulator format, the pixel
// formats the spans step them in (SteppedPlane), the exact evaluation small triangles and slivers
// use (ExactAttributes), and the depth and intensity words the pixels take from them.
#pragma once

#include <array>
#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include <fxr/detail/raster_grid.hpp>
#include <fxr/detail/wide_multiply.hpp>

FXR_BEGIN_NAMESPACE

namespace detail {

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
    FXR_FORCE_INLINE static constexpr Attribute make(std::int32_t a0, std::int32_t a1, std::int32_t a2, EdgeSteps e1,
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
               ((mul_64_by_32(step_x, dx_q8) + mul_64_by_32(step_y, dy_q8) + (1 << (kSubpixelBits - 1))) >>
                kSubpixelBits);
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
    const std::int64_t v =
        extra_bits == kAttributeExtraBits ? step : shift_round_bounded(step, kAttributeExtraBits - extra_bits);
    return static_cast<Word>(static_cast<std::uint64_t>(v));
}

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

    FXR_FORCE_INLINE static constexpr SteppedPlane make(const Attribute& a, int extra_bits, Pixel reference,
                                                        std::int32_t x0_q8, std::int32_t y0_q8) {
        const Word step_x = in_pixel_format<Word>(a.step_x, extra_bits),
                   step_y = in_pixel_format<Word>(a.step_y, extra_bits);
        const Word at_reference = in_pixel_format<Word>(a.at_pixel(reference.x, reference.y, x0_q8, y0_q8), extra_bits);
        return {static_cast<Word>(at_reference - step_x * static_cast<Word>(reference.x) -
                                  step_y * static_cast<Word>(reference.y)),
                step_x, step_y};
    }
    // A span's steps only: a sliver's first pixels are evaluated exactly.
    static constexpr SteppedPlane along_x(const Attribute& a, int extra_bits) {
        return {0, in_pixel_format<Word>(a.step_x, extra_bits), 0};
    }
    constexpr Word at_row(std::int32_t y) const { return static_cast<Word>(at_origin + step_y * static_cast<Word>(y)); }
};

// What the exact evaluation of an attribute needs: Attribute's a0, delta1 and delta2.
struct ExactPlane {
    std::int32_t a0;
    std::int64_t delta1, delta2;
};

// Exact evaluation of attributes from the weights: area2 scaled below 2^31 and its reciprocal.
struct ExactAttributes {
    int shift = 0;
    Reciprocal inverse{0, 0};
    constexpr ExactAttributes() = default;  // unused: the triangle steps its attributes
    explicit constexpr ExactAttributes(std::int64_t area2)
        : shift(bit_length(static_cast<std::uint64_t>(area2)) > 31 ? bit_length(static_cast<std::uint64_t>(area2)) - 31
                                                                   : 0),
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

    FXR_FORCE_INLINE static constexpr SteppedPlanes make(const Planes<Shader::kAttributes>& planes, bool stepping,
                                                         Pixel reference, const RasterVertex& v0) {
        constexpr int kExtraBits = ValueFormat<wants_wide_values<Shader>()>::kExtraBits;
        const auto plane = [&](const Attribute& a, int extra_bits, auto word) {
            using PlaneWord = decltype(word);
            return stepping ? SteppedPlane<PlaneWord>::make(a, extra_bits, reference, v0.x_q8, v0.y_q8)
                            : SteppedPlane<PlaneWord>::along_x(a, extra_bits);
        };
        SteppedPlanes out;
        out.depth = plane(planes.depth, kDepthExtraBits, std::uint32_t{});
        for (std::size_t k = 0; k < Shader::kAttributes; ++k)
            out.attributes[k] = plane(planes.attributes[k], kExtraBits, Word{});
        return out;
    }
};

}  // namespace detail

FXR_END_NAMESPACE
