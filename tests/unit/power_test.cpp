// power.hpp: power_q30 (x^n for the specular term (6.8)/(6.9)) against std::pow in long double.
//
// The header proves |power_q30(x, n) / 2^30 - x^n| <= (n + 3) * 2^-33, i.e. (n + 3) / 8 raw Q2.30
// units, for n >= 1 (n = 0 is exact). The accuracy test checks that bound for every n in
// [0, kMaxShininess] on a dense set of x over the whole domain [0, 1]. The reference is evaluated in
// units of 2^-30; its own error (below 2^-52 relative where long double is a double, 2^-63 on
// x86-64) is far below one raw unit and is absorbed by kReferenceSlack. Exact values follow from
// powers of two, which every Q0.32 product represents exactly while they stay above 2^-32.

#include "light/power.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

namespace fxr {
namespace {
using namespace fxr::detail;  // the core's internals under test

constexpr std::uint32_t kOne = std::uint32_t{1} << kQ30;  // 1 in Q2.30
constexpr long double kReferenceSlack = 1e-6L;            // raw units, against the reference's own error

// The proven bound in raw Q2.30 units.
long double bound_raw(int n) { return n == 0 ? 0.0L : static_cast<long double>(n + 3) / 8.0L; }

long double exact_raw(std::int64_t x_q30, int n) {
    return std::ldexp(std::pow(std::ldexp(static_cast<long double>(x_q30), -kQ30), n), kQ30);
}

// The x of the accuracy test: 2,049 evenly spaced values i / 2048 (exact in Q2.30); near 1, where
// rounding errors are amplified up to n times, the 65 values 2^30 - k and 512 values 2^30 - 32 k
// down to 1 - 2^-15 (where the error of squaring 1 - d, which drops d^2 each time, peaks for
// n ~ 1000); and 1,000 random ones.
std::vector<std::int64_t> dense_x() {
    std::vector<std::int64_t> xs;
    for (std::int64_t i = 0; i <= 2048; ++i) xs.push_back(i * (kOneQ30 / 2048));
    for (std::int64_t k = 0; k <= 64; ++k) xs.push_back(kOneQ30 - k);
    for (std::int64_t k = 1; k <= 512; ++k) xs.push_back(kOneQ30 - 32 * k);
    std::mt19937 rng(20250101);
    for (int i = 0; i < 1000; ++i) xs.push_back(static_cast<std::int64_t>(rng() % (kOne + 1)));
    return xs;
}

TEST(Power, AccuracyOverTheWholeRangeEveryN) {
    const std::vector<std::int64_t> xs = dense_x();
    long double worst = 0;
    int failures = 0;
    for (const std::int64_t x : xs) {
        for (int n = 0; n <= kMaxShininess; ++n) {
            const long double error = std::fabs(static_cast<long double>(power_q30(x, n)) - exact_raw(x, n));
            if (error > worst) worst = error;
            if (error > bound_raw(n) + kReferenceSlack && ++failures <= 5) {
                ADD_FAILURE() << "x = " << x << " / 2^30, n = " << n << ": error " << static_cast<double>(error)
                              << " raw units, bound " << static_cast<double>(bound_raw(n));
            }
        }
    }
    EXPECT_EQ(failures, 0);
    // The uniform bound: 1027 / 8 units = 1027 * 2^-33 < 1.2e-7, well inside 2^-20 = 1024 units.
    EXPECT_LE(worst, bound_raw(kMaxShininess) + kReferenceSlack);
    ::testing::Test::RecordProperty("worst_error_raw_q30", std::to_string(static_cast<double>(worst)));
}

TEST(Power, ExactCases) {
    for (int n = 0; n <= kMaxShininess; ++n) {
        EXPECT_EQ(power_q30(kOneQ30, n), kOne) << "1^" << n;
        EXPECT_EQ(power_q30(0, n), n == 0 ? kOne : 0u) << "0^" << n;
    }
    std::mt19937 rng(7);
    for (int i = 0; i < 1000; ++i) {
        const std::int64_t x = static_cast<std::int64_t>(rng() % (kOne + 1));
        EXPECT_EQ(power_q30(x, 0), kOne) << x << "^0";
        EXPECT_EQ(power_q30(x, 1), static_cast<std::uint32_t>(x)) << x << "^1";  // exact in Q0.32 and back
    }
    // (2^-k)^n = 2^(30 - k n) raw while k n <= 30.
    for (int k = 1; k <= 3; ++k) {
        for (int n = 0; k * n <= 30; ++n) {
            EXPECT_EQ(power_q30(kOneQ30 >> k, n), kOne >> (k * n)) << "2^-" << k << " to the " << n;
        }
    }
    // 2^-31 is half a raw unit and rounds up; 2^-32 is a quarter and rounds down.
    EXPECT_EQ(power_q30(kOneQ30 / 2, 31), 1u);
    EXPECT_EQ(power_q30(kOneQ30 / 2, 32), 0u);
    // The smallest x: 2^-30 squared is 2^-60, far below half a Q0.32 unit.
    EXPECT_EQ(power_q30(1, 2), 0u);
    EXPECT_EQ(power_q30(1, kMaxShininess), 0u);
}

// Ascending x: a grid of 2^14-unit steps over [0, 1], then every raw value of the last 4,096.
TEST(Power, NonDecreasingInXForEachN) {
    std::vector<std::int64_t> xs;
    for (std::int64_t x = 0; x < kOneQ30 - 4096; x += std::int64_t{1} << 14) xs.push_back(x);
    for (std::int64_t x = kOneQ30 - 4096; x <= kOneQ30; ++x) xs.push_back(x);
    int failures = 0;
    for (const int n : {1, 2, 3, 5, 8, 13, 32, 100, 127, 128, 255, 256, 511, 512, 777, 1000, 1023, 1024}) {
        std::uint32_t previous = 0;
        for (const std::int64_t x : xs) {
            const std::uint32_t p = power_q30(x, n);
            if (p < previous && ++failures <= 5) ADD_FAILURE() << "n = " << n << ": decreases at x = " << x;
            previous = p;
        }
    }
    // Neighbouring raw values at random places.
    std::mt19937 rng(11);
    for (int i = 0; i < 20000; ++i) {
        const std::int64_t x = static_cast<std::int64_t>(rng() % kOne);
        const int n = static_cast<int>(rng() % (kMaxShininess + 1));
        if (power_q30(x, n) > power_q30(x + 1, n) && ++failures <= 5) {
            ADD_FAILURE() << "n = " << n << ": decreases from x = " << x << " to x + 1";
        }
    }
    EXPECT_EQ(failures, 0);
}

TEST(Power, NonIncreasingInNForXBelowOne) {
    std::vector<std::int64_t> xs;
    for (std::int64_t i = 0; i < 256; ++i) xs.push_back(i * (kOneQ30 / 256));
    for (std::int64_t k = 1; k <= 256; ++k) xs.push_back(kOneQ30 - k);
    std::mt19937 rng(13);
    for (int i = 0; i < 200; ++i) xs.push_back(static_cast<std::int64_t>(rng() % kOne));
    int failures = 0;
    for (const std::int64_t x : xs) {
        std::uint32_t previous = power_q30(x, 0);
        for (int n = 1; n <= kMaxShininess; ++n) {
            const std::uint32_t p = power_q30(x, n);
            if (p > previous && ++failures <= 5) ADD_FAILURE() << "x = " << x << ": increases at n = " << n;
            previous = p;
        }
    }
    EXPECT_EQ(failures, 0);
}

TEST(Power, ClampsOutOfDomainInputs) {
    constexpr std::int64_t kMinX = std::numeric_limits<std::int64_t>::min();
    constexpr std::int64_t kMaxX = std::numeric_limits<std::int64_t>::max();
    constexpr int kMinN = std::numeric_limits<int>::min();
    constexpr int kMaxN = std::numeric_limits<int>::max();
    // x < 0 is 0, x > 1 is 1.
    for (const std::int64_t x : {std::int64_t{-1}, -std::int64_t{kOneQ30}, kMinX}) {
        EXPECT_EQ(power_q30(x, 0), kOne) << x;
        EXPECT_EQ(power_q30(x, 3), 0u) << x;
        EXPECT_EQ(power_q30(x, kMaxN), 0u) << x;
    }
    for (const std::int64_t x : {std::int64_t{kOneQ30} + 1, std::int64_t{2} * kOneQ30, kMaxX}) {
        EXPECT_EQ(power_q30(x, 3), kOne) << x;
        EXPECT_EQ(power_q30(x, kMaxShininess), kOne) << x;
        EXPECT_EQ(power_q30(x, kMaxN), kOne) << x;
    }
    // n < 0 is 0, n > kMaxShininess is kMaxShininess. This x makes x^1024 and x^1023 differ by
    // about 1000 raw units (x^n ~ 1 - 1000 n 2^-30), so clamping to a wrong n would show.
    const std::int64_t x = kOneQ30 - 1000;
    ASSERT_NE(power_q30(x, kMaxShininess), power_q30(x, kMaxShininess - 1));
    for (const int n : {-1, -1000, kMinN}) EXPECT_EQ(power_q30(x, n), kOne) << n;
    for (const int n : {kMaxShininess + 1, 5000, kMaxN}) {
        EXPECT_EQ(power_q30(x, n), power_q30(x, kMaxShininess)) << n;
    }
}

TEST(Power, ConstexprEvaluation) {
    // (3/4)^2 = 9/16 and (1/2)^10 = 2^-10: exact. Evaluated at compile time, and the same at run time.
    static_assert(power_q30(kOneQ30 / 4 * 3, 2) == kOne / 16 * 9);
    static_assert(power_q30(kOneQ30 / 2, 10) == kOne >> 10);
    static_assert(power_q30(kOneQ30, kMaxShininess) == kOne);
    constexpr std::uint32_t at_compile_time = power_q30(kOneQ30 - 12345, 777);
    volatile std::int64_t x = kOneQ30 - 12345;  // not a constant expression: a run-time call
    EXPECT_EQ(power_q30(x, 777), at_compile_time);
}

}  // namespace
}  // namespace fxr
