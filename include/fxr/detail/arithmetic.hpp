// The integer operations behind the fixed-point formats of fixed.hpp: rounded shifts and divisions,
// reciprocals that turn a triangle's divisions into multiplications, exact floor division that needs
// no 64-bit library division on a 32-bit CPU, and the integer square root. Part of the core's
// implementation (for targets of your own, custom_target.hpp), not of its interface.
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <type_traits>

#include <fxr/config.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/wide_multiply.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {

// Number of significant bits of v (0 for 0): the position of the highest set bit plus one.
constexpr int bit_length(std::uint64_t v) { return static_cast<int>(std::bit_width(v)); }

constexpr std::uint64_t abs_u64(std::int64_t v) {
    return v < 0 ? std::uint64_t{0} - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
}

// |v| for any int32 (2^31 for the most negative).
constexpr std::uint32_t abs_u32(std::int32_t v) {
    return v < 0 ? 0u - static_cast<std::uint32_t>(v) : static_cast<std::uint32_t>(v);
}

// Arithmetic shift right by s >= 0, rounding half away from zero; no overflow for any int64.
constexpr std::int64_t shift_round(std::int64_t v, int s) {
    if (s <= 0) return v;
    const std::uint64_t magnitude = ((abs_u64(v) >> (s - 1)) + 1) >> 1;
    return v < 0 ? -static_cast<std::int64_t>(magnitude) : static_cast<std::int64_t>(magnitude);
}

// Division rounded to nearest, half away from zero. den > 0.
constexpr std::int64_t div_round(std::int64_t num, std::int64_t den) {
    return num >= 0 ? (num + den / 2) / den : -((-num + den / 2) / den);
}

// m * f <= bound, exactly, for any m < 2^32 and f, bound < 2^64 (the product may pass 2^64): two
// 32 x 32-bit products, no 128-bit type and no library call on a 32-bit CPU.
constexpr bool product_at_most(std::uint32_t m, std::uint64_t f, std::uint64_t bound) {
    const std::uint64_t high = umul_wide(m, static_cast<std::uint32_t>(f >> 32));  // m f = high 2^32 + low
    const std::uint64_t low = umul_wide(m, static_cast<std::uint32_t>(f));
    if ((high >> 32) != 0) return false;  // m f >= 2^64 > bound
    const std::uint64_t sum = (high << 32) + low;
    return sum >= low && sum <= bound;  // sum < low: carried past 2^64
}

constexpr std::int32_t clamp_i32(std::int64_t v, std::int32_t lo, std::int32_t hi) {
    return v < lo ? lo : (v > hi ? hi : static_cast<std::int32_t>(v));
}

constexpr std::int32_t min3_i32(std::int32_t a, std::int32_t b, std::int32_t c) {
    return a < b ? (a < c ? a : c) : (b < c ? b : c);
}
constexpr std::int32_t max3_i32(std::int32_t a, std::int32_t b, std::int32_t c) {
    return a > b ? (a > c ? a : c) : (b > c ? b : c);
}

// floor((2^63 - 1) / d) for d in [2^31, 2^32); the result lies in [2^31, 2^32). Two 32-bit
// divisions by d's top 16 bits plus one (an under-estimate of d / 2^16), each quotient digit then
// corrected by a few subtractions: a 32-bit CPU with a 32-bit divider never calls a 64-bit library
// division.
constexpr std::uint32_t reciprocal_digits_portable(std::uint32_t d) {
    const std::uint32_t divisor_estimate = (d >> 16) + 1;  // <= 2^16
    std::uint64_t remainder = (std::uint64_t{1} << 63) - 1;
    const std::uint64_t d_high = std::uint64_t{d} << 16;
    // High digit: remainder / (d * 2^16) is below 2^16.
    std::uint32_t high = static_cast<std::uint32_t>(remainder >> 32) / divisor_estimate;
    remainder -= umul_wide(high, d) << 16;  // high d_high
    while (remainder >= d_high) {
        remainder -= d_high;
        ++high;
    }
    // Low digit: remainder < d * 2^16 < 2^48, so remainder >> 16 fits 32 bits.
    std::uint32_t low = static_cast<std::uint32_t>(remainder >> 16) / divisor_estimate;
    remainder -= umul_wide(low, d);
    while (remainder >= d) {
        remainder -= d;
        ++low;
    }
    return (high << 16) + low;
}

// The same value, by the native 64-bit division where the CPU has one. Both are the exact floor,
// so frames are bit-identical on every CPU.
constexpr std::uint32_t reciprocal_digits(std::uint32_t d) {
    if constexpr (sizeof(void*) >= 8) {
        return static_cast<std::uint32_t>(((std::uint64_t{1} << 63) - 1) / d);
    } else {
        return reciprocal_digits_portable(d);
    }
}

// A reciprocal as a 32-bit mantissa and a binary exponent: 1/v ~ mantissa / 2^shift with a
// relative error below 2^-30. It turns a triangle's divisions into multiplications.
struct Reciprocal {
    std::uint32_t mantissa;  // in [2^31, 2^32)
    int shift;               // in [32, 95]
};

// For v in [1, 2^64).
constexpr Reciprocal reciprocal(std::uint64_t v) {
    const int bits = bit_length(v);
    // d: the top 32 bits of v (a relative error below 2^-31); 1/v = (2^63 / d) / 2^(bits + 31).
    const std::uint32_t d = static_cast<std::uint32_t>(bits <= 32 ? v << (32 - bits) : v >> (bits - 32));
    return {reciprocal_digits(d), bits + 31};
}

// round(a * mantissa / 2^shift) with halves rounded up, i.e. floor((a m + 2^(shift-1)) / 2^shift),
// for |a| < 2^62 and shift in [1, 95], saturated at +-2^62. The product has up to 96 bits: formed
// from 32 x 32-bit partial products (a 32-bit CPU needs no library call), or as __int128 where the
// compiler has it, which is the same value.
FXR_FORCE_INLINE constexpr std::int64_t mul_shift_portable(std::int64_t a, std::uint32_t mantissa, int shift) {
    const std::uint64_t magnitude = abs_u64(a);
    const std::uint64_t low = umul_wide(static_cast<std::uint32_t>(magnitude), mantissa);
    const std::uint64_t high = umul_wide(static_cast<std::uint32_t>(magnitude >> 32), mantissa);
    if (shift >= 33) {
        // The common case (a reciprocal's shift): t = floor(P / 2^32) = high + floor(low / 2^32),
        // below 2^62 + 2^32, and floor(X / 2^s) = floor(floor(X / 2^32) / 2^(s-32)). With L the
        // low 32 bits of P, a >= 0 adds h = 2^(s-1) as 2^(s-33) to t; a < 0 adds h - 1, which is
        // 2^(s-33) - 1 to t and 2^32 - 1 to L: one more unless L = 0. The result is below 2^61:
        // no saturation.
        const std::uint64_t t = high + (low >> 32);
        const std::uint64_t add = (std::uint64_t{1} << (shift - 33)) - (a < 0 && (low & 0xFFFFFFFF) == 0 ? 1 : 0);
        const std::uint64_t result = (t + add) >> (shift - 32);
        return a < 0 ? -static_cast<std::int64_t>(result) : static_cast<std::int64_t>(result);
    }
    // shift <= 32: |a| m = high * 2^32 + low as two 64-bit halves top:bottom; a >= 0 gives
    // floor((P + h) / 2^s), a < 0 -floor((P + h - 1) / 2^s), with P = |a| m, h = 2^(s-1).
    const std::uint64_t middle = (high & 0xFFFFFFFF) + (low >> 32);
    std::uint64_t top = (high >> 32) + (middle >> 32);
    std::uint64_t bottom = (middle << 32) | (low & 0xFFFFFFFF);
    const std::uint64_t add = (std::uint64_t{1} << (shift - 1)) - (a < 0 ? 1 : 0);
    bottom += add;
    if (bottom < add) ++top;
    constexpr std::uint64_t kLimit = std::uint64_t{1} << 62;
    std::uint64_t result = kLimit;
    if ((top >> shift) == 0) result = (bottom >> shift) | (top << (64 - shift));
    if (result > kLimit) result = kLimit;
    return a < 0 ? -static_cast<std::int64_t>(result) : static_cast<std::int64_t>(result);
}

constexpr std::int64_t mul_shift(std::int64_t a, std::uint32_t mantissa, int shift) {
#if defined(__SIZEOF_INT128__)
    const __int128 product = __int128{a} * mantissa;
    if (shift > 32) {
        // floor((p + 2^(s-1)) / 2^s) = floor((floor(p / 2^32) + 2^(s-33)) / 2^(s-32)), and
        // |p| / 2^32 < 2^63: two 64-bit steps, no saturation needed (the result is below 2^62).
        const std::int64_t high = static_cast<std::int64_t>(product >> 32);
        return (high + (std::int64_t{1} << (shift - 33))) >> (shift - 32);
    }
    constexpr __int128 kLimit = __int128{1} << 62;
    const __int128 rounded = (product + (__int128{1} << (shift - 1))) >> shift;
    return static_cast<std::int64_t>(rounded > kLimit ? kLimit : (rounded < -kLimit ? -kLimit : rounded));
#else
    return mul_shift_portable(a, mantissa, shift);
#endif
}

// floor(n / d) for d > 0, given r = reciprocal(d), for |n| < 2^62 and |n / d| < 2^62: a rounded
// product (relative error below 2^-29), refined once by the remainder (then off by less than 2)
// and corrected by a step or two. Multiplications only.
constexpr std::int64_t floor_div_by_reciprocal(std::int64_t n, std::int64_t d, Reciprocal r) {
    std::int64_t q = mul_shift(n, r.mantissa, r.shift);
    q += mul_shift(n - q * d, r.mantissa, r.shift);
    while (q * d > n) --q;
    while ((q + 1) * d <= n) ++q;
    return q;
}

// floor(n / d) for quotients below 2^31, d in [1, 2^30), by one reciprocal of d: a vertex's depth
// z divides its three projections, the frame's depth span every vertex's (z - n) 2^30. With b the bit length of d, r = floor((2^(31 + b) - 1) / d)
// lies in [2^31, 2^32), from reciprocal_digits (two 32-bit divisions where the CPU has no 64-bit
// one). For n < 2^31 d (so n < 2^(31 + b)) the top bits n' = floor(n / 2^(b-1)) fit 32 bits, and
// n' r / 2^32 falls short of n / d by less than 3 (n' drops below 1 of n / 2^(b-1), r below 1 of
// 2^(31+b) / d, the floor 1): one 32 x 32-bit product gives the quotient within 3 below, the
// remainder n - q d (another product) the steps up.
struct SmallQuotientDivisor {
    std::uint32_t d;
    std::uint32_t reciprocal;
    int bits;
};

constexpr SmallQuotientDivisor make_small_quotient_divisor(std::uint32_t d) {
    const int bits = bit_length(d);
    return {d, reciprocal_digits(d << (32 - bits)), bits};
}

// n in [0, 2^31 d), d < 2^30. The remainder of the estimate, n - q d, lies in [0, 3 d), below
// 2^32: the low words give it.
// n's top bits come from its two words by 32-bit shifts: a 64-bit shift by a variable amount takes
// twice the instructions on a 32-bit CPU.
constexpr std::uint32_t small_quotient(std::uint64_t n, const SmallQuotientDivisor& s) {
    const int shift = s.bits - 1;  // in [0, 29]
    const auto low = static_cast<std::uint32_t>(n), high = static_cast<std::uint32_t>(n >> 32);
    const std::uint32_t top = (low >> shift) | ((high << 1) << (31 - shift));  // n < 2^31 d: below 2^32
    auto q = static_cast<std::uint32_t>(umul_wide(top, s.reciprocal) >> 32);
    for (std::uint32_t remainder = static_cast<std::uint32_t>(n) - q * s.d; remainder >= s.d; remainder -= s.d) ++q;
    return q;
}

// 32-bit division in one instruction: every 64-bit CPU, Armv7-M and Armv8-M (sdiv, udiv); not
// Armv6-M (the M0 and M0+) or Armv7-A parts without the division extension (__aeabi_idiv).
#if defined(__arm__) && !defined(__ARM_FEATURE_IDIV)
inline constexpr bool kNativeDivision32 = false;
#else
inline constexpr bool kNativeDivision32 = true;
#endif

// floor((2^32 - 1) / m) for m in (2^15, 2^16], without a division instruction (Armv6-M calls
// __aeabi_uidiv, some 140 instructions for this quotient). A seed from m's top bits is at most
// 1,024 below the floor (128 steps of m, each seed the quotient at its step's end); each round adds
// e q / 2^32 for the remainder e = 2^32 - 1 - m q, with operands cut to 16 bits so that the
// product fits 32 bits. q <= 2^32 / m, so a round never passes the floor: the first leaves q at
// most 8 below it (e < 9 m), the second at most 1, which the last step takes. Exact: the test
// runs every m.
inline constexpr std::array<std::uint16_t, 128> kAllOnesQuotientSeeds = [] {
    std::array<std::uint16_t, 128> seeds{};
    for (std::uint32_t i = 0; i < seeds.size(); ++i)
        seeds[i] = static_cast<std::uint16_t>(0xFFFFFFFFu / ((1u << 15) + 256 * (i + 1)) - 0xFFFFu);
    return seeds;
}();
constexpr std::uint32_t all_ones_quotient_words(std::uint32_t m) {
    std::uint32_t q = 0xFFFFu + detail::kAllOnesQuotientSeeds[(m - (1u << 15) - 1) >> 8];
    std::uint32_t remainder = 0xFFFFFFFFu - m * q;  // below 1025 m < 2^27
    q += ((remainder >> 10) * (q >> 1)) >> 21;
    remainder = 0xFFFFFFFFu - m * q;  // below 9 m < 2^20
    q += ((remainder >> 5) * (q >> 1)) >> 26;
    return 0xFFFFFFFFu - m * q >= m ? q + 1 : q;
}

constexpr std::uint32_t all_ones_quotient(std::uint32_t m) {
    if (kNativeDivision32 || std::is_constant_evaluated()) return 0xFFFFFFFFu / m;
    return all_ones_quotient_words(m);
}

// floor((2^63 - 1) / d) or at most 3 below it, for d in [2^31, 2^32), from one 32-bit quotient
// (where reciprocal_digits_portable has two and loops of 64-bit corrections): r0 = (2^32 - 1) /
// ((d >> 16) + 1) 2^15, below 2^63 / d by a relative e < 3 2^-16, and the series 2^63 / d =
// r0 (1 + e + e^2 + e^3 ...) to its third term, e = (2^63 - r0 d) / 2^63 from one product; each
// term floored, the tail r0 e^3 below 2^-11: the sum falls short of 2^63 / d by less than 3 and
// is below it (so at most floor((2^63 - 1) / d)).
constexpr std::uint32_t reciprocal_digits_estimate(std::uint32_t d) {
    const std::uint32_t r0 = all_ones_quotient((d >> 16) + 1) << 15;                         // in [2^31 - 2^15, 2^32)
    const std::uint64_t shortfall = (std::uint64_t{1} << 63) - umul_wide(d, r0);             // 2^63 e, below 2^49
    const auto shortfall_high = static_cast<std::uint32_t>(shortfall >> 17);                 // 2^46 e
    const auto first = static_cast<std::uint32_t>(umul_wide(r0, shortfall_high) >> 46);      // r0 e < 2^18
    const auto second = static_cast<std::uint32_t>(umul_wide(first, shortfall_high) >> 46);  // r0 e^2 < 10
    return r0 + first + second;
}

// A SmallQuotientDivisor of d in [2, 2^28) by reciprocal_digits_estimate, for a divisor used a few
// times: small_quotient's estimate then falls short by less than 3 + 3 n / 2^(31 + bits), below 6,
// and the remainder it steps up by stays below 6 d < 2^31: still the exact floor, for n < 2^31 d.
// The same quotients on every CPU.
constexpr SmallQuotientDivisor make_small_quotient_divisor_estimate(std::uint32_t d) {
    const auto bits = static_cast<int>(std::bit_width(d));
    return {d, reciprocal_digits_estimate(d << (32 - bits)), bits};
}

// A divisor, possibly used several times. Where the CPU has no 64-bit divider (32-bit ARM: a
// library call of some hundred cycles) it carries its reciprocal and each division is a few
// multiplications; on 64-bit CPUs the native division. Both give the exact floor: bit-identical
// frames everywhere.
inline constexpr bool kNativeDivision64 = sizeof(void*) >= 8;

struct Divisor {
    std::int64_t value;  // > 0
    Reciprocal inverse;  // of value, where !kNativeDivision64
};

constexpr Divisor make_divisor(std::int64_t d) {
    return {d, kNativeDivision64 ? Reciprocal{0, 0} : reciprocal(static_cast<std::uint64_t>(d))};
}

// floor(n / d) exactly; |n| < 2^62.
constexpr std::int64_t floor_div(std::int64_t n, const Divisor& d) {
    if constexpr (kNativeDivision64) {
        const std::int64_t q = n / d.value;
        return (n % d.value != 0 && n < 0) ? q - 1 : q;
    } else {
        return floor_div_by_reciprocal(n, d.value, d.inverse);
    }
}

// div_round(n, d): halves away from zero; |n| + d/2 < 2^62.
constexpr std::int64_t div_round(std::int64_t n, const Divisor& d) {
    return n >= 0 ? floor_div(n + d.value / 2, d) : -floor_div(-n + d.value / 2, d);
}

// floor(n / d) for a divisor used once.
constexpr std::int64_t floor_div(std::int64_t n, std::int64_t d) { return floor_div(n, make_divisor(d)); }

// floor(n / d) and the remainder n - floor(n / d) d, in [0, d), for a divisor used once; |n| < 2^62,
// d > 0. One native division gives both where the CPU has it.
struct FloorDivision {
    std::int64_t quotient;
    std::int64_t remainder;
};

constexpr FloorDivision floor_divmod(std::int64_t n, std::int64_t d) {
    if constexpr (kNativeDivision64) {
        const std::int64_t q = n / d, r = n % d;
        return r < 0 ? FloorDivision{q - 1, r + d} : FloorDivision{q, r};
    } else {
        const std::int64_t q = floor_div(n, d);
        return {q, n - q * d};
    }
}

// floor(n / d) and its remainder, in [0, d), in 32 bits; d > 0. C++'s division truncates towards
// zero: one step down where the remainder is negative. (One instruction each where the CPU
// divides, __aeabi_idivmod on Armv6-M.)
struct FloorDivision32 {
    std::int32_t quotient;
    std::int32_t remainder;
};
constexpr FloorDivision32 floor_divmod32(std::int32_t n, std::int32_t d) {
    const std::int32_t q = n / d, r = n % d;
    return r < 0 ? FloorDivision32{q - 1, r + d} : FloorDivision32{q, r};
}

// The 32-bit path on any CPU (for tests).
constexpr std::int64_t floor_div_portable(std::int64_t n, std::int64_t d) {
    return floor_div_by_reciprocal(n, d, reciprocal(static_cast<std::uint64_t>(d)));
}

// shift_round for |v| < 2^62, without branches: (v + 2^(s-1) - [v < 0]) >> s is the same value.
constexpr std::int64_t shift_round_bounded(std::int64_t v, int s) {
    return (v + (std::int64_t{1} << (s - 1)) - (v < 0 ? 1 : 0)) >> s;
}

// 1/sqrt(M) for M = m / 2^30 in [1, 4), Q2.30 in (2^29, 2^30]: a table of 48 first guesses (the
// top 6 bits of m; relative error below 1.6 %) and two Newton steps y' = y (3 - M y^2) / 2, each
// squaring the relative error (times 3/2): below 2^-22 in all, no division.
struct InverseSqrtTable {
    std::uint32_t guess_q30[48];  // 1/sqrt((i + 16.5) / 16) for m >> 26 = i + 16
};
constexpr InverseSqrtTable make_inverse_sqrt_table() {
    // 1/sqrt((i + 16.5) / 16) * 2^30 = sqrt(2^65 / (2 (i + 16) + 1)), its root taken bit by bit
    // (at compile time only).
    const auto floor_sqrt = [](std::uint64_t v) {
        std::uint64_t root = 0, bit = std::uint64_t{1} << 62;
        while (bit > v) bit >>= 2;
        for (; bit != 0; bit >>= 2) {
            if (v >= root + bit) {
                v -= root + bit;
                root = (root >> 1) + bit;
            } else {
                root >>= 1;
            }
        }
        return static_cast<std::uint32_t>(root);
    };
    InverseSqrtTable table{};
    for (std::uint64_t i = 0; i < 48; ++i)
        table.guess_q30[i] = floor_sqrt(((std::uint64_t{1} << 63) / (2 * (i + 16) + 1)) << 2);
    return table;
}
inline constexpr InverseSqrtTable kInverseSqrtTable = make_inverse_sqrt_table();

constexpr std::uint32_t inverse_sqrt_q30(std::uint32_t m) {         // m in [2^30, 2^32)
    std::uint32_t y = kInverseSqrtTable.guess_q30[(m >> 26) - 16];  // within 2 % of 2^30 / sqrt(M)
    for (int step = 0; step < 2; ++step) {
        const auto y2 = static_cast<std::uint32_t>(umul_wide(y, y) >> 30);    // y^2, Q2.30, below 2^31
        const auto my2 = static_cast<std::uint32_t>(umul_wide(y2, m) >> 30);  // M y^2, Q2.30, near 1
        y = static_cast<std::uint32_t>(umul_wide(y, (3u << 30) - my2) >> 31);
    }
    return y;
}

// floor(sqrt(v)) for any 64-bit v, exactly, with multiplications only. With v ~ m 2^e (m in
// [2^30, 2^32), e even) and y = inverse_sqrt_q30(m) ~ 2^45 / sqrt(m):
//   r0 = m y / 2^(45 - e/2)                          within 2^-21 of sqrt(v) (below 2^11 off)
//   r1 = r0 + (v - r0^2) y' / 2^(31 + e/2)            Newton's step, with y' = y / 2^15 standing
//                                                     for 2^(30 + e/2) / r0: within 1 or so
// and then r1 stepped down while r1^2 > v and up while (r1 + 1)^2 <= v, which makes it exact
// whatever the estimate. |v - r0^2| < 2^45 and y' < 2^16: the product fits int64.
constexpr std::uint32_t isqrt64(std::uint64_t v) {
    if (v < 2) return static_cast<std::uint32_t>(v);
    int e = bit_length(v) - 32;
    if (e % 2 != 0) ++e;  // in [-30, 32]
    const auto m = static_cast<std::uint32_t>(e >= 0 ? v >> e : v << -e);
    const std::uint64_t y = inverse_sqrt_q30(m);
    std::uint64_t r0 = (std::uint64_t{m} * y) >> (45 - e / 2);
    if (r0 > 0xFFFFFFFFu) r0 = 0xFFFFFFFFu;
    const auto residual = static_cast<std::int64_t>(v - r0 * r0);  // wraps back into range
    std::int64_t r1 = static_cast<std::int64_t>(r0) + ((residual * static_cast<std::int64_t>(y >> 15)) >> (31 + e / 2));
    if (r1 > 0xFFFFFFFF) r1 = 0xFFFFFFFF;
    if (r1 < 0) r1 = 0;
    auto root = static_cast<std::uint64_t>(r1);
    while (root * root > v) --root;
    while (root < 0xFFFFFFFFu && (root + 1) * (root + 1) <= v) ++root;
    return static_cast<std::uint32_t>(root);
}

}  // namespace detail
FXR_END_NAMESPACE
