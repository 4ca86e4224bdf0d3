#include "trig.hpp"

#include <array>

namespace fxr {
namespace {

// Angles inside the rotation are degrees in Q8.24: |angle| <= 180 deg = 3.0e9 / 2^24 fits int32.
constexpr int kAngleBits = 24;
constexpr std::int64_t kDeg180 = std::int64_t{180} << kAngleBits;
constexpr std::int64_t kDeg90 = std::int64_t{90} << kAngleBits;

// atan(2^-i) in degrees, Q8.24, i = 0..27 (computed once offline, rounded to nearest).
constexpr std::array<std::int32_t, 28> kAtanDeg{
    754974720, 445687602, 235489088, 119537938, 60000934, 30029717, 15018523, 7509720,
    3754917,   1877466,   938734,    469367,    234684,   117342,   58671,    29335,
    14668,     7334,      3667,      1833,      917,      458,      229,      115,
    57,        29,        14,        7};
// The CORDIC gain 1 / prod(sqrt(1 + 2^-2i)) = 0.60725293500888..., Q2.30.
constexpr std::int32_t kInverseGainQ30 = 652032874;

} // namespace

SinCos sin_cos_deg(std::int32_t degrees_q16) {
    // Reduce to [-180, 180) in Q8.24, then fold into [-90, 90], where CORDIC converges:
    // sin(a) = sin(180 - a), cos(a) = -cos(180 - a).
    const std::int64_t full_turn = std::int64_t{360} << kAngleBits;
    std::int64_t angle = (std::int64_t{degrees_q16} << (kAngleBits - 16)) % full_turn;
    if (angle >= kDeg180) angle -= full_turn;
    if (angle < -kDeg180) angle += full_turn;
    bool negate_cos = false;
    if (angle > kDeg90) {
        angle = kDeg180 - angle;
        negate_cos = true;
    } else if (angle < -kDeg90) {
        angle = -kDeg180 - angle;
        negate_cos = true;
    }
    // Rotation mode: turn (1/gain, 0) by +-atan(2^-i) until the residual angle is zero.
    std::int64_t x = kInverseGainQ30;
    std::int64_t y = 0;
    for (std::size_t i = 0; i < kAtanDeg.size(); ++i) {
        const std::int64_t dx = y >> i;
        const std::int64_t dy = x >> i;
        if (angle >= 0) {
            x -= dx;
            y += dy;
            angle -= kAtanDeg[i];
        } else {
            x += dx;
            y -= dy;
            angle += kAtanDeg[i];
        }
    }
    return {static_cast<std::int32_t>(y), static_cast<std::int32_t>(negate_cos ? -x : x)};
}

} // namespace fxr
