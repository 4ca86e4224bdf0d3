// Phong's pixel under directional lights with diffuse terms only (lighting_uses_point false: the
// bench scene, the lab's model (6.7) with a sun): the model folded into a few constants once a
// frame, so that a pixel costs 32-bit products of its normal's top 16 bits, a table and one Newton
// step instead of a renormalised normal and the general model (shade_q8):
//   level_c = min(255, round(A_c + sum over lights of K_ic max(0, L_i.n) / |n|))
// with A_c = Ia ka s and K_ic = Ii kd s (Q8.8 products of light.hpp, s the range policy's scale)
// and n the interpolated, unnormalised normal. No division, no 64-bit product: the same few
// instructions on a Cortex-M0+ (MULS) as on an M3.
#pragma once

#include <array>
#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include <fxr/detail/shade.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {

// The per-frame constants. Formats: direction Q1.14 (light.hpp's unit L, |L| <= 1 + 2^-13);
// diffuse Q8.8 (Ii kd s, at most 255 << 8 = 65280: 16 bits); ambient Q8.14 (Ia ka s, at most
// 255 << 14) with the rounding half of the level (2^13) added.
// Entries from light_count on stay zero.
struct DirectionalTerms {
    int light_count = 0;
    std::size_t channels = 1;  // 1 or 3
    std::array<Vec3q14, kMaxLights> direction{};
    std::array<std::array<std::uint16_t, kChannels>, kMaxLights> diffuse_q8{};
    std::array<std::uint32_t, kChannels> ambient_q14{};   // plus 2^13
    std::array<std::uint8_t, kChannels> ambient_level{};  // the level where no light reaches
};

// The constants of `terms` (directional lights, no specular, no distance term: the caller's
// contract, lighting_uses_point false) under the range scale `scale_q16` (Q16.16 in (0, 1]).
// Each product with the scale is rounded once: within 2^-9 of a level of ranged_q8's.
constexpr DirectionalTerms directional_terms(const LightTerms& terms, std::int32_t scale_q16) {
    DirectionalTerms d;
    d.light_count = terms.light_count;
    d.channels = terms.channels;
    // Q8.8 * Q16.16 -> Q8.8 rounded; at most 65280 * 2^16: int64.
    const auto scaled_q8 = [scale_q16](std::int32_t q8) {
        return static_cast<std::uint32_t>((std::int64_t{q8} * scale_q16 + (1 << 15)) >> kQ16);
    };
    for (std::size_t c = 0; c < d.channels; ++c) {
        const std::uint32_t ambient_q8 = scaled_q8(terms.ambient_q8[c]);
        d.ambient_q14[c] = (ambient_q8 << 6) + (1u << 13);
        const std::uint32_t level = d.ambient_q14[c] >> 14;
        d.ambient_level[c] = static_cast<std::uint8_t>(level > 255 ? 255 : level);
    }
    for (int i = 0; i < d.light_count; ++i) {
        const auto l = static_cast<std::size_t>(i);
        d.direction[l] = terms.lights[l].direction;
        for (std::size_t c = 0; c < d.channels; ++c) {
            d.diffuse_q8[l][c] = static_cast<std::uint16_t>(scaled_q8(terms.lights[l].diffuse_q8[c]));
        }
    }
    return d;
}

// The normals DirectionalPhongShader interpolates carry this bias, the rounding half of the >> 14
// that takes their top 16 bits: added once at the corners (frame.hpp's phong_attributes), it is
// carried exactly by the planes, which are affine, so a pixel rounds with a shift alone.
inline constexpr std::int32_t kDirectionalNormalBias = 1 << 13;

// Light 0 and the ambient in 32-bit words, copied once a triangle (DirectionalPhongShader::bind):
// the pixels' 16-bit stores cannot alias them, so a loop over pixels keeps them in registers
// rather than loading them through the terms at every pixel.
struct DirectionalFirstLight {
    std::int32_t x = 0, y = 0, z = 0;                    // direction, Q1.14
    std::array<std::uint32_t, kChannels> diffuse_q8{};   // as DirectionalTerms
    std::array<std::uint32_t, kChannels> ambient_q14{};  // plus 2^13
    int light_count = 0;
};
constexpr DirectionalFirstLight first_light(const DirectionalTerms& d) {
    DirectionalFirstLight first;
    first.x = d.direction[0].x, first.y = d.direction[0].y, first.z = d.direction[0].z;
    for (std::size_t c = 0; c < kChannels; ++c)
        first.diffuse_q8[c] = d.diffuse_q8[0][c], first.ambient_q14[c] = d.ambient_q14[c];
    first.light_count = d.light_count;
    return first;
}

// First guesses of 1/sqrt(S) for S = s / 2^30 in [1/4, 2) (|n| in [1/2, sqrt 2)), by
// i = s >> 23 in [32, 256): round(2^14 / sqrt((i + 1/2) / 128)) = round(sqrt(2^36 / (2 i + 1))),
// Q2.14 in [11597, 32515]. Within 0.8 % (at i = 32, |n| = 1/2; 0.4 % from |n| = 1/sqrt 2 up) of
// 1/sqrt(S) over the interval. 448 bytes.
struct DirectionalSeedTable {
    std::uint16_t inverse_sqrt_q14[224];
};
constexpr DirectionalSeedTable make_directional_seed_table() {
    DirectionalSeedTable table{};
    for (std::uint64_t i = 32; i < 256; ++i) {
        const std::uint32_t twice = isqrt64((std::uint64_t{1} << 38) / (2 * i + 1));  // ~ 2 sqrt(2^36 / (2i + 1))
        table.inverse_sqrt_q14[i - 32] = static_cast<std::uint16_t>((twice + 1) >> 1);
    }
    return table;
}
inline constexpr DirectionalSeedTable kDirectionalSeedTable = make_directional_seed_table();

// The range of s = |n|^2 (Q2.30) the table covers: |n| in [1/2, sqrt 2), so that the faces of a
// box, whose corner normals lie up to 110 degrees apart (|n| down to 1/sqrt 3 inside them), keep
// to this path.
inline constexpr std::uint32_t kDirectionalMinLengthSq = 1u << 28, kDirectionalMaxLengthSq = 1u << 31;

// 1/|n| for s = |n|^2 in Q2.30 within [2^28, 2^31), Q2.30: the table's guess y0 and one Newton
// step y0 (3 - S y0^2) / 2, which turns a relative error e into about -1.5 e^2 (below 1e-4),
// within 2^-14 more for the truncations of its operands to 16 bits (2^-13 below |n| = 1/sqrt 2,
// where s >> 15 keeps 13).
constexpr std::uint32_t directional_inverse_length_q30(std::uint32_t s) {
    const std::uint32_t y0_q14 = kDirectionalSeedTable.inverse_sqrt_q14[(s >> 23) - 32];
    // S y0^2 near 1: Q2.15 (below 2^16) times Q4.15 (below 2^17), Q.30 below 1.05 * 2^30.
    const std::uint32_t s_y0_sq_q30 = (s >> 15) * ((y0_q14 * y0_q14) >> 13);
    const std::uint32_t correction_q30 = ((3u << 30) - s_y0_sq_q30) >> 1;  // (3 - S y0^2) / 2, near 2^30
    return y0_q14 * (correction_q30 >> 14);  // Q2.14 * Q2.16: 1/|n| <= 2, below 2^31 (1 + 2^-12)
}

// The levels of channels 0 .. kCount - 1 (1, or 3 with RGB lighting: d.channels) of a pixel with
// interpolated normal n (Q1.29 components within about +-2^29, any length): the fast path for |n|
// in [1/2, sqrt 2) (a box's faces included, whose corner normals lie up to 110 degrees apart),
// returning false for a lit normal of another length (the caller renormalises and shades in
// general). Components are rounded to Q1.15, cosines are Q1.15 (rounded), each light's term Q8.14
// (truncated: within 2^-14 level), the sum rounded once. The error of a cosine: below 2e-4 (1e-4
// from |n| = 0.9 up), so a level within 0.05 of the exact model's before its rounding. Light 0
// and the ambient come from `first` (first_light(d)), lights 1 .. from d.
template <std::size_t kCount>
FXR_PIXEL_INLINE constexpr bool directional_levels(const DirectionalTerms& d, const DirectionalFirstLight& first,
                                                   std::int32_t nx_q29, std::int32_t ny_q29, std::int32_t nz_q29,
                                                   std::array<std::uint8_t, kChannels>& level) {
    static_assert(kCount == 1 || kCount == kChannels);
    // The top 16 bits of each component, rounded (the bias), Q1.15 (|x| <= 2^15): each product
    // below 2^30.
    const std::int32_t x = nx_q29 >> 14, y = ny_q29 >> 14, z = nz_q29 >> 14;
    std::array<std::uint32_t, kCount> sum_q14;
    for (std::size_t c = 0; c < kCount; ++c) sum_q14[c] = first.ambient_q14[c];
    std::uint32_t inverse_q15 = 0;  // 1/|n| (Q2.15 rounded, below 2^16), once a light reaches the pixel
    // A light's terms added (direction L, Q1.14, and its diffuse Q8.8 per channel); false where n's
    // length is out of range.
    const auto add_light = [&](std::int32_t lx, std::int32_t ly, std::int32_t lz,
                               const auto& diffuse_q8) FXR_PIXEL_INLINE {
        // L.n, Q2.29 (|L.n| <= |L| |n|): a light behind the surface gives nothing.
        const std::int32_t dot_q29 = lx * x + ly * y + lz * z;
        if (dot_q29 <= 0) return true;
        if (inverse_q15 == 0) {
            // |n|^2, Q2.30, below 3 * 2^30 + 2^17.
            const std::uint32_t length_sq = static_cast<std::uint32_t>(x * x) + static_cast<std::uint32_t>(y * y) +
                                            static_cast<std::uint32_t>(z * z);
            if (length_sq < kDirectionalMinLengthSq || length_sq >= kDirectionalMaxLengthSq) return false;
            inverse_q15 = (directional_inverse_length_q30(length_sq) + (1u << 14)) >> 15;
        }
        // L.n / |n|: Q.15 (rounded, below 2^15 |n|) times Q2.15, Q.30 -> Q1.15 rounded, at most
        // 2^15 (1 + 2^-12).
        const std::uint32_t cos_q15 =
            (((static_cast<std::uint32_t>(dot_q29) + (1u << 13)) >> 14) * inverse_q15 + (1u << 14)) >> 15;
        // K cos: Q8.8 times Q1.15, below 2^31.1 (unsigned), Q8.23 -> Q8.14; at most 8 such terms and
        // the ambient: below 2^26.
        for (std::size_t c = 0; c < kCount; ++c) sum_q14[c] += (std::uint32_t{diffuse_q8[c]} * cos_q15) >> 9;
        return true;
    };
    // Light 0 outside the loop (the common single light): without lights its direction is zero.
    if (!add_light(first.x, first.y, first.z, first.diffuse_q8)) return false;
    for (int i = 1; i < first.light_count; ++i) {
        const Vec3q14& l = d.direction[static_cast<std::size_t>(i)];
        if (!add_light(l.x, l.y, l.z, d.diffuse_q8[static_cast<std::size_t>(i)])) return false;
    }
    for (std::size_t c = 0; c < kCount; ++c) {
        const std::uint32_t v = sum_q14[c] >> 14;
        level[c] = static_cast<std::uint8_t>(v > 255 ? 255 : v);
    }
    return true;
}

// The same of a normal without the bias.
template <std::size_t kCount>
constexpr bool directional_levels(const DirectionalTerms& d, std::int32_t nx_q29, std::int32_t ny_q29,
                                  std::int32_t nz_q29, std::array<std::uint8_t, kChannels>& level) {
    constexpr std::int32_t kBias = kDirectionalNormalBias;
    return directional_levels<kCount>(d, first_light(d), nx_q29 + kBias, ny_q29 + kBias, nz_q29 + kBias, level);
}

}  // namespace detail
FXR_END_NAMESPACE
