// The float reference's lighting model (src/light/light.cpp: 6.7-6.10), in double.
#pragma once

#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include <fxr/scene.hpp>
#include <fxr/surface.hpp>

namespace fxr::host {

struct ReferenceLight {
    glm::dvec3 position;  // a point light's position, or a directional light's direction towards it
    bool directional;
    glm::dvec3 diffuse;   // Ii kd per channel
    glm::dvec3 specular;  // Ii ks per channel
};

// The core's Lighting as exact doubles. A one-channel scene (rgb false) has channel 0's values in
// all three channels, so that every channel of a shade is the lab's one intensity.
struct ReferenceLighting {
    glm::dvec3 ambient;  // Ia ka per channel
    std::vector<ReferenceLight> lights;
    int shininess;                     // n
    glm::dvec3 eye;                    // O, for V and r
    std::optional<double> distance_k;  // (6.10)'s k; none: f = 1
    double r0;                         // |O - G|
    bool rgb;
    RangePolicy range;
};

// `eye` and `view_point` are the camera's O and G.
ReferenceLighting to_reference(const Lighting& lighting, const glm::dvec3& eye, const glm::dvec3& view_point);

// The lighting of a face of `material` (src/light/light.cpp's material_light_terms) as exact
// doubles: on each channel c, with the scene's channel sc (c with rgb lighting, else 0, so that a
// one-channel scene lights every channel with its one level),
//   ambient   Ia_sc ka_sc Ka_c          diffuse   Ii_sc kd_sc Kd_c
//   specular  Ii_sc Ks_c where the material gives Ks or Ns (own_specular), else Ii_sc ks_sc
//   n         Ns where it does, else the scene's
// every term times tint_c / 255 (flat and Phong: the mean of the face's vertex colours; 255
// otherwise). `unlit` (TextureUse::unlit): the ambient term 255 Kd_c tint_c / 255 alone, no lights.
ReferenceLighting material_lighting(const Lighting& lighting, const glm::dvec3& eye, const glm::dvec3& view_point,
                                    const Material& material, const glm::dvec3& tint, bool unlit);

// (6.10): f(r) = (r0 + k) / (r + k) with r = |O - point|, at most kMaxDistanceFactor; 1 without
// the distance term.
double distance_factor(const ReferenceLighting& lighting, const glm::dvec3& point);

// The model at `point` with unit normal `normal`, per channel, before the range policy:
//   Ia ka + sum over lights of f(r) Ii (kd max(0, L.N) + ks max(0, R.V)^n)   (6.8)-(6.10)
// R = 2 (L.N) N - L (6.9), V = unit(O - point), the specular term only where L.N > 0. A zero normal
// gives the ambient term alone, a point light at the point (L zero) none of its terms.
glm::dvec3 shade(const ReferenceLighting& lighting, const glm::dvec3& normal, const glm::dvec3& point);

// Where the model is discontinuous: with a specular term (some ks > 0) it jumps from
// f Ii ks max(0, R.V)^n to 0 as L.N falls through 0 (the light passes behind the surface), so a
// renderer whose L.N differs by its rounding may take either side. The smallest |L.N| over the
// lights at `point` with `normal`; infinity without a specular term or lights.
double terminator_margin(const ReferenceLighting& lighting, const glm::dvec3& normal, const glm::dvec3& point);

// The range policy's scale: 255 / peak for frame_max when the peak exceeds 255, otherwise 1.
double range_scale(RangePolicy range, double peak);
// A shade after the range policy: each channel times `scale`, then at most 255.
glm::dvec3 ranged(const glm::dvec3& shade, double scale);

}  // namespace fxr::host
