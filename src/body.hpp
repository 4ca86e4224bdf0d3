// A body ready to render: placed positions (6.2), face normals (4.9) and vertex normals (6.4), all
// in the caller's storage.
#pragma once

#include <cstdint>
#include <span>

#include "mesh.hpp"
#include "status.hpp"
#include "vec.hpp"

namespace fxr {

struct Body {
    std::span<const Vec3q16> positions;  // placed in [-1,1], Q16.16
    std::span<const Triangle> triangles;
    std::span<const Vec3q14> face_normals;    // one per triangle, Q1.14
    std::span<const Vec3q14> vertex_normals;  // one per vertex, Q1.14
    // Two-sided faces (the faces of open parts, which can be seen from either side): one flag per
    // triangle, nonzero where a face seen from behind is drawn, lit with its normals turned, instead
    // of culled. Empty: every face one-sided.
    std::span<const std::uint8_t> two_sided = {};
    // The face across each edge (edges.hpp: 3 per triangle, kNoNeighbour where none), with which
    // the wireframe draws a shared edge once. Empty: each face draws its whole outline.
    std::span<const std::uint32_t> neighbours = {};
};

// Where prepare_body writes: each span at least as long as the raw mesh needs.
struct BodyStorage {
    std::span<Vec3q16> positions;                // one per vertex
    std::span<Vec3q14> face_normals;             // one per triangle
    std::span<Vec3q14> vertex_normals;           // one per vertex
    std::span<Vec3<std::int64_t>> normal_sums;   // scratch, one per vertex; free again afterwards
};

// Places the raw mesh in the work space and computes its normals. The raw mesh's triangles must
// index its vertices (parse_obj guarantees it); the body refers to them as they are.
Status prepare_body(const RawMesh& raw, const BodyStorage& storage, Body& body);

} // namespace fxr
