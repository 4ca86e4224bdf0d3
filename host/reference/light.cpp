#include "reference/light.hpp"

#include <algorithm>
#include <cmath>

#include <fxr/detail/shade.hpp>

#include "reference/numbers.hpp"

namespace fxr::host {

ReferenceLighting to_reference(const Lighting& lighting, const glm::dvec3& eye, const glm::dvec3& view_point) {
    // A one-channel scene: channel 0 in all three.
    const auto channels = [&](const ChannelLevels& levels, const ChannelK& k_q15) {
        const auto product = [&](std::size_t c) {
            const std::size_t from = lighting.rgb ? c : 0;
            return levels[from] * from_q15(k_q15[from].raw);
        };
        return glm::dvec3(product(0), product(1), product(2));
    };
    ReferenceLighting out{channels(lighting.ambient_level, lighting.ambient_k),
                          {},
                          lighting.shininess,
                          eye,
                          std::nullopt,
                          glm::length(eye - view_point),
                          lighting.rgb,
                          lighting.range};
    for (int l = 0; l < lighting.light_count; ++l) {
        const LightSource& source = lighting.lights[static_cast<std::size_t>(l)];
        out.lights.push_back({from_q16(source.position), source.kind == LightSource::Kind::directional,
                              channels(source.level, lighting.diffuse_k), channels(source.level, lighting.specular_k)});
    }
    if (lighting.distance_k) out.distance_k = from_q16(lighting.distance_k->raw);
    return out;
}

ReferenceLighting material_lighting(const Lighting& lighting, const glm::dvec3& eye, const glm::dvec3& view_point,
                                    const Material& material, const glm::dvec3& tint, bool unlit) {
    ReferenceLighting out = to_reference(lighting, eye, view_point);
    const auto per_channel = [](const ChannelK& k_q15) {
        return glm::dvec3(from_q15(k_q15[0].raw), from_q15(k_q15[1].raw), from_q15(k_q15[2].raw));
    };
    const glm::dvec3 tint_k = tint / 255.0, ka = per_channel(material.ambient_k), kd = per_channel(material.diffuse_k);
    if (unlit) {
        out.ambient = 255.0 * kd * tint_k;
        out.lights.clear();
        out.distance_k.reset();
        return out;
    }
    // The scene's levels on channel sc (channel 0 in all three for a one-channel scene).
    const auto levels = [&](const ChannelLevels& level) {
        const auto of = [&](std::size_t c) { return static_cast<double>(level[lighting.rgb ? c : 0]); };
        return glm::dvec3(of(0), of(1), of(2));
    };
    const auto scene_k = [&](const ChannelK& k_q15) {
        const auto of = [&](std::size_t c) { return from_q15(k_q15[lighting.rgb ? c : 0].raw); };
        return glm::dvec3(of(0), of(1), of(2));
    };
    out.ambient = levels(lighting.ambient_level) * scene_k(lighting.ambient_k) * ka * tint_k;
    const glm::dvec3 ks = material.own_specular ? per_channel(material.specular_k) : scene_k(lighting.specular_k);
    for (int l = 0; l < lighting.light_count; ++l) {
        const glm::dvec3 level = levels(lighting.lights[static_cast<std::size_t>(l)].level);
        ReferenceLight& light = out.lights[static_cast<std::size_t>(l)];
        light.diffuse = level * scene_k(lighting.diffuse_k) * kd * tint_k;
        light.specular = level * ks * tint_k;
    }
    if (material.own_specular) out.shininess = material.shininess;
    return out;
}

double distance_factor(const ReferenceLighting& lighting, const glm::dvec3& point) {
    if (!lighting.distance_k) return 1;
    const double k = *lighting.distance_k;
    // r + k = 0 (the eye on the point, k = 0) divides to infinity: the bound.
    return std::min(static_cast<double>(detail::kMaxDistanceFactor),
                    (lighting.r0 + k) / (glm::length(lighting.eye - point) + k));
}

glm::dvec3 shade(const ReferenceLighting& lighting, const glm::dvec3& normal, const glm::dvec3& point) {
    const glm::dvec3 to_eye = unit_or_zero(lighting.eye - point);  // V
    glm::dvec3 lit(0);
    for (const ReferenceLight& light : lighting.lights) {
        const glm::dvec3 to_light = unit_or_zero(light.directional ? light.position : light.position - point);  // L
        const double cosine = glm::dot(to_light, normal);                                                       // L.N
        if (!(cosine > 0)) continue;
        lit += light.diffuse * cosine;
        // (6.9): R = 2 (L.N) N - L; max(0, R.V)^n (0^0 = 1, as power_q30).
        const glm::dvec3 reflected = 2 * cosine * normal - to_light;
        lit += light.specular * std::pow(std::max(0.0, glm::dot(reflected, to_eye)), lighting.shininess);
    }
    return lighting.ambient + lit * distance_factor(lighting, point);
}

double terminator_margin(const ReferenceLighting& lighting, const glm::dvec3& normal, const glm::dvec3& point) {
    double margin = kInfinity;
    const auto positive = [](const glm::dvec3& v) { return v.x > 0 || v.y > 0 || v.z > 0; };
    for (const ReferenceLight& light : lighting.lights) {
        if (!positive(light.specular)) continue;
        const glm::dvec3 to_light = unit_or_zero(light.directional ? light.position : light.position - point);
        margin = std::min(margin, std::abs(glm::dot(to_light, normal)));
    }
    return margin;
}

double range_scale(RangePolicy range, double peak) {
    return range == RangePolicy::frame_max && peak > 255 ? 255 / peak : 1;
}

glm::dvec3 ranged(const glm::dvec3& shade, double scale) { return glm::min(shade * scale, glm::dvec3(255)); }

}  // namespace fxr::host
