// normalize.hpp: scale_to_30_bits, normalize_q14 and normalize_q30.
//
// The header promises, per component, |result / 2^f - v_c / |v|| < 2^-f + 2^-28 (f = 14 or 30),
// and the zero vector stays zero. Those promises are tested here exactly, against a long double
// reference (64-bit mantissa: components up to 2^62 are exact, and the reference direction is
// good to ~2^-63, far below the bounds). Unit length follows from the component bound:
// ||n| - 1| <= |n - v/|v|| < sqrt(3) * (2^-f + 2^-28). Exact values are worked out by hand from
// Pythagorean quadruples (|(3,4,0)| = 5, |(1,2,2)| = 3, |(2,3,6)| = 7).

#include <fxr/detail/normalize.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

namespace fxr {
namespace {
using namespace fxr::detail;  // the core's internals under test

using V64 = Vec3<std::int64_t>;

struct Reference {
    long double x, y, z;
};

Reference unit_reference(const V64& v) {
    const long double x = static_cast<long double>(v.x), y = static_cast<long double>(v.y),
                      z = static_cast<long double>(v.z);
    const long double length = std::sqrt(x * x + y * y + z * z);
    return {x / length, y / length, z / length};
}

// Largest component error of n (with `frac_bits` fractional bits) against the exact direction.
template <typename T, int F>
long double max_error(const Vec3<T, F>& n, const V64& v, int frac_bits) {
    const Reference r = unit_reference(v);
    const long double scale = std::ldexp(1.0L, -frac_bits);
    const long double ex = std::fabs(static_cast<long double>(n.x) * scale - r.x);
    const long double ey = std::fabs(static_cast<long double>(n.y) * scale - r.y);
    const long double ez = std::fabs(static_cast<long double>(n.z) * scale - r.z);
    return std::fmax(ex, std::fmax(ey, ez));
}

template <typename T, int F>
long double length_of(const Vec3<T, F>& n, int frac_bits) {
    const long double x = std::ldexp(static_cast<long double>(n.x), -frac_bits);
    const long double y = std::ldexp(static_cast<long double>(n.y), -frac_bits);
    const long double z = std::ldexp(static_cast<long double>(n.z), -frac_bits);
    return std::sqrt(x * x + y * y + z * z);
}

long double promised_bound(int frac_bits) { return std::ldexp(1.0L, -frac_bits) + std::ldexp(1.0L, -28); }

// A random component with magnitude in [0, 2^bits) (bits <= 62), random sign.
std::int64_t random_component(std::mt19937_64& rng, int bits) {
    if (bits == 0) return 0;
    const std::int64_t m = static_cast<std::int64_t>(rng() >> (64 - bits));
    return (rng() & 1) ? m : -m;
}

// Random vectors whose largest component has exactly `top_bits` bits (1..63, capped at 2^62) and
// whose other components have anything from 0 to top_bits bits.
V64 random_vector(std::mt19937_64& rng, int top_bits) {
    const int other_bits = top_bits < 62 ? top_bits : 62;
    std::int64_t c[3];
    for (std::int64_t& x : c) {
        x = random_component(rng, static_cast<int>(rng() % static_cast<std::uint64_t>(other_bits + 1)));
    }
    const std::size_t big = static_cast<std::size_t>(rng() % 3);
    std::int64_t top = 1;
    if (top_bits >= 63) {
        top = std::int64_t{1} << 62;
    } else if (top_bits > 1) {
        top = static_cast<std::int64_t>((std::uint64_t{1} << (top_bits - 1)) | (rng() >> (65 - top_bits)));
    }
    c[big] = (rng() & 1) ? top : -top;
    return {c[0], c[1], c[2]};
}

TEST(ScaleTo30Bits, ScalesUpExactly) {
    EXPECT_EQ(scale_to_30_bits(V64{1, 0, 0}), (V64{std::int64_t{1} << 29, 0, 0}));
    // bit_length(3) = 2: shifted up by 28.
    EXPECT_EQ(scale_to_30_bits(V64{3, -1, 2}),
              (V64{3 * (std::int64_t{1} << 28), -(std::int64_t{1} << 28), std::int64_t{1} << 29}));
    // Already 30 bits: unchanged.
    const std::int64_t b30 = (std::int64_t{1} << 30) - 1;
    EXPECT_EQ(scale_to_30_bits(V64{b30, -5, 7}), (V64{b30, -5, 7}));
}

TEST(ScaleTo30Bits, ScalesDownWithRounding) {
    // 2^62 has 63 bits: shift by 33. (2^32 + 2^31) / 2^33 = 0.75 -> 1; (2^32 + 2^31 - 1) / 2^33
    // = 0.74999... -> -1 for the negative; 2^32 / 2^33 = 0.5 -> 1 (half away from zero).
    const std::int64_t p62 = std::int64_t{1} << 62;
    const std::int64_t a = (std::int64_t{1} << 32) + (std::int64_t{1} << 31);
    EXPECT_EQ(scale_to_30_bits(V64{p62, a, -(a - 1)}), (V64{std::int64_t{1} << 29, 1, -1}));
    EXPECT_EQ(scale_to_30_bits(V64{-p62, std::int64_t{1} << 32, (std::int64_t{1} << 32) - 1}),
              (V64{-(std::int64_t{1} << 29), 1, 0}));
}

TEST(ScaleTo30Bits, LargestComponentHasExactly30Bits) {
    std::mt19937_64 rng(3);
    for (int top_bits = 1; top_bits <= 63; ++top_bits) {
        for (int i = 0; i < 200; ++i) {
            const V64 s = scale_to_30_bits(random_vector(rng, top_bits));
            std::uint64_t largest = abs_u64(s.x);
            if (abs_u64(s.y) > largest) largest = abs_u64(s.y);
            if (abs_u64(s.z) > largest) largest = abs_u64(s.z);
            // Rounding up can carry into bit 31 only at exactly 2^30 (e.g. 2^31 - 1 shifted by 1).
            EXPECT_TRUE(bit_length(largest) == 30 || largest == (std::uint64_t{1} << 30))
                << "top_bits " << top_bits << " largest " << largest;
        }
    }
}

TEST(Normalize, ZeroVectorStaysZero) {
    EXPECT_EQ(normalize_q14(V64{0, 0, 0}), (Vec3q14{0, 0, 0}));
    EXPECT_EQ(normalize_q30(V64{0, 0, 0}), (Vec3q30{0, 0, 0}));
}

TEST(Normalize, AxisVectorsOfEveryMagnitudeAreExact) {
    for (int bits = 0; bits <= 62; ++bits) {
        // 2^bits, 2^bits + 3 and 2^(bits+1) - 1, all within the promised range 1..2^62.
        const std::int64_t p = std::int64_t{1} << bits;
        for (const std::int64_t m : {p, bits > 1 && bits < 62 ? p + 3 : p, bits < 62 ? p - 1 + p : p}) {
            for (const std::int64_t s : {m, -m}) {
                const std::int16_t one14 = static_cast<std::int16_t>(s > 0 ? kOneQ14 : -kOneQ14);
                const std::int32_t one30 = s > 0 ? kOneQ30 : -kOneQ30;
                EXPECT_EQ(normalize_q14(V64{s, 0, 0}), (Vec3q14{one14, 0, 0})) << s;
                EXPECT_EQ(normalize_q14(V64{0, s, 0}), (Vec3q14{0, one14, 0})) << s;
                EXPECT_EQ(normalize_q14(V64{0, 0, s}), (Vec3q14{0, 0, one14})) << s;
                EXPECT_EQ(normalize_q30(V64{s, 0, 0}), (Vec3q30{one30, 0, 0})) << s;
                EXPECT_EQ(normalize_q30(V64{0, s, 0}), (Vec3q30{0, one30, 0})) << s;
                EXPECT_EQ(normalize_q30(V64{0, 0, s}), (Vec3q30{0, 0, one30})) << s;
            }
        }
    }
}

TEST(Normalize, PythagoreanQuadruplesByHand) {
    // (3,4,0)/5: 0.6 * 16384 = 9830.4 -> 9830, 0.8 * 16384 = 13107.2 -> 13107;
    // 0.6 * 2^30 = 644245094.4 -> 644245094, 0.8 * 2^30 = 858993459.2 -> 858993459.
    EXPECT_EQ(normalize_q14(V64{3, 4, 0}), (Vec3q14{9830, 13107, 0}));
    EXPECT_EQ(normalize_q14(V64{-3, 0, 4}), (Vec3q14{-9830, 0, 13107}));
    EXPECT_EQ(normalize_q30(V64{3, 4, 0}), (Vec3q30{644245094, 858993459, 0}));
    // Scaled by a power of two (up or down) the direction is the same exact one.
    const std::int64_t k = std::int64_t{1} << 58;
    EXPECT_EQ(normalize_q14(V64{3 * k, 4 * k, 0}), (Vec3q14{9830, 13107, 0}));
    EXPECT_EQ(normalize_q30(V64{-3 * k, -4 * k, 0}), (Vec3q30{-644245094, -858993459, 0}));
    // (1,2,2)/3: 16384/3 = 5461.33 -> 5461, 32768/3 = 10922.67 -> 10923.
    EXPECT_EQ(normalize_q14(V64{1, 2, 2}), (Vec3q14{5461, 10923, 10923}));
    EXPECT_EQ(normalize_q14(V64{-2, 1, -2}), (Vec3q14{-10923, 5461, -10923}));
    // 2^30/3 = 357913941.33 -> 357913941, 2^31/3 = 715827882.67 -> 715827883.
    EXPECT_EQ(normalize_q30(V64{1, 2, 2}), (Vec3q30{357913941, 715827883, 715827883}));
    // (2,3,6)/7: 32768/7 = 4681.14 -> 4681, 49152/7 = 7021.71 -> 7022, 98304/7 = 14043.43 -> 14043.
    EXPECT_EQ(normalize_q14(V64{2, 3, 6}), (Vec3q14{4681, 7022, 14043}));
    EXPECT_EQ(normalize_q14(V64{200, -300, 600}), (Vec3q14{4681, -7022, 14043}));
}

TEST(Normalize, DiagonalByHand) {
    // 1/sqrt(3) = 0.57735026919: * 16384 = 9459.31 -> 9459 (within the promised 2^-14 + 2^-28).
    const Vec3q14 n = normalize_q14(V64{5, 5, 5});
    EXPECT_NEAR(n.x, 9459, 1);
    EXPECT_EQ(n.x, n.y);
    EXPECT_EQ(n.y, n.z);
}

template <typename T, int F>
void check_random_vectors(Vec3<T, F> (*normalize_fn)(const V64&), int frac_bits) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(frac_bits) * 1000003u);
    const long double bound = promised_bound(frac_bits);
    const long double length_bound = std::sqrt(3.0L) * bound;
    const std::int64_t one = std::int64_t{1} << frac_bits;
    long double worst = 0;
    int failures = 0;
    for (int top_bits = 1; top_bits <= 63; ++top_bits) {
        for (int i = 0; i < 3000; ++i) {
            const V64 v = random_vector(rng, top_bits);
            const Vec3<T, F> n = normalize_fn(v);
            const long double error = max_error(n, v, frac_bits);
            worst = std::fmax(worst, error);
            const bool ok = error < bound && std::fabs(length_of(n, frac_bits) - 1.0L) < length_bound &&
                            std::int64_t{n.x} <= one && std::int64_t{n.x} >= -one && std::int64_t{n.y} <= one &&
                            std::int64_t{n.y} >= -one && std::int64_t{n.z} <= one && std::int64_t{n.z} >= -one;
            if (!ok && ++failures <= 5) {
                ADD_FAILURE() << "v = (" << v.x << ", " << v.y << ", " << v.z << ") -> (" << n.x << ", " << n.y << ", "
                              << n.z << "), error " << static_cast<double>(error) << " bound "
                              << static_cast<double>(bound);
            }
        }
    }
    EXPECT_EQ(failures, 0);
    ::testing::Test::RecordProperty("worst_error_in_ulps",
                                    std::to_string(static_cast<double>(std::ldexp(worst, frac_bits))));
}

TEST(Normalize, Q14RandomVectorsOfEveryMagnitude) { check_random_vectors<std::int16_t, kQ14>(normalize_q14<0>, kQ14); }

TEST(Normalize, Q30RandomVectorsOfEveryMagnitude) { check_random_vectors<std::int32_t, kQ30>(normalize_q30<0>, kQ30); }

TEST(Normalize, ExtremeComponents) {
    const std::int64_t p62 = std::int64_t{1} << 62;
    const V64 cases[] = {
        {p62, p62, p62},
        {-p62, p62, -p62},
        {p62, 1, -1},
        {1, p62, 1},
        {p62, p62 - 1, 1},
        {p62 - 1, 0, 1},
        {1, 1, 1},
        {1, 0, -1},
        {p62, 3037000499, 0},
        {kMaxRawQ32, -kMaxRawQ32, 0},
        {0, (std::int64_t{1} << 31) - 1, 1},  // 31-bit component: the one scaling-down case that can carry
    };
    for (const V64& v : cases) {
        EXPECT_LT(max_error(normalize_q14(v), v, kQ14), promised_bound(kQ14)) << v.x << " " << v.y << " " << v.z;
        EXPECT_LT(max_error(normalize_q30(v), v, kQ30), promised_bound(kQ30)) << v.x << " " << v.y << " " << v.z;
    }
}

// The header promises "any magnitude that fits an int64 component": the extremes INT64_MAX and
// INT64_MIN (beyond the 2^62 the rest of the core uses), where rounding the dropped bits must not
// overflow.
TEST(Normalize, FullInt64Range) {
    const std::int64_t max = std::numeric_limits<std::int64_t>::max();
    const std::int64_t min = std::numeric_limits<std::int64_t>::min();
    EXPECT_EQ(normalize_q14(V64{max, 0, 0}), (Vec3q14{16384, 0, 0}));
    EXPECT_EQ(normalize_q14(V64{min, 0, 0}), (Vec3q14{-16384, 0, 0}));
    EXPECT_EQ(normalize_q30(V64{0, min, 0}), (Vec3q30{0, -kOneQ30, 0}));
    EXPECT_EQ(normalize_q30(V64{0, 0, max}), (Vec3q30{0, 0, kOneQ30}));
    for (const V64& v :
         {V64{0, max, min}, V64{max, max, max}, V64{min, min, min}, V64{min, max, 1}, V64{max, -1, min}}) {
        EXPECT_LT(max_error(normalize_q14(v), v, kQ14), promised_bound(kQ14)) << v.x << " " << v.y << " " << v.z;
        EXPECT_LT(max_error(normalize_q30(v), v, kQ30), promised_bound(kQ30)) << v.x << " " << v.y << " " << v.z;
    }
}

TEST(Widen, CopiesComponentsAndKeepsTheFormat) {
    EXPECT_EQ(widen(Vec3q14{-16384, 5, 16384}), (Vec3<std::int64_t, kQ14>{-16384, 5, 16384}));
    EXPECT_EQ(widen(Vec3q30{kOneQ30, -kOneQ30, 0}), (Vec3<std::int64_t, kQ30>{kOneQ30, -kOneQ30, 0}));
}

}  // namespace
}  // namespace fxr

namespace fxr {
namespace {

// renormalize_q14 (per-pixel normals): against double over random vectors of every magnitude, and
// the inverse square root over its whole domain's table cells.
TEST(Renormalize, MatchesDoubleWithinItsBound) {
    std::mt19937_64 rng(65);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    double worst = 0;
    for (int i = 0; i < 200000; ++i) {
        const double scale = std::ldexp(1.0, static_cast<int>(rng() % 50));
        const Vec3<std::int64_t> v{std::llround(uniform(rng) * scale), std::llround(uniform(rng) * scale),
                                   std::llround(uniform(rng) * scale)};
        if (v.x == 0 && v.y == 0 && v.z == 0) continue;
        const Vec3q14 n = renormalize_q14(v);
        const double x = static_cast<double>(v.x), y = static_cast<double>(v.y), z = static_cast<double>(v.z);
        const double length = std::sqrt(x * x + y * y + z * z);
        for (const auto& [got, c] : {std::pair{n.x, v.x}, std::pair{n.y, v.y}, std::pair{n.z, v.z}}) {
            worst = std::max(worst, std::fabs(got / 16384.0 - static_cast<double>(c) / length));
        }
    }
    // Rounding to Q1.14 (2^-15), scaling to 20 bits and the inverse square root (2^-19 together).
    EXPECT_LE(worst, std::ldexp(1.0, -15) + std::ldexp(1.0, -19));
    EXPECT_EQ(renormalize_q14(V64{0, 0, 0}), (Vec3q14{0, 0, 0}));
    EXPECT_EQ(renormalize_q14(V64{0, 0, 5}), (Vec3q14{0, 0, 16384}));
    EXPECT_EQ(renormalize_q14(V64{-(std::int64_t{1} << 40), 0, 0}), (Vec3q14{-16384, 0, 0}));
}

TEST(Renormalize, InverseSqrtOverItsDomain) {
    double worst = 0;
    for (std::uint64_t m = std::uint64_t{1} << 30; m < (std::uint64_t{1} << 32); m += 4099) {
        const double exact = 1 / std::sqrt(static_cast<double>(m) / (1 << 30));
        worst = std::max(worst,
                         std::fabs(inverse_sqrt_q30(static_cast<std::uint32_t>(m)) / double(1 << 30) - exact) / exact);
    }
    EXPECT_LE(worst, std::ldexp(1.0, -22));
}

}  // namespace
}  // namespace fxr
