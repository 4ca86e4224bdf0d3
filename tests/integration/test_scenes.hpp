// Scenes for tests written with raw fixed-point values: a camera with a field of view in Q16.16
// degrees (0: the lab's projection) and the lab's single light with raw Q1.15 coefficients.
#pragma once

#include <cstdint>

#include <fxr/scene.hpp>

namespace fxr::test {

inline Camera camera_of(const Vec3q16& eye, const Vec3q16& target, const Vec3q16& up, std::int32_t fov_deg_q16) {
    return {eye, target, up, fov_deg_q16 == 0 ? Projection::lab() : Projection::field_of_view(Q16{fov_deg_q16})};
}

inline Lighting lab_light(const Vec3q16& position, bool directional, std::int32_t ia, std::int32_t ka_q15, std::int32_t ii,
                          std::int32_t kd_q15) {
    const LightSource light = directional ? directional_light(position, same_level(ii)) : point_light(position, same_level(ii));
    return lab_lighting({.light = light, .ambient_level = ia, .ambient_k = Q15{ka_q15}, .diffuse_k = Q15{kd_q15}});
}

} // namespace fxr::test
