// Texturing in integers: a face's texture coordinates as texel coordinates, their perspective-
// correct division at a pixel, the texel fetch (nearest or bilinear, repeat or clamp) and the texel
// modulated by a lighting level. surface.hpp has the interface (Texture, Sampling, Wrap); the
// shaders that use these are raster_textured.hpp's. docs/textures.md derives the bounds.
//
// Formats:
//   texel coordinates  16.16 texels (s across, t down the image), a face's from its smallest whole
//                      texel, in [0, 2^29) (face_texels): any Q16.16 UV fits
//   q                  the perspective weight near / z of a corner, scaled per triangle so that its
//                      largest corner is kMaxWeight (just below 2^30): linear on the screen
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

inline constexpr int kTexelBits = 16;                                    // 16.16 texel coordinates
inline constexpr std::int32_t kMaxTexelCoordinate = (1 << 29) - 1;       // a face's s, t from its origin (2^13 texels)
inline constexpr std::int32_t kMaxOriginTexels = 1 << 13;                // clamp: an origin beyond the texture
// q at a triangle's nearest corner: below 2^30 by more than the planes' stepping error (raster_planes.hpp:
// under 2^12 + 1 units), so that q < 2^30 at every pixel.
inline constexpr std::int32_t kMaxWeight = (1 << 30) - (1 << 16);

constexpr bool is_power_of_two(std::int32_t n) { return n > 0 && (n & (n - 1)) == 0; }

struct TexelPoint {
    std::int32_t s, t;  // 16.16 texels
};

// A texture coordinate's texel coordinates (u W, (1 - v) H), 16.16 texels, exactly (|u|, |v| <= 32767:
// below 2^43).
constexpr std::int64_t texel_s(const TexCoord& uv, std::int32_t width) { return std::int64_t{uv.u.raw} * width; }
constexpr std::int64_t texel_t(const TexCoord& uv, std::int32_t height) { return (std::int64_t{kOneQ16} - uv.v.raw) * height; }

// A face's texel coordinates are taken from its smallest whole texel, `from` (exact), so that the
// rasteriser interpolates numbers as small as the face is in texels: each corner's in [0, 2^29),
// a face up to 2^13 texels across (beyond, saturated: its mapping is then off). The pixel adds back
// `origin`: the same texel wrapped into [0, size) under repeat (the texture's period: the same
// texels), or clamped into [-2^13, size + 2^13] under clamp (a face wholly beyond the texture keeps
// its side of it: every texel it shows is the edge's).
struct FaceTexels {
    std::int64_t from_s, from_t;
    TexelPoint origin;
};

constexpr FaceTexels face_texels(const Texture& texture, const TexCoord& a, const TexCoord& b, const TexCoord& c) {
    const auto min3 = [](std::int64_t p, std::int64_t q, std::int64_t r) { return p < q ? (p < r ? p : r) : (q < r ? q : r); };
    const auto whole = [](std::int64_t v) { return v >> kTexelBits; };  // floor, in texels
    const std::int64_t s = whole(min3(texel_s(a, texture.width), texel_s(b, texture.width), texel_s(c, texture.width)));
    const std::int64_t t = whole(min3(texel_t(a, texture.height), texel_t(b, texture.height), texel_t(c, texture.height)));
    // A whole texel is below 2^27 in magnitude (2^43 / 2^16): the remainder is a 32-bit one (no
    // 64-bit division helper on a Cortex-M).
    const auto placed = [&](std::int64_t texel, std::int32_t size) {
        if (texture.wrap == Wrap::repeat) return (static_cast<std::int32_t>(texel) % size + size) % size;
        const std::int64_t low = -kMaxOriginTexels, high = std::int64_t{size} + kMaxOriginTexels;
        return static_cast<std::int32_t>(texel < low ? low : (texel > high ? high : texel));
    };
    return {s << kTexelBits, t << kTexelBits,
            {placed(s, texture.width) * (1 << kTexelBits), placed(t, texture.height) * (1 << kTexelBits)}};
}

// A corner's texel coordinates from the face's `from`, saturated at kMaxTexelCoordinate.
constexpr TexelPoint corner_texels(const FaceTexels& face, const Texture& texture, const TexCoord& uv) {
    const auto from = [](std::int64_t v, std::int64_t origin) {
        const std::int64_t d = v - origin;  // >= 0: the origin is the face's smallest
        return static_cast<std::int32_t>(d > kMaxTexelCoordinate ? kMaxTexelCoordinate : d);
    };
    return {from(texel_s(uv, texture.width), face.from_s), from(texel_t(uv, texture.height), face.from_t)};
}
constexpr bool texel_saturated(std::int32_t s) { return s == kMaxTexelCoordinate; }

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
        return static_cast<std::int32_t>(static_cast<std::uint32_t>(static_cast<std::int32_t>(mul_wide(v, r) >> 16)) << up);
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
FXR_FORCE_INLINE constexpr std::uint16_t modulate(std::uint16_t c, std::uint32_t mr, std::uint32_t mg, std::uint32_t mb) {
    const std::uint32_t r = (c >> 11) * mr + 0x80u, g = green(c) * mg + (0x80u << 5), b = (c & 0x1Fu) * mb + 0x80u;
    return static_cast<std::uint16_t>(((r >> 8) << 11) | ((g >> 8) & 0x07E0u) | (b >> 8));
}

// Where textures are read: the texels and the two axes.
struct TexelSource {
    const std::uint16_t* texels;
    TexelAxis x, y;

    static constexpr TexelSource of(const Texture& t) {
        return {t.texels.data(), TexelAxis::make(t.width, t.wrap), TexelAxis::make(t.height, t.wrap)};
    }
    FXR_FORCE_INLINE constexpr std::uint16_t at(std::int32_t i, std::int32_t j) const {
        return texels[static_cast<std::size_t>(j) * static_cast<std::size_t>(x.size) + static_cast<std::size_t>(i)];
    }
    // The texel whose square holds (s, t).
    FXR_FORCE_INLINE constexpr std::uint16_t nearest(std::int32_t s, std::int32_t t) const {
        return at(x.wrap(s >> kTexelBits), y.wrap(t >> kTexelBits));
    }
    // The four texels around (s, t), their centres at (i + 1/2, j + 1/2), weighted by 1/32 texel:
    // with fx, fy in 0 .. 32 the weights (32 - fx)(32 - fy), fx (32 - fy), (32 - fx) fy, fx fy sum
    // to 1024, and each field's sum (at most 31 or 63 times 1024) stays below its neighbour.
    // Not inlined: its work is four times nearest's, so the call costs little beside it, and each
    // pixel loop of a build stays small.
    [[gnu::noinline]] std::uint16_t bilinear(std::int32_t s, std::int32_t t) const {
        constexpr int kFraction = 5;
        const std::int32_t sc = s - (1 << (kTexelBits - 1)), tc = t - (1 << (kTexelBits - 1));
        const std::int32_t i = sc >> kTexelBits, j = tc >> kTexelBits;
        const auto fx = static_cast<std::uint32_t>((sc >> (kTexelBits - kFraction)) & 31), fy = static_cast<std::uint32_t>((tc >> (kTexelBits - kFraction)) & 31);
        const std::int32_t i0 = x.wrap(i), i1 = x.wrap(i + 1), j0 = y.wrap(j), j1 = y.wrap(j + 1);
        const std::uint32_t c00 = at(i0, j0), c10 = at(i1, j0), c01 = at(i0, j1), c11 = at(i1, j1);
        const std::uint32_t w00 = (32 - fx) * (32 - fy), w10 = fx * (32 - fy), w01 = (32 - fx) * fy, w11 = fx * fy;
        const std::uint32_t rb = red_blue(c00) * w00 + red_blue(c10) * w10 + red_blue(c01) * w01 + red_blue(c11) * w11 + 0x02000200u;
        const std::uint32_t g = green(c00) * w00 + green(c10) * w10 + green(c01) * w01 + green(c11) * w11 + (0x200u << 5);
        return pack_fields(rb >> 10, g >> 10);
    }
};

} // namespace detail
FXR_END_NAMESPACE
