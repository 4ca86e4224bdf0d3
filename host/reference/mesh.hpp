// The float reference's body (src/mesh/: placement 6.2, face normals 4.9, vertex normals 6.4), in
// double with GLM, and its surface (body.hpp's spans: texture coordinates, vertex colours,
// materials, textures) on the vertices of the core's split body (src/mesh/corners.cpp).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include <fxr/body.hpp>
#include <fxr/color.hpp>
#include <fxr/status.hpp>
#include <fxr/surface.hpp>

#include "loaded_body.hpp"
#include "reference/texture.hpp"
#include "result.hpp"

namespace fxr::host {

struct ReferenceBody {
    std::vector<glm::dvec3> positions;  // placed in [-1,1] (6.2)
    std::vector<Triangle> triangles;
    std::vector<glm::dvec3> face_normals;    // unit (4.9); zero for degenerate faces
    std::vector<glm::dvec3> vertex_normals;  // unit (6.4); zero where the face normals cancel or are none
    std::vector<std::uint8_t> two_sided;     // as Body::two_sided: empty, or per triangle
    Bounds bounds = kWorkSpaceBounds;        // the core body's (Body::bounds)
    // The surface, as the core's Body has it (every one empty for a body of one colour). A vertex
    // of the core's split body (one for each distinct position, texture coordinate, normal and
    // material its corners meet) is one here: at its position's placed point, with its position's
    // normal (6.4).
    std::vector<glm::dvec2> uvs;               // per vertex: the Q16.16 texture coordinates exactly, or empty
    std::vector<Rgb888> colors;                // per vertex: the core's 8-bit vertex colours, or empty
    std::vector<std::uint8_t> face_materials;  // per triangle, into materials; empty: all 0
    std::vector<Material> materials;           // the core's (Q1.15 coefficients); empty: none
    std::vector<ReferenceTexture> textures;    // what Material::texture indexes
};

// Whether the body has anything beyond one colour (has_surface, body.hpp: vertex colours or materials).
inline bool has_surface(const ReferenceBody& body) { return !body.colors.empty() || !body.materials.empty(); }

// From raw Q32.32 coordinates (each raw / 2^32 as a double). Fails with no_vertices, no_faces,
// bad_index or zero_extent, as prepare_body does.
Status make_reference_body(std::span<const Vec3q32> raw_positions, std::span<const Triangle> triangles,
                           ReferenceBody& body);

class LoadedBody;

// The reference of a body the core prepared: make_reference_body of its raw positions and
// triangles (after welding and the winding policy), with its two-sided flags, its sphere and its
// surface. A body the core split by its corners (LoadedBody::split_text) is prepared again without
// its per-corner data, which gives the same faces on the positions: corner k of face i of the split
// body is a vertex of the position corner k of face i is there. Where the core's normals are not
// 6.4's (smoothing groups, a crease, the file's vn) the vertices take the core's own (Q1.14,
// normalised in double): the reference does not redo those rules. Fails with bad_index where the
// two preparations disagree.
Status reference_body_of(const LoadedBody& core, ReferenceBody& body);

// Prepares OBJ text with the core (LoadedBody: the same triangles, wound and two-sided as the core
// draws them), then reference_body_of it. A failure's problem is "SOURCE:LINE: message" (or
// "SOURCE: message"), as LoadedBody::load gives it.
Result<> load_reference_body(std::string_view text, const std::string& source, ReferenceBody& body,
                             const BodyOptions& options = {}, const TextureOptions& textures = {});

}  // namespace fxr::host
