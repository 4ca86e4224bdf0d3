// The fixed-point formats of the core, and literals that write them in readable units.
//
// Qm.n means a signed two's-complement value with n fractional bits: raw = round(value * 2^n).
// Every format used anywhere in the core is named here, with its range and where it is used:
//
//   format   storage  range                resolution   used for
//   Q32.32   int64    |x| < 2^30 (checked) 2.3e-10      raw OBJ coordinates (obj_parse), so that
//                                                       files of +-0.5 and +-3000 units both keep
//                                                       ~30 significant bits
//   Q16.16   int32    [-32768, 32768)      1.5e-5       placed positions (in [-1,1]) and the scene:
//                                                       eye, view point, light, view-space coords;
//                                                       scene values are limited to |x| <= 1024;
//                                                       angles in degrees
//   Q4.60    int64    [-8, 8)              8.7e-19      cross products of two Q2.30 vectors
//   Q2.30    int32    [-2, 2)              9.3e-10      unit vectors of the camera basis, sin/cos,
//                                                       face normals while averaging; depth 0..1
//   Q1.29    int32    [-1, 1]              1.9e-9       Phong's normals while interpolated (Q1.14
//                                                       shifted up 15 bits)
//   Q1.14    int16    [-2, 2), |n| <= 1    6.1e-5       unit normals and unit light vectors
//   Q1.15    int32    [0, 1]               3.1e-5       material/light coefficients ka, kd, ks
//   Q8.22    int32    [0, 256)             2.4e-7       intensities at a triangle's corners
//   Q8.8     uint16   [0, 256)             0.0039       intensities per face/vertex (0-255 levels);
//                                                       int32 before the range policy (shade.hpp)
//   Q0.32    uint32   [0, 1)               2.3e-10      the running power of the specular term
//   24.8     int32    +-2^23 px            1/256 px     screen positions (sub-pixel raster input);
//                                                       used within a +-2^13 px guard band
//   Q0.16    uint16   [0, 1)               1.5e-5       depth buffer: 1/z mapped from near to far
//   Q.38     int64    [0, 2^38]            2^-38        rasteriser accumulators: a Q30 attribute
//                                                       (depth Q0.30, intensity Q8.22) times 2^8, so
//                                                       that stepping it along a span drifts little
//   1/v      uint32 + exponent             2^-30 rel.   reciprocals of triangle areas (Reciprocal)
//
// Products that can exceed 32 bits are formed in int64; where even that could overflow, the inputs
// are first shifted down (see normalize_q14) so that the result is proven in range.
//
// Where a program sets a value, the format is in the type: Fixed<16> (Q16) is a Q16.16 number,
// Fixed<15> (Q15) a Q1.15 one, and a Vec3q16 (vec.hpp) is built from three Q16. The literals
// 1.5_q16 and 0.25_q15 are read from the literal's characters at compile time (exact decimal,
// rounded to nearest, halves away from zero; no floating point anywhere), and a literal that does
// not fit its format does not compile.
#pragma once

#include <fxr/config.hpp>  // first: below C++20 it stops with what fxr needs

#include <compare>  // the defaulted operator<=> below (clang needs it named)
#include <cstdint>
#include <type_traits>

FXR_BEGIN_NAMESPACE

inline constexpr int kQ32 = 32;          // fractional bits of Q32.32
inline constexpr int kQ16 = 16;          // fractional bits of Q16.16
inline constexpr int kQ30 = 30;          // fractional bits of Q2.30
inline constexpr int kQ14 = 14;          // fractional bits of Q1.14
inline constexpr int kQ15 = 15;          // fractional bits of Q1.15
inline constexpr int kSubpixelBits = 8;  // 24.8 screen coordinates

inline constexpr std::int32_t kOneQ16 = std::int32_t{1} << kQ16;
inline constexpr std::int32_t kOneQ30 = std::int32_t{1} << kQ30;
inline constexpr std::int32_t kOneQ14 = std::int32_t{1} << kQ14;
inline constexpr std::int32_t kOneQ15 = std::int32_t{1} << kQ15;
inline constexpr std::int64_t kOneQ32 = std::int64_t{1} << kQ32;

// Raw coordinates must stay below 2^30 units so that differences of two of them fit an int64.
inline constexpr std::int64_t kMaxRawQ32 = (std::int64_t{1} << 62) - 1;
// Scene values (eye, view point, light) must stay within +-1024 units, so that view-space
// coordinates (|x| <= 2048 units = 2^27 raw Q16.16) times a Q2.30 basis fit the int64 sums used.
inline constexpr std::int32_t kMaxSceneQ16 = 1024 * kOneQ16;

// A number with kFrac fractional bits, stored in Rep: value = raw / 2^kFrac.
template <int kFrac, typename Rep = std::int32_t>
struct Fixed {
    static_assert(std::is_integral_v<Rep> && std::is_signed_v<Rep> && kFrac >= 0 && kFrac < 8 * sizeof(Rep));
    static constexpr int kFractionBits = kFrac;
    Rep raw = 0;

    constexpr Fixed operator-() const { return {static_cast<Rep>(-raw)}; }
    friend constexpr auto operator<=>(const Fixed&, const Fixed&) = default;
};

using Q16 = Fixed<kQ16>;  // Q16.16: scene units (positions within 1024), degrees
using Q15 = Fixed<kQ15>;  // Q1.15: coefficients in [0, 1]

namespace detail {

// Reached only when a literal is malformed or out of range: calling it from a consteval function
// makes the literal fail to compile, with this name in the message.
void fixed_literal_is_malformed_or_out_of_range();

// round(text * 2^frac_bits) for a decimal literal's characters: digits, an optional point, an
// optional exponent, digit separators ('); at most 18 significant digits, |exponent| <= 18.
consteval std::int64_t parse_fixed_literal(const char* text, int frac_bits, std::int64_t max_raw) {
    std::uint64_t mantissa = 0;
    int digits = 0, exponent = 0, i = 0;
    bool point = false, any = false;
    for (;; ++i) {
        const char c = text[i];
        if (c == '\'') continue;
        if (c == '.' && !point) {
            point = true;
        } else if (c >= '0' && c <= '9') {
            any = true;
            if (mantissa == 0 && c == '0') {
                if (point) --exponent;  // leading zeros after the point only scale
                continue;
            }
            if (++digits > 18) fixed_literal_is_malformed_or_out_of_range();
            mantissa = mantissa * 10 + static_cast<std::uint64_t>(c - '0');
            if (point) --exponent;
        } else {
            break;
        }
    }
    if (!any) fixed_literal_is_malformed_or_out_of_range();
    if (text[i] == 'e' || text[i] == 'E') {
        ++i;
        const bool negative = text[i] == '-';
        if (text[i] == '-' || text[i] == '+') ++i;
        int e = 0;
        if (text[i] < '0' || text[i] > '9') fixed_literal_is_malformed_or_out_of_range();
        for (; text[i] >= '0' && text[i] <= '9'; ++i) {
            e = e * 10 + (text[i] - '0');
            if (e > 99) fixed_literal_is_malformed_or_out_of_range();
        }
        exponent += negative ? -e : e;
    }
    if (text[i] != '\0') fixed_literal_is_malformed_or_out_of_range();  // hex, binary, suffixes
    if (mantissa == 0) return 0;
    const std::uint64_t limit = static_cast<std::uint64_t>(max_raw);
    if (exponent >= 0) {  // mantissa * 10^exponent * 2^frac_bits, exact
        std::uint64_t value = mantissa;
        for (int k = 0; k < exponent + frac_bits; ++k) {
            const std::uint64_t factor = k < exponent ? 10 : 2;
            if (value > limit / factor) fixed_literal_is_malformed_or_out_of_range();
            value *= factor;
        }
        return static_cast<std::int64_t>(value);
    }
    if (exponent < -18) fixed_literal_is_malformed_or_out_of_range();
    std::uint64_t divisor = 1;
    for (int k = 0; k < -exponent; ++k) divisor *= 10;  // <= 10^18 < 2^60
    // floor(mantissa * 2^frac_bits / divisor) bit by bit, then rounded half away from zero.
    std::uint64_t quotient = mantissa / divisor, remainder = mantissa % divisor;
    for (int k = 0; k < frac_bits; ++k) {
        if (quotient > limit) fixed_literal_is_malformed_or_out_of_range();
        quotient <<= 1;
        remainder <<= 1;
        if (remainder >= divisor) {
            remainder -= divisor;
            quotient |= 1;
        }
    }
    if (2 * remainder >= divisor) ++quotient;
    if (quotient > limit) fixed_literal_is_malformed_or_out_of_range();
    return static_cast<std::int64_t>(quotient);
}

}  // namespace detail

inline namespace literals {

// 1.5_q16, 3_q16, 2.5e-3_q16: Q16.16, at most 32767.99998 (negate with unary minus).
consteval Q16 operator""_q16(const char* text) {
    return {static_cast<std::int32_t>(detail::parse_fixed_literal(text, kQ16, std::int64_t{0x7FFFFFFF}))};
}
// 0.25_q15, 1_q15: Q1.15, at most 1.
consteval Q15 operator""_q15(const char* text) {
    return {static_cast<std::int32_t>(detail::parse_fixed_literal(text, kQ15, kOneQ15))};
}

}  // namespace literals

FXR_END_NAMESPACE
