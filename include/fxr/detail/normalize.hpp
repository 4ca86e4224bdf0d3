// Scaling an integer vector to unit length, for any magnitude that fits an int64 component.
#pragma once

#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include <fxr/vec.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {

// Rescales v so that its largest component has exactly 30 significant bits: enough for 2^-29
// relative precision, and small enough that x^2 + y^2 + z^2 < 3 * 2^60 fits an unsigned int64.
// Rounding the dropped bits keeps the direction to within 2^-29.
template <int F>
constexpr Vec3<std::int64_t, F> scale_to_30_bits(const Vec3<std::int64_t, F>& v) {
    std::uint64_t largest = abs_u64(v.x);
    if (abs_u64(v.y) > largest) largest = abs_u64(v.y);
    if (abs_u64(v.z) > largest) largest = abs_u64(v.z);
    const int shift = bit_length(largest) - 30;
    if (shift > 0) return {shift_round(v.x, shift), shift_round(v.y, shift), shift_round(v.z, shift)};
    const int up = -shift;  // v.x << up is below 2^30: no overflow
    return {v.x * (std::int64_t{1} << up), v.y * (std::int64_t{1} << up), v.z * (std::int64_t{1} << up)};
}

// v / |v| (of any format: only its direction counts) with kOut fractional bits (14 for Q1.14, 30
// for Q2.30); the zero vector stays zero. Error per component: below 2^-kOut (rounding) plus 2^-28.
template <typename T, int kOut, int F>
constexpr Vec3<T, kOut> normalize(const Vec3<std::int64_t, F>& v) {
    constexpr int frac_bits = kOut;
    if (v.x == 0 && v.y == 0 && v.z == 0) return {0, 0, 0};
    const Vec3<std::int64_t, F> s = scale_to_30_bits(v);
    const std::uint64_t length_sq = static_cast<std::uint64_t>(s.x * s.x) + static_cast<std::uint64_t>(s.y * s.y) +
                                    static_cast<std::uint64_t>(s.z * s.z);
    // |s| >= 2^29 because one component has 30 bits; |c| <= |s|, so |c| << frac_bits / |s| <= 2^frac_bits.
    // One Divisor for the three components: on 32-bit CPUs one reciprocal, no library division.
    const Divisor length = make_divisor(isqrt64(length_sq));
    const auto unit = [&](std::int64_t c) {
        return static_cast<T>(div_round(c * (std::int64_t{1} << frac_bits), length));
    };
    return {unit(s.x), unit(s.y), unit(s.z)};
}

template <int F>
constexpr Vec3q14 normalize_q14(const Vec3<std::int64_t, F>& v) {
    return normalize<std::int16_t, kQ14>(v);
}
template <int F>
constexpr Vec3q30 normalize_q30(const Vec3<std::int64_t, F>& v) {
    return normalize<std::int32_t, kQ30>(v);
}

// v / |v| in Q1.14 for a vector of any length, without a division or a square root loop: for
// per-pixel normals (Phong shading). v is first scaled so that its largest component has 20 bits
// (direction kept within 2^-20); then |v|^2 = m 2^e with m in [2^30, 2^32) and e even, and
// v / |v| = v (1/sqrt(m / 2^30)) / 2^((30 + e) / 2). Error per component below 2^-15 (rounding)
// plus 2^-19. The zero vector stays zero.
template <int F>
constexpr Vec3q14 renormalize_q14(const Vec3<std::int64_t, F>& v) {
    std::uint64_t largest = abs_u64(v.x);
    if (abs_u64(v.y) > largest) largest = abs_u64(v.y);
    if (abs_u64(v.z) > largest) largest = abs_u64(v.z);
    if (largest == 0) return {0, 0, 0};
    const int shift = bit_length(largest) - 20;
    const auto scaled = [shift](std::int64_t c) { return shift >= 0 ? c >> shift : c * (std::int64_t{1} << -shift); };
    // |c| < 2^20, the largest >= 2^19
    const auto x = static_cast<std::int32_t>(scaled(v.x)), y = static_cast<std::int32_t>(scaled(v.y)),
               z = static_cast<std::int32_t>(scaled(v.z));
    const auto length_sq =
        static_cast<std::uint64_t>(mul_wide(x, x) + mul_wide(y, y) + mul_wide(z, z));  // in [2^38, 3 * 2^40)
    int e = bit_length(length_sq) - 32;                                                // length_sq >> e below 2^32 ...
    if (e % 2 != 0) ++e;  // ... and at least 2^30 with e even
    const std::uint32_t m = static_cast<std::uint32_t>(e >= 0 ? length_sq >> e : length_sq << -e);
    const auto inverse_q30 = static_cast<std::int32_t>(inverse_sqrt_q30(m));  // <= 2^30
    const int down = kQ30 + (kQ30 + e) / 2 - kQ14;                            // c * inverse < 2^50
    const auto unit = [&](std::int32_t c) {
        return static_cast<std::int16_t>(shift_round_bounded(mul_wide(c, inverse_q30), down));
    };
    return {unit(x), unit(y), unit(z)};
}

}  // namespace detail
FXR_END_NAMESPACE
