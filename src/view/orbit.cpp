#include <fxr/config.hpp>
#include <fxr/scene.hpp>

#include <fxr/detail/arithmetic.hpp>

#include "view/trig.hpp"

FXR_BEGIN_NAMESPACE
using namespace detail;  // the core's own helpers (fxr/detail/, src/*.hpp)

namespace {

// `p` turned by the angle of `sc` about the vertical line through `centre` (turned_xz of its offset
// from the centre, within +-2048 units: 2^27 raw); the result within 3072 units of the origin
// (below 2^28 raw), an int32. (A point beyond the scene's +-1024 units is refused where the scene is checked.)
Vec3q16 turned_about(const Vec3q16& p, const Vec3q16& centre, const SinCos& sc) {
    const TurnedXZ d = turned_xz(std::int64_t{p.x} - centre.x, std::int64_t{p.z} - centre.z, sc);
    return {static_cast<std::int32_t>(centre.x + d.x), p.y, static_cast<std::int32_t>(centre.z + d.z)};
}

}  // namespace

Camera orbited(const Camera& camera, Q16 degrees) {
    Camera turned = camera;
    turned.eye = turned_about(camera.eye, camera.target, sin_cos_deg(degrees.raw));
    return turned;
}

// Turning the body by a about the line is turning everything else, the eye and the lights, by -a
// about it: the same relative geometry, so the same view and the same lighting (6.7) of the body.
Scene turned_body(const Scene& scene, Q16 degrees) {
    const SinCos sc = sin_cos_deg(-degrees.raw);
    Scene turned = scene;
    turned.camera.eye = turned_about(scene.camera.eye, scene.camera.target, sc);
    const std::int32_t lights = scene.lighting.light_count < 0            ? 0
                                : scene.lighting.light_count > kMaxLights ? kMaxLights
                                                                          : scene.lighting.light_count;
    for (std::int32_t k = 0; k < lights; ++k) {
        LightSource& light = turned.lighting.lights[static_cast<std::size_t>(k)];
        // A point light about the line; a direction about the origin (a direction has no place).
        light.position =
            turned_about(light.position, light.kind == LightSource::Kind::point ? scene.camera.target : Vec3q16{}, sc);
    }
    return turned;
}

FXR_END_NAMESPACE
