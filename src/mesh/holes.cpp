// The holes of nearly closed parts (holes.hpp; docs/culling.md has the argument):
//   1. per part, its boundary edges (an edge of one face) counted, and whether an edge joins it to
//      another part; the candidates (holes.hpp's conditions) of most faces chosen, while they fit;
//   2. each chosen part's boundary edges as corner slots, in the direction its faces run them;
//   3. per chosen part: its holes (edges joined where they share a corner), and the volume the part
//      encloses capped by the cone from each hole's centroid over the hole's edges (the edge
//      u -> v of a face gives the cap triangle c, v, u). Positive: the part keeps its holes;
//      otherwise its faces stay two-sided.
// The same holes bound the caps and the boxes on the screen, so the argument holds as it is made.
#include "mesh/holes.hpp"

#include <array>
#include <utility>

#include <fxr/config.hpp>

#include "mesh/volume.hpp"

FXR_BEGIN_NAMESPACE
using namespace detail;  // the core's own helpers (fxr/detail/, src/*.hpp)
namespace {

// The face's corner that is vertex v, as a slot 3 * face + corner (vertex_at_slot's inverse).
std::uint32_t slot_of(const Triangle& t, std::uint32_t face, std::uint32_t v) {
    return 3 * face + (t.a == v ? 0u : t.b == v ? 1u : 2u);
}
std::uint32_t vertex_at(const RawMesh& mesh, std::uint32_t slot) { return vertex_at_slot(mesh.triangles, slot); }

// Whether the part's faces could be drawn as a closed body's, apart from what its holes show:
// open, orientable, manifold, no edge shared with another part, drawn in one orientation; and
// nearly closed, at most one boundary edge for every 8 faces: a patch whose rim is its hole (a
// teapot's) has hole boxes round nearly all of its faces, so its holes would cost a body 8 bytes
// a boundary edge and cull next to nothing (real/teapot: 2 of 992 faces).
bool candidate(const WindingPart& part, const WindingPartSums& sums, bool repaired) {
    return !part.closed && part.orientable && part.nonmanifold_edges == 0 && !sums.touches &&
           sums.boundary_corners > 0 && std::uint64_t{sums.boundary_corners} * 4 <= part.faces &&
           (repaired || part.flipped_faces == 0);
}

// A part's boundary edges: corner slots from, to (edge e at 2e, 2e + 1 of `slots`).
struct Boundary {
    const RawMesh& mesh;
    std::span<std::uint32_t> slots;
    std::uint32_t from(std::size_t e) const { return vertex_at(mesh, slots[2 * e]); }
    std::uint32_t to(std::size_t e) const { return vertex_at(mesh, slots[2 * e + 1]); }
    std::size_t edges() const { return slots.size() / 2; }
};

// Moves the edges of each hole together (edges joined when they share a corner: union-find,
// pairwise, as a part holds at most kMaxHoleCorners / 2 of them), holes in the order of their
// first edges; writes at most out.size() holes, the last taking whatever follows. `first`: the
// slots' offset in Body::hole_vertices. Returns the holes written.
std::size_t split_holes(const Boundary& b, std::uint32_t first, std::uint32_t part, std::span<HoleRef> out) {
    const std::size_t edges = b.edges();
    std::array<std::uint16_t, kMaxHoleCorners / 2> root{};
    const auto find = [&root](std::size_t e) {
        while (root[e] != e) e = root[e] = root[root[e]];
        return e;
    };
    for (std::size_t e = 0; e < edges; ++e) root[e] = static_cast<std::uint16_t>(e);
    for (std::size_t e = 0; e < edges; ++e) {
        const std::uint32_t ef = b.from(e), et = b.to(e);
        for (std::size_t d = e + 1; d < edges; ++d) {
            const std::uint32_t df = b.from(d), dt = b.to(d);
            if (ef != df && ef != dt && et != df && et != dt) continue;
            const std::size_t x = find(e), y = find(d);
            if (x != y) root[x > y ? x : y] = static_cast<std::uint16_t>(x < y ? x : y);
        }
    }
    for (std::size_t e = 0; e < edges; ++e) root[e] = static_cast<std::uint16_t>(find(e));
    std::size_t holes = 0;
    for (std::size_t placed = 0; placed < edges && holes < out.size();) {
        const std::size_t begin = placed;
        const std::uint16_t hole = root[placed];
        for (std::size_t e = placed; e < edges; ++e) {
            if (root[e] != hole) continue;
            std::swap(root[e], root[placed]);
            std::swap(b.slots[2 * e], b.slots[2 * placed]);
            std::swap(b.slots[2 * e + 1], b.slots[2 * placed + 1]);
            ++placed;
        }
        if (holes + 1 == out.size()) placed = edges;  // the last: the rest with it
        out[holes++] = {first + static_cast<std::uint32_t>(2 * begin), static_cast<std::uint32_t>(2 * (placed - begin)),
                        part};
    }
    return holes;
}

// The part's volume (in the orientation it is drawn in) capped at each of `holes`: positive when
// its front faces face out of what it nearly closes, beyond what rounding the centroids can make of
// a flat part (a lone triangle's or square's capped volume is 0 exactly): a centroid rounded by at
// most 1/2 a unit per axis moves c . (v x u) by at most |v x u|_1 / 2.
bool encloses(const RawMesh& mesh, const WindingPartSums& sums, std::span<const std::uint32_t> corner_slots,
              std::span<const HoleRef> holes) {
    const PartFrame frame = part_frame(sums.lo, sums.hi);
    const auto at = [&](std::uint32_t slot) { return quantise(mesh.vertices[vertex_at(mesh, slot)], frame); };
    Volume128 volume = sums.turn_over ? sums.volume.negated() : sums.volume;
    std::int64_t rounding = 0;  // below 2^10 edges of 3 * 2^39 each
    for (const HoleRef& hole : holes) {
        const std::span<const std::uint32_t> slots = corner_slots.subspan(hole.first, hole.count);
        Vec3<std::int64_t> sum{};  // each corner below 2^19, at most 2^10 of them
        for (const std::uint32_t slot : slots) {
            const Vec3<std::int32_t> q = at(slot);
            sum = {sum.x + q.x, sum.y + q.y, sum.z + q.z};
        }
        const auto n = static_cast<std::int64_t>(slots.size());
        const auto mean = [n](std::int64_t s) { return static_cast<std::int32_t>((s + (s < 0 ? -n / 2 : n / 2)) / n); };
        const Vec3<std::int32_t> centre{mean(sum.x), mean(sum.y), mean(sum.z)};
        for (std::size_t e = 0; e + 1 < slots.size(); e += 2) {
            const Vec3<std::int32_t> from = at(slots[e]), to = at(slots[e + 1]);
            volume.add(det3(centre, to, from));
            const auto normal = cross64(to, from);
            rounding += ((normal.x < 0 ? -normal.x : normal.x) + (normal.y < 0 ? -normal.y : normal.y) +
                         (normal.z < 0 ? -normal.z : normal.z) + 1) /
                        2;
        }
    }
    volume.add(-rounding);
    return volume.sign() == VolumeSign::positive;
}

}  // namespace

HoleCounts find_holes(const RawMesh& mesh, const WindingScratch& scratch, std::span<const WindingPart> parts,
                      std::size_t repeated_index_faces, bool repaired, const HoleStorage& storage) {
    const std::span<const WindingHalfEdge> sorted =
        scratch.half_edges.first(3 * (mesh.triangles.size() - repeated_index_faces));
    const std::span<const WindingFace> faces = scratch.faces;
    const std::span<WindingPartSums> sums = scratch.part_sums;

    // 1. The boundaries' corners, the parts an edge joins, and the candidates of most faces (the
    // first on a tie) while they and their corners fit; numbered in part order.
    for (std::size_t i = 0; i < sorted.size();) {
        const std::size_t end = edge_run_end(sorted, i);
        const std::uint32_t part = faces[face_of(sorted[i])].part;
        if (end - i == 1) sums[part].boundary_corners += 2;
        for (std::size_t k = i + 1; k < end; ++k) {
            const std::uint32_t other = faces[face_of(sorted[k])].part;
            if (other != part) sums[part].touches = sums[other].touches = true;
        }
        i = end;
    }
    const std::size_t most = storage.holes.size() < kMaxHoles ? storage.holes.size() : kMaxHoles;
    std::size_t chosen = 0, corners = 0;
    for (; chosen < most; ++chosen) {
        std::size_t best = parts.size();
        for (std::size_t p = 0; p < parts.size(); ++p) {
            const WindingPartSums& s = sums[p];
            if (s.hole != kNoHole || !candidate(parts[p], s, repaired) ||
                corners + s.boundary_corners > storage.corner_slots.size()) {
                continue;
            }
            if (best == parts.size() || parts[p].faces > parts[best].faces) best = p;
        }
        if (best == parts.size()) break;
        sums[best].hole = 0;  // chosen; numbered below
        corners += sums[best].boundary_corners;
    }
    std::array<std::uint32_t, kMaxHoles> group_part{}, group_first{}, filled{};
    std::size_t groups = 0;
    corners = 0;
    for (std::size_t p = 0; p < parts.size() && groups < chosen; ++p) {
        if (sums[p].hole == kNoHole) continue;
        sums[p].hole = static_cast<std::uint8_t>(groups);
        group_part[groups] = static_cast<std::uint32_t>(p);
        group_first[groups++] = static_cast<std::uint32_t>(corners);
        corners += sums[p].boundary_corners;
    }

    // 2. Each chosen part's boundary edges, as its faces run them (repair turned `flip` over).
    for (std::size_t i = 0; i < sorted.size();) {
        const std::size_t end = edge_run_end(sorted, i);
        const WindingHalfEdge& e = sorted[i];
        const std::uint32_t face = face_of(e);
        const std::uint8_t group = sums[faces[face].part].hole;
        if (end - i == 1 && group != kNoHole) {
            const bool up = runs_up(e) != (repaired && faces[face].flip);  // as drawn: lo -> hi
            const Triangle& t = mesh.triangles[face];
            const std::uint32_t at = group_first[group] + filled[group];
            storage.corner_slots[at] = slot_of(t, face, up ? e.lo : e.hi);
            storage.corner_slots[at + 1] = slot_of(t, face, up ? e.hi : e.lo);
            filled[group] += 2;
        }
        i = end;
    }

    // 3. Each part's holes, kept where the capped part encloses a positive volume. The holes share
    // kMaxHoles, one at least for each part still to come.
    HoleCounts counts;
    counts.corners = corners;
    for (std::size_t g = 0; g < groups; ++g) {
        WindingPartSums& s = sums[group_part[g]];
        const Boundary boundary{mesh, storage.corner_slots.subspan(group_first[g], s.boundary_corners)};
        const std::span<HoleRef> out = storage.holes.subspan(counts.holes, most - counts.holes - (groups - g - 1));
        const std::size_t holes = split_holes(boundary, group_first[g], static_cast<std::uint32_t>(g), out);
        if (encloses(mesh, s, storage.corner_slots, out.first(holes))) {
            counts.holes += holes;
        } else {
            s.hole = kNoHole;  // wound inward, or no volume: two-sided
        }
    }
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        const std::uint32_t part = faces[f].part;
        if (part == kNoPart || (parts[part].closed && parts[part].orientable)) {
            storage.two_sided[f] = kOneSided;
        } else {
            const std::uint8_t group = sums[part].hole;
            storage.two_sided[f] = group == kNoHole ? kTwoSided : static_cast<std::uint8_t>(kThroughHole + group);
        }
    }
    return counts;
}

FXR_END_NAMESPACE
