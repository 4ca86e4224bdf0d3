// Body preparation: the stages of src/mesh/ in order, in one arena of caller storage.
//
// The arena is carved in one pass that body_needs repeats without storage, so the size it reports
// is exactly what prepare_body takes:
//   the body's arrays    positions, vertex normals, triangles, face normals, two-sided flags,
//                        neighbours, and for a body with a surface (surface.hpp) texture
//                        coordinates, colours, face materials and materials (these first
//                        body_bytes stay with the body)
//   the report's         the raw Q32.32 positions, the winding parts, the materials' and
//                        textures' descriptions (valid after return)
//   per-corner input     what the OBJ text and its libraries give per corner and face, kept
//                        until the split: texture coordinates, normals, colours, the corners'
//                        references, the faces' materials and smoothing groups, the catalog of
//                        the libraries' materials, the placed positions and the corner normals
//   scratch, by phase    the weld's vertex order and map, then winding (half-edges, faces, part
//                        sums), then vertex-normal sums, then the edge keys, then the corner
//                        normals' adjacency, then the split's order: each phase starts at the
//                        same offset, after the per-corner input
//
// A body of one colour (no vt, materials, vn used, smoothing groups or crease) takes exactly the
// arrays it always has: no per-corner input, no split, the same bytes.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>

#include <fxr/body.hpp>
#include <fxr/config.hpp>

#include <fxr/detail/minimax.hpp>

#include "mesh/corners.hpp"
#include "mesh/edges.hpp"
#include "mesh/holes.hpp"
#include "mesh/mtl_parse.hpp"
#include "mesh/normals.hpp"
#include "mesh/obj_parse.hpp"
#include "mesh/place.hpp"
#include "mesh/text_lines.hpp"
#include "mesh/weld.hpp"
#include "mesh/winding.hpp"

FXR_BEGIN_NAMESPACE
using namespace detail;  // the core's own helpers (fxr/detail/, src/*.hpp)
namespace {

// Coordinates whose largest is of this decimal order or below (|c| < 10^-4) are read again, shifted.
constexpr std::int64_t kSmallestUnshiftedOrder = -5;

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

// What the input holds, from the quick scans: the counts the arena is carved for.
struct Input {
    std::size_t vertices = 0, triangles = 0;
    std::size_t texcoords = 0, normals = 0, catalog = 0;
    bool colors = false, corner_uvs = false, file_normals = false, materials = false, groups = false;
    bool crease = false;
    // The body is split by its corners: it has texture coordinates, normals that can differ
    // between the corners of a position, or materials.
    bool split() const { return corner_uvs || file_normals || groups || crease || materials; }
    bool surface() const { return split() || colors; }
};

struct Layout {
    std::span<Vec3q16> positions;
    std::span<Vec3q14> vertex_normals;
    std::span<Triangle> triangles;
    std::span<Vec3q14> face_normals;
    std::span<std::uint8_t> two_sided;
    std::span<std::uint32_t> neighbours;
    std::span<HoleRef> holes;
    std::span<std::uint32_t> hole_vertices;  // face-corner slots until the split, then vertices
    std::span<TexCoord> uvs;
    std::span<Rgb888> colors;
    std::span<std::uint8_t> face_materials;
    std::span<Material> materials;
    std::size_t body_bytes = 0;
    std::span<Vec3q32> raw;
    std::span<WindingPart> parts;
    std::span<MaterialInfo> material_info;
    std::span<TextureRef> texture_refs;
    // Per-corner input.
    std::span<TexCoord> texcoords;
    std::span<Vec3q14> file_normals;
    std::span<Rgb888> raw_colors;
    std::span<std::uint32_t> corner_uvs;
    std::span<std::uint32_t> corner_normal_refs;
    std::span<std::uint16_t> catalog_materials;  // per face
    std::span<std::uint32_t> face_groups;
    std::span<MtlMaterial> catalog;
    std::span<std::uint16_t> catalog_to_body;
    std::span<Vec3q16> placed;            // per position (split bodies)
    std::span<Vec3q14> position_normals;  // per position (split bodies: 6.4's, before the corners')
    std::span<Vec3q14> corner_normals;    // per corner
    // Scratch by phase.
    std::span<std::uint32_t> weld;
    WindingScratch winding;
    std::span<Vec3<std::int64_t, kQ30>> normal_sums;
    std::span<EdgeKey> edge_keys;
    CornerNormalScratch corner_scratch;
    std::span<std::uint32_t> split_order, split_vertex_of;
    std::size_t high_water = 0;
};

// Whether the faces need the winding analysis: to repair them, or to find the open parts.
bool analyses(const BodyOptions& options) {
    return options.winding == Winding::repair || options.open == OpenParts::two_sided;
}

Layout carve(Carver& carver, const Input& in, const BodyOptions& options) {
    const std::size_t vertices = in.vertices, triangles = in.triangles;
    const std::size_t body_vertices = in.split() ? 3 * triangles : vertices;
    const std::size_t body_materials = in.materials ? std::min<std::size_t>(in.catalog + 1, kMaxMaterials) : 0;
    Layout l;
    l.positions = carver.take<Vec3q16>(body_vertices);
    l.vertex_normals = carver.take<Vec3q14>(body_vertices);
    l.triangles = carver.take<Triangle>(triangles);
    l.face_normals = carver.take<Vec3q14>(triangles);
    if (options.open == OpenParts::two_sided) {
        l.two_sided = carver.take<std::uint8_t>(triangles);
        l.holes = carver.take<HoleRef>(kMaxHoles);
        l.hole_vertices = carver.take<std::uint32_t>(kMaxHoleCorners);
    }
    if (options.shared_edges) l.neighbours = carver.take<std::uint32_t>(3 * triangles);
    if (in.corner_uvs) l.uvs = carver.take<TexCoord>(body_vertices);
    if (in.colors) l.colors = carver.take<Rgb888>(body_vertices);
    if (in.materials) {
        l.face_materials = carver.take<std::uint8_t>(triangles);
        l.materials = carver.take<Material>(body_materials);
    }
    l.body_bytes = carver.mark();
    l.raw = carver.take<Vec3q32>(vertices);
    const WindingSizes sizes = winding_scratch_sizes(analyses(options) ? triangles : 0);
    l.parts = carver.take<WindingPart>(sizes.parts);
    if (in.materials) {
        l.material_info = carver.take<MaterialInfo>(body_materials);
        l.texture_refs = carver.take<TextureRef>(body_materials);
    }
    if (in.corner_uvs) {
        l.texcoords = carver.take<TexCoord>(in.texcoords);
        l.corner_uvs = carver.take<std::uint32_t>(3 * triangles);
    }
    if (in.file_normals) {
        l.file_normals = carver.take<Vec3q14>(in.normals);
        l.corner_normal_refs = carver.take<std::uint32_t>(3 * triangles);
    }
    if (in.colors) l.raw_colors = carver.take<Rgb888>(vertices);
    if (in.materials) {
        l.catalog_materials = carver.take<std::uint16_t>(triangles);
        l.catalog = carver.take<MtlMaterial>(in.catalog);
        l.catalog_to_body = carver.take<std::uint16_t>(in.catalog + 1);
    }
    if (in.groups) l.face_groups = carver.take<std::uint32_t>(triangles);
    if (in.split()) {
        l.placed = carver.take<Vec3q16>(vertices);
        l.position_normals = carver.take<Vec3q14>(vertices);
        l.corner_normals = carver.take<Vec3q14>(3 * triangles);
    }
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
    if (in.groups || in.crease) {
        l.corner_scratch = {carver.take<std::uint32_t>(vertices + 1), carver.take<std::uint32_t>(3 * triangles),
                            carver.take<Vec3q30>(triangles)};
    }
    phase_end();
    if (in.split()) {
        l.split_order = carver.take<std::uint32_t>(3 * triangles);
        l.split_vertex_of = carver.take<std::uint32_t>(3 * triangles);
    }
    phase_end();
    l.high_water = high_water;
    return l;
}

BodyNeeds needs_of(const Input& in, const BodyOptions& options) {
    BodyNeeds needs;
    if (in.vertices > kMaxBodyElements || (in.split() && 3 * in.triangles > kMaxBodyElements))
        needs.status = Status::too_many_vertices;
    if (in.triangles > kMaxBodyElements) needs.status = Status::too_many_faces;
    if (needs.status != Status::ok) return needs;
    Carver counter({});
    const Layout layout = carve(counter, in, options);
    needs.vertices = static_cast<std::uint32_t>(in.split() ? 3 * in.triangles : in.vertices);
    needs.triangles = static_cast<std::uint32_t>(in.triangles);
    needs.arena_bytes = counter.arena_bytes(layout.high_water);
    needs.body_bytes = layout.body_bytes;
    return needs;
}

// What the OBJ text and its libraries hold, by the quick scans.
Input input_of(const ObjInput& input, const BodyOptions& options) {
    const ObjCounts counts = count_obj(input.obj);
    Input in;
    in.vertices = counts.vertices;
    in.triangles = counts.triangles;
    if (!options.surface) return in;
    in.texcoords = counts.texcoords;
    in.normals = counts.normals;
    in.colors = counts.colors;
    in.corner_uvs = counts.corner_uvs;
    in.file_normals = options.normals == Normals::file && counts.corner_normals;
    in.groups = options.smoothing_groups && counts.groups;
    in.crease = options.crease.has_value();
    for (const MaterialLibrary& library : input.libraries) {
        if (library.found) in.catalog += count_mtl(library.text);
    }
    in.materials = counts.materials && !input.libraries.empty();
    return in;
}

// The libraries' materials into the catalog, in the order given.
BodyReport read_libraries(const ObjInput& input, const Layout& l, MaterialReport& report, std::size_t& count) {
    count = 0;
    for (std::size_t k = 0; k < input.libraries.size(); ++k) {
        const MaterialLibrary& library = input.libraries[k];
        if (!library.found) continue;
        ++report.libraries;
        const auto index = static_cast<std::uint16_t>(k);
        const MtlResult read = parse_mtl(library.text, index, l.catalog.subspan(count), report);
        if (read.status != Status::ok) {
            BodyReport failed{read.status, read.line};
            failed.library = index;
            return failed;
        }
        count += read.count;
    }
    report.materials = static_cast<std::uint32_t>(count);
    return {};
}

// The body's materials: those its faces use, numbered by first use (kDefaultMaterial for faces no
// usemtl resolved), with their textures numbered by first use (one per library and path). Beyond
// kMaxMaterials: too_many_materials at the first material past them (its newmtl line).
BodyReport number_materials(const Layout& l, std::size_t triangles, std::size_t catalog_size, std::size_t& materials,
                            std::size_t& textures) {
    materials = textures = 0;
    const std::uint16_t none = 0xFFFF;
    const std::span<std::uint16_t> to_body = l.catalog_to_body.first(catalog_size + 1);  // the last: the default
    std::fill(to_body.begin(), to_body.end(), none);
    bool resolved = false;
    for (std::size_t f = 0; f < triangles; ++f) {
        const std::uint16_t c = l.catalog_materials[f];
        resolved = resolved || c != kNoCatalogMaterial;
        const std::size_t entry = c == kNoCatalogMaterial ? catalog_size : c;
        if (to_body[entry] == none) {
            if (materials == kMaxMaterials) {
                BodyReport failed{Status::too_many_materials};
                if (entry != catalog_size)
                    failed.line = l.catalog[entry].line, failed.library = l.catalog[entry].library;
                return failed;
            }
            to_body[entry] = static_cast<std::uint16_t>(materials);
            MaterialInfo& info = l.material_info[materials];
            Material& m = l.materials[materials];
            if (entry == catalog_size) {
                m = kDefaultMaterial;
                info = {{}, kFromObj, 0, 0, 0};
            } else {
                const MtlMaterial& source = l.catalog[entry];
                m = source.material;
                info = {source.name, source.library, source.line, 0, source.clamped};
                if (!source.texture.empty()) {
                    std::size_t t = 0;
                    while (t < textures &&
                           !(l.texture_refs[t].path == source.texture && l.texture_refs[t].library == source.library))
                        ++t;
                    if (t == textures)
                        l.texture_refs[textures++] = {source.texture, source.library, source.texture_line,
                                                      source.texture_clamp};
                    m.texture = static_cast<std::uint16_t>(t);
                }
            }
            ++materials;
        }
        l.face_materials[f] = static_cast<std::uint8_t>(to_body[entry]);
        ++l.material_info[to_body[entry]].faces;
    }
    if (!resolved) materials = textures = 0;  // no usemtl found its material: a body of one colour
    return {};
}

// The stages after the raw mesh is in the arena: welding, winding, two-sided flags, placement,
// normals, shared edges and, for a body with per-corner data, the split.
BodyReport finish(const Layout& l, const Input& in, std::size_t vertices, std::size_t triangles,
                  const BodyOptions& options, Body& body) {
    BodyReport report;
    const std::span<Triangle> faces = l.triangles.first(triangles);
    HoleCounts holes;
    turn_up_to_y(options.up, l.raw.first(vertices), in.file_normals ? l.file_normals : std::span<Vec3q14>{});
    report.weld.vertices_before = report.weld.vertices_after = static_cast<std::uint32_t>(vertices);
    if (options.weld != Weld::never) {
        report.weld.unshared = shares_no_vertex(faces, vertices, l.weld);
        if (options.weld == Weld::always || report.weld.unshared) {
            report.weld.welded = true;
            report.weld.vertices_after = weld_vertices(l.raw.first(vertices), faces, l.weld);
            if (in.colors) {
                // The colours follow the kept vertices down (weld.hpp: the map, old to new, in the
                // scratch's second half; a kept vertex is the first of its run).
                const std::span<const std::uint32_t> map = l.weld.subspan(vertices, vertices);
                std::uint32_t next = 0;
                for (std::size_t v = 0; v < vertices; ++v) {
                    if (map[v] == next) l.raw_colors[next++] = l.raw_colors[v];
                }
            }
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
        if (options.winding == Winding::repair && in.split()) {
            // A face turned over (b and c swapped) takes its corners' references with it.
            for (std::size_t i = 0; i < triangles; ++i) {
                if (!l.winding.faces[i].flip) continue;
                for (const std::span<std::uint32_t> refs : {l.corner_uvs, l.corner_normal_refs}) {
                    if (!refs.empty()) std::swap(refs[3 * i + 1], refs[3 * i + 2]);
                }
            }
        }
        if (options.open == OpenParts::two_sided) {
            // The faces of open or non-orientable parts can be seen from behind: a nearly closed
            // part's through its holes alone (holes.hpp).
            holes = find_holes({raw, faces}, l.winding, report.parts, report.winding.repeated_index_faces,
                               options.winding == Winding::repair,
                               {l.holes, l.hole_vertices, l.two_sided.first(triangles)});
        }
    }
    const bool split = in.split();
    const std::span<Vec3q16> placed = split ? l.placed : l.positions;
    const std::span<Vec3q14> position_normals = split ? l.position_normals : l.vertex_normals;
    Status status = place_in_work_space(raw, placed);
    if (status == Status::ok) status = compute_face_normals(raw, faces, l.face_normals);
    if (status == Status::ok) status = compute_vertex_normals(raw, faces, l.normal_sums, position_normals);
    if (status == Status::ok && options.shared_edges) status = find_neighbours(faces, l.edge_keys, l.neighbours);
    if (status != Status::ok) return {status};
    std::size_t body_vertices = vertices;
    if (split) {
        const std::span<Vec3q14> corner_normals = l.corner_normals.first(3 * triangles);
        if (in.groups || in.crease) {
            status = compute_corner_normals({raw, faces},
                                            {l.face_groups.first(in.groups ? triangles : 0), options.crease},
                                            l.corner_scratch, corner_normals);
            if (status != Status::ok) return {status};
        } else {
            for (std::size_t i = 0; i < triangles; ++i) {
                const Triangle& t = faces[i];
                corner_normals[3 * i] = position_normals[t.a];
                corner_normals[3 * i + 1] = position_normals[t.b];
                corner_normals[3 * i + 2] = position_normals[t.c];
            }
        }
        if (in.file_normals) {
            // The file's normal where the corner names one (a zero vn: undefined, as computed ones can be).
            for (std::size_t s = 0; s < 3 * triangles; ++s) {
                const std::uint32_t ref = l.corner_normal_refs[s];
                if (ref < l.file_normals.size()) corner_normals[s] = l.file_normals[ref];
            }
        }
        const CornerData corners{corner_normals, l.texcoords, l.corner_uvs.first(in.corner_uvs ? 3 * triangles : 0),
                                 l.face_materials.first(in.materials && !body.materials.empty() ? triangles : 0)};
        body_vertices = split_vertices(placed.first(vertices), l.raw_colors, faces, corners, l.split_order,
                                       l.split_vertex_of, {l.positions, l.vertex_normals, l.uvs, l.colors});
    } else if (in.colors) {
        std::copy(l.raw_colors.begin(), l.raw_colors.begin() + static_cast<std::ptrdiff_t>(vertices), l.colors.begin());
    }
    report.corners.vertices_before = static_cast<std::uint32_t>(vertices);
    report.corners.vertices_after = static_cast<std::uint32_t>(body_vertices);
    report.corners.split = split;
    const std::span<const Vec3q16> positions = l.positions.first(body_vertices);
    const std::span<const Material> materials = body.materials;
    body = {positions,
            faces,
            l.face_normals.first(triangles),
            l.vertex_normals.first(body_vertices),
            l.two_sided.first(options.open == OpenParts::two_sided ? triangles : 0),
            l.neighbours.first(options.shared_edges ? 3 * triangles : 0),
            bounding_sphere(bounding_box_of(positions))};
    // The holes' corners, face-corner slots so far, as the vertices the split left at them.
    for (std::uint32_t& corner : l.hole_vertices.first(holes.corners)) corner = vertex_at_slot(faces, corner);
    body.holes = l.holes.first(holes.holes);
    body.hole_vertices = l.hole_vertices.first(holes.corners);
    body.uvs = l.uvs.first(in.corner_uvs ? body_vertices : 0);
    body.colors = l.colors.first(in.colors ? body_vertices : 0);
    body.materials = materials;
    body.face_materials = l.face_materials.first(materials.empty() ? 0 : triangles);
    return report;
}

}  // namespace

BodyNeeds body_needs(std::size_t vertices, std::size_t triangles, const BodyOptions& options) {
    Input in;
    in.vertices = vertices;
    in.triangles = triangles;
    return needs_of(in, options);
}

BodyNeeds body_needs(const ObjInput& input, const BodyOptions& options) {
    return needs_of(input_of(input, options), options);
}

BodyNeeds body_needs(std::string_view obj_text, const BodyOptions& options) {
    return body_needs(ObjInput{obj_text}, options);
}

std::size_t material_library_names(std::string_view obj_text, std::span<LibraryName> out) {
    std::size_t count = 0;
    LineReader lines(obj_text);
    for (std::string_view line; lines.next(line);) {
        const KeywordLine l = split_keyword(line);
        if (l.keyword != "mtllib") continue;
        for (Token t = next_token(l.arguments); !t.token.empty(); t = next_token(t.rest)) {
            if (count < out.size()) out[count] = {t.token, lines.number()};
            ++count;
        }
    }
    return count;
}

BodyReport prepare_body(const ObjInput& input, std::span<std::byte> arena, Body& body, const BodyOptions& options) {
    body = {};
    const Input in = input_of(input, options);
    if (in.vertices > kMaxBodyElements || (in.split() && 3 * in.triangles > kMaxBodyElements))
        return {Status::too_many_vertices};
    if (in.triangles > kMaxBodyElements) return {Status::too_many_faces};
    if (input.libraries.size() > kMaxLibraries) return {Status::too_many_materials};  // their indices are 16-bit
    Carver carver(arena);
    const Layout layout = carve(carver, in, options);
    if (!carver.fits()) return {Status::storage_too_small};
    MaterialReport libraries{};
    std::size_t catalog_size = 0;
    if (in.materials) {
        BodyReport read = read_libraries(input, layout, libraries, catalog_size);
        if (read.status != Status::ok) {
            read.material_libraries = libraries;
            return read;
        }
    }
    bool some_missing = false;
    for (const MaterialLibrary& library : input.libraries) some_missing = some_missing || !library.found;
    ObjStorage storage{layout.raw, layout.triangles};
    storage.surface = options.surface;
    storage.texcoords = layout.texcoords;
    storage.normals = layout.file_normals;
    storage.colors = layout.raw_colors;
    storage.corner_uvs = layout.corner_uvs;
    storage.corner_normals = layout.corner_normal_refs;
    storage.face_materials = layout.catalog_materials;
    storage.face_groups = layout.face_groups;
    storage.catalog = {layout.catalog.first(catalog_size), some_missing, !input.libraries.empty()};
    ObjResult parsed = parse_obj(input.obj, storage);
    // Placement from exact decimals: a body whose coordinates all lie below 10^-4 (fewer than
    // 2^19 steps of Q32.32 across, near the 2^17 of its placed Q16.16 positions: its rounding
    // would show) or one of which is out of Q32.32's range (2^30) is read again with its decimals
    // moved so that the largest lies in [1, 10). Placement fits the body's box, so nothing after
    // it depends on the file's unit; the report says the shift (raw_positions' unit).
    std::int64_t shift = 0;
    if (parsed.status == Status::ok && parsed.largest_order != kZeroOrder &&
        parsed.largest_order <= kSmallestUnshiftedOrder) {
        shift = -parsed.largest_order;
    } else if (parsed.coordinate_out_of_range) {
        const std::int64_t order = largest_vertex_order(input.obj);
        if (order != kZeroOrder) shift = -order;
    }
    if (shift != 0) {
        storage.decimal_shift = shift;
        parsed = parse_obj(input.obj, storage);  // its error, if any, is another line's (a vt out of range)
    }
    if (parsed.status != Status::ok) {
        BodyReport failed{parsed.status, parsed.line};
        failed.material_libraries = libraries;
        return failed;
    }
    std::size_t materials = 0, textures = 0;
    if (in.materials) {
        const BodyReport numbered = number_materials(layout, parsed.triangle_count, catalog_size, materials, textures);
        if (numbered.status != Status::ok) return numbered;
        body.materials = layout.materials.first(materials);
    }
    BodyReport report = finish(layout, in, parsed.vertex_count, parsed.triangle_count, options, body);
    if (report.status != Status::ok) body = {};
    report.decimal_shift = storage.decimal_shift;
    report.polygons = parsed.polygons;
    report.extras = parsed.extras;
    report.material_libraries = libraries;
    report.materials = layout.material_info.first(materials);
    report.textures = layout.texture_refs.first(textures);
    CornerReport& corners = report.corners;
    corners.texcoords = parsed.texcoord_count;
    corners.normals = parsed.normal_count;
    corners.colored_vertices = parsed.colored_vertices;
    corners.colors_clamped = parsed.colors_clamped;
    corners.smoothing_groups = in.groups;
    corners.uvs_used = !body.uvs.empty();
    corners.normals_used = in.file_normals;
    corners.corners_without_uv = parsed.corners_without_uv;
    corners.corners_without_normal = parsed.corners_without_normal;
    return report;
}

BodyReport prepare_body(std::string_view obj_text, std::span<std::byte> arena, Body& body, const BodyOptions& options) {
    return prepare_body(ObjInput{obj_text}, arena, body, options);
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
    Input in;
    in.vertices = vertices;
    in.triangles = triangles;
    in.crease = options.crease.has_value();
    Carver carver(arena);
    const Layout layout = carve(carver, in, options);
    if (!carver.fits()) return {Status::storage_too_small};
    for (std::size_t v = 0; v < vertices; ++v) {  // Q16.16 to Q32.32: exact
        const Vec3q16& p = mesh.positions[v];
        layout.raw[v] = {std::int64_t{p.x} * kOneQ16, std::int64_t{p.y} * kOneQ16, std::int64_t{p.z} * kOneQ16};
    }
    std::copy(mesh.triangles.begin(), mesh.triangles.end(), layout.triangles.begin());
    BodyReport report = finish(layout, in, vertices, triangles, options, body);
    if (report.status != Status::ok) body = {};
    return report;
}

FXR_END_NAMESPACE
