// 32 x 32 -> 64-bit products. Every Cortex-M from the M3 on has them as one instruction (smull,
// umull); the M0 and M0+ (Armv6-M) multiply only 32 x 32 -> 32, and for int64{a} * b the compiler
// calls libgcc's 64 x 64-bit __aeabi_lmul, some 40 instructions. From 16-bit halves the same
// product takes four 32-bit multiplications and additions in 32-bit words (written as 64-bit sums,
// GCC 12 made 42 instructions of them for the M0+). The value is the exact product on every CPU;
// only the instructions differ.
#pragma once

#include <cstdint>
#include <type_traits>

#include <fxr/config.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {

#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
inline constexpr bool kNativeWideMultiply = false;
#else
inline constexpr bool kNativeWideMultiply = true;
#endif

// a * b for any uint32 a, b, in 32-bit words: four 32 x 32 -> 32-bit products of 16-bit halves,
// the middle two summed with their carry (bit 32 of the sum, 2^48 of the product), the low word's
// carry into the high word. What the M0+ runs; exact on every CPU (tested against the native product).
constexpr std::uint64_t umul_wide_words(std::uint32_t a, std::uint32_t b) {
    const std::uint32_t a_low = a & 0xFFFF, a_high = a >> 16, b_low = b & 0xFFFF, b_high = b >> 16;
    const std::uint32_t low = a_low * b_low, high = a_high * b_high;
    const std::uint32_t cross_first = a_high * b_low;
    const std::uint32_t cross = cross_first + a_low * b_high;  // modulo 2^32
    const std::uint32_t cross_carry = cross < cross_first ? 0x10000u : 0u;
    const std::uint32_t result_low = low + (cross << 16);
    const std::uint32_t result_high = high + (cross >> 16) + cross_carry + (result_low < low ? 1u : 0u);
    return (std::uint64_t{result_high} << 32) | result_low;
}

// a * b for any int32 a, b, from the unsigned product: with a = a_u - 2^32 [a < 0] and b alike,
// a b = a_u b_u - 2^32 (b_u [a < 0] + a_u [b < 0]) modulo 2^64, the exact product.
constexpr std::int64_t mul_wide_words(std::int32_t a, std::int32_t b) {
    const auto a_unsigned = static_cast<std::uint32_t>(a), b_unsigned = static_cast<std::uint32_t>(b);
    const std::uint64_t product = umul_wide_words(a_unsigned, b_unsigned);
    const std::uint32_t high = static_cast<std::uint32_t>(product >> 32) - (a < 0 ? b_unsigned : 0u) -
                               (b < 0 ? a_unsigned : 0u);
    return static_cast<std::int64_t>((std::uint64_t{high} << 32) | static_cast<std::uint32_t>(product));
}

// a * b for any int32 a, b.
constexpr std::int64_t mul_wide(std::int32_t a, std::int32_t b) {
    if (kNativeWideMultiply || std::is_constant_evaluated()) return std::int64_t{a} * b;
    return mul_wide_words(a, b);
}

// a * b for any int32 a and |b| <= 2^15, in 32-bit words: with a = a_high 2^16 + a_low (a_low <
// 2^16, |a_high| <= 2^15), a b = a_high b 2^16 + a_low b, two products that fit int32 (|.| <= 2^30,
// |.| < 2^31). Two multiplications and a 64-bit add where the words take four and a call.
constexpr std::int64_t mul_wide_short_words(std::int32_t a, std::int32_t b) {
    const std::int32_t high = (a >> 16) * b,
                       low = static_cast<std::int32_t>(static_cast<std::uint32_t>(a) & 0xFFFF) * b;
    return std::int64_t{high} * 65536 + low;
}

// a * b for any int32 a and |b| <= 2^15.
constexpr std::int64_t mul_wide_short(std::int32_t a, std::int32_t b) {
    if (kNativeWideMultiply || std::is_constant_evaluated()) return std::int64_t{a} * b;
    return mul_wide_short_words(a, b);
}

// a * b for any uint32 a, b.
constexpr std::uint64_t umul_wide(std::uint32_t a, std::uint32_t b) {
    if (kNativeWideMultiply || std::is_constant_evaluated()) return std::uint64_t{a} * b;
    return umul_wide_words(a, b);
}

// a * b for an int64 a and an int32 b whose product fits int64, in 32-bit words. Modulo 2^64, with
// a = a_high 2^32 + a_low and b = b_unsigned - 2^32 [b < 0]: a b = a_low b_unsigned - [b < 0]
// a_low 2^32 + a_high b 2^32, one wide product and one 32-bit one; the exact product is that residue.
constexpr std::int64_t mul_64_by_32_words(std::int64_t a, std::int32_t b) {
    const auto a_low = static_cast<std::uint32_t>(a),
               a_high = static_cast<std::uint32_t>(static_cast<std::uint64_t>(a) >> 32);
    const auto b_unsigned = static_cast<std::uint32_t>(b);
    const std::uint64_t low = umul_wide_words(a_low, b_unsigned);
    const std::uint32_t high = static_cast<std::uint32_t>(low >> 32) + a_high * b_unsigned - (b < 0 ? a_low : 0u);
    return static_cast<std::int64_t>((std::uint64_t{high} << 32) | static_cast<std::uint32_t>(low));
}

constexpr std::int64_t mul_64_by_32(std::int64_t a, std::int32_t b) {
    if (kNativeWideMultiply || std::is_constant_evaluated()) return a * b;
    return mul_64_by_32_words(a, b);
}

}  // namespace detail
FXR_END_NAMESPACE
