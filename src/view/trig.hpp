// Sine and cosine in integers (CORDIC), for the field-of-view projection and orbiting cameras.
#pragma once

#include <cstdint>

#include <fxr/config.hpp>
FXR_BEGIN_NAMESPACE

struct SinCos {
    std::int32_t sin_q30;  // Q2.30
    std::int32_t cos_q30;  // Q2.30
};

// sin and cos of an angle in degrees, Q16.16 (any value; reduced modulo 360). Error below 2^-28
// per result (tested densely against the float library in the host tests).
SinCos sin_cos_deg(std::int32_t degrees_q16);

FXR_END_NAMESPACE
