// Welding: vertices at equal positions become one vertex. Meshes converted from STL give every
// triangle three vertices of its own; welded, their faces share edges again, so winding repair sees
// closed parts, the vertex normals are smooth and the open-part policy has real boundaries to see.
//
// No heap: the caller passes scratch of two std::uint32_t per vertex.
#pragma once

#include <cstdint>
#include <span>

#include "mesh/raw_mesh.hpp"
#include <fxr/body.hpp>
#include <fxr/config.hpp>
#include <fxr/vec.hpp>

FXR_BEGIN_NAMESPACE

// Whether no vertex is a corner of two faces: the mark of a mesh that was never welded. False for
// a mesh of one triangle (nothing to share).
// `scratch`: at least `vertices` entries. Every index must be below `vertices`.
bool shares_no_vertex(std::span<const Triangle> triangles, std::size_t vertices, std::span<std::uint32_t> scratch);

// Merges vertices whose Q32.32 positions are equal, exactly (no tolerance: the same decimal text, or
// the same converter output, gives the same bits). Each run of equal positions keeps its first vertex;
// the kept vertices move down in their order, and every triangle's indices follow. Returns the number
// of vertices kept (positions.first(kept) is the welded mesh). Triangles whose corners meet are left
// for winding analysis to count as degenerate. `scratch`: at least 2 * positions.size() entries;
// every index must be below positions.size().
std::uint32_t weld_vertices(std::span<Vec3q32> positions, std::span<Triangle> triangles,
                            std::span<std::uint32_t> scratch);

FXR_END_NAMESPACE
