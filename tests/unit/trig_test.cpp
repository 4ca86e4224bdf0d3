// trig.hpp: sin_cos_deg (CORDIC) against the C library's sin/cos.
//
// The header promises an error below 2^-28 per result for any Q16.16 angle (reduced modulo 360).
// In Q2.30 that is 4 raw units. The reference reduces the angle exactly in integers (360 degrees
// is the integer 360 * 2^16 in Q16.16), then evaluates std::sin/std::cos in long double, whose
// own error (~1e-19) is negligible against 2^-28 = 3.7e-9.

#include "view/trig.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

namespace fxr {
namespace {
using namespace fxr::detail;  // the core's internals under test

constexpr std::int64_t kFullTurnQ16 = std::int64_t{360} << 16;
constexpr long double kBoundRaw = 4.0L;  // 2^-28 in Q2.30 units
const long double kPi = std::acos(-1.0L);

struct Expected {
    long double sin_raw, cos_raw;  // exact values scaled by 2^30
};

Expected reference(std::int32_t degrees_q16) {
    const std::int64_t reduced = degrees_q16 % kFullTurnQ16;  // exact; |reduced| < 360 degrees
    const long double radians = static_cast<long double>(reduced) / 65536.0L * kPi / 180.0L;
    return {std::ldexp(std::sin(radians), 30), std::ldexp(std::cos(radians), 30)};
}

struct Errors {
    long double sin_error, cos_error;
};

Errors errors_of(std::int32_t degrees_q16) {
    const SinCos sc = sin_cos_deg(degrees_q16);
    const Expected e = reference(degrees_q16);
    return {std::fabs(static_cast<long double>(sc.sin_q30) - e.sin_raw),
            std::fabs(static_cast<long double>(sc.cos_q30) - e.cos_raw)};
}

constexpr std::int32_t deg(std::int32_t d) { return d * kOneQ16; }

TEST(SinCosDeg, DenseSweepEverySixteenthDegreeFromMinus720To720) {
    long double worst = 0;
    int failures = 0;
    for (std::int32_t k = -720 * 16; k <= 720 * 16; ++k) {
        const std::int32_t a = k * (kOneQ16 / 16);
        const Errors e = errors_of(a);
        worst = std::fmax(worst, std::fmax(e.sin_error, e.cos_error));
        if ((e.sin_error >= kBoundRaw || e.cos_error >= kBoundRaw) && ++failures <= 5) {
            ADD_FAILURE() << "angle " << static_cast<double>(a) / 65536.0 << " deg: sin error "
                          << static_cast<double>(e.sin_error) << ", cos error " << static_cast<double>(e.cos_error)
                          << " raw Q2.30 units (bound 4)";
        }
    }
    EXPECT_EQ(failures, 0);
    ::testing::Test::RecordProperty("worst_error_raw_q30", std::to_string(static_cast<double>(worst)));
}

TEST(SinCosDeg, EveryRawStepAroundTheFoldPoints) {
    // The reduction and folding switch at 0, +-90, +-180 and 360 degrees: check every raw Q16.16
    // angle within 64 units of each of them.
    int failures = 0;
    for (const std::int32_t centre :
         {0, deg(90), deg(-90), deg(180), deg(-180), deg(270), deg(360), deg(-360), deg(720), deg(45), deg(-45)}) {
        for (std::int32_t d = -64; d <= 64; ++d) {
            const Errors e = errors_of(centre + d);
            if ((e.sin_error >= kBoundRaw || e.cos_error >= kBoundRaw) && ++failures <= 5) {
                ADD_FAILURE() << "raw angle " << centre + d << ": errors " << static_cast<double>(e.sin_error) << ", "
                              << static_cast<double>(e.cos_error);
            }
        }
    }
    EXPECT_EQ(failures, 0);
}

TEST(SinCosDeg, RandomAnglesOverTheWholeInt32Range) {
    std::mt19937 rng(42);
    int failures = 0;
    for (int i = 0; i < 200000; ++i) {
        const std::int32_t a = static_cast<std::int32_t>(rng());
        const Errors e = errors_of(a);
        if ((e.sin_error >= kBoundRaw || e.cos_error >= kBoundRaw) && ++failures <= 5) {
            ADD_FAILURE() << "raw angle " << a << ": errors " << static_cast<double>(e.sin_error) << ", "
                          << static_cast<double>(e.cos_error);
        }
    }
    EXPECT_EQ(failures, 0);
}

TEST(SinCosDeg, Int32Extremes) {
    for (const std::int32_t a :
         {std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max(),
          std::numeric_limits<std::int32_t>::min() + 1, std::numeric_limits<std::int32_t>::max() - 1}) {
        const Errors e = errors_of(a);
        EXPECT_LT(e.sin_error, kBoundRaw) << a;
        EXPECT_LT(e.cos_error, kBoundRaw) << a;
    }
}

// Values known by hand, in Q2.30: 1 = 2^30 = 1073741824, 1/2 = 2^29 = 536870912,
// sqrt(2)/2 = 2^29.5 = 759250124.99, sqrt(3)/2 * 2^30 = 929887697.56.
constexpr std::int32_t kOne = 1073741824;
constexpr std::int32_t kHalf = 536870912;
constexpr std::int32_t kHalfSqrt2 = 759250125;
constexpr std::int32_t kHalfSqrt3 = 929887698;

void expect_sin_cos(std::int32_t degrees_q16, std::int32_t sin_raw, std::int32_t cos_raw) {
    const SinCos sc = sin_cos_deg(degrees_q16);
    EXPECT_NEAR(sc.sin_q30, sin_raw, 4) << "sin of " << static_cast<double>(degrees_q16) / 65536.0;
    EXPECT_NEAR(sc.cos_q30, cos_raw, 4) << "cos of " << static_cast<double>(degrees_q16) / 65536.0;
}

TEST(SinCosDeg, KnownAngles) {
    expect_sin_cos(0, 0, kOne);
    expect_sin_cos(deg(30), kHalf, kHalfSqrt3);
    expect_sin_cos(deg(45), kHalfSqrt2, kHalfSqrt2);
    expect_sin_cos(deg(60), kHalfSqrt3, kHalf);
    expect_sin_cos(deg(90), kOne, 0);
    expect_sin_cos(deg(120), kHalfSqrt3, -kHalf);
    expect_sin_cos(deg(135), kHalfSqrt2, -kHalfSqrt2);
    expect_sin_cos(deg(180), 0, -kOne);
    expect_sin_cos(deg(210), -kHalf, -kHalfSqrt3);
    expect_sin_cos(deg(270), -kOne, 0);
    expect_sin_cos(deg(-90), -kOne, 0);
    expect_sin_cos(deg(-30), -kHalf, kHalfSqrt3);
    expect_sin_cos(deg(-180), 0, -kOne);
    expect_sin_cos(deg(-135), -kHalfSqrt2, -kHalfSqrt2);
    expect_sin_cos(deg(360), 0, kOne);
    expect_sin_cos(deg(390), kHalf, kHalfSqrt3);
    expect_sin_cos(deg(-330), kHalf, kHalfSqrt3);
    expect_sin_cos(deg(450), kOne, 0);
    expect_sin_cos(deg(-450), -kOne, 0);
    expect_sin_cos(deg(32760), 0, kOne);  // 91 turns
}

TEST(SinCosDeg, WholeTurnsGiveIdenticalResults) {
    // Reduction modulo 360 is exact in integers, so a and a + k*360 deg are the same angle and
    // must give bit-identical results.
    std::mt19937 rng(5);
    for (int i = 0; i < 20000; ++i) {
        const std::int32_t a = static_cast<std::int32_t>(rng() % (720u << 16)) - (360 << 16);
        const std::int32_t turns = static_cast<std::int32_t>(rng() % 80) - 40;
        const std::int32_t b = a + turns * (360 << 16);
        const SinCos sa = sin_cos_deg(a), sb = sin_cos_deg(b);
        ASSERT_EQ(sa.sin_q30, sb.sin_q30) << a << " vs " << b;
        ASSERT_EQ(sa.cos_q30, sb.cos_q30) << a << " vs " << b;
    }
}

}  // namespace
}  // namespace fxr
