// Texturing in integers: a face's texture coordinates as texel coordinates, their perspective-
// correct division at a pixel, the texel fetch (nearest or bilinear, repeat or clamp) and the texel
// modulated by a lighting level. surface.hpp has the interface (Texture, Sampling, Wrap); the
// shaders that use these are raster_textured.hpp's. docs/textures.md derives the bounds.
//
// Formats:
//   texel coordinates  16.16 texels (s across, t down the image), a face's from its smallest whole
//                      texel, in [0, 2^29) (face_texels): any Q16.16 UV fits
//   q                  the perspective weight near / z of a corner, shifted per polygon so that its
//                      largest corner lies in [2^29, 2^30), at most kMaxWeight: linear on the screen
//   s q, t q           16.16 texels times q / 2^30: in [0, 2^29), linear on the screen
//   modulation m       0 .. 256 for levels 0 .. 255: m = level + (level >> 7), so 255 gives the texel
//                      unchanged; a channel x of the texel becomes (x m + 128) >> 8
#pragma once

#include <array>
#include <bit>
#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/fixed.hpp>
#include <fxr/surface.hpp>
#include <fxr/detail/arithmetic.hpp>
#include <fxr/detail/wide_multiply.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {

inline constexpr int kTexelBits = 16;                               // 16.16 texel coordinates
inline constexpr std::int32_t kMaxTexelCoordinate = (1 << 29) - 1;  // a face's s, t from its origin (2^13 texels)
inline constexpr std::int32_t kMaxOriginTexels = 1 << 13;           // clamp: an origin beyond the texture
// q at most (a polygon's nearest corner): below 2^30 by more than the planes' stepping error (raster_planes.hpp:
// under 2^12 + 1 units), so that q < 2^30 at every pixel.
inline constexpr std::int32_t kMaxWeight = (1 << 30) - (1 << 16);

constexpr bool is_power_of_two(std::int32_t n) { return n > 0 && (n & (n - 1)) == 0; }

struct TexelPoint {
    std::int32_t s, t;  // 16.16 texels
};

// A face's texel coordinates are taken from its smallest whole texel, so that the rasteriser
// interpolates numbers as small as the face is in texels: each corner's in [0, 2^29), a face up to
// 2^13 texels across (beyond, saturated: its mapping is then off). The pixel adds back `origin`:
// that texel wrapped into [0, size) under repeat (the texture's period: the same texels), or
// clamped into [-2^13, size + 2^13] under clamp (a face wholly beyond the texture keeps its side of
// it: every texel it shows is the edge's).
struct FaceTexels {
    TexelPoint corner[3];  // the triangle's corners a, b, c, 16.16 texels from the smallest whole texel
    TexelPoint origin;
};
constexpr bool texel_saturated(std::int32_t s) { return s == kMaxTexelCoordinate; }

// One axis of a face's texel coordinates X N (s: X = u, N the width; t: X = 1 - v, N the height),
// in 32-bit words. The face's smallest X, m = k + f / 2^16 (k whole, f in [0, 2^16)), puts its
// smallest texel coordinate at m N = k N + f N / 2^16: the whole texel k N + floor(f N / 2^16)
// (|k N| <= 2^27, f N < 2^28) and the fraction (f N) mod 2^16. A corner lies (X - m) N plus that
// fraction from the whole texel, its offset X - m below 2^32 (|X| < 2^31); under 2^17 the product
// is below 2^29, beyond it saturates unless N is small. Under repeat the whole texel's remainder by
// N is floor(f N / 2^16) itself (k N is a multiple of N): no division.
constexpr std::int32_t corner_texel(std::uint32_t offset, std::uint32_t fraction, std::int32_t size) {
    constexpr auto kMax = static_cast<std::uint32_t>(kMaxTexelCoordinate);
    if (offset < (1u << 17)) {
        const std::uint32_t texel = offset * static_cast<std::uint32_t>(size) + fraction;  // below 2^29 + 2^16
        return static_cast<std::int32_t>(texel > kMax ? kMax : texel);
    }
    const std::uint64_t texel = umul_wide(offset, static_cast<std::uint32_t>(size)) + fraction;
    return static_cast<std::int32_t>(texel > kMax ? kMax : texel);
}
struct AxisTexels {
    std::int32_t origin;     // 16.16 texels
    std::int32_t corner[3];  // 16.16 texels from the whole texel
};
constexpr AxisTexels axis_texels(std::int32_t k, std::uint32_t f, const std::uint32_t (&offset)[3], std::int32_t size,
                                 Wrap wrap) {
    const std::uint32_t product = f * static_cast<std::uint32_t>(size);
    const std::uint32_t fraction = product & 0xFFFFu;
    const auto above_whole = static_cast<std::int32_t>(product >> kTexelBits);  // in [0, size)
    std::int32_t origin = above_whole;
    if (wrap == Wrap::clamp) {
        const std::int32_t whole = k * size + above_whole;
        origin = whole < -kMaxOriginTexels ? -kMaxOriginTexels
                                           : (whole > size + kMaxOriginTexels ? size + kMaxOriginTexels : whole);
    }
    return {origin * (1 << kTexelBits),
            {corner_texel(offset[0], fraction, size), corner_texel(offset[1], fraction, size),
             corner_texel(offset[2], fraction, size)}};
}

// The texel frame of a face of texture coordinates a, b, c (its corners in that order).
constexpr FaceTexels face_texels(const Texture& texture, const TexCoord& a, const TexCoord& b, const TexCoord& c) {
    // s: X = u, m the smallest u.
    const std::int32_t u_min = min3_i32(a.u.raw, b.u.raw, c.u.raw);
    const auto from_u = [u_min](const TexCoord& uv) {
        return static_cast<std::uint32_t>(uv.u.raw) - static_cast<std::uint32_t>(u_min);
    };
    const AxisTexels s = axis_texels(u_min >> kTexelBits, static_cast<std::uint32_t>(u_min) & 0xFFFFu,
                                     {from_u(a), from_u(b), from_u(c)}, texture.width, texture.wrap);
    // t: X = 1 - v, m = 1 - V with V the largest v: k = 1 + floor(-V) and f = (-V) mod 2^16 (|V| <
    // 2^31, so -V is an int32 where 1 - V may not be).
    const std::int32_t v_max = max3_i32(a.v.raw, b.v.raw, c.v.raw);
    const auto from_v = [v_max](const TexCoord& uv) {
        return static_cast<std::uint32_t>(v_max) - static_cast<std::uint32_t>(uv.v.raw);
    };
    const AxisTexels t = axis_texels(1 + ((-v_max) >> kTexelBits), static_cast<std::uint32_t>(-v_max) & 0xFFFFu,
                                     {from_v(a), from_v(b), from_v(c)}, texture.height, texture.wrap);
    return {{{s.corner[0], t.corner[0]}, {s.corner[1], t.corner[1]}, {s.corner[2], t.corner[2]}}, {s.origin, t.origin}};
}

// s and t at a pixel from the interpolated s q, t q and q (q > 0): (s q) 2^30 / q by one reciprocal
// of q's top 16 bits and a 64-bit product each, with q normalised by its leading zeros n (q < 2^30,
// so n >= 2): with m = (q 2^n) / 2^16 + 1 in (2^15, 2^16] and r = floor((2^32 - 1) / m),
// 1 / q ~ r 2^(n - 48), so s ~ ((s q) r / 2^16) 2^(n - 2). The estimate is within a relative
// 2^-14 (m above q 2^n / 2^16 by up to 2^-15 of it, r's floor 2^-16) plus 2^(n - 2) units of s:
// one unit (2^-16 texel) at the triangle's nearest corner (q near 2^30), more where q is smaller,
// where a pixel spans as many more texels (docs/textures.md). s is taken from texel_origin, so the
// relative part is of the face's own extent in texels (face_texels).
FXR_FORCE_INLINE constexpr TexelPoint divide_by_weight(std::int32_t sq, std::int32_t tq, std::int32_t q) {
    const std::uint32_t w = static_cast<std::uint32_t>(q > 0 ? q : 1);
    const int n = std::countl_zero(w);
    const std::uint32_t m = ((w << n) >> 16) + 1;
    const auto r = static_cast<std::int32_t>(all_ones_quotient(m));
    const int up = n - 2;
    const auto quotient = [&](std::int32_t v) {
        return static_cast<std::int32_t>(static_cast<std::uint32_t>(static_cast<std::int32_t>(mul_wide(v, r) >> 16))
                                         << up);
    };
    return {quotient(sq), quotient(tq)};
}

// One axis of a texture: a texel index to the texel it wraps or clamps to.
struct TexelAxis {
    std::int32_t size;         // 1 .. kMaxTextureSide
    std::uint32_t mask;        // repeat with a power of two: size - 1
    std::uint32_t reciprocal;  // repeat otherwise: floor(2^32 / size) + 1
    bool clamp;

    static constexpr TexelAxis make(std::int32_t size, Wrap wrap) {
        const bool pow2 = is_power_of_two(size);
        return {size, wrap == Wrap::repeat && pow2 ? static_cast<std::uint32_t>(size - 1) : 0u,
                static_cast<std::uint32_t>(0xFFFFFFFFu / static_cast<std::uint32_t>(size) + 1u), wrap == Wrap::clamp};
    }
    // Under repeat i >= -1 (an origin in [0, size) plus a face's coordinates, which interpolation can
    // leave a unit below 0; a power of two wraps any i): the remainder of i mod size from the
    // estimate i r / 2^32, at most one above the quotient for i < 2^22.
    FXR_FORCE_INLINE constexpr std::int32_t wrap(std::int32_t i) const {
        if (clamp) return i < 0 ? 0 : (i >= size ? size - 1 : i);
        if (mask != 0 || size == 1) return static_cast<std::int32_t>(static_cast<std::uint32_t>(i) & mask);
        const std::uint32_t u = static_cast<std::uint32_t>(i < 0 ? i + size : i);
        const auto quotient = static_cast<std::uint32_t>(umul_wide(u, reciprocal) >> 32);
        const std::int32_t rest = static_cast<std::int32_t>(u - quotient * static_cast<std::uint32_t>(size));
        return rest < 0 ? rest + size : rest;
    }
};

// RGB565 split into fields a multiplication keeps apart: red and blue 16 bits apart (b at 0, r at
// 16) and green in place (bits 5-10).
FXR_FORCE_INLINE constexpr std::uint32_t red_blue(std::uint32_t c) { return (c | (c << 5)) & 0x001F001Fu; }
FXR_FORCE_INLINE constexpr std::uint32_t green(std::uint32_t c) { return c & 0x07E0u; }
// Back to RGB565 from red-blue and green fields holding 5/6-bit values.
FXR_FORCE_INLINE constexpr std::uint16_t pack_fields(std::uint32_t rb, std::uint32_t g) {
    return static_cast<std::uint16_t>((rb & 0x1Fu) | ((rb >> 5) & 0xF800u) | (g & 0x07E0u));
}

// The modulation of a 0-255 level (see the top of the file).
FXR_FORCE_INLINE constexpr std::uint32_t modulation_of(std::uint32_t level) { return level + (level >> 7); }

// Each channel x of c times m / 256, rounded: (x m + 128) >> 8, m in [0, 256].
FXR_FORCE_INLINE constexpr std::uint16_t modulate(std::uint16_t c, std::uint32_t m) {
    const std::uint32_t rb = red_blue(c) * m + 0x00800080u, g = green(c) * m + (0x80u << 5);
    return pack_fields(rb >> 8, g >> 8);
}
// Per channel: red by mr, green by mg, blue by mb.
FXR_FORCE_INLINE constexpr std::uint16_t modulate(std::uint16_t c, std::uint32_t mr, std::uint32_t mg,
                                                  std::uint32_t mb) {
    const std::uint32_t r = (c >> 11) * mr + 0x80u, g = green(c) * mg + (0x80u << 5), b = (c & 0x1Fu) * mb + 0x80u;
    return static_cast<std::uint16_t>(((r >> 8) << 11) | ((g >> 8) & 0x07E0u) | (b >> 8));
}

// How a pixel reads its texel: nearest from a texture repeated with sides of powers of two (its
// indices masked, inline), or through TexelSource::sample (nearest or bilinear, any size and wrap).
enum class TexelFetch : std::uint8_t { masked, nearest, bilinear };

// Where textures are read: the texels and the two axes.
struct TexelSource {
    const std::uint16_t* texels;
    TexelAxis x, y;
    int row_shift;  // masked: log2 of the width

    static constexpr TexelSource of(const Texture& t) {
        return {t.texels.data(), TexelAxis::make(t.width, t.wrap), TexelAxis::make(t.height, t.wrap),
                std::countr_zero(static_cast<std::uint32_t>(t.width))};
    }
    static constexpr TexelFetch fetch_of(const Texture& t) {
        if (t.sampling == Sampling::bilinear) return TexelFetch::bilinear;
        return t.wrap == Wrap::repeat && is_power_of_two(t.width) && is_power_of_two(t.height) ? TexelFetch::masked
                                                                                               : TexelFetch::nearest;
    }
    FXR_FORCE_INLINE constexpr std::uint16_t at(std::int32_t i, std::int32_t j) const {
        return texels[static_cast<std::size_t>(j) * static_cast<std::size_t>(x.size) + static_cast<std::size_t>(i)];
    }
    // The texel whose square holds (s, t).
    FXR_FORCE_INLINE constexpr std::uint16_t nearest(std::int32_t s, std::int32_t t) const {
        return at(x.wrap(s >> kTexelBits), y.wrap(t >> kTexelBits));
    }
    // nearest() where both sides are powers of two under repeat (TexelFetch::masked).
    FXR_FORCE_INLINE constexpr std::uint16_t masked_nearest(std::int32_t s, std::int32_t t) const {
        const std::uint32_t i = static_cast<std::uint32_t>(s >> kTexelBits) & x.mask,
                            j = static_cast<std::uint32_t>(t >> kTexelBits) & y.mask;
        return texels[(j << row_shift) + i];
    }
    // The texel at (s, t) as `fetch` reads it. Not inlined where a pixel calls it: the masked
    // fetch, the common one, stays the pixel loop's.
    [[gnu::noinline]] std::uint16_t sample(std::int32_t s, std::int32_t t, TexelFetch fetch) const {
        if (fetch == TexelFetch::bilinear) return bilinear(s, t);
        return nearest(s, t);
    }
    // The four texels around (s, t), their centres at (i + 1/2, j + 1/2), weighted by 1/32 texel:
    // with fx, fy in 0 .. 32 the weights (32 - fx)(32 - fy), fx (32 - fy), (32 - fx) fy, fx fy sum
    // to 1024, and each field's sum (at most 31 or 63 times 1024) stays below its neighbour.
    FXR_FORCE_INLINE std::uint16_t bilinear(std::int32_t s, std::int32_t t) const {
        constexpr int kFraction = 5;
        const std::int32_t sc = s - (1 << (kTexelBits - 1)), tc = t - (1 << (kTexelBits - 1));
        const std::int32_t i = sc >> kTexelBits, j = tc >> kTexelBits;
        const auto fx = static_cast<std::uint32_t>((sc >> (kTexelBits - kFraction)) & 31),
                   fy = static_cast<std::uint32_t>((tc >> (kTexelBits - kFraction)) & 31);
        const std::int32_t i0 = x.wrap(i), i1 = x.wrap(i + 1), j0 = y.wrap(j), j1 = y.wrap(j + 1);
        const std::uint32_t c00 = at(i0, j0), c10 = at(i1, j0), c01 = at(i0, j1), c11 = at(i1, j1);
        const std::uint32_t w00 = (32 - fx) * (32 - fy), w10 = fx * (32 - fy), w01 = (32 - fx) * fy, w11 = fx * fy;
        const std::uint32_t rb = red_blue(c00) * w00 + red_blue(c10) * w10 + red_blue(c01) * w01 + red_blue(c11) * w11 +
                                 0x02000200u;
        const std::uint32_t g = green(c00) * w00 + green(c10) * w10 + green(c01) * w01 + green(c11) * w11 +
                                (0x200u << 5);
        return pack_fields(rb >> 10, g >> 10);
    }
};

}  // namespace detail
FXR_END_NAMESPACE
