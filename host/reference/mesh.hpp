// The float reference's body (src/mesh/: placement 6.2, face normals 4.9, vertex normals 6.4), in
// double with GLM.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include <fxr/body.hpp>
#include <fxr/status.hpp>

namespace fxr::host {

struct ReferenceBody {
    std::vector<glm::dvec3> positions;       // placed in [-1,1] (6.2)
    std::vector<Triangle> triangles;
    std::vector<glm::dvec3> face_normals;    // unit (4.9); zero for degenerate faces
    std::vector<glm::dvec3> vertex_normals;  // unit (6.4); zero where the face normals cancel or are none
    std::vector<std::uint8_t> two_sided;     // as Body::two_sided: empty, or per triangle
    Bounds bounds = kWorkSpaceBounds;        // the core body's (Body::bounds)
};

// From raw Q32.32 coordinates (each raw / 2^32 as a double). Fails with no_vertices, no_faces,
// bad_index or zero_extent, as prepare_body does.
Status make_reference_body(std::span<const Vec3q32> raw_positions, std::span<const Triangle> triangles, ReferenceBody& body);

class LoadedBody;

// The reference of a body the core prepared: make_reference_body of its raw positions and
// triangles (after welding and the winding policy), with its two-sided flags and sphere.
Status reference_body_of(const LoadedBody& core, ReferenceBody& body);

// Prepares OBJ text with the core (LoadedBody: the same triangles, wound and two-sided as the core
// draws them), then reference_body_of it. On
// failure `error` is "SOURCE:LINE: message" (or "SOURCE: message"), as LoadedBody::load writes it.
bool load_reference_body(std::string_view text, const std::string& source, ReferenceBody& body, std::string& error,
                         const BodyOptions& options = {});

} // namespace fxr::host
