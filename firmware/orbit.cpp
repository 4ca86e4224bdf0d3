#include "orbit.hpp"

#include "fixed.hpp"
#include "trig.hpp"

namespace fxr::panel {

Vec3q16 orbit_eye(const Camera& camera, std::int32_t angle_deg_q16) {
    const SinCos sc = sin_cos_deg(angle_deg_q16);
    // Offsets within +-2048 units (2^27 raw) times Q2.30: each product below 2^57, sums below 2^58.
    const std::int64_t dx = std::int64_t{camera.eye.x} - camera.target.x;
    const std::int64_t dz = std::int64_t{camera.eye.z} - camera.target.z;
    const std::int64_t x = shift_round(dx * sc.cos_q30 + dz * sc.sin_q30, kQ30);
    const std::int64_t z = shift_round(dz * sc.cos_q30 - dx * sc.sin_q30, kQ30);
    return {static_cast<std::int32_t>(camera.target.x + x), camera.eye.y, static_cast<std::int32_t>(camera.target.z + z)};
}

} // namespace fxr::panel
