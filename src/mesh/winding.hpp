// Winding analysis and repair: which way each connected part of a mesh faces, and turning over the
// faces that point inward or disagree with their neighbours. Runs on the raw mesh, before normals.
//
// Parts are connected through shared EDGES (an undirected pair of vertex indices used by exactly
// two faces), not shared vertices: orientation is only carried from face to face across an edge
// (the two faces must use it in opposite directions), so a part is exactly a set of faces whose
// relative winding is determined. Two bodies touching at a corner stay two parts, each with its own
// volume. Edges used by three or more faces (non-manifold) do not connect parts.
//
// Per part:
// - closed: every edge of its faces is used by exactly two faces of the part;
// - orientable: the faces can be turned so that every edge used by two faces of the part is used
//   in opposite directions; a part that cannot (Möbius-like, or a non-manifold fold) is left as it is;
// - the signed volume: sum over the faces of det(a, b, c) = a . (b x c) (6x the volume enclosed), of
//   the part's consistent orientation. Positive: counter-clockwise seen from outside (4.4).
//   Computed exactly in integers, see winding.cpp: the raw Q32.32 corners, taken relative to the
//   centre of the part's bounding box and rounded down to at most 20 significant bits per part
//   (|q| <= 2^19), give terms below 2^60, summed in a 128-bit accumulator of two 64-bit words.
//
// Repair: an orientable part gets its consistent orientation, the one that keeps the most faces of
// the file as they are (on a tie the part's first face keeps its winding); a closed orientable part
// whose volume is then negative is turned over entirely. Turning a face over swaps its last two
// corners: (a, b, c) becomes (a, c, b).
//
// Degenerate faces: a repeated index (in no part: its "edges" are not edges) or zero area (three
// collinear corners, exact; these stay in their part, as they can close it).
//
// No heap: the caller passes scratch sized by winding_scratch_sizes(). The part and report types
// are public (body.hpp: prepare_body reports them).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include <fxr/body.hpp>
#include <fxr/config.hpp>
#include <fxr/status.hpp>
#include <fxr/vec.hpp>

#include "mesh/raw_mesh.hpp"
#include "mesh/volume.hpp"

FXR_BEGIN_NAMESPACE

// One directed edge of a face, sorted by its undirected key (lo, hi) to find the faces sharing it.
struct WindingHalfEdge {
    std::uint32_t lo, hi;        // vertex indices, lo < hi
    std::uint32_t face_and_dir;  // face index << 1 | 1 when the face runs lo -> hi
};

inline bool same_edge(const WindingHalfEdge& a, const WindingHalfEdge& b) { return a.lo == b.lo && a.hi == b.hi; }
inline std::uint32_t face_of(const WindingHalfEdge& e) { return e.face_and_dir >> 1; }
inline bool runs_up(const WindingHalfEdge& e) { return (e.face_and_dir & 1u) != 0; }  // lo -> hi in the file
// The end of the run of sorted half-edges of the edge that starts at `i`: the faces that share it.
inline std::size_t edge_run_end(std::span<const WindingHalfEdge> sorted, std::size_t i) {
    std::size_t end = i + 1;
    while (end < sorted.size() && same_edge(sorted[i], sorted[end])) ++end;
    return end;
}

// Per face: union-find link while parts are found, then its part and orientation.
struct WindingFace {
    std::uint32_t link;  // union-find parent (a face index); the root is the part's first face
    std::uint32_t part;  // index into the parts span; kNoPart for repeated-index faces
    bool reversed;       // runs against the part's first face (the parity of the union-find)
    bool flip;           // repair turns it over
};
inline constexpr std::uint32_t kNoPart = 0xFFFFFFFFu;
inline constexpr std::uint8_t kNoHole = 0xFF;

// Per part, while measuring it: the bounding box of its raw corners and the volume sum; then, for
// an open part, what holes.hpp measures of its boundary.
struct WindingPartSums {
    Vec3q32 lo, hi;
    detail::Volume128 volume;      // in the orientation of the part's first face (volume.hpp)
    std::uint32_t reversed_faces;  // faces that run against the part's first face
    bool turn_over;                // the orientation chosen runs against the part's first face
    // holes.cpp: the boundary's corners counted, whether the part shares an edge with another, and
    // the holes it is given (kNoHole: none).
    std::uint32_t boundary_corners = 0;
    bool touches = false;
    std::uint8_t hole = kNoHole;
};

struct WindingScratch {
    std::span<WindingHalfEdge> half_edges;  // 3 per triangle
    std::span<WindingFace> faces;           // 1 per triangle
    std::span<WindingPartSums> part_sums;   // 1 per triangle (the most parts there can be)
};

struct WindingSizes {
    std::size_t half_edges, faces, part_sums, parts;
};
constexpr WindingSizes winding_scratch_sizes(std::size_t triangles) {
    return {3 * triangles, triangles, triangles, triangles};
}

// The largest mesh the half-edge encoding holds.
inline constexpr std::size_t kMaxWindingTriangles = 0x7FFFFFFFu;

// Analyses the winding of `mesh`; fills `report` and one WindingPart per part in `parts` (as many
// as there are parts, at most one per triangle), in the order of their first faces. Fails with
// bad_index when a triangle indexes past the vertices, storage_too_small when a span is short,
// out_of_range above kMaxWindingTriangles.
Status analyze_winding(const RawMesh& mesh, const WindingScratch& scratch, std::span<WindingPart> parts,
                       WindingReport& report);

// analyze_winding, then turns over the faces it marked (WindingPart::flipped_faces).
Status repair_winding(std::span<const Vec3q32> vertices, std::span<Triangle> triangles, const WindingScratch& scratch,
                      std::span<WindingPart> parts, WindingReport& report);

FXR_END_NAMESPACE
