// Body preparation: the stages of src/mesh/ in order, in one arena of caller storage.
//
// The arena is carved in one pass that body_needs repeats without storage, so the size it reports
// is exactly what prepare_body takes:
//   the body's arrays    positions, vertex normals, triangles, face normals, two-sided flags,
//                        neighbours (these first body_bytes stay with the body)
//   the report's         the raw Q32.32 positions and the winding parts (valid after return)
//   scratch, by phase    the weld's vertex order and map, then winding (half-edges, faces, part
//                        sums), then vertex-normal sums, then the edge keys: each phase starts at
//                        the same offset, after the report's parts
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>

#include <fxr/body.hpp>
#include <fxr/config.hpp>

#include <fxr/detail/minimax.hpp>

#include "mesh/edges.hpp"
#include "mesh/normals.hpp"
#include "mesh/obj_parse.hpp"
#include "mesh/place.hpp"
#include "mesh/weld.hpp"
#include "mesh/winding.hpp"

FXR_BEGIN_NAMESPACE
namespace {

// The most vertices or triangles a body holds: their indices and counts fit 32 bits, with
// kNoNeighbour and kNoPart left free.
constexpr std::size_t kMaxBodyElements = 0xFFFFFFFEu;

// Hands out aligned spans from the arena (or, without one, counts what they would take).
class Carver {
public:
    explicit Carver(std::span<std::byte> arena) : arena_(arena) {
        const std::uintptr_t address = reinterpret_cast<std::uintptr_t>(arena.data());
        skip_ = arena.empty() ? 0 : static_cast<std::size_t>((kAlign - address % kAlign) % kAlign);
    }

    template <typename T>
    std::span<T> take(std::size_t count) {
        static_assert(alignof(T) <= kAlign);
        used_ = (used_ + alignof(T) - 1) / alignof(T) * alignof(T);
        const std::size_t begin = used_;
        used_ += count * sizeof(T);
        if (arena_.empty() || skip_ + used_ > arena_.size()) {
            if (!arena_.empty()) fits_ = false;
            return {};
        }
        return {reinterpret_cast<T*>(arena_.data() + skip_ + begin), count};
    }
    std::size_t mark() const { return used_; }
    void rewind(std::size_t mark) { used_ = mark; }
    bool fits() const { return fits_ && !arena_.empty(); }
    // Bytes of an arena of any alignment that hold everything taken so far, at the most.
    std::size_t arena_bytes(std::size_t high_water) const { return high_water + kAlign - 1; }

private:
    static constexpr std::size_t kAlign = 8;
    std::span<std::byte> arena_;
    std::size_t skip_ = 0;
    std::size_t used_ = 0;
    bool fits_ = true;
};

struct Layout {
    std::span<Vec3q16> positions;
    std::span<Vec3q14> vertex_normals;
    std::span<Triangle> triangles;
    std::span<Vec3q14> face_normals;
    std::span<std::uint8_t> two_sided;
    std::span<std::uint32_t> neighbours;
    std::size_t body_bytes = 0;
    std::span<Vec3q32> raw;
    std::span<WindingPart> parts;
    std::span<std::uint32_t> weld;
    WindingScratch winding;
    std::span<Vec3<std::int64_t, kQ30>> normal_sums;
    std::span<EdgeKey> edge_keys;
    std::size_t high_water = 0;
};

// Whether the faces need the winding analysis: to repair them, or to find the open parts.
bool analyses(const BodyOptions& options) { return options.winding == Winding::repair || options.open == OpenParts::two_sided; }

Layout carve(Carver& carver, std::size_t vertices, std::size_t triangles, const BodyOptions& options) {
    Layout l;
    l.positions = carver.take<Vec3q16>(vertices);
    l.vertex_normals = carver.take<Vec3q14>(vertices);
    l.triangles = carver.take<Triangle>(triangles);
    l.face_normals = carver.take<Vec3q14>(triangles);
    if (options.open == OpenParts::two_sided) l.two_sided = carver.take<std::uint8_t>(triangles);
    if (options.shared_edges) l.neighbours = carver.take<std::uint32_t>(3 * triangles);
    l.body_bytes = carver.mark();
    l.raw = carver.take<Vec3q32>(vertices);
    const WindingSizes sizes = winding_scratch_sizes(analyses(options) ? triangles : 0);
    l.parts = carver.take<WindingPart>(sizes.parts);
    const std::size_t phases = carver.mark();
    std::size_t high_water = phases;
    const auto phase_end = [&] {
        high_water = std::max(high_water, carver.mark());
        carver.rewind(phases);
    };
    if (options.weld != Weld::never) l.weld = carver.take<std::uint32_t>(2 * vertices);
    phase_end();
    l.winding = {carver.take<WindingHalfEdge>(sizes.half_edges), carver.take<WindingFace>(sizes.faces),
                 carver.take<WindingPartSums>(sizes.part_sums)};
    phase_end();
    l.normal_sums = carver.take<Vec3<std::int64_t, kQ30>>(vertices);
    phase_end();
    if (options.shared_edges) l.edge_keys = carver.take<EdgeKey>(3 * triangles);
    phase_end();
    l.high_water = high_water;
    return l;
}

BodyNeeds needs_of(std::size_t vertices, std::size_t triangles, const BodyOptions& options) {
    BodyNeeds needs;
    if (vertices > kMaxBodyElements) needs.status = Status::too_many_vertices;
    if (triangles > kMaxBodyElements) needs.status = Status::too_many_faces;
    if (needs.status != Status::ok) return needs;
    Carver counter({});
    const Layout layout = carve(counter, vertices, triangles, options);
    needs.vertices = static_cast<std::uint32_t>(vertices);
    needs.triangles = static_cast<std::uint32_t>(triangles);
    needs.arena_bytes = counter.arena_bytes(layout.high_water);
    needs.body_bytes = layout.body_bytes;
    return needs;
}

// The stages after the raw mesh is in the arena: welding, winding, two-sided flags, placement,
// normals and shared edges.
BodyReport finish(const Layout& l, std::size_t vertices, std::size_t triangles, const BodyOptions& options, Body& body) {
    BodyReport report;
    const std::span<Triangle> faces = l.triangles.first(triangles);
    report.weld.vertices_before = report.weld.vertices_after = static_cast<std::uint32_t>(vertices);
    if (options.weld != Weld::never) {
        report.weld.unshared = shares_no_vertex(faces, vertices, l.weld);
        if (options.weld == Weld::always || report.weld.unshared) {
            report.weld.welded = true;
            report.weld.vertices_after = weld_vertices(l.raw.first(vertices), faces, l.weld);
            vertices = report.weld.vertices_after;
        }
    }
    const std::span<const Vec3q32> raw = l.raw.first(vertices);
    report.raw_positions = raw;
    if (analyses(options)) {
        const Status wound = options.winding == Winding::repair
                                 ? repair_winding(raw, faces, l.winding, l.parts, report.winding)
                                 : analyze_winding({raw, faces}, l.winding, l.parts, report.winding);
        if (wound != Status::ok) return {wound};
        report.parts = l.parts.first(report.winding.parts);
        if (options.open == OpenParts::two_sided) {
            // The faces of open or non-orientable parts can be seen from behind.
            for (std::size_t i = 0; i < triangles; ++i) {
                const std::uint32_t part = l.winding.faces[i].part;
                l.two_sided[i] = part != kNoPart && (!l.parts[part].closed || !l.parts[part].orientable) ? 1 : 0;
            }
        }
    }
    Status status = place_in_work_space(raw, l.positions);
    if (status == Status::ok) status = compute_face_normals(raw, faces, l.face_normals);
    if (status == Status::ok) status = compute_vertex_normals(raw, faces, l.normal_sums, l.vertex_normals);
    if (status == Status::ok && options.shared_edges) status = find_neighbours(faces, l.edge_keys, l.neighbours);
    if (status != Status::ok) return {status};
    const std::span<const Vec3q16> positions = l.positions.first(vertices);
    body = {positions, faces, l.face_normals.first(triangles), l.vertex_normals.first(vertices),
            l.two_sided.first(options.open == OpenParts::two_sided ? triangles : 0),
            l.neighbours.first(options.shared_edges ? 3 * triangles : 0), bounding_sphere(bounding_box_of(positions))};
    return report;
}

} // namespace

BodyNeeds body_needs(std::size_t vertices, std::size_t triangles, const BodyOptions& options) {
    return needs_of(vertices, triangles, options);
}

BodyNeeds body_needs(std::string_view obj_text, const BodyOptions& options) {
    const ObjCounts counts = count_obj(obj_text);
    return needs_of(counts.vertices, counts.triangles, options);
}

BodyReport prepare_body(std::string_view obj_text, std::span<std::byte> arena, Body& body, const BodyOptions& options) {
    body = {};
    const ObjCounts counts = count_obj(obj_text);
    if (counts.vertices > kMaxBodyElements) return {Status::too_many_vertices};
    if (counts.triangles > kMaxBodyElements) return {Status::too_many_faces};
    Carver carver(arena);
    const Layout layout = carve(carver, counts.vertices, counts.triangles, options);
    if (!carver.fits()) return {Status::storage_too_small};
    const ObjResult parsed = parse_obj(obj_text, {layout.raw, layout.triangles});
    if (parsed.status != Status::ok) return {parsed.status, parsed.line};
    BodyReport report = finish(layout, parsed.vertex_count, parsed.triangle_count, options, body);
    report.polygons = parsed.polygons;
    return report;
}

BodyReport prepare_body(const Mesh& mesh, std::span<std::byte> arena, Body& body, const BodyOptions& options) {
    body = {};
    const std::size_t vertices = mesh.positions.size(), triangles = mesh.triangles.size();
    if (vertices > kMaxBodyElements) return {Status::too_many_vertices};
    if (triangles > kMaxBodyElements) return {Status::too_many_faces};
    if (vertices == 0) return {Status::no_vertices};
    if (triangles == 0) return {Status::no_faces};
    for (const Triangle& t : mesh.triangles) {
        if (t.a >= vertices || t.b >= vertices || t.c >= vertices) return {Status::bad_index};
    }
    Carver carver(arena);
    const Layout layout = carve(carver, vertices, triangles, options);
    if (!carver.fits()) return {Status::storage_too_small};
    for (std::size_t v = 0; v < vertices; ++v) {  // Q16.16 to Q32.32: exact
        const Vec3q16& p = mesh.positions[v];
        layout.raw[v] = {std::int64_t{p.x} * kOneQ16, std::int64_t{p.y} * kOneQ16, std::int64_t{p.z} * kOneQ16};
    }
    std::copy(mesh.triangles.begin(), mesh.triangles.end(), layout.triangles.begin());
    return finish(layout, vertices, triangles, options, body);
}

FXR_END_NAMESPACE
