#include "float_body.hpp"

namespace fxr::bench {
namespace {

Float3 to_float(const glm::dvec3& v) {
    return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}
float from_q16(std::int32_t v) { return static_cast<float>(v) * (1.0f / 65536.0f); }

}  // namespace

FloatBodyStorage make_float_body(const host::ReferenceBody& body) {
    FloatBodyStorage out;
    for (const glm::dvec3& p : body.positions) out.positions.push_back(to_float(p));
    for (const glm::dvec3& n : body.face_normals) out.face_normals.push_back(to_float(n));
    for (const glm::dvec3& n : body.vertex_normals) out.vertex_normals.push_back(to_float(n));
    out.triangles = body.triangles;
    out.bounds_centre = {from_q16(body.bounds.centre.x), from_q16(body.bounds.centre.y),
                         from_q16(body.bounds.centre.z)};
    out.bounds_radius = from_q16(body.bounds.radius_q16);
    if (!body.textures.empty() && !body.uvs.empty()) {
        for (const glm::dvec2& uv : body.uvs) out.uvs.push_back({static_cast<float>(uv.x), static_cast<float>(uv.y)});
        const host::ReferenceTexture& texture = body.textures[0];
        out.texels = texture.texels;
        out.texture_width = texture.width;
        out.texture_height = texture.height;
        out.bilinear = texture.sampling == Sampling::bilinear;
        out.clamp = texture.wrap == Wrap::clamp;
    }
    return out;
}

}  // namespace fxr::bench
