// fixed.hpp: isqrt64 (exhaustive below 2^24, dense around perfect squares over the whole 64-bit
// range, extremes), shift_round and div_round (half away from zero, checked against exact
// references), bit_length, abs_u64 and clamp_i32. Expected values are worked out by hand or from
// an independent exact computation in the test (unsigned __int128, long double).

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace fxr {
namespace {
using namespace fxr::detail;  // the core's internals under test

using u128 = unsigned __int128;

// r == floor(sqrt(v)) exactly when r^2 <= v < (r + 1)^2 (in 128 bits: (2^32)^2 overflows 64).
bool is_floor_sqrt(std::uint64_t v, std::uint32_t r) {
    const u128 root = r;
    return root * root <= v && (root + 1) * (root + 1) > v;
}

TEST(Isqrt64, ExhaustiveBelow2To24) {
    // The expected root is tracked incrementally: it steps up exactly when v reaches (r + 1)^2.
    constexpr std::uint64_t kLimit = std::uint64_t{1} << 24;
    std::uint64_t expected = 0;
    std::uint64_t failures = 0, first_failure = 0;
    for (std::uint64_t v = 0; v < kLimit; ++v) {
        if ((expected + 1) * (expected + 1) == v) ++expected;
        if (isqrt64(v) != expected) {
            if (failures == 0) first_failure = v;
            ++failures;
        }
    }
    EXPECT_EQ(expected, 4095u);  // floor(sqrt(2^24 - 1)) = 2^12 - 1
    EXPECT_EQ(failures, 0u) << "first failing v = " << first_failure;
}

TEST(Isqrt64, SmallValuesByHand) {
    EXPECT_EQ(isqrt64(0), 0u);
    EXPECT_EQ(isqrt64(1), 1u);
    EXPECT_EQ(isqrt64(2), 1u);
    EXPECT_EQ(isqrt64(3), 1u);
    EXPECT_EQ(isqrt64(4), 2u);
    EXPECT_EQ(isqrt64(8), 2u);
    EXPECT_EQ(isqrt64(9), 3u);
    EXPECT_EQ(isqrt64(99), 9u);
    EXPECT_EQ(isqrt64(100), 10u);
    EXPECT_EQ(isqrt64(1000000), 1000u);
    EXPECT_EQ(isqrt64(999999), 999u);
}

TEST(Isqrt64, AroundPerfectSquaresOverTheWholeRange) {
    std::mt19937_64 rng(20240611);
    std::uint64_t failures = 0, first_k = 0;
    const auto check_k = [&](std::uint64_t k) {
        const std::uint64_t square = k * k;  // k < 2^32: fits 64 bits
        bool ok = isqrt64(square) == k && is_floor_sqrt(square, isqrt64(square));
        if (k > 0) ok = ok && isqrt64(square - 1) == k - 1 && is_floor_sqrt(square - 1, isqrt64(square - 1));
        // (k + 1)^2 - k^2 = 2k + 1 > 1, so k^2 + 1 still has root k (k^2 + 1 <= 2^64 - 2^33 + 2).
        if (k > 0) ok = ok && isqrt64(square + 1) == k && is_floor_sqrt(square + 1, isqrt64(square + 1));
        if (!ok) {
            if (failures == 0) first_k = k;
            ++failures;
        }
    };
    for (int i = 0; i < 1000000; ++i) check_k(rng() >> 32);
    for (std::uint64_t k = 0; k < 4096; ++k) check_k(k);  // every small root
    for (int b = 1; b <= 32; ++b) {                       // around every power of two
        const std::uint64_t p = std::uint64_t{1} << b;
        check_k(p - 1);
        if (b < 32) check_k(p);
        if (b < 32) check_k(p + 1);
    }
    check_k(0xFFFFFFFFu);
    EXPECT_EQ(failures, 0u) << "first failing k = " << first_k;
}

TEST(Isqrt64, RandomValuesOfEveryBitLength) {
    std::mt19937_64 rng(7);
    std::uint64_t failures = 0, first_v = 0;
    for (int bits = 1; bits <= 64; ++bits) {
        for (int i = 0; i < 20000; ++i) {
            std::uint64_t v = rng();
            if (bits < 64) v = (v >> (64 - bits)) | (std::uint64_t{1} << (bits - 1));
            if (!is_floor_sqrt(v, isqrt64(v))) {
                if (failures == 0) first_v = v;
                ++failures;
            }
        }
    }
    EXPECT_EQ(failures, 0u) << "first failing v = " << first_v;
}

TEST(Isqrt64, Extremes) {
    constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
    // (2^32 - 1)^2 = 2^64 - 2^33 + 1 <= 2^64 - 1 < (2^32)^2.
    EXPECT_EQ(isqrt64(kMax), 0xFFFFFFFFu);
    EXPECT_EQ(isqrt64(kMax - 1), 0xFFFFFFFFu);
    EXPECT_EQ(isqrt64(0xFFFFFFFE00000001u), 0xFFFFFFFFu);  // (2^32 - 1)^2
    EXPECT_EQ(isqrt64(0xFFFFFFFE00000000u), 0xFFFFFFFEu);  // (2^32 - 1)^2 - 1
    EXPECT_EQ(isqrt64(std::uint64_t{1} << 62), 1u << 31);  // 2^62 = (2^31)^2
    EXPECT_EQ(isqrt64((std::uint64_t{1} << 62) - 1), (1u << 31) - 1);
    EXPECT_EQ(isqrt64(std::uint64_t{1} << 63), 3037000499u);  // floor(2^31.5)
    EXPECT_TRUE(is_floor_sqrt(std::uint64_t{1} << 63, 3037000499u));
    EXPECT_EQ(isqrt64(std::uint64_t{1} << 60), 1u << 30);
    EXPECT_EQ(isqrt64(3ull << 60), 1859775393u);  // floor(sqrt(3) * 2^30) = floor(1859775393.06)
}

TEST(Isqrt64, UsableAtCompileTime) {
    static_assert(isqrt64(144) == 12);
    static_assert(isqrt64(std::uint64_t{1} << 62) == (1u << 31));
    SUCCEED();
}

// Exact reference for v / 2^s rounded half away from zero: long double has a 64-bit mantissa on
// x86-64, so v (|v| < 2^63) and v / 2^s are exact, and roundl rounds halves away from zero.
std::int64_t reference_shift_round(std::int64_t v, int s) {
    return static_cast<std::int64_t>(std::roundl(std::ldexp(static_cast<long double>(v), -s)));
}

TEST(ShiftRound, TiesGoAwayFromZero) {
    EXPECT_EQ(shift_round(1, 1), 1);                       // 0.5
    EXPECT_EQ(shift_round(-1, 1), -1);                     // -0.5
    EXPECT_EQ(shift_round(3, 1), 2);                       // 1.5
    EXPECT_EQ(shift_round(-3, 1), -2);                     // -1.5
    EXPECT_EQ(shift_round(5, 1), 3);                       // 2.5
    EXPECT_EQ(shift_round(-5, 1), -3);                     // -2.5
    EXPECT_EQ(shift_round(6, 2), 2);                       // 1.5
    EXPECT_EQ(shift_round(-6, 2), -2);                     // -1.5
    EXPECT_EQ(shift_round(2, 2), 1);                       // 0.5
    EXPECT_EQ(shift_round(-2, 2), -1);                     // -0.5
    EXPECT_EQ(shift_round(std::int64_t{3} << 31, 32), 2);  // 1.5
    EXPECT_EQ(shift_round(-(std::int64_t{3} << 31), 32), -2);
}

TEST(ShiftRound, NonTiesGoToNearest) {
    EXPECT_EQ(shift_round(5, 2), 1);    // 1.25
    EXPECT_EQ(shift_round(-5, 2), -1);  // -1.25
    EXPECT_EQ(shift_round(7, 2), 2);    // 1.75
    EXPECT_EQ(shift_round(-7, 2), -2);  // -1.75
    EXPECT_EQ(shift_round(1, 2), 0);    // 0.25
    EXPECT_EQ(shift_round(-1, 2), 0);   // -0.25
    EXPECT_EQ(shift_round(3, 2), 1);    // 0.75
    EXPECT_EQ(shift_round(-3, 2), -1);  // -0.75
    EXPECT_EQ(shift_round(0, 5), 0);
    EXPECT_EQ(shift_round(1000, 3), 125);  // exact
    EXPECT_EQ(shift_round(-1000, 3), -125);
    EXPECT_EQ(shift_round(kOneQ32 - 1, 32), 1);      // just below 1
    EXPECT_EQ(shift_round(kOneQ32 / 2 - 1, 32), 0);  // just below 0.5
}

TEST(ShiftRound, ZeroAndNegativeShiftsLeaveTheValue) {
    EXPECT_EQ(shift_round(12345, 0), 12345);
    EXPECT_EQ(shift_round(-12345, 0), -12345);
    EXPECT_EQ(shift_round(-7, -3), -7);
}

TEST(ShiftRound, MatchesExactReferenceForRandomValues) {
    std::mt19937_64 rng(99);
    int failures = 0;
    for (int s = 1; s <= 40; ++s) {
        for (int i = 0; i < 5000; ++i) {
            // |v| < 2^62, the range the core uses (the whole int64 range is tested below).
            const std::int64_t v = static_cast<std::int64_t>(rng() >> 2) * ((i & 1) ? 1 : -1);
            if (shift_round(v, s) != reference_shift_round(v, s)) ++failures;
            // Force a tie: the dropped bits are exactly 100...0 (an odd multiple of 2^(s-1), below 2^62).
            const std::uint64_t odd = ((rng() >> (s + 3)) << 1) | 1;  // below 2^(62 - s)
            const std::int64_t tie = static_cast<std::int64_t>(odd << (s - 1)) * ((i & 2) ? 1 : -1);
            if (shift_round(tie, s) != reference_shift_round(tie, s)) ++failures;
        }
    }
    EXPECT_EQ(failures, 0);
}

TEST(ShiftRound, NoOverflowForAnyInt64) {
    // fixed.hpp: "no overflow for any int64". (2^63 - 1) / 2 = 2^62 - 0.5 -> 2^62; -2^63 / 2 = -2^62;
    // (2^63 - 1) / 2^63 = 0.99999 -> 1; -2^63 / 2^63 = -1; (2^63 - 1) / 2^33 = 2^30 - 2^-33 -> 2^30.
    constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
    constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();
    EXPECT_EQ(shift_round(kMax, 1), std::int64_t{1} << 62);
    EXPECT_EQ(shift_round(kMin, 1), -(std::int64_t{1} << 62));
    EXPECT_EQ(shift_round(kMax, 63), 1);
    EXPECT_EQ(shift_round(kMin, 63), -1);
    EXPECT_EQ(shift_round(kMax, 33), std::int64_t{1} << 30);
    EXPECT_EQ(shift_round(kMin, 33), -(std::int64_t{1} << 30));
    EXPECT_EQ(shift_round(kMin + 1, 62), -2);                    // -1.99999... -> -2
    EXPECT_EQ(shift_round(std::int64_t{3} << 61, 62), 2);        // 1.5 -> 2 (tie)
    EXPECT_EQ(shift_round((std::int64_t{3} << 61) - 1, 62), 1);  // 1.5 - 2^-62 -> 1
    EXPECT_EQ(shift_round(-(std::int64_t{3} << 61), 62), -2);    // -1.5 -> -2
    std::mt19937_64 rng(64);
    int failures = 0;
    for (int i = 0; i < 100000; ++i) {
        const std::int64_t v = static_cast<std::int64_t>(rng());  // the whole int64 range
        const int s = static_cast<int>(rng() % 63) + 1;
        if (shift_round(v, s) != reference_shift_round(v, s)) ++failures;
    }
    EXPECT_EQ(failures, 0);
}

// n/d correctly rounded, half away from zero: |n - r*d| * 2 <= d, and at equality |r*d| > |n|.
bool is_round_half_away(std::int64_t n, std::int64_t d, std::int64_t r) {
    const __int128 diff = static_cast<__int128>(n) - static_cast<__int128>(r) * d;
    const __int128 twice = diff < 0 ? -2 * diff : 2 * diff;
    if (twice > d) return false;
    if (twice == d) {
        const __int128 rd = static_cast<__int128>(r) * d;
        return (rd < 0 ? -rd : rd) > (n < 0 ? -static_cast<__int128>(n) : static_cast<__int128>(n));
    }
    return true;
}

TEST(DivRound, ByHand) {
    EXPECT_EQ(div_round(0, 7), 0);
    EXPECT_EQ(div_round(1, 2), 1);    // 0.5
    EXPECT_EQ(div_round(-1, 2), -1);  // -0.5
    EXPECT_EQ(div_round(7, 2), 4);    // 3.5
    EXPECT_EQ(div_round(-7, 2), -4);  // -3.5
    EXPECT_EQ(div_round(9, 6), 2);    // 1.5
    EXPECT_EQ(div_round(-9, 6), -2);  // -1.5
    EXPECT_EQ(div_round(3, 6), 1);    // 0.5
    EXPECT_EQ(div_round(4, 3), 1);    // 1.33
    EXPECT_EQ(div_round(5, 3), 2);    // 1.67
    EXPECT_EQ(div_round(-4, 3), -1);  // -1.33
    EXPECT_EQ(div_round(-5, 3), -2);  // -1.67
    EXPECT_EQ(div_round(1, 3), 0);    // 0.33
    EXPECT_EQ(div_round(-1, 3), 0);   // -0.33
    EXPECT_EQ(div_round(100, 10), 10);
    EXPECT_EQ(div_round(-100, 10), -10);
    EXPECT_EQ(div_round(5, 1), 5);
    EXPECT_EQ(div_round(-5, 1), -5);
}

TEST(DivRound, MatchesExactReferenceForRandomValues) {
    std::mt19937_64 rng(1234);
    int failures = 0;
    for (int i = 0; i < 200000; ++i) {
        const int num_bits = static_cast<int>(rng() % 62) + 1;
        const int den_bits = static_cast<int>(rng() % 40) + 1;
        std::int64_t n = static_cast<std::int64_t>(rng() >> (64 - num_bits));
        if (rng() & 1) n = -n;
        const std::int64_t d = static_cast<std::int64_t>(rng() >> (64 - den_bits)) | 1;
        if (!is_round_half_away(n, d, div_round(n, d))) ++failures;
        // An exact tie: n = (2m + 1) * d / 2 with d even.
        const std::int64_t even_d = 2 * static_cast<std::int64_t>(rng() % 100000 + 1);
        const std::int64_t m = static_cast<std::int64_t>(rng() % 100000);
        const std::int64_t tie = (2 * m + 1) * (even_d / 2) * ((i & 1) ? 1 : -1);
        const std::int64_t expected_tie = (m + 1) * ((i & 1) ? 1 : -1);  // |tie/d| = m + 0.5
        if (div_round(tie, even_d) != expected_tie) ++failures;
    }
    EXPECT_EQ(failures, 0);
}

TEST(BitLength, ByHand) {
    EXPECT_EQ(bit_length(0), 0);
    EXPECT_EQ(bit_length(1), 1);
    EXPECT_EQ(bit_length(2), 2);
    EXPECT_EQ(bit_length(3), 2);
    EXPECT_EQ(bit_length(4), 3);
    EXPECT_EQ(bit_length(255), 8);
    EXPECT_EQ(bit_length(256), 9);
    EXPECT_EQ(bit_length(std::uint64_t{1} << 63), 64);
    EXPECT_EQ(bit_length(std::numeric_limits<std::uint64_t>::max()), 64);
    static_assert(bit_length(0x80000000u) == 32);
}

TEST(BitLength, EveryPowerOfTwoAndItsNeighbours) {
    for (int k = 0; k < 64; ++k) {
        const std::uint64_t p = std::uint64_t{1} << k;
        EXPECT_EQ(bit_length(p), k + 1) << "2^" << k;
        EXPECT_EQ(bit_length(p - 1), k) << "2^" << k << " - 1";
        if (k > 0) {
            EXPECT_EQ(bit_length(p + 1), k + 1) << "2^" << k << " + 1";
        }
        EXPECT_EQ(bit_length(p | (p - 1)), k + 1) << "2^" << (k + 1) << " - 1";
    }
}

TEST(AbsU64, IncludingTheMostNegativeValue) {
    EXPECT_EQ(abs_u64(0), 0u);
    EXPECT_EQ(abs_u64(5), 5u);
    EXPECT_EQ(abs_u64(-5), 5u);
    EXPECT_EQ(abs_u64(std::numeric_limits<std::int64_t>::max()), (std::uint64_t{1} << 63) - 1);
    EXPECT_EQ(abs_u64(std::numeric_limits<std::int64_t>::min()), std::uint64_t{1} << 63);
}

TEST(ClampI32, InsideAndOutside) {
    EXPECT_EQ(clamp_i32(5, -10, 10), 5);
    EXPECT_EQ(clamp_i32(-10, -10, 10), -10);
    EXPECT_EQ(clamp_i32(10, -10, 10), 10);
    EXPECT_EQ(clamp_i32(11, -10, 10), 10);
    EXPECT_EQ(clamp_i32(-11, -10, 10), -10);
    EXPECT_EQ(clamp_i32(std::int64_t{1} << 40, 0, 100), 100);
    EXPECT_EQ(clamp_i32(-(std::int64_t{1} << 40), 0, 100), 0);
}

// The 32-bit CPU paths (no 64-bit division, no __int128) against exact 128-bit arithmetic, and the
// host paths against them: frames are bit-identical only if both give the same values.
TEST(ReciprocalDigits, PortableIsTheExactFloorForEveryDivisorShape) {
    std::mt19937_64 random(2026);
    const auto check = [](std::uint32_t d) {
        const std::uint64_t exact = ((std::uint64_t{1} << 63) - 1) / d;
        ASSERT_EQ(reciprocal_digits_portable(d), exact) << d;
        ASSERT_EQ(reciprocal_digits(d), exact) << d;
    };
    for (std::uint32_t d : {0x80000000u, 0x80000001u, 0xFFFFFFFFu, 0xFFFF0000u, 0x8000FFFFu, 0xC0000000u}) check(d);
    for (int i = 0; i < 200000; ++i) check(static_cast<std::uint32_t>(random()) | 0x80000000u);
    for (std::uint32_t top = 0x8000; top <= 0xFFFF; ++top) {  // every 16-bit estimate, both ends
        check(top << 16);
        check((top << 16) | 0xFFFF);
    }
}

TEST(Reciprocal, RelativeErrorBelow2ToMinus30) {
    std::mt19937_64 random(7);
    for (int i = 0; i < 100000; ++i) {
        const std::uint64_t v = (random() >> (random() % 63)) | 1;
        const Reciprocal r = reciprocal(v);
        ASSERT_GE(r.mantissa, 0x80000000u);
        const long double approx = static_cast<long double>(r.mantissa) / std::ldexp(1.0L, r.shift);
        const long double exact = 1.0L / static_cast<long double>(v);
        ASSERT_LT(std::fabs(approx / exact - 1), std::ldexp(1.0L, -30)) << v;
    }
}

__int128 round_half_up_shift(__int128 product, int shift) {
    // floor((p + 2^(s-1)) / 2^s) with an arithmetic shift of a 128-bit value.
    return (product + (__int128{1} << (shift - 1))) >> shift;
}

TEST(MulShift, PortableAndHostPathsAgreeWithExactArithmetic) {
    std::mt19937_64 random(99);
    const auto check = [](std::int64_t a, std::uint32_t m, int shift) {
        __int128 exact = round_half_up_shift(__int128{a} * m, shift);
        const __int128 limit = __int128{1} << 62;
        if (exact > limit) exact = limit;
        if (exact < -limit) exact = -limit;
        ASSERT_EQ(mul_shift_portable(a, m, shift), static_cast<std::int64_t>(exact)) << a << " " << m << " " << shift;
        ASSERT_EQ(mul_shift(a, m, shift), static_cast<std::int64_t>(exact)) << a << " " << m << " " << shift;
    };
    for (int i = 0; i < 300000; ++i) {
        const int bits = static_cast<int>(random() % 62);
        std::int64_t a = static_cast<std::int64_t>(random() >> (63 - bits));
        if (random() & 1) a = -a;
        const std::uint32_t m = static_cast<std::uint32_t>(random()) | 0x80000000u;
        check(a, m, 1 + static_cast<int>(random() % 95));
    }
    for (int shift : {1, 31, 32, 33, 63, 64, 65, 95}) {  // exact halves, both signs, around the shift splits
        for (std::int64_t a : {std::int64_t{1}, std::int64_t{-1}, std::int64_t{3}, std::int64_t{-3},
                               (std::int64_t{1} << 61) + 1, -(std::int64_t{1} << 61) - 1, std::int64_t{0}}) {
            check(a, 0x80000000u, shift);
            check(a, 0xFFFFFFFFu, shift);
        }
    }
}

TEST(FloorDiv, PortableAndHostPathsAreTheExactFloor) {
    std::mt19937_64 random(5);
    const auto check = [](std::int64_t n, std::int64_t d) {
        std::int64_t exact = n / d;
        if (n % d != 0 && n < 0) --exact;
        ASSERT_EQ(floor_div_portable(n, d), exact) << n << " / " << d;
        ASSERT_EQ(floor_div(n, d), exact) << n << " / " << d;
    };
    for (int i = 0; i < 300000; ++i) {
        std::int64_t n = static_cast<std::int64_t>(random() >> (16 + random() % 48));  // |n| < 2^48
        if (random() & 1) n = -n;
        const std::int64_t d = static_cast<std::int64_t>(random() >> (33 + random() % 31)) + 1;  // 1 .. 2^31
        check(n, d);
    }
    for (std::int64_t d : {std::int64_t{1}, std::int64_t{256}, std::int64_t{1} << 31}) {
        for (std::int64_t n :
             {std::int64_t{0}, d, -d, d - 1, 1 - d, (std::int64_t{1} << 48) - 1, 1 - (std::int64_t{1} << 48)})
            check(n, d);
    }
}

TEST(ShiftRoundBounded, EqualsShiftRoundBelow2To62) {
    std::mt19937_64 random(3);
    for (int i = 0; i < 200000; ++i) {
        std::int64_t v = static_cast<std::int64_t>(random() >> (2 + random() % 62));
        if (random() & 1) v = -v;
        const int s = 1 + static_cast<int>(random() % 40);
        ASSERT_EQ(shift_round_bounded(v, s), shift_round(v, s)) << v << " >> " << s;
    }
    for (int s : {1, 2, 30}) {  // exact halves of both signs
        const std::int64_t half = std::int64_t{1} << (s - 1);
        for (std::int64_t v : {half, -half, 3 * half, -3 * half, half - 1, 1 - half}) {
            EXPECT_EQ(shift_round_bounded(v, s), shift_round(v, s)) << v << " >> " << s;
        }
    }
}

TEST(Divisor, ScaledReciprocalAndRoundingMatchPlainDivision) {
    std::mt19937_64 random(8);
    for (int i = 0; i < 100000; ++i) {
        const std::int64_t d = static_cast<std::int64_t>(random() >> (34 + random() % 30)) + 1;
        const Divisor divisor = make_divisor(d << 8);
        std::int64_t n = static_cast<std::int64_t>(random() >> (8 + random() % 56));
        if (random() & 1) n = -n;
        ASSERT_EQ(div_round(n, divisor), div_round(n, d << 8)) << n << " / " << (d << 8);
        const Reciprocal r = reciprocal(static_cast<std::uint64_t>(d));
        ASSERT_EQ(floor_div_by_reciprocal(n, d << 8, {r.mantissa, r.shift + 8}), floor_div(n, d << 8));
    }
}

TEST(Formats, ConstantsMatchTheirDefinitions) {
    EXPECT_EQ(kOneQ16, 65536);
    EXPECT_EQ(kOneQ30, 1073741824);
    EXPECT_EQ(kOneQ14, 16384);
    EXPECT_EQ(kOneQ15, 32768);
    EXPECT_EQ(kOneQ32, 4294967296);
    EXPECT_EQ(kMaxRawQ32, 4611686018427387903);  // 2^62 - 1: just below 2^30 units
    EXPECT_EQ(kMaxSceneQ16, 1024 * 65536);
}

}  // namespace
}  // namespace fxr
