#include <fxr/config.hpp>
#include <fxr/scene.hpp>

#include <fxr/detail/arithmetic.hpp>

#include "view/trig.hpp"

FXR_BEGIN_NAMESPACE

Camera orbited(const Camera& camera, Q16 degrees) {
    const SinCos sc = sin_cos_deg(degrees.raw);
    // x' = cx + dx cos a + dz sin a, z' = cz - dx sin a + dz cos a with (dx, dz) the eye's offset from
    // the target: offsets within +-2048 units (2^27 raw) times Q2.30, each product below 2^57, the
    // sums below 2^58, rounded once to Q16.16.
    const std::int64_t dx = std::int64_t{camera.eye.x} - camera.target.x;
    const std::int64_t dz = std::int64_t{camera.eye.z} - camera.target.z;
    const std::int64_t x = shift_round(dx * sc.cos_q30 + dz * sc.sin_q30, kQ30);
    const std::int64_t z = shift_round(dz * sc.cos_q30 - dx * sc.sin_q30, kQ30);
    Camera turned = camera;
    turned.eye = {static_cast<std::int32_t>(camera.target.x + x), camera.eye.y, static_cast<std::int32_t>(camera.target.z + z)};
    return turned;
}

FXR_END_NAMESPACE
