// Sine and cosine in integers (CORDIC), for the field-of-view projection and orbiting cameras.
#pragma once

#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
FXR_BEGIN_NAMESPACE
namespace detail {

struct SinCos {
    std::int32_t sin_q30;  // Q2.30
    std::int32_t cos_q30;  // Q2.30
};

// sin and cos of an angle in degrees, Q16.16 (any value; reduced modulo 360). Error below 2^-28
// per result (tested densely against the float library in the host tests).
SinCos sin_cos_deg(std::int32_t degrees_q16);

// (x, z) turned by the angle of `sc` about +y: x' = x cos a + z sin a, z' = z cos a - x sin a
// (counter-clockwise seen from above), each sum of Q2.30 products rounded once to x's format.
// |x|, |z| < 2^31: each product below 2^61, each sum below 2^62.
struct TurnedXZ {
    std::int64_t x, z;
};
inline TurnedXZ turned_xz(std::int64_t x, std::int64_t z, const SinCos& sc) {
    return {shift_round(x * sc.cos_q30 + z * sc.sin_q30, kQ30), shift_round(z * sc.cos_q30 - x * sc.sin_q30, kQ30)};
}

}  // namespace detail
FXR_END_NAMESPACE
