// Scaling an integer vector to unit length, for any magnitude that fits an int64 component.
#pragma once

#include <cstdint>

#include "fixed.hpp"
#include "vec.hpp"

namespace fxr {

// Rescales v so that its largest component has exactly 30 significant bits: enough for 2^-29
// relative precision, and small enough that x^2 + y^2 + z^2 < 3 * 2^60 fits an unsigned int64.
// Rounding the dropped bits keeps the direction to within 2^-29.
constexpr Vec3<std::int64_t> scale_to_30_bits(const Vec3<std::int64_t>& v) {
    std::uint64_t largest = abs_u64(v.x);
    if (abs_u64(v.y) > largest) largest = abs_u64(v.y);
    if (abs_u64(v.z) > largest) largest = abs_u64(v.z);
    const int shift = bit_length(largest) - 30;
    if (shift > 0) return {shift_round(v.x, shift), shift_round(v.y, shift), shift_round(v.z, shift)};
    const int up = -shift;  // v.x << up is below 2^30: no overflow
    return {v.x * (std::int64_t{1} << up), v.y * (std::int64_t{1} << up), v.z * (std::int64_t{1} << up)};
}

// v / |v| with `frac_bits` fractional bits (14 for Q1.14, 30 for Q2.30); the zero vector stays
// zero. Error per component: below 2^-frac_bits (rounding) plus 2^-28.
template <typename T>
constexpr Vec3<T> normalize(const Vec3<std::int64_t>& v, int frac_bits) {
    if (v.x == 0 && v.y == 0 && v.z == 0) return {0, 0, 0};
    const Vec3<std::int64_t> s = scale_to_30_bits(v);
    const std::uint64_t length_sq = static_cast<std::uint64_t>(s.x * s.x) +
                                    static_cast<std::uint64_t>(s.y * s.y) +
                                    static_cast<std::uint64_t>(s.z * s.z);
    // |s| >= 2^29 because one component has 30 bits; |c| <= |s|, so |c| << frac_bits / |s| <= 2^frac_bits.
    // One Divisor for the three components: on 32-bit CPUs one reciprocal, no library division.
    const Divisor length = make_divisor(isqrt64(length_sq));
    const auto unit = [&](std::int64_t c) { return static_cast<T>(div_round(c * (std::int64_t{1} << frac_bits), length)); };
    return {unit(s.x), unit(s.y), unit(s.z)};
}

constexpr Vec3q14 normalize_q14(const Vec3<std::int64_t>& v) { return normalize<std::int16_t>(v, kQ14); }
constexpr Vec3q30 normalize_q30(const Vec3<std::int64_t>& v) { return normalize<std::int32_t>(v, kQ30); }

template <typename T>
constexpr Vec3<std::int64_t> widen(const Vec3<T>& v) {
    return {v.x, v.y, v.z};
}

} // namespace fxr
