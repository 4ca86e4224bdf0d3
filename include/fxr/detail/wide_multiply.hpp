// 32 x 32 -> 64-bit products. Every Cortex-M from the M3 on has them as one instruction (smull,
// umull); the M0 and M0+ (Armv6-M) multiply only 32 x 32 -> 32, and for int64{a} * b the compiler
// calls libgcc's 64 x 64-bit __aeabi_lmul, some 40 instructions. From 16-bit halves the same
// product takes four 32-bit multiplications and additions (GCC 12 makes 42 instructions of
// mul_wide's for the M0+: no faster than the call yet, but no call). The value is the exact
// product on every CPU; only the instructions differ.
#pragma once

#include <cstdint>
#include <type_traits>

#include <fxr/config.hpp>

FXR_BEGIN_NAMESPACE

#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
inline constexpr bool kNativeWideMultiply = false;
#else
inline constexpr bool kNativeWideMultiply = true;
#endif

// a * b for any int32 a, b.
constexpr std::int64_t mul_wide(std::int32_t a, std::int32_t b) {
    if (kNativeWideMultiply || std::is_constant_evaluated()) return std::int64_t{a} * b;
    // a = a_high 2^16 + a_low with a_high signed (|a_high| <= 2^15) and a_low in [0, 2^16), b alike:
    // the cross products stay within int32 and their sum within int64.
    const std::int32_t a_high = a >> 16, b_high = b >> 16;
    const std::uint32_t a_low = static_cast<std::uint32_t>(a) & 0xFFFF, b_low = static_cast<std::uint32_t>(b) & 0xFFFF;
    const std::int64_t cross = std::int64_t{a_high * static_cast<std::int32_t>(b_low)} + std::int64_t{static_cast<std::int32_t>(a_low) * b_high};
    return std::int64_t{a_high * b_high} * 4294967296 + cross * 65536 + std::int64_t{a_low * b_low};
}

// a * b for any uint32 a, b.
constexpr std::uint64_t umul_wide(std::uint32_t a, std::uint32_t b) {
    if (kNativeWideMultiply || std::is_constant_evaluated()) return std::uint64_t{a} * b;
    const std::uint32_t a_high = a >> 16, a_low = a & 0xFFFF, b_high = b >> 16, b_low = b & 0xFFFF;
    const std::uint64_t cross = std::uint64_t{a_high * b_low} + a_low * b_high;  // below 2^33
    return (std::uint64_t{a_high * b_high} << 32) + (cross << 16) + a_low * b_low;
}

// a * b for an int64 a and an int32 b whose product fits int64. Modulo 2^64, with a = a_high 2^32
// + a_low and b = b_unsigned - 2^32 [b < 0]: a b = a_low b_unsigned - [b < 0] a_low 2^32 +
// a_high b 2^32, one wide product and one 32-bit one; the exact product is that residue.
constexpr std::int64_t mul_64_by_32(std::int64_t a, std::int32_t b) {
    if (kNativeWideMultiply || std::is_constant_evaluated()) return a * b;
    const auto a_low = static_cast<std::uint32_t>(a), a_high = static_cast<std::uint32_t>(static_cast<std::uint64_t>(a) >> 32);
    const auto b_unsigned = static_cast<std::uint32_t>(b);
    std::uint64_t product = umul_wide(a_low, b_unsigned) + (std::uint64_t{a_high * b_unsigned} << 32);
    if (b < 0) product -= std::uint64_t{a_low} << 32;
    return static_cast<std::int64_t>(product);
}

FXR_END_NAMESPACE
