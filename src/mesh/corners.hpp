// Per-corner data: a corner's normal (smoothing groups, the crease angle, or the file's vn), and
// the split of positions into the body's vertices, one for each distinct (position, texture
// coordinate, normal, material) the corners meet. Runs after winding repair and placement, on
// triangles that index positions.
//
// No heap: the caller passes scratch, sized below.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "mesh/raw_mesh.hpp"
#include <fxr/body.hpp>
#include <fxr/color.hpp>
#include <fxr/config.hpp>
#include <fxr/status.hpp>
#include <fxr/surface.hpp>
#include <fxr/vec.hpp>

FXR_BEGIN_NAMESPACE

// How computed corner normals are grouped: a corner of face f at position p averages the unit
// normals (4.9) of the faces g around p that
//   - share f's smoothing group, where `groups` is given (a face of group 0 keeps its own normal);
//   - lie within `crease` degrees of f's normal (n_f . n_g >= cos crease), where it is given;
// normalised as 6.4's vertex normals are (a sum that cancels gives the zero vector). Without either
// every face around p counts: 6.4's vertex normal, the same value compute_vertex_normals gives.
struct CornerNormalRules {
    std::span<const std::uint32_t> groups = {};  // one per triangle, or empty
    std::optional<Q16> crease{};
};

struct CornerNormalScratch {
    std::span<std::uint32_t> offsets;       // positions + 1
    std::span<std::uint32_t> faces_around;  // 3 per triangle
    std::span<Vec3q30> face_normals;        // 1 per triangle
};

// Corner normals, 3 per triangle (corner k of face f at 3 f + k), by the rules above.
Status compute_corner_normals(const RawMesh& mesh, const CornerNormalRules& rules, const CornerNormalScratch& scratch,
                              std::span<Vec3q14> corner_normals);

// What the split reads per corner (3 per triangle, corner k of face f at 3 f + k), and per face.
struct CornerData {
    std::span<const Vec3q14> normals;                // 3 per triangle
    std::span<const TexCoord> texcoords = {};        // what corner_uvs indexes; empty: no uvs
    std::span<const std::uint32_t> corner_uvs = {};  // 3 per triangle, or kNoReference (uv 0, 0)
    std::span<const std::uint8_t> materials = {};    // 1 per triangle (body material), or empty
};

// The body's vertices: positions in `placed` and colours in `colors` (per position, or empty) are
// copied to each vertex a position splits into; `triangles` (indexing positions) are rewritten to
// index the vertices. `order` and `vertex_of`: scratch of 3 per triangle. The vertex spans hold
// 3 per triangle at least. Returns the vertex count. Vertices come in the order of their positions,
// then of their (texture coordinate, normal, material): the same on every CPU.
struct SplitOutput {
    std::span<Vec3q16> positions;
    std::span<Vec3q14> normals;
    std::span<TexCoord> uvs;   // empty: none
    std::span<Rgb888> colors;  // empty: none
};
std::uint32_t split_vertices(std::span<const Vec3q16> placed, std::span<const Rgb888> colors,
                             std::span<Triangle> triangles, const CornerData& corners, std::span<std::uint32_t> order,
                             std::span<std::uint32_t> vertex_of, const SplitOutput& out);

FXR_END_NAMESPACE
