#include "mesh/winding.hpp"

#include <algorithm>

#include <fxr/config.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

FXR_BEGIN_NAMESPACE
using namespace detail;  // the core's own helpers (fxr/detail/, src/*.hpp)
namespace {

bool repeats_index(const Triangle& t) { return t.a == t.b || t.b == t.c || t.c == t.a; }

// ---- exact products of two int64 (for the zero-area test) ----

struct U128 {
    std::uint64_t hi, lo;
    friend constexpr bool operator==(const U128&, const U128&) = default;
};

// The full 128-bit product, from 32-bit halves.
U128 multiply_u64(std::uint64_t a, std::uint64_t b) {
    const std::uint64_t a0 = a & 0xFFFFFFFFu, a1 = a >> 32, b0 = b & 0xFFFFFFFFu, b1 = b >> 32;
    const std::uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
    const std::uint64_t middle = (p00 >> 32) + (p01 & 0xFFFFFFFFu) + (p10 & 0xFFFFFFFFu);
    return {p11 + (p01 >> 32) + (p10 >> 32) + (middle >> 32), (p00 & 0xFFFFFFFFu) | (middle << 32)};
}

int product_sign(std::int64_t a, std::int64_t b) {
    if (a == 0 || b == 0) return 0;
    return (a < 0) == (b < 0) ? 1 : -1;
}

// a * b == c * d, exactly.
bool products_equal(std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d) {
    const int sign = product_sign(a, b);
    if (sign != product_sign(c, d)) return false;
    return sign == 0 || multiply_u64(abs_u64(a), abs_u64(b)) == multiply_u64(abs_u64(c), abs_u64(d));
}

// Zero area: (b - a) x (c - a) = 0. Raw differences are below 2^63 (|raw| < 2^62, fixed.hpp).
bool has_zero_area(std::span<const Vec3q32> v, const Triangle& t) {
    const Vec3q32 e = v[t.b] - v[t.a], f = v[t.c] - v[t.a];
    return products_equal(e.y, f.z, e.z, f.y) && products_equal(e.z, f.x, e.x, f.z) &&
           products_equal(e.x, f.y, e.y, f.x);
}

// ---- union-find over faces, with each face's orientation relative to its parent ----

// The root of f; `parity` gets whether f runs against the root. Compresses the path.
std::uint32_t find_root(std::span<WindingFace> faces, std::uint32_t f, bool& parity) {
    std::uint32_t root = f;
    bool to_root = false;
    while (faces[root].link != root) {
        to_root = to_root != faces[root].reversed;
        root = faces[root].link;
    }
    parity = to_root;
    for (std::uint32_t x = f; x != root;) {
        const std::uint32_t next = faces[x].link;
        const bool next_parity = to_root != faces[x].reversed;
        faces[x].link = root;
        faces[x].reversed = to_root;
        x = next;
        to_root = next_parity;
    }
    return root;
}

// Joins the parts of f and g; `opposite` says that g must run against f. The smaller root stays,
// so a part's root is its first face.
void join(std::span<WindingFace> faces, std::uint32_t f, std::uint32_t g, bool opposite) {
    bool parity_f = false, parity_g = false;
    const std::uint32_t root_f = find_root(faces, f, parity_f), root_g = find_root(faces, g, parity_g);
    if (root_f == root_g) return;
    const std::uint32_t kept = std::min(root_f, root_g), joined = std::max(root_f, root_g);
    faces[joined].link = kept;
    faces[joined].reversed = (parity_f != parity_g) != opposite;
}

// ---- the signed volume ----

void extend(WindingPartSums& sums, const Vec3q32& v) {
    sums.lo = {std::min(sums.lo.x, v.x), std::min(sums.lo.y, v.y), std::min(sums.lo.z, v.z)};
    sums.hi = {std::max(sums.hi.x, v.x), std::max(sums.hi.y, v.y), std::max(sums.hi.z, v.z)};
}

VolumeSign negated(VolumeSign sign) {
    return sign == VolumeSign::positive   ? VolumeSign::negative
           : sign == VolumeSign::negative ? VolumeSign::positive
                                          : sign;
}

// ---- the edges ----

WindingHalfEdge half_edge(std::uint32_t from, std::uint32_t to, std::uint32_t face) {
    return from < to ? WindingHalfEdge{from, to, (face << 1) | 1u} : WindingHalfEdge{to, from, face << 1};
}

// The faces of one part on one edge (a run of the sorted group): boundary, consistent pair, or fold.
void count_run(std::span<const WindingHalfEdge> run, bool nonmanifold, std::span<const WindingFace> faces,
               WindingPart& part) {
    if (nonmanifold) ++part.nonmanifold_edges;
    if (run.size() == 1) {
        ++part.boundary_edges;
        part.closed = false;
    } else if (run.size() == 2) {
        // In the part's orientation a face runs lo -> hi when its file direction and its reversal differ.
        const bool up0 = runs_up(run[0]) != faces[face_of(run[0])].reversed;
        const bool up1 = runs_up(run[1]) != faces[face_of(run[1])].reversed;
        if (up0 == up1) ++part.inconsistent_edges;
    } else {
        part.closed = false;  // three or more faces of the part fold about one edge
    }
}

}  // namespace

Status analyze_winding(const RawMesh& mesh, const WindingScratch& scratch, std::span<WindingPart> parts,
                       WindingReport& report) {
    const std::span<const Triangle> triangles = mesh.triangles;
    const std::span<WindingFace> faces = scratch.faces;
    const std::size_t count = triangles.size();
    if (count > kMaxWindingTriangles) return Status::out_of_range;
    const WindingSizes needed = winding_scratch_sizes(count);
    if (scratch.half_edges.size() < needed.half_edges || faces.size() < needed.faces) return Status::storage_too_small;
    for (const Triangle& t : triangles) {
        if (t.a >= mesh.vertices.size() || t.b >= mesh.vertices.size() || t.c >= mesh.vertices.size()) {
            return Status::bad_index;
        }
    }
    report = {};
    report.triangles = static_cast<std::uint32_t>(count);

    // Half-edges of every face with three distinct corners, sorted so that shared edges are adjacent.
    std::size_t edges = 0;
    for (std::uint32_t f = 0; f < count; ++f) {
        const Triangle& t = triangles[f];
        faces[f] = {f, kNoPart, false, false};
        if (repeats_index(t)) {
            ++report.repeated_index_faces;
            continue;
        }
        scratch.half_edges[edges++] = half_edge(t.a, t.b, f);
        scratch.half_edges[edges++] = half_edge(t.b, t.c, f);
        scratch.half_edges[edges++] = half_edge(t.c, t.a, f);
    }
    const std::span<WindingHalfEdge> sorted = scratch.half_edges.first(edges);
    std::sort(sorted.begin(), sorted.end(), [](const WindingHalfEdge& a, const WindingHalfEdge& b) {
        return a.lo != b.lo ? a.lo < b.lo : a.hi != b.hi ? a.hi < b.hi : a.face_and_dir < b.face_and_dir;
    });

    // Parts: faces joined across every edge exactly two faces use; the second must run the edge the
    // other way, so it is reversed relative to the first when both run it the same way.
    for (std::size_t i = 0; i + 1 < edges;) {
        const std::size_t end = edge_run_end(sorted, i);
        if (end - i == 2)
            join(faces, face_of(sorted[i]), face_of(sorted[i + 1]), runs_up(sorted[i]) == runs_up(sorted[i + 1]));
        i = end;
    }

    // Number the parts by their first faces; per part: faces, reversed faces, bounds, zero areas.
    for (std::uint32_t f = 0; f < count; ++f) {
        const Triangle& t = triangles[f];
        if (repeats_index(t)) continue;
        bool reversed = false;
        const std::uint32_t root = find_root(faces, f, reversed);
        if (root == f) {
            if (report.parts >= parts.size() || report.parts >= scratch.part_sums.size())
                return Status::storage_too_small;
            const std::uint32_t p = report.parts++;
            parts[p] = {f, 0, 0, 0, 0, 0, 0, 0, VolumeSign::undefined, true, true};
            scratch.part_sums[p] = {mesh.vertices[t.a], mesh.vertices[t.a], {}, 0, false};
            faces[f].part = p;
        } else {
            faces[f].part = faces[root].part;
        }
        WindingPart& part = parts[faces[f].part];
        WindingPartSums& sums = scratch.part_sums[faces[f].part];
        ++part.faces;
        if (reversed) ++sums.reversed_faces;
        for (const std::uint32_t corner : {t.a, t.b, t.c}) extend(sums, mesh.vertices[corner]);
        if (has_zero_area(mesh.vertices, t)) {
            ++part.zero_area_faces;
            ++report.zero_area_faces;
        }
    }

    // Each edge: its faces grouped by part, each run a boundary, a pair to check, or a fold.
    const auto by_part = [&](const WindingHalfEdge& a, const WindingHalfEdge& b) {
        const std::uint32_t pa = faces[face_of(a)].part, pb = faces[face_of(b)].part;
        return pa != pb ? pa < pb : a.face_and_dir < b.face_and_dir;
    };
    for (std::size_t i = 0; i < edges;) {
        const std::size_t end = edge_run_end(sorted, i);
        const bool nonmanifold = end - i >= 3;
        if (nonmanifold) {
            ++report.nonmanifold_edges;
            std::sort(sorted.begin() + static_cast<std::ptrdiff_t>(i),
                      sorted.begin() + static_cast<std::ptrdiff_t>(end), by_part);
        }
        for (std::size_t run = i; run < end;) {
            std::size_t run_end = run + 1;
            const std::uint32_t p = faces[face_of(sorted[run])].part;
            while (run_end < end && faces[face_of(sorted[run_end])].part == p) ++run_end;
            count_run(sorted.subspan(run, run_end - run), nonmanifold, faces, parts[p]);
            run = run_end;
        }
        i = end;
    }

    // The signed volume of each part in the orientation of its first face.
    for (std::uint32_t f = 0; f < count; ++f) {
        if (faces[f].part == kNoPart) continue;
        WindingPartSums& sums = scratch.part_sums[faces[f].part];
        const PartFrame frame = part_frame(sums.lo, sums.hi);
        const Triangle& t = triangles[f];
        const Vec3<std::int32_t> a = quantise(mesh.vertices[t.a], frame), b = quantise(mesh.vertices[t.b], frame),
                                 c = quantise(mesh.vertices[t.c], frame);
        const std::int64_t det = det3(a, b, c);
        sums.volume.add(faces[f].reversed ? -det : det);
    }

    // Per part: the majority orientation, then outward for closed parts; what repair turns over.
    for (std::uint32_t p = 0; p < report.parts; ++p) {
        WindingPart& part = parts[p];
        WindingPartSums& sums = scratch.part_sums[p];
        part.orientable = part.inconsistent_edges == 0;
        report.boundary_edges += part.boundary_edges;
        report.inconsistent_edges += part.inconsistent_edges;
        if (part.closed) ++report.closed_parts;
        if (!part.orientable) {
            ++report.nonorientable_parts;
            continue;
        }
        const std::uint32_t reversed = sums.reversed_faces, kept = part.faces - reversed;
        const bool majority_reversed = reversed > kept;  // on a tie the first face keeps its winding
        part.disagreeing_faces = std::min(reversed, kept);
        if (part.disagreeing_faces != 0) ++report.mixed_parts;
        bool turn_over = majority_reversed;  // relative to the first face's orientation
        if (part.closed) {
            const VolumeSign first_face_sign = sums.volume.sign();
            part.volume = majority_reversed ? negated(first_face_sign) : first_face_sign;
            if (part.volume == VolumeSign::negative) {
                turn_over = !turn_over;
                ++report.inward_parts;
            }
        }
        part.flipped_faces = turn_over ? kept : reversed;
        report.flipped_faces += part.flipped_faces;
        sums.turn_over = turn_over;
    }
    // A face turns over when it runs against the orientation chosen for its part.
    for (std::uint32_t f = 0; f < count; ++f) {
        if (faces[f].part == kNoPart || !parts[faces[f].part].orientable) continue;
        faces[f].flip = faces[f].reversed != scratch.part_sums[faces[f].part].turn_over;
    }
    return Status::ok;
}

Status repair_winding(std::span<const Vec3q32> vertices, std::span<Triangle> triangles, const WindingScratch& scratch,
                      std::span<WindingPart> parts, WindingReport& report) {
    const Status status = analyze_winding({vertices, triangles}, scratch, parts, report);
    if (status != Status::ok) return status;
    for (std::size_t f = 0; f < triangles.size(); ++f) {
        if (scratch.faces[f].flip) std::swap(triangles[f].b, triangles[f].c);
    }
    return Status::ok;
}

FXR_END_NAMESPACE
