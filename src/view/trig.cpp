#include "view/trig.hpp"

#include <array>

#include <fxr/config.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {
namespace {

// Inside the rotation, angles are degrees with 32 fractional bits (|angle| <= 180 deg < 2^40) and
// x, y have 40 fractional bits (|x|, |y| <= 1.65 * 2^40), so that the rounding of 32 steps stays far
// below the Q2.30 result's last bit.
constexpr int kAngleBits = 32;
constexpr int kWorkBits = 40;
constexpr std::int64_t kDeg90 = std::int64_t{90} << kAngleBits;
constexpr std::int64_t kDeg180 = std::int64_t{180} << kAngleBits;
constexpr std::int64_t kDeg360 = std::int64_t{360} << kAngleBits;

// atan(2^-i) in degrees with 32 fractional bits, i = 0..31 (computed offline to 60 digits, rounded).
constexpr std::array<std::int64_t, 32> kAtanDeg{
    193273528320, 114096026022, 60285206653, 30601712202, 15360239180, 7687607525, 3844741810, 1922488225,
    961258780,    480631223,    240315841,   120157949,   60078978,    30039490,   15019745,   7509872,
    3754936,      1877468,      938734,      469367,      234684,      117342,     58671,      29335,
    14668,        7334,         3667,        1833,        917,         458,        229,        115};
// The CORDIC gain's inverse, prod(1 / sqrt(1 + 2^-2i)) = 0.6072529350088812..., 40 fractional bits.
constexpr std::int64_t kInverseGain = 667681663043;

}  // namespace

SinCos sin_cos_deg(std::int32_t degrees_q16) {
    // Reduce to [-180, 180), then fold into [-90, 90], where CORDIC converges:
    // sin(a) = sin(180 - a), cos(a) = -cos(180 - a).
    // The remainder in 32 bits (360 degrees is below 2^25 in Q16.16), then scaled: the same value,
    // and no 64-bit division on a CPU without one.
    std::int64_t angle = std::int64_t{degrees_q16 % (360 << kQ16)} << (kAngleBits - kQ16);
    if (angle >= kDeg180) angle -= kDeg360;
    if (angle < -kDeg180) angle += kDeg360;
    bool negate_cos = false;
    if (angle > kDeg90) {
        angle = kDeg180 - angle;
        negate_cos = true;
    } else if (angle < -kDeg90) {
        angle = -kDeg180 - angle;
        negate_cos = true;
    }
    // Rotation mode: turn (1/gain, 0) by -+atan(2^-i), driving the residual angle to zero.
    std::int64_t x = kInverseGain;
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
    const std::int64_t sin_q30 = shift_round(y, kWorkBits - kQ30);
    const std::int64_t cos_q30 = shift_round(x, kWorkBits - kQ30);
    return {static_cast<std::int32_t>(sin_q30), static_cast<std::int32_t>(negate_cos ? -cos_q30 : cos_q30)};
}

}  // namespace detail
FXR_END_NAMESPACE
