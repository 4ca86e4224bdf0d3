// The float reference's numbers: the core's fixed-point values as exact doubles, and its unit vector.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include <glm/glm.hpp>

#include <fxr/fixed.hpp>
#include <fxr/vec.hpp>

namespace fxr::host {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
inline constexpr double kNearMin = 1.0 / 64;  // the core's kNearMinQ16

inline double from_q16(std::int32_t v) { return std::ldexp(static_cast<double>(v), -kQ16); }
inline double from_q15(std::int32_t v) { return std::ldexp(static_cast<double>(v), -kQ15); }
inline glm::dvec3 from_q16(const Vec3q16& v) { return {from_q16(v.x), from_q16(v.y), from_q16(v.z)}; }
inline glm::dvec3 from_q32(const Vec3q32& v) {
    return {std::ldexp(static_cast<double>(v.x), -kQ32), std::ldexp(static_cast<double>(v.y), -kQ32),
            std::ldexp(static_cast<double>(v.z), -kQ32)};
}

// v / |v|, the zero vector staying zero (as the core's normalize).
inline glm::dvec3 unit_or_zero(const glm::dvec3& v) {
    const double length = glm::length(v);
    return length > 0 ? v / length : glm::dvec3(0);
}

}  // namespace fxr::host
