// The fixed-point formats of the core and the integer operations they need.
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
//                                                       scene values are limited to |x| <= 1024
//   Q2.30    int32    [-2, 2)              9.3e-10      unit vectors of the camera basis, sin/cos
//   Q1.14    int16    [-2, 2), |n| <= 1    6.1e-5       unit normals and unit light vectors
//   Q8.8     uint16   [0, 256)             0.0039       intensities per face/vertex (0-255 levels)
//   Q1.15    int32    [0, 1]               3.1e-5       material/light coefficients ka, kd
//   24.8     int32    +-2^23 px            1/256 px     screen positions (sub-pixel raster input);
//                                                       used within a +-2^13 px guard band
//   Q0.16    uint16   [0, 1)               1.5e-5       depth buffer: 1/z mapped from near to far
//
// Products that can exceed 32 bits are formed in int64; where even that could overflow, the inputs
// are first shifted down (see normalize_q14) so that the result is proven in range.
#pragma once

#include <bit>
#include <cstdint>

namespace fxr {

inline constexpr int kQ32 = 32;  // fractional bits of Q32.32
inline constexpr int kQ16 = 16;  // fractional bits of Q16.16
inline constexpr int kQ30 = 30;  // fractional bits of Q2.30
inline constexpr int kQ14 = 14;  // fractional bits of Q1.14
inline constexpr int kQ15 = 15;  // fractional bits of Q1.15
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

// Number of significant bits of v (0 for 0): the position of the highest set bit plus one.
constexpr int bit_length(std::uint64_t v) { return static_cast<int>(std::bit_width(v)); }

constexpr std::uint64_t abs_u64(std::int64_t v) {
    return v < 0 ? std::uint64_t{0} - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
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

constexpr std::int32_t clamp_i32(std::int64_t v, std::int32_t lo, std::int32_t hi) {
    return v < lo ? lo : (v > hi ? hi : static_cast<std::int32_t>(v));
}

// floor(sqrt(v)) for any 64-bit v, bit by bit (no division, no floating point).
constexpr std::uint32_t isqrt64(std::uint64_t v) {
    std::uint64_t root = 0;
    std::uint64_t bit = std::uint64_t{1} << 62;
    while (bit > v) bit >>= 2;
    while (bit != 0) {
        if (v >= root + bit) {
            v -= root + bit;
            root = (root >> 1) + bit;
        } else {
            root >>= 1;
        }
        bit >>= 2;
    }
    return static_cast<std::uint32_t>(root);
}

} // namespace fxr
