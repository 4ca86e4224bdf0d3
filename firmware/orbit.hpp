// The turning body: the eye orbits the vertical axis (+y) through the view point.
#pragma once

#include <cstdint>

#include "camera.hpp"

namespace fxr::panel {

// The eye of `camera` turned by `angle_deg_q16` (degrees, Q16.16, any value) about the vertical line
// through its target: x' = cx + dx cos a + dz sin a, z' = cz - dx sin a + dz cos a, with (dx, dz) the
// eye's offset from the target, sin/cos Q2.30 from the core's CORDIC, rounded once to Q16.16.
Vec3q16 orbit_eye(const Camera& camera, std::int32_t angle_deg_q16);

} // namespace fxr::panel
