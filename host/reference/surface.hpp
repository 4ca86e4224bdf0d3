// The float reference's surface per face (include/fxr/detail/frame_setup.hpp: material_of,
// face_tint, texture_of, use_material, surface_peak_q8; render.hpp: lit_channels): which material,
// colour and texture each face of a body with a surface is drawn with, the lighting made of them,
// and the peak the frame_max range policy scales by.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include <fxr/scene.hpp>
#include <fxr/status.hpp>
#include <fxr/surface.hpp>

#include "reference/light.hpp"
#include "reference/mesh.hpp"
#include "reference/texture.hpp"

namespace fxr::host {

// The channels a body is lit on, as render.hpp's lit_channels decides: three with rgb lighting or
// a surface (a face's colour then comes from its material); one for a body without a surface, and
// in a one-channel scene where no vertex colour tints the body and every material is grey (Ka, Kd,
// Ks each the same on the three channels) and textured, the texels colouring the one level.
int lit_channels(const ReferenceBody& body, const Scene& scene);

// Face i's material: Body::materials[face_materials[i]] (0 where face_materials is empty), or
// kDefaultMaterial for a body without materials.
const Material& material_of(const ReferenceBody& body, std::size_t i);

// The colour that tints face i's lighting, 0-255 per channel: flat and Phong, the mean of its
// corners' vertex colours (exact, where the core rounds it to a whole level); Gouraud, which tints
// each vertex's intensities instead, and a body without vertex colours: white.
glm::dvec3 face_tint(const ReferenceBody& body, ShadeMode mode, std::size_t i);

// The texture a face of `material` is drawn with: its map_Kd where the scene draws textures and the
// body has texture coordinates; null otherwise.
const ReferenceTexture* texture_of(const ReferenceBody& body, const Scene& scene, const Material& material);

// bad_texture where the scene draws textures and a material names one the body does not hold, or
// one of no texels or beyond kMaxTextureSide a side (frame_setup.hpp's textures_valid); ok otherwise.
Status check_textures(const ReferenceBody& body, const Scene& scene);

// The lighting of each face: material_lighting of its material and tint (TextureUse::unlit: the
// material's unlit term). A vertex's faces share their material (the core splits a position where
// they do not), so under Gouraud any of them lights the vertex.
std::vector<ReferenceLighting> face_lightings(const ReferenceBody& body, const Scene& scene, const glm::dvec3& eye,
                                              const glm::dvec3& view_point);

// Each vertex's lighting: that of the first face it is a corner of (its faces share a material),
// pointing into `faces` (one a triangle); null for a vertex of no face.
std::vector<const ReferenceLighting*> vertex_lightings(const ReferenceBody& body,
                                                       const std::vector<ReferenceLighting>& faces);

// The largest channel value of the model over a body with a surface, before the range policy
// (surface_peak_q8): at each face's centroid with its face normal (flat), or at its corners with
// the vertex normals (Gouraud and Phong; Gouraud's tinted by the vertex colours), by the face's
// lighting.
double surface_peak(const ReferenceBody& body, const std::vector<ReferenceLighting>& lightings, ShadeMode mode);

}  // namespace fxr::host
