// The holes of nearly closed parts: which open parts' faces can be seen from behind only through
// their holes (Body::two_sided's kThroughHole + h), and the corners that bound each such part's
// holes (Body::holes, Body::hole_vertices). docs/culling.md has the argument; in short:
//
// Split a part's boundary into its holes (boundary edges joined where they share a corner) and cap
// each with the cone from its corners' centroid: with the part they make a closed surface. When the
// part is orientable, manifold, shares no edge with another part, has at most one boundary edge for
// every 8 faces (nearly closed), and the capped surface encloses a positive volume in the
// orientation the part is drawn in, its front faces face out of that volume. A ray from outside the body's bounding sphere that reaches the back of one of its faces
// enters the volume first: through a front face, which hides the back, or through a cap, which
// lies in the convex hull of its hole's corners, so on the screen within the box of their
// projections. Such a face is drawn from behind only where its box on the screen meets one of its
// part's hole boxes (frame_faces.hpp); elsewhere it is hidden and is culled as a closed body's
// face is, and the picture stays the same.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include <fxr/body.hpp>
#include <fxr/config.hpp>

#include "mesh/raw_mesh.hpp"
#include "mesh/winding.hpp"

FXR_BEGIN_NAMESPACE

// The vertex at a corner slot 3 * face + corner of `triangles`.
inline std::uint32_t vertex_at_slot(std::span<const Triangle> triangles, std::uint32_t slot) {
    const Triangle& t = triangles[slot / 3];
    return slot % 3 == 0 ? t.a : slot % 3 == 1 ? t.b : t.c;
}

struct HoleStorage {
    std::span<HoleRef> holes;               // kMaxHoles
    std::span<std::uint32_t> corner_slots;  // kMaxHoleCorners: 3 * face + corner, until the split
    std::span<std::uint8_t> two_sided;      // one per triangle
};

struct HoleCounts {
    std::size_t holes = 0, corners = 0;  // corner slots written (a part that does not enclose a volume's too)
};

// After analyze_winding (or repair_winding, `repaired`) of `mesh` (its triangles as drawn) with
// `scratch` and `parts`: fills storage.two_sided (kOneSided for closed parts' faces, kTwoSided for
// other open or non-orientable parts', kThroughHole + p for the faces of nearly closed part p) and
// the holes: the parts of most faces first while they fit kMaxHoles holes and kMaxHoleCorners
// corners, numbered in the order of their first faces; each hole a range of corner slots (3 * face
// + corner, each boundary edge's two in the direction its face runs it). A part's holes beyond its
// share of kMaxHoles are kept as one. Uses the scratch's sorted half-edges, faces and part sums as
// analyze_winding left them.
HoleCounts find_holes(const RawMesh& mesh, const WindingScratch& scratch, std::span<const WindingPart> parts,
                      std::size_t repeated_index_faces, bool repaired, const HoleStorage& storage);

FXR_END_NAMESPACE
