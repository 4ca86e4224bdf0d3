// parse_decimal_q32: exact values, round-half-to-even, exponents, limits and rejected forms.
// Expected raw values are worked out by hand: raw = round(value * 2^32); the decimal expansions
// of k/2^32 used below are exact (2^-32 = 5^32 / 10^32).

#include "mesh/decimal.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <string_view>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

namespace fxr {
namespace {

constexpr std::int64_t q(std::int64_t units) { return units * kOneQ32; }

// Parses a text that must be one whole valid number and returns its raw value.
std::int64_t parse_whole(std::string_view text) {
    const DecimalResult r = parse_decimal_q32(text);
    EXPECT_EQ(r.status, Status::ok) << "text: " << text;
    EXPECT_EQ(r.length, text.size()) << "text: " << text;
    return r.value_q32;
}

Status parse_status(std::string_view text) { return parse_decimal_q32(text).status; }

TEST(Decimal, Integers) {
    EXPECT_EQ(parse_whole("0"), 0);
    EXPECT_EQ(parse_whole("-0"), 0);
    EXPECT_EQ(parse_whole("+0.000"), 0);
    EXPECT_EQ(parse_whole("1"), q(1));
    EXPECT_EQ(parse_whole("3000"), q(3000));
    EXPECT_EQ(parse_whole("-3000"), -q(3000));
    EXPECT_EQ(parse_whole("+17"), q(17));
    EXPECT_EQ(parse_whole("007"), q(7));
    EXPECT_EQ(parse_whole(std::string(399, '0') + "7"), q(7));  // 400 digits, leading zeros
}

TEST(Decimal, ExactPowersOfTwoAndNeighbours) {
    EXPECT_EQ(parse_whole("2"), q(2));
    EXPECT_EQ(parse_whole("0.5"), std::int64_t{1} << 31);
    EXPECT_EQ(parse_whole("0.25"), std::int64_t{1} << 30);
    EXPECT_EQ(parse_whole("0.0009765625"), std::int64_t{1} << 22);    // 2^-10
    EXPECT_EQ(parse_whole("536870912"), std::int64_t{1} << 61);       // 2^29
    EXPECT_EQ(parse_whole("0.00000000023283064365386962890625"), 1);  // 2^-32
    EXPECT_EQ(parse_whole("-0.00000000023283064365386962890625"), -1);
    EXPECT_EQ(parse_whole("0.00000000046566128730773925781250"), 2);         // 2^-31
    EXPECT_EQ(parse_whole("0.99999999976716935634613037109375"), q(1) - 1);  // 1 - 2^-32
    EXPECT_EQ(parse_whole("1.00000000023283064365386962890625"), q(1) + 1);  // 1 + 2^-32
    // 2^-32 plus or minus 10^-40 still rounds to 1 unit.
    EXPECT_EQ(parse_whole("0.0000000002328306436538696289062500000001"), 1);
    EXPECT_EQ(parse_whole("0.0000000002328306436538696289062499999999"), 1);
}

TEST(Decimal, NonDyadicValuesRoundToNearest) {
    EXPECT_EQ(parse_whole("0.1"), 429496730);  // 0.1 * 2^32 = 429496729.6
    EXPECT_EQ(parse_whole("-0.1"), -429496730);
    EXPECT_EQ(parse_whole("0.3"), 1288490189);  // 1288490188.8
    EXPECT_EQ(parse_whole("0.9"), 3865470566);  // 3865470566.4
    EXPECT_EQ(parse_whole("5e-11"), 0);         // 0.21 units
    EXPECT_EQ(parse_whole("1.16e-10"), 0);      // 0.4982 units
    EXPECT_EQ(parse_whole("1.1642e-10"), 1);    // 0.50002 units
    EXPECT_EQ(parse_whole("1.2e-10"), 1);       // 0.515 units
    // 400 threes: 2^32 / 3 = 1431655765.33; 400 sixes: 2863311530.67.
    EXPECT_EQ(parse_whole("0." + std::string(400, '3')), 1431655765);
    EXPECT_EQ(parse_whole("0." + std::string(400, '6')), 2863311531);
    EXPECT_EQ(parse_whole("-0." + std::string(400, '6')), -2863311531);
}

TEST(Decimal, TiesGoToEven) {
    EXPECT_EQ(parse_whole("0.000000000116415321826934814453125"), 0);  // 2^-33: 0.5 units
    EXPECT_EQ(parse_whole("0.000000000349245965480804443359375"), 2);  // 3 * 2^-33: 1.5 units
    EXPECT_EQ(parse_whole("0.000000000582076609134674072265625"), 2);  // 5 * 2^-33: 2.5 units
    EXPECT_EQ(parse_whole("0.000000000814907252788543701171875"), 4);  // 7 * 2^-33: 3.5 units
    EXPECT_EQ(parse_whole("1.000000000349245965480804443359375"), q(1) + 2);
    EXPECT_EQ(parse_whole("0.999999999883584678173065185546875"), q(1));  // 1 - 2^-33
    // Trailing zeros do not change a tie.
    EXPECT_EQ(parse_whole("0.000000000116415321826934814453125" + std::string(60, '0')), 0);
    EXPECT_EQ(parse_whole("0.000000000349245965480804443359375000"), 2);
}

TEST(Decimal, NegativeValuesRoundSymmetrically) {
    EXPECT_EQ(parse_whole("-0.000000000116415321826934814453125"), 0);
    EXPECT_EQ(parse_whole("-0.000000000349245965480804443359375"), -2);
    EXPECT_EQ(parse_whole("-0.000000000582076609134674072265625"), -2);
    EXPECT_EQ(parse_whole("-0.0000000001164153218269348144531250001"), -1);
    EXPECT_EQ(parse_whole("-1.2e-10"), -1);
    EXPECT_EQ(parse_whole("-0.3"), -1288490189);
}

TEST(Decimal, StickyDigitsFarBeyondTheTieRoundUp) {
    // A 1 at the 37th digit, just past the 36 digits kept exactly.
    EXPECT_EQ(parse_whole("0.0000000001164153218269348144531250001"), 1);
    // A 1 at the 34th digit (inside the kept digits, after the tie's last digit).
    EXPECT_EQ(parse_whole("0.0000000001164153218269348144531251"), 1);
    // A 1 a hundred digits further.
    EXPECT_EQ(parse_whole("0.000000000116415321826934814453125" + std::string(100, '0') + "1"), 1);
    EXPECT_EQ(parse_whole("0.000000000349245965480804443359375" + std::string(100, '0') + "1"), 2);
    EXPECT_EQ(parse_whole("0.000000000582076609134674072265625" + std::string(100, '0') + "1"), 3);
    // Just below a tie, with the nines running past the kept digits.
    EXPECT_EQ(parse_whole("0.000000000116415321826934814453124" + std::string(100, '9')), 0);
    EXPECT_EQ(parse_whole("0.000000000349245965480804443359374" + std::string(100, '9')), 1);
}

TEST(Decimal, ExponentsShiftTheDecimalPoint) {
    const std::int64_t expected = 6442451;  // 0.0015 * 2^32 = 6442450.944
    EXPECT_EQ(parse_whole("0.0015"), expected);
    EXPECT_EQ(parse_whole("1.5e-3"), expected);
    EXPECT_EQ(parse_whole("15e-4"), expected);
    EXPECT_EQ(parse_whole("1500E-6"), expected);
    EXPECT_EQ(parse_whole("0.00015e+1"), expected);
    EXPECT_EQ(parse_whole("-1.5e-3"), -expected);
    EXPECT_EQ(parse_whole("1e5"), q(100000));
    EXPECT_EQ(parse_whole("1E5"), q(100000));
    EXPECT_EQ(parse_whole("1e+5"), q(100000));
    EXPECT_EQ(parse_whole("1e0"), q(1));
    EXPECT_EQ(parse_whole("0.001e3"), q(1));
    EXPECT_EQ(parse_whole("100000e-5"), q(1));
    EXPECT_EQ(parse_whole("2.5e-1"), std::int64_t{1} << 30);
    EXPECT_EQ(parse_whole("1.e5"), q(100000));
    EXPECT_EQ(parse_whole("1e-0000000000000000000000000000000000001"), 429496730);  // 0.1
    // 2^-33 written with an exponent: still a tie, to 0; 3 * 2^-33: to 2.
    EXPECT_EQ(parse_whole("116415321826934814453125e-33"), 0);
    EXPECT_EQ(parse_whole("349245965480804443359375e-33"), 2);
    EXPECT_EQ(parse_whole("0.0000000000349245965480804443359375e1"), 2);
}

TEST(Decimal, HugeExponents) {
    EXPECT_EQ(parse_whole("1e-400"), 0);
    EXPECT_EQ(parse_whole("-1e-400"), 0);
    EXPECT_EQ(parse_whole("0e400"), 0);
    EXPECT_EQ(parse_whole("0.000e99999999999999999999999999"), 0);
    EXPECT_EQ(parse_whole("9e-99999999999999999999999999"), 0);
    EXPECT_EQ(parse_whole("0.000000000000000000000000000000000000000001"), 0);
    EXPECT_EQ(parse_status("1e400"), Status::number_out_of_range);
    EXPECT_EQ(parse_status("0.0001e400"), Status::number_out_of_range);
    EXPECT_EQ(parse_status("1e99999999999999999999999999"), Status::number_out_of_range);
    EXPECT_EQ(parse_status("-1e+99999999999999999999999999"), Status::number_out_of_range);
    // An exponent that brings a far-away digit back: 1 at 10^-400, times 10^400.
    EXPECT_EQ(parse_whole("0." + std::string(399, '0') + "1e400"), q(1));
    EXPECT_EQ(parse_whole("1" + std::string(300, '0') + "e-300"), q(1));
}

TEST(Decimal, LimitsNearTwoToThirty) {
    EXPECT_EQ(parse_whole("1073741823"), q(1073741823));  // 2^30 - 1
    EXPECT_EQ(parse_whole("-1073741823"), -q(1073741823));
    EXPECT_EQ(parse_whole("1e9"), q(1000000000));
    // 2^30 - 2^-32, the largest value.
    EXPECT_EQ(parse_whole("1073741823.99999999976716935634613037109375"), kMaxRawQ32);
    EXPECT_EQ(parse_whole("-1073741823.99999999976716935634613037109375"), -kMaxRawQ32);
    // Fraction 0.9999999998 -> 4294967295.14 units, so still the largest value.
    EXPECT_EQ(parse_whole("1073741823.9999999998"), kMaxRawQ32);
    // Just below the tie 2^30 - 2^-33, which would round to the even 2^62.
    EXPECT_EQ(parse_whole("1073741823.999999999883584678173065185546874"), kMaxRawQ32);
    // 0.9 -> 3865470566.4 units.
    EXPECT_EQ(parse_whole("10737418239e-1"), q(1073741823) + 3865470566);
    // Values that round up to 2^30 are out of range, as is 2^30 itself.
    EXPECT_EQ(parse_status("1073741823.999999999883584678173065185546875"), Status::number_out_of_range);
    EXPECT_EQ(parse_status("1073741823.9999999999"), Status::number_out_of_range);  // .57 units up
    EXPECT_EQ(parse_status("1073741824"), Status::number_out_of_range);
    EXPECT_EQ(parse_status("-1073741824"), Status::number_out_of_range);
    EXPECT_EQ(parse_status("0.1073741824e10"), Status::number_out_of_range);
    EXPECT_EQ(parse_status("107374182.4e1"), Status::number_out_of_range);
    EXPECT_EQ(parse_status("1e10"), Status::number_out_of_range);
    EXPECT_EQ(parse_status("1" + std::string(399, '0')), Status::number_out_of_range);
    EXPECT_EQ(parse_status(std::string(400, '9')), Status::number_out_of_range);
    EXPECT_EQ(parse_status("-" + std::string(400, '9') + ".5"), Status::number_out_of_range);
}

TEST(Decimal, RejectedForms) {
    for (const std::string_view text : {"",     "1.2.3", "--1",   "+-1",  "1e",   "1e+",      "1e-", "e5", ".",  "-.",
                                        ".e5",  "nan",   "NaN",   "inf",  "-inf", "Infinity", "-",   "+",  "1x", "1,5",
                                        "0x1A", "1e5.0", "1e5e5", "1.5f", " 1",   "1..2",     "/1",  "#1", "1#"}) {
        EXPECT_EQ(parse_status(text), Status::bad_number) << "text: '" << text << "'";
    }
    // Syntax is checked before range.
    EXPECT_EQ(parse_status("1e400x"), Status::bad_number);
    // A NUL byte is not a terminator.
    EXPECT_EQ(parse_status(std::string_view("1\0", 2)), Status::bad_number);
    EXPECT_EQ(parse_status(std::string_view("\0", 1)), Status::bad_number);
}

TEST(Decimal, ErrorResultsHaveNoValue) {
    const DecimalResult bad = parse_decimal_q32("1.2.3");
    EXPECT_EQ(bad.value_q32, 0);
    EXPECT_EQ(bad.length, 3u);  // where the second '.' is
    const DecimalResult big = parse_decimal_q32("5e20 1");
    EXPECT_EQ(big.status, Status::number_out_of_range);
    EXPECT_EQ(big.value_q32, 0);
    EXPECT_EQ(big.length, 4u);
}

TEST(Decimal, NumberEndsAtWhitespaceSlashOrEnd) {
    struct Case {
        std::string_view text;
        std::int64_t value;
        std::size_t length;
    };
    for (const Case& c :
         {Case{"1.5 2", q(3) / 2, 3}, Case{"-2e3/4", -q(2000), 4}, Case{"7\r\n", q(7), 1}, Case{"7\n", q(7), 1},
          Case{"+.25\t", q(1) / 4, 4}, Case{"1.", q(1), 2}, Case{"1.\v", q(1), 2}, Case{"3\f", q(3), 1}}) {
        const DecimalResult r = parse_decimal_q32(c.text);
        EXPECT_EQ(r.status, Status::ok) << "text: " << c.text;
        EXPECT_EQ(r.value_q32, c.value) << "text: " << c.text;
        EXPECT_EQ(r.length, c.length) << "text: " << c.text;
    }
}

// ---- Dense property tests: exact decimal expansions of raw values parse back exactly. -----------

using U128 = unsigned __int128;

constexpr std::uint64_t kFractionMask = (std::uint64_t{1} << 32) - 1;

U128 power_of_five(int n) {
    U128 p = 1;
    for (int i = 0; i < n; ++i) p *= 5;
    return p;
}

// v as exactly `width` decimal digits, with leading zeros.
std::string padded_digits(U128 v, int width) {
    std::string digits(static_cast<std::size_t>(width), '0');
    for (std::size_t i = digits.size(); i-- > 0;) {
        digits[i] = static_cast<char>('0' + static_cast<int>(v % 10));
        v /= 10;
    }
    EXPECT_TRUE(v == 0) << "value does not fit the width";
    return digits;
}

// k / 2^32 written exactly: the integer part, then (k mod 2^32) * 5^32 as 32 fraction digits.
std::string exact_decimal(std::uint64_t k) {
    return std::to_string(k >> 32) + "." + padded_digits(U128{k & kFractionMask} * power_of_five(32), 32);
}

// (2k+1) / 2^33, the tie between raw values k and k+1, written exactly with 33 fraction digits and
// `extra` (at most 3, to stay within 128 bits) zeros more; then `adjust` (+1, -1 or 0) is added at
// the last digit, giving the nearest 36-digit neighbours of the tie.
std::string tie_decimal(std::uint64_t k, int extra, int adjust) {
    U128 fraction = (U128{k & kFractionMask} * 2 + 1) * power_of_five(33);
    for (int i = 0; i < extra; ++i) fraction *= 10;
    if (adjust > 0) fraction += 1;
    if (adjust < 0) fraction -= 1;
    return std::to_string(k >> 32) + "." + padded_digits(fraction, 33 + extra);
}

// Raw values to test: runs around interesting points, and a fixed-seed pseudo-random spread.
template <typename F>
void for_each_test_value(F&& check) {
    for (std::uint64_t k = 0; k < 10000; ++k) check(k);
    const std::uint64_t one = std::uint64_t{1} << 32;
    for (std::uint64_t k = one - 2000; k < one + 2000; ++k) check(k);
    for (std::uint64_t k = 0x7ffffffful - 2000; k < 0x7ffffffful + 2000; ++k) check(k);
    const auto max_raw = static_cast<std::uint64_t>(kMaxRawQ32);
    for (std::uint64_t k = max_raw - 2000; k < max_raw; ++k) check(k);
    std::mt19937_64 random(20240601);
    for (int i = 0; i < 10000; ++i) check(random() & static_cast<std::uint64_t>(kMaxRawQ32));
    for (int i = 0; i < 10000; ++i) check(random() & ((std::uint64_t{1} << 40) - 1));
}

TEST(DecimalProperty, ExactExpansionsParseToTheirRawValue) {
    int failures = 0;
    for_each_test_value([&](std::uint64_t k) {
        const auto expected = static_cast<std::int64_t>(k);
        const std::string text = exact_decimal(k);
        const DecimalResult r = parse_decimal_q32(text);
        const DecimalResult negative = parse_decimal_q32("-" + text);
        // The same digits with the point moved by exponents.
        const std::string digits = std::to_string(k >> 32) + text.substr(text.find('.') + 1);
        const DecimalResult scientific = parse_decimal_q32(digits + "e-32");
        const DecimalResult shifted = parse_decimal_q32("0.00" + digits + "e" + std::to_string(digits.size() - 30));
        if (r.value_q32 != expected || negative.value_q32 != -expected || scientific.value_q32 != expected ||
            shifted.value_q32 != expected || r.status != Status::ok || shifted.status != Status::ok) {
            if (++failures <= 10) ADD_FAILURE() << "k = " << k << ", text " << text;
        }
    });
    EXPECT_EQ(failures, 0);
}

TEST(DecimalProperty, TiesRoundToEvenAndTinyTailsDecide) {
    int failures = 0;
    for_each_test_value([&](std::uint64_t k) {
        if (k >= static_cast<std::uint64_t>(kMaxRawQ32)) return;  // the tie above would be 2^62
        const auto low = static_cast<std::int64_t>(k);
        const std::int64_t even = (k & 1) == 0 ? low : low + 1;
        const bool ok = parse_decimal_q32(tie_decimal(k, 0, 0)).value_q32 == even &&
                        parse_decimal_q32(tie_decimal(k, 3, -1)).value_q32 == low &&  // 36 digits
                        parse_decimal_q32(tie_decimal(k, 3, +1)).value_q32 == low + 1 &&
                        parse_decimal_q32(tie_decimal(k, 0, 0) + "0000001").value_q32 == low + 1 &&
                        parse_decimal_q32(tie_decimal(k, 0, 0) + "0000000001").value_q32 == low + 1 &&
                        parse_decimal_q32(tie_decimal(k, 3, -1) + "9999999999").value_q32 == low &&
                        parse_decimal_q32("-" + tie_decimal(k, 0, 0)).value_q32 == -even;
        if (!ok && ++failures <= 10) {
            ADD_FAILURE() << "k = " << k << ", tie " << tie_decimal(k, 0, 0);
        }
    });
    EXPECT_EQ(failures, 0);
}

// decimal_shift moves the point before rounding: exact at any shift, as the shifted text would be.
TEST(Decimal, ShiftMovesThePointExactly) {
    EXPECT_EQ(parse_decimal_q32("1e-12", 12).value_q32, q(1));
    EXPECT_EQ(parse_decimal_q32("0.000000000000123", 15).value_q32, q(123));
    EXPECT_EQ(parse_decimal_q32("5e12", -12).value_q32, q(5));
    EXPECT_EQ(parse_decimal_q32("-2.5e-300", 300).value_q32, -q(5) / 2);
    EXPECT_EQ(parse_decimal_q32("0.3e-9", 9).value_q32, parse_decimal_q32("0.3").value_q32);  // rounded as 0.3 is
    EXPECT_EQ(parse_decimal_q32("2e9", -9).status, Status::ok);
    EXPECT_EQ(parse_decimal_q32("2e9", 0).status, Status::number_out_of_range);
    EXPECT_EQ(parse_decimal_q32("2", 9).status, Status::number_out_of_range);
}

// The order of the leading nonzero digit of the exact value, unshifted, also for out-of-range numbers.
TEST(Decimal, OrderOfTheLeadingDigit) {
    EXPECT_EQ(parse_decimal_q32("1").order, 0);
    EXPECT_EQ(parse_decimal_q32("9.99").order, 0);
    EXPECT_EQ(parse_decimal_q32("10").order, 1);
    EXPECT_EQ(parse_decimal_q32("-0.00042").order, -4);
    EXPECT_EQ(parse_decimal_q32("00042e3").order, 4);
    EXPECT_EQ(parse_decimal_q32("5e8").order, 8);
    EXPECT_EQ(parse_decimal_q32("1e-12", 12).order, -12);
    EXPECT_EQ(parse_decimal_q32("1e400").order, 400);
    EXPECT_EQ(parse_decimal_q32("1e400").status, Status::number_out_of_range);
    EXPECT_EQ(parse_decimal_q32("0.000").order, kZeroOrder);
    EXPECT_EQ(parse_decimal_q32("-0e99").order, kZeroOrder);
    EXPECT_EQ(parse_decimal_q32("1e999999999999999999").order,
              1'000'000'000'000'000);  // the exponent saturated at 10^15
    EXPECT_EQ(parse_decimal_q32("1e-999999999999999999").order, -1'000'000'000'000'000);
}

}  // namespace
}  // namespace fxr
