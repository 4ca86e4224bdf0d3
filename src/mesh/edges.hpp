// Shared edges: for each face, the face across each of its three edges. The wireframe draws an
// edge two faces share once instead of once per face (detail/frame_draw.hpp).
//
// An edge is an undirected pair of vertex indices; two faces are neighbours across it when they
// are the only two faces that use it (in either direction). Edges used by one face (a boundary),
// by three or more (non-manifold), with a repeated index or twice by one face (degenerate faces)
// have none.
//
// No heap: the caller passes scratch of 3 EdgeKey per triangle.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "mesh/raw_mesh.hpp"
#include <fxr/config.hpp>
#include <fxr/status.hpp>

FXR_BEGIN_NAMESPACE

// One edge of one face while sorting: its undirected key and where it came from.
struct EdgeKey {
    std::uint32_t lo, hi;  // vertex indices, lo <= hi
    std::uint32_t slot;    // 3 * face + k for the face's edge k
};

// The largest mesh whose slots fit 32 bits (kNoNeighbour excluded).
inline constexpr std::size_t kMaxEdgeTriangles = 0x55555554u;

// neighbours[3 * i + k]: the face across edge k of face i, which runs from its corner k to corner
// k + 1 (a b, b c, c a), or kNoNeighbour. Symmetric: when face j is across edge k of face i, face
// i is across one of j's edges. Fails with storage_too_small when a span is short (3 entries per
// triangle each) and out_of_range above kMaxEdgeTriangles.
Status find_neighbours(std::span<const Triangle> triangles, std::span<EdgeKey> scratch,
                       std::span<std::uint32_t> neighbours);

FXR_END_NAMESPACE
