// x^n in integers, for the specular term of the Phong model (6.8)/(6.9):
//   I = Ia ka + Ii (kd (L.N) + ks (R.V)^n),   n the shininess.
#pragma once

#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/scene.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {

// Q0.32   uint32   [0, 1)   2.3e-10   the running power inside power_q30: raw = value * 2^32; two
//                                     more bits than Q2.30, and 1 itself (not representable) is
//                                     handled apart.
inline constexpr int kQ0_32 = 32;

// a b in Q0.32, rounded to nearest (halves up): error at most 2^-33. a, b < 2^32 give a product
// below 2^32 - 1, so it fits. One 32 x 32 -> 64-bit multiply-accumulate (UMLAL on a Cortex-M3).
constexpr std::uint32_t mul_q0_32(std::uint32_t a, std::uint32_t b) {
    constexpr std::uint64_t kHalf = std::uint64_t{1} << (kQ0_32 - 1);
    return static_cast<std::uint32_t>((std::uint64_t{a} * b + kHalf) >> kQ0_32);
}

// x^n for x in Q2.30 with 0 <= x <= 2^30 (i.e. [0, 1]); the result is Q2.30 in [0, 2^30].
// n in [0, kMaxShininess]; x^0 = 1, also for x = 0. Inputs outside the domain are clamped into it
// (x < 0 -> 0, x > 2^30 -> 2^30, n < 0 -> 0, n > kMaxShininess -> kMaxShininess).
//
// Method: binary exponentiation from the top bit of n down (square, then times x where the bit is
// set), in Q0.32 with rounded products, then rounded to Q2.30. x = 1 returns 1 exactly. Stops with
// 0 as soon as the running power underflows to 0 (every later product would be 0 too).
// Multiplications: floor(log2 n) squarings + (ones in n) - 1 products by x: 7 for n = 128, 10 for
// n = 1024, at most 18 (n = 1023). Only 32 x 32 -> 64-bit products and shifts: no division.
//
// Error bound, |power_q30(x, n) / 2^30 - x^n| <= (n + 3) * 2^-33 for n >= 1 (n = 0 and n = 1 are
// exact), so <= 1027 * 2^-33 = 1.2e-7 (2^-22.99, 128.4 Q2.30 units) over the whole domain.
// Proof: let p_k be the computed Q0.32 value of x^k, e_k = |p_k - x^k|. x < 1 is exact in Q0.32
// (e_1 = 0). p_k is the rounded product of some p_i and p_j, i + j = k, and p_i p_j - x^i x^j =
// p_i (p_j - x^j) + x^j (p_i - x^i) with p_i < 1, x^j <= 1: e_k <= e_i + e_j + 2^-33 (rounding).
// By induction e_k <= (k - 1) 2^-33; the final rounding to Q2.30 adds at most 2^-31 = 4 * 2^-33.
// Measured, the error comes to nearly 3/4 of the bound for x just below 1, since rounding the square
// of 1 - d drops d^2 every time: at most 93 units (8.7e-8 = 2^-23.46, at x = 2^30 - 8190 and
// n = 1022) over every n and every x in [2^30 - 2^16, 2^30]; 87 units on the x of
// tests/unit/power_test.cpp, which checks the bound for every n.
//
// Monotonic: non-decreasing in x for each n (each rounded product is non-decreasing in its
// operands, and the sequence of operations depends on n only; x < 1 gives at most 2^30 - 1). For
// x < 1 it does not increase with n on every x checked (all n, every x in [2^30 - 2^18, 2^30) and
// every 997th below: 1.3e9 cases), but that is not proven.
constexpr std::uint32_t power_q30(std::int64_t x_q30, int n) {
    const int exponent = n < 0 ? 0 : (n > kMaxShininess ? kMaxShininess : n);
    const std::int64_t x = x_q30 < 0 ? 0 : (x_q30 > kOneQ30 ? kOneQ30 : x_q30);
    constexpr std::uint32_t kOne = std::uint32_t{1} << kQ30;
    if (exponent == 0 || x == kOneQ30) return kOne;
    const std::uint32_t x_q0_32 = static_cast<std::uint32_t>(x) << (kQ0_32 - kQ30);  // exact, < 2^32
    std::uint32_t power_q0_32 = x_q0_32;  // x^(n >> (bit + 1)) at the top of the loop
    const unsigned bits = static_cast<unsigned>(exponent);
    for (int bit = bit_length(bits) - 2; bit >= 0; --bit) {
        if (power_q0_32 == 0) return 0;
        power_q0_32 = mul_q0_32(power_q0_32, power_q0_32);
        if (((bits >> bit) & 1u) != 0) power_q0_32 = mul_q0_32(power_q0_32, x_q0_32);
    }
    // To Q2.30, rounded (halves up). x <= 1 - 2^-30 makes x_q0_32 <= 2^32 - 4, and a rounded
    // product of two such values is at most 2^32 - 8: the sum does not overflow, and the result is
    // at most 2^30 - 1.
    constexpr int kDrop = kQ0_32 - kQ30;
    return (power_q0_32 + (std::uint32_t{1} << (kDrop - 1))) >> kDrop;
}

}  // namespace detail
FXR_END_NAMESPACE
