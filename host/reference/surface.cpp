#include "reference/surface.hpp"

#include <algorithm>

#include <fxr/config.hpp>

namespace fxr::host {

namespace {

bool grey(const ChannelK& k) { return k[0] == k[1] && k[1] == k[2]; }

glm::dvec3 colour_of(Rgb888 c) { return {c.r, c.g, c.b}; }

}  // namespace

int lit_channels(const ReferenceBody& body, const Scene& scene) {
    if (scene.lighting.rgb) return kChannels;
    if (!has_surface(body)) return 1;
    if (!body.colors.empty() || body.materials.empty() || scene.texturing.use == TextureUse::off) return kChannels;
    for (const Material& m : body.materials) {
        if (m.texture == kNoTexture || body.uvs.empty() || !grey(m.ambient_k) || !grey(m.diffuse_k) ||
            (m.own_specular && !grey(m.specular_k))) {
            return kChannels;
        }
    }
    return 1;
}

const Material& material_of(const ReferenceBody& body, std::size_t i) {
    if (body.materials.empty()) return kDefaultMaterial;
    return body.materials[body.face_materials.empty() ? 0 : body.face_materials[i]];
}

glm::dvec3 face_tint(const ReferenceBody& body, ShadeMode mode, std::size_t i) {
    if (body.colors.empty() || mode == ShadeMode::gouraud) return glm::dvec3(255);
    const Triangle& t = body.triangles[i];
    return (colour_of(body.colors[t.a]) + colour_of(body.colors[t.b]) + colour_of(body.colors[t.c])) / 3.0;
}

const ReferenceTexture* texture_of(const ReferenceBody& body, const Scene& scene, const Material& material) {
    if (scene.texturing.use == TextureUse::off || material.texture == kNoTexture || body.uvs.empty()) return nullptr;
    return &body.textures[material.texture];
}

Status check_textures(const ReferenceBody& body, const Scene& scene) {
    if (scene.texturing.use == TextureUse::off) return Status::ok;
    for (const Material& m : body.materials) {
        if (m.texture == kNoTexture) continue;
        if (m.texture >= body.textures.size()) return Status::bad_texture;
        const ReferenceTexture& texture = body.textures[m.texture];
        const bool sized = texture.width >= 1 && texture.width <= kMaxTextureSide && texture.height >= 1 &&
                           texture.height <= kMaxTextureSide;
        if (!sized || texture.texels.size() <
                          static_cast<std::size_t>(texture.width) * static_cast<std::size_t>(texture.height)) {
            return Status::bad_texture;
        }
    }
    return Status::ok;
}

std::vector<ReferenceLighting> face_lightings(const ReferenceBody& body, const Scene& scene, const glm::dvec3& eye,
                                              const glm::dvec3& view_point) {
    const bool unlit = scene.texturing.use == TextureUse::unlit;
    std::vector<ReferenceLighting> lightings;
    lightings.reserve(body.triangles.size());
    for (std::size_t i = 0; i < body.triangles.size(); ++i) {
        lightings.push_back(material_lighting(scene.lighting, eye, view_point, material_of(body, i),
                                              face_tint(body, scene.mode, i), unlit));
    }
    return lightings;
}

std::vector<const ReferenceLighting*> vertex_lightings(const ReferenceBody& body,
                                                       const std::vector<ReferenceLighting>& faces) {
    std::vector<const ReferenceLighting*> lighting(body.positions.size(), nullptr);
    for (std::size_t i = body.triangles.size(); i-- > 0;) {  // the first face last
        const Triangle& t = body.triangles[i];
        for (const std::uint32_t v : {t.a, t.b, t.c}) lighting[v] = &faces[i];
    }
    return lighting;
}

double surface_peak(const ReferenceBody& body, const std::vector<ReferenceLighting>& lightings, ShadeMode mode) {
    double peak = 0;
    const auto take = [&peak](const glm::dvec3& s) { peak = std::max({peak, s.x, s.y, s.z}); };
    for (std::size_t i = 0; i < body.triangles.size(); ++i) {
        const Triangle& t = body.triangles[i];
        if (mode == ShadeMode::flat) {
            take(shade(lightings[i], body.face_normals[i],
                       (body.positions[t.a] + body.positions[t.b] + body.positions[t.c]) / 3.0));
            continue;
        }
        for (const std::uint32_t v : {t.a, t.b, t.c}) {
            const glm::dvec3 tint = mode == ShadeMode::gouraud && !body.colors.empty() ? colour_of(body.colors[v])
                                                                                       : glm::dvec3(255);
            take(shade(lightings[i], body.vertex_normals[v], body.positions[v]) * tint / 255.0);
        }
    }
    return peak;
}

}  // namespace fxr::host
