// The lighting model (lab 6.7-6.10): ambient light plus, for each of up to kMaxLights lights, a
// diffuse and a specular term, optionally weakened with the distance from the eye,
//   I = Ia ka + sum over lights of  Ii f(r) (kd max(0, L.N) + ks max(0, R.V)^n)      (6.8)/(6.9)
//   R = 2 (L.N) N - L                                                                    (6.9)
//   f(r) = (r0 + k) / (r + k)   (the lab's Ii / (r + k), normalised at r0)             (6.10)
// evaluated on one channel (the lab's intensity, turned into colour by the surface's palette) or on
// three (RGB: per-channel light colours and material coefficients). L is the unit vector from the
// point to the light, N the unit normal, V the unit vector from the point to the eye, r = |O - P|
// the point's distance from the eye and r0 = |O - G| the view point's, so that a light keeps its
// level Ii at the view point's distance.
#pragma once

#include <array>
#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/scene.hpp>
#include <fxr/surface.hpp>
#include <fxr/color.hpp>
#include <fxr/vec.hpp>
#include <fxr/detail/wide_multiply.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {

// Whether every value lies in its range (levels 0-255, coefficients [0, 1], n, the light count,
// positions within 1024 units, k within 1024 units).
bool lighting_in_range(const Lighting& lighting);

// Whether a material's Ka, Kd and Ks lie in [0, 1] and its Ns in 0 .. kMaxShininess.
bool material_in_range(const Material& material);

// Intensities of one point, per channel, Q8.8 before the range policy: 0 .. kMaxShadeQ8.
struct Shade {
    std::array<std::int32_t, kChannels> q8;
};
// Bound of a Shade channel: ambient 255 plus kMaxLights lights of (255 + 255) times a distance
// factor of at most kMaxDistanceFactor, in Q8.8: below 2^24.
inline constexpr std::int32_t kMaxDistanceFactor = 16;
inline constexpr std::int32_t kMaxShadeQ8 = (255 + kMaxLights * (255 + 255) * kMaxDistanceFactor) << 8;
static_assert(kMaxShadeQ8 < (1 << 24));

// Per-frame constants: the products Ia ka, Ii kd, Ii ks in Q8.8, unit directions of the
// directional lights, the eye and (6.10)'s r0 + k.
struct LightTerm {
    Vec3q16 position;
    bool directional;
    Vec3q14 direction;                                // unit L of a directional light
    std::array<std::int32_t, kChannels> diffuse_q8;   // Ii kd, 0..255 in Q8.8
    std::array<std::int32_t, kChannels> specular_q8;  // Ii ks
};
struct LightTerms {
    std::array<LightTerm, kMaxLights> lights;
    int light_count;
    std::size_t channels;                            // 1 or 3
    std::array<std::int32_t, kChannels> ambient_q8;  // Ia ka
    bool specular;                                   // some ks > 0
    std::int32_t shininess;
    Vec3q16 eye;
    bool distance;                // (6.10) on
    std::int32_t distance_k_q16;  // k
    std::int32_t reference_q16;   // r0 + k, > 0 when distance is on
    // The bench's case, which shade_q8 evaluates inline: one channel, no specular, no distance
    // term, every light directional with Ii kd below 2^16 (always, for lighting in range).
    bool directional_diffuse;
};
// `eye` and `view_point` are the camera's O and G (for V, r and r0).
LightTerms light_terms(const Lighting& lighting, const Vec3q16& eye, const Vec3q16& view_point);

// The terms of a face of material `material` (surface.hpp) on `channels` channels (1 or 3): the
// scene's (`scene`, from light_terms) with the coefficients ka Ka, kd Kd per channel and the
// material's Ks and Ns where it gives them; in a one-channel scene every light (and the ambient)
// takes its channel-0 level on each channel. Each term then times tint / 255 per channel (a face's
// colour; white: unchanged). Unlit: the surface colour alone, an ambient term of level 255 times Kd
// and the tint, and no lights.
LightTerms material_light_terms(const LightTerms& scene, const Lighting& lighting, const Material& material,
                                int channels, Rgb888 tint, bool unlit);

// The model at `point` with unit normal `normal`: every channel in use, before the range policy.
// A zero normal (a degenerate face) gives the ambient term alone, a light at the point none of its
// terms. Out of line, for every case; shade_q8 below gives the same values.
Shade shade_q8_general(const LightTerms& terms, const Vec3q14& normal, const Vec3q16& point);

// A directional light's diffuse term Ii kd max(0, L.N), Q8.8, rounded as shade_q8_general rounds
// it: (Ii kd L.N + 2^27) >> 28 with L.N in Q2.28. For a unit normal 0 < L.N < 2^29 and, with
// Ii kd < 2^16 (LightTerms::directional_diffuse), the product fits 32-bit words when L.N is split
// as c_high 2^14 + c_low: floor((d c + 2^27) / 2^28) = (d c_high + ((d c_low + 2^27) >> 14)) >> 14,
// d c_high < 2^31 and the sum below 2^32. Other normals (not unit) take the 64-bit product.
inline std::int32_t directional_diffuse_q8(const LightTerm& light, const Vec3q14& normal) {
    const std::int64_t cos_q28 = dot64(light.direction, normal);
    if (cos_q28 <= 0) return 0;
    const auto diffuse_q8 = static_cast<std::uint32_t>(light.diffuse_q8[0]);
    if (cos_q28 >= (std::int64_t{1} << 29))
        return static_cast<std::int32_t>((diffuse_q8 * cos_q28 + (std::int64_t{1} << 27)) >> 28);
    const auto cos = static_cast<std::uint32_t>(cos_q28);
    const std::uint32_t low = (diffuse_q8 * (cos & 0x3FFFu) + (1u << 27)) >> 14;
    return static_cast<std::int32_t>((diffuse_q8 * (cos >> 14) + low) >> 14);
}

// The model as shade_q8_general evaluates it, the bench's case (directional_diffuse) inline: the
// ambient term plus each light's diffuse term.
inline Shade shade_q8(const LightTerms& terms, const Vec3q14& normal, const Vec3q16& point) {
    if (!terms.directional_diffuse) return shade_q8_general(terms, normal, point);
    std::int32_t sum_q8 = terms.ambient_q8[0];
    for (int i = 0; i < terms.light_count; ++i)
        sum_q8 += directional_diffuse_q8(terms.lights[static_cast<std::size_t>(i)], normal);
    return {{sum_q8, 0, 0}};
}

inline constexpr std::uint16_t kMaxIntensityQ8 = 255 << 8;  // level 255 exactly: the clamp policy

// The range policy's scale, Q16.16 in (0, 1]: 1 for clamp, 255 / max(255, peak) for frame_max
// with `peak_q8` the frame's largest channel value (Q8.8), rounded down.
std::int32_t range_scale_q16(RangePolicy range, std::int32_t peak_q8);

// A channel after the range policy: value * scale, saturated at level 255 (Q8.8).
constexpr std::uint16_t ranged_q8(std::int32_t shade_q8, std::int32_t scale_q16) {
    const std::int64_t scaled = scale_q16 == (1 << 16) ? shade_q8 : (std::int64_t{shade_q8} * scale_q16) >> 16;
    return static_cast<std::uint16_t>(scaled > kMaxIntensityQ8 ? kMaxIntensityQ8 : scaled);
}

// Channel 0 under the clamp policy: the lab's intensity (6.7), Q8.8.
std::uint16_t intensity_q8(const LightTerms& terms, const Vec3q14& normal, const Vec3q16& point);

// Rounds a Q8.8 intensity to the nearest 0-255 level.
constexpr std::uint8_t level_of(std::uint16_t intensity_q8) {
    return static_cast<std::uint8_t>(intensity_q8 >= 0xFF80 ? 255 : (intensity_q8 + 0x80) >> 8);
}

}  // namespace detail
FXR_END_NAMESPACE
