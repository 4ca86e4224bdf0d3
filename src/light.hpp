// Intensity of a point lit by one light (lab 6.7): ambient + diffuse, as 0-255 levels.
#pragma once

#include <cstdint>

#include "vec.hpp"

namespace fxr {

// Light intensities Ia, Ii are levels 0-255; reflection coefficients ka, kd are Q1.15 in [0, 1].
struct Lighting {
    Vec3q16 light_position;        // in the scene, Q16.16 (within 1024 units)
    std::int32_t ambient_level;    // Ia, 0-255
    std::int32_t ambient_k_q15;    // ka
    std::int32_t diffuse_level;    // Ii, 0-255
    std::int32_t diffuse_k_q15;    // kd
    // A directional light: light_position is then the direction towards the light (the light at
    // infinity), the same L for every point.
    bool directional = false;
};

// Per-frame constants of (6.7): Ia*ka and Ii*kd in Q8.8.
struct LightTerms {
    Vec3q16 light_position;
    bool directional;
    Vec3q14 direction;        // unit L of a directional light
    std::int32_t ambient_q8;  // Ia * ka, 0..255 in Q8.8
    std::int32_t diffuse_q8;  // Ii * kd, 0..255 in Q8.8
};
LightTerms light_terms(const Lighting& lighting);

inline constexpr std::uint16_t kMaxIntensityQ8 = 0xFFFF;  // 255.996: full scale of Q8.8

// (6.7) I = Ia*ka + Ii*kd*max(0, L.N), L the unit vector from `point` to the light (or the
// directional light's direction), N a unit normal; Q8.8, saturated at 255.996. A zero normal (degenerate face) or a light at the point
// gives the ambient term alone.
std::uint16_t intensity_q8(const LightTerms& terms, const Vec3q14& normal, const Vec3q16& point);

// Rounds a Q8.8 intensity to the nearest 0-255 level.
constexpr std::uint8_t level_of(std::uint16_t intensity_q8) {
    return static_cast<std::uint8_t>(intensity_q8 >= 0xFF80 ? 255 : (intensity_q8 + 0x80) >> 8);
}

} // namespace fxr
