// Scenes for tests written with raw fixed-point values: a camera with a field of view in Q16.16
// degrees (0: the lab's projection) and the lab's single light with raw Q1.15 coefficients; values
// from decimals as fxr's options read them, the accuracy tests' four coloured lights, and room for
// a body arranged into a scene.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <fxr/scene.hpp>
#include <fxr/scenes.hpp>

namespace fxr::test {

inline Camera camera_of(const Vec3q16& eye, const Vec3q16& target, const Vec3q16& up, std::int32_t fov_deg_q16) {
    return {eye, target, up, fov_deg_q16 == 0 ? Projection::lab() : Projection::field_of_view(Q16{fov_deg_q16})};
}

inline Lighting lab_light(const Vec3q16& position, bool directional, std::int32_t ia, std::int32_t ka_q15,
                          std::int32_t ii, std::int32_t kd_q15) {
    const LightSource light = directional ? directional_light(position, same_level(ii))
                                          : point_light(position, same_level(ii));
    return lab_lighting({.light = light, .ambient_level = ia, .ambient_k = Q15{ka_q15}, .diffuse_k = Q15{kd_q15}});
}

// A coefficient as fxr's options read it (0.15: round(0.15 * 2^15)), so that docs/make_accuracy.sh's
// commands measure the very scenes the tests hold; per channel; a point in Q16.16.
inline Q15 k15(double k) { return {static_cast<std::int32_t>(std::lround(k * kOneQ15))}; }
inline ChannelK k15(double r, double g, double b) { return {k15(r), k15(g), k15(b)}; }
inline Vec3q16 q16(double x, double y, double z) {
    return {static_cast<std::int32_t>(std::lround(x * kOneQ16)), static_cast<std::int32_t>(std::lround(y * kOneQ16)),
            static_cast<std::int32_t>(std::lround(z * kOneQ16))};
}

// Two coloured point lights and two directional ones (`--light -2,4,5:ff503c --sun 1,1,1:3cdc5a
// --light 2,-1,3:285aff --sun -1,-0.5,2:787878`) in place of `lighting`'s lights.
inline void four_coloured_lights(Lighting& lighting) {
    lighting.lights[0] = point_light(q16(-2, 4, 5), {255, 80, 60});
    lighting.lights[1] = directional_light(q16(1, 1, 1), {60, 220, 90});
    lighting.lights[2] = point_light(q16(2, -1, 3), {40, 90, 255});
    lighting.lights[3] = directional_light(q16(-1, -0.5, 2), {120, 120, 120});
    lighting.light_count = 4;
}

// Room for `placed` arranged into a scene, its normals turned with it (arrange_body's storage).
struct ArrangedBuffers {
    explicit ArrangedBuffers(const Body& placed)
        : positions(placed.positions.size()),
          face_normals(placed.face_normals.size()),
          vertex_normals(placed.vertex_normals.size()) {}
    ArrangedStorage storage() { return {positions, face_normals, vertex_normals}; }

    std::vector<Vec3q16> positions;
    std::vector<Vec3q14> face_normals, vertex_normals;
};

}  // namespace fxr::test
