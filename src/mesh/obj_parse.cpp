// The OBJ reader. The text is read line by line (text_lines.hpp); a line's keyword is its first
// token. Read:
//
//   v x y z [more numbers]       decimal numbers (decimal.hpp); six: x y z r g b
//   vt u [v [w]]                 texture coordinates
//   vn x y z                     a normal
//   f c1 c2 c3 [c4 ...]          corners i, i/t, i/t/n or i//n, with i, t, n [+-]digits
//   usemtl NAME, s N | off       the material and smoothing group of the faces that follow
//
// count_obj and parse_obj share the line and keyword rules, so on a valid text the counts are
// exactly what parse_obj stores.

#include <fxr/config.hpp>
#include "mesh/obj_parse.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>

#include "mesh/decimal.hpp"
#include "mesh/polygon.hpp"
#include "mesh/text_lines.hpp"

#include <fxr/detail/normalize.hpp>

FXR_BEGIN_NAMESPACE
using namespace detail;  // the core's own helpers (fxr/detail/, src/*.hpp)
namespace {

constexpr std::uint32_t kMaxCount = std::numeric_limits<std::uint32_t>::max();

bool is_digit(char c) { return c >= '0' && c <= '9'; }

enum class LineKind { vertex, texcoord, normal, face, material, smoothing, line_element, freeform, known, other };

struct ObjLine {
    LineKind kind;
    std::string_view arguments;  // what follows the keyword, without the comment
};

// Keywords of OBJ that hold nothing the body draws differently: names and display settings.
constexpr std::array<std::string_view, 12> kKnownKeywords{
    "g", "o", "mg", "mtllib", "bevel", "c_interp", "d_interp", "lod", "shadow_obj", "trace_obj", "ctech", "stech"};
// Free-form geometry (curves and surfaces), which the body does not draw.
constexpr std::array<std::string_view, 15> kFreeformKeywords{
    "vp", "cstype", "deg", "bmat", "step", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "con"};

ObjLine classify(std::string_view line) {
    const KeywordLine l = split_keyword(line);
    const std::string_view k = l.keyword;
    if (k.empty()) return {LineKind::known, {}};
    if (k == "v") return {LineKind::vertex, l.arguments};
    if (k == "f") return {LineKind::face, l.arguments};
    if (k == "vt") return {LineKind::texcoord, l.arguments};
    if (k == "vn") return {LineKind::normal, l.arguments};
    if (k == "usemtl") return {LineKind::material, l.arguments};
    if (k == "s") return {LineKind::smoothing, l.arguments};
    if (k == "l" || k == "p") return {LineKind::line_element, {}};
    for (const std::string_view known : kKnownKeywords) {
        if (k == known) return {LineKind::known, {}};
    }
    for (const std::string_view freeform : kFreeformKeywords) {
        if (k == freeform) return {LineKind::freeform, {}};
    }
    return {LineKind::other, {}};
}

std::uint32_t saturating_add(std::uint32_t a, std::size_t b) {
    return b > kMaxCount - a ? kMaxCount : static_cast<std::uint32_t>(a + b);
}

// A signed integer at the start of a corner: [+-]digits. The magnitude saturates at
// kIndexSaturation, above any vertex count, so that an overflowing index is out of range.
constexpr std::uint64_t kIndexSaturation = std::uint64_t{1} << 32;

struct SignedInteger {
    bool ok;
    bool negative;
    std::uint64_t magnitude;
    std::size_t length;
};

SignedInteger scan_integer(std::string_view s) {
    SignedInteger n{};
    std::size_t pos = sign_length(s, 0, n.negative);
    const std::size_t digits_start = pos;
    for (; pos < s.size() && is_digit(s[pos]); ++pos) {
        n.magnitude = n.magnitude * 10 + static_cast<std::uint64_t>(s[pos] - '0');
        if (n.magnitude > kIndexSaturation) n.magnitude = kIndexSaturation;
    }
    n.ok = pos > digits_start;
    n.length = pos;
    return n;
}

// The references of a corner token after its vertex index: "", "/t", "/t/n" or "//n".
struct CornerReferences {
    bool ok;
    SignedInteger texture;  // .ok when present
    SignedInteger normal;
};
CornerReferences scan_references(std::string_view rest) {
    CornerReferences r{true, {}, {}};
    if (rest.empty()) return r;
    if (rest[0] != '/') return {false, {}, {}};
    rest.remove_prefix(1);
    r.texture = scan_integer(rest);
    if (r.texture.ok) rest.remove_prefix(r.texture.length);
    if (rest.empty()) return {r.texture.ok, r.texture, {}};
    if (rest[0] != '/') return {false, {}, {}};
    rest.remove_prefix(1);
    r.normal = scan_integer(rest);
    r.ok = r.normal.ok && r.normal.length == rest.size();
    return r;
}

// An index i (1-based, or counting back from the last of `count` when negative), 0-based; or
// `count` itself when it is 0 or out of range.
std::uint32_t resolve_index(const SignedInteger& index, std::uint32_t count) {
    if (index.magnitude == 0 || index.magnitude > count) return count;
    const auto magnitude = static_cast<std::uint32_t>(index.magnitude);
    return index.negative ? count - magnitude : magnitude - 1;
}

struct Corner {
    Status status;
    std::uint32_t vertex;   // 0-based
    std::uint32_t texture;  // 0-based, or kNoReference
    std::uint32_t normal;   // 0-based, or kNoReference (also where normals are not read)
};

// The counts a corner's indices are checked against, and which references are checked.
struct IndexLimits {
    std::uint32_t vertices, texcoords, normals;
    bool check_texcoords, check_normals;
};

Corner parse_corner(std::string_view token, const IndexLimits& limits) {
    const SignedInteger index = scan_integer(token);
    token.remove_prefix(index.length);
    const CornerReferences refs = scan_references(token);
    if (!index.ok || !refs.ok) return {Status::bad_corner, 0, kNoReference, kNoReference};
    Corner corner{Status::ok, resolve_index(index, limits.vertices), kNoReference, kNoReference};
    if (corner.vertex == limits.vertices) return {Status::bad_index, 0, kNoReference, kNoReference};
    if (refs.texture.ok && limits.check_texcoords) {
        corner.texture = resolve_index(refs.texture, limits.texcoords);
        if (corner.texture == limits.texcoords) return {Status::bad_texture_index, 0, kNoReference, kNoReference};
    }
    if (refs.normal.ok && limits.check_normals) {
        corner.normal = resolve_index(refs.normal, limits.normals);
        if (corner.normal == limits.normals) return {Status::bad_normal_index, 0, kNoReference, kNoReference};
    }
    return corner;
}

// Whether a corner token names a texture coordinate and a normal (for count_obj's scan).
struct CornerKinds {
    bool uv, normal;
};
CornerKinds corner_kinds(std::string_view token) {
    const std::size_t slash = token.find('/');
    if (slash == std::string_view::npos) return {false, false};
    token.remove_prefix(slash);  // not substr: it may throw
    const CornerReferences refs = scan_references(token);
    return {refs.texture.ok, refs.normal.ok};
}

// Up to kMax numbers of a line into `out`; the count of all (each checked), or an error.
template <std::size_t kMax>
Status read_numbers(std::string_view arguments, std::array<std::int64_t, kMax>& out, std::size_t& count) {
    count = 0;
    for (arguments = skip_blanks(arguments); !arguments.empty(); arguments = skip_blanks(arguments)) {
        const DecimalResult number = parse_decimal_q32(arguments);
        if (number.status != Status::ok) return number.status;
        if (count < kMax) out[count] = number.value_q32;
        ++count;
        arguments.remove_prefix(number.length);
    }
    return Status::ok;
}

// A colour component in [0, 1] (Q32.32) to 0-255, rounded; outside, clamped and counted.
std::uint8_t color_level(std::int64_t value_q32, std::uint32_t& clamped) {
    if (value_q32 < 0) return ++clamped, 0;
    if (value_q32 > kOneQ32) return ++clamped, 255;
    return static_cast<std::uint8_t>((value_q32 * 255 + (std::int64_t{1} << 31)) >> 32);
}

class ObjReader {
public:
    explicit ObjReader(const ObjStorage& storage)
        : storage_(storage),
          vertex_capacity_(capped(storage.vertices.size())),
          triangle_capacity_(capped(storage.triangles.size())) {}

    const ObjResult& result() const { return result_; }

    // `v x y z ...`: at least three numbers, all of them valid; x y z shifted (ObjStorage).
    Status read_vertex(std::string_view arguments) {
        std::array<std::int64_t, 6> numbers{};
        std::size_t count = 0;
        for (arguments = skip_blanks(arguments); !arguments.empty(); arguments = skip_blanks(arguments)) {
            const bool coordinate = count < 3;
            const DecimalResult number = parse_decimal_q32(arguments, coordinate ? storage_.decimal_shift : 0);
            if (coordinate) result_.largest_order = std::max(result_.largest_order, number.order);
            if (number.status != Status::ok) {
                result_.coordinate_out_of_range = coordinate && number.status == Status::number_out_of_range;
                return number.status;
            }
            if (count < numbers.size()) numbers[count] = number.value_q32;
            ++count;
            arguments.remove_prefix(number.length);
        }
        if (count < 3) return Status::missing_coordinate;
        if (result_.vertex_count == vertex_capacity_) return Status::too_many_vertices;
        const std::uint32_t v = result_.vertex_count++;
        storage_.vertices[v] = {numbers[0], numbers[1], numbers[2]};
        if (count == 6) {
            ++result_.colored_vertices;
        } else if (count != 3) {
            ++result_.extras.extra_numbers;
        }
        if (!storage_.colors.empty()) {
            storage_.colors[v] = count == 6 ? Rgb888{color_level(numbers[3], result_.colors_clamped),
                                                     color_level(numbers[4], result_.colors_clamped),
                                                     color_level(numbers[5], result_.colors_clamped)}
                                            : Rgb888{255, 255, 255};
        }
        return Status::ok;
    }

    // `vt u [v [w]]`: Q16.16 within +-32767 units.
    Status read_texcoord(std::string_view arguments) {
        std::array<std::int64_t, 3> numbers{};
        std::size_t count = 0;
        if (const Status status = read_numbers(arguments, numbers, count); status != Status::ok) return status;
        if (count < 1 || count > 3) return Status::missing_coordinate;
        const auto q16 = [](std::int64_t q32) { return (q32 + (std::int64_t{1} << 15)) >> 16; };
        const std::int64_t u = q16(numbers[0]), v = q16(numbers[1]);
        if (u < -kMaxTexCoordQ16 || u > kMaxTexCoordQ16 || v < -kMaxTexCoordQ16 || v > kMaxTexCoordQ16)
            return Status::number_out_of_range;
        if (result_.texcoord_count == kMaxCount) return Status::too_many_vertices;
        const std::uint32_t t = result_.texcoord_count++;
        if (t < storage_.texcoords.size())
            storage_.texcoords[t] = {Q16{static_cast<std::int32_t>(u)}, Q16{static_cast<std::int32_t>(v)}};
        return Status::ok;
    }

    // `vn x y z`.
    Status read_normal(std::string_view arguments) {
        std::array<std::int64_t, 3> numbers{};
        std::size_t count = 0;
        if (const Status status = read_numbers(arguments, numbers, count); status != Status::ok) return status;
        if (count != 3) return Status::missing_coordinate;
        if (result_.normal_count == kMaxCount) return Status::too_many_vertices;
        const std::uint32_t n = result_.normal_count++;
        if (n < storage_.normals.size())
            storage_.normals[n] = normalize_q14(Vec3<std::int64_t, kQ32>{numbers[0], numbers[1], numbers[2]});
        return Status::ok;
    }

    // A vn line where normals are not read: counted (BodyReport::corners.normals), not checked.
    Status count_normal() {
        if (result_.normal_count != kMaxCount) ++result_.normal_count;
        return Status::ok;
    }

    // `usemtl NAME`: the catalog's material of that name for the faces that follow.
    Status read_material(std::string_view arguments) {
        const std::string_view name = trim_end(skip_blanks(arguments));
        material_ = kNoCatalogMaterial;
        const MaterialCatalog& catalog = storage_.catalog;
        for (std::size_t k = 0; k < catalog.materials.size(); ++k) {
            if (catalog.materials[k].name == name) {
                material_ = static_cast<std::uint16_t>(k);
                return Status::ok;
            }
        }
        if (catalog.any && !catalog.some_missing) return Status::unknown_material;
        ++result_.extras.usemtl_unresolved;
        return Status::ok;
    }

    // `s N` or `s off`: N's low 32 bits (0: off).
    Status read_smoothing(std::string_view arguments) {
        const Token t = next_token(arguments);
        group_ = 0;
        if (t.token.empty() || t.token == "off") return Status::ok;
        const SignedInteger n = scan_integer(t.token);
        if (!n.ok || n.negative || n.length != t.token.size()) return Status::bad_number;
        group_ = static_cast<std::uint32_t>(n.magnitude > kMaxCount ? kMaxCount : n.magnitude);
        return Status::ok;
    }

    // `f c1 c2 c3 ...`, stored fan-split into (c1, ck, ck+1) as the corners are read; a polygon of
    // four or more corners is then split again by its shape (polygon.hpp). A bad corner is reported
    // before a full storage, wherever on the line each occurs.
    Status read_face(std::string_view arguments) {
        std::array<Corner, kMaxClippedCorners> corner_list{};
        const std::uint32_t first_triangle = result_.triangle_count;
        const IndexLimits limits{result_.vertex_count, result_.texcoord_count, result_.normal_count, storage_.surface,
                                 !storage_.corner_normals.empty()};
        Corner first{}, previous{};
        std::size_t corners = 0;
        bool storage_full = false;
        for (Token t = next_token(arguments); !t.token.empty(); t = next_token(t.rest)) {
            const Corner corner = parse_corner(t.token, limits);
            if (corner.status != Status::ok) return corner.status;
            if (!storage_.corner_uvs.empty() && corner.texture == kNoReference) ++result_.corners_without_uv;
            if (!storage_.corner_normals.empty() && corner.normal == kNoReference) ++result_.corners_without_normal;
            if (corners < corner_list.size()) corner_list[corners] = corner;
            if (corners == 0) first = corner;
            if (corners >= 2 && !store_triangle(first, previous, corner)) storage_full = true;
            previous = corner;
            ++corners;
        }
        if (corners < 3) return Status::too_few_corners;
        if (storage_full) return Status::too_many_faces;
        if (corners > 3)
            split_polygon(std::span(corner_list).first(corners <= corner_list.size() ? corners : 0), first_triangle);
        return Status::ok;
    }

private:
    static std::uint32_t capped(std::size_t size) {
        return size > kMaxCount ? kMaxCount : static_cast<std::uint32_t>(size);
    }

    // Replaces a polygon's fan by its shape's split; `corners` is empty past kMaxClippedCorners.
    // The polygon is split over its corner slots (0 .. n-1, their positions gathered), so that each
    // triangle's corners keep their own references.
    void split_polygon(std::span<const Corner> corners, std::uint32_t first_triangle) {
        ++result_.polygons.polygons;
        if (corners.empty()) {
            ++result_.polygons.unchecked;
            return;
        }
        std::array<std::uint32_t, kMaxClippedCorners> slots{};
        std::array<Vec3q32, kMaxClippedCorners> points{};
        for (std::size_t k = 0; k < corners.size(); ++k) {
            slots[k] = static_cast<std::uint32_t>(k);
            points[k] = storage_.vertices[corners[k].vertex];
        }
        std::array<Triangle, kMaxClippedCorners - 2> split{};
        const std::span<Triangle> out = std::span(split).first(corners.size() - 2);
        switch (
            triangulate_polygon(std::span(slots).first(corners.size()), std::span(points).first(corners.size()), out)) {
        case PolygonShape::convex: break;
        case PolygonShape::concave: ++result_.polygons.concave; break;
        case PolygonShape::non_simple: ++result_.polygons.non_simple; break;
        case PolygonShape::flat: ++result_.polygons.flat; break;
        }
        for (std::size_t k = 0; k < out.size(); ++k) {
            put_triangle(first_triangle + static_cast<std::uint32_t>(k), corners[out[k].a], corners[out[k].b],
                         corners[out[k].c]);
        }
    }

    void put_triangle(std::uint32_t i, const Corner& a, const Corner& b, const Corner& c) {
        storage_.triangles[i] = {a.vertex, b.vertex, c.vertex};
        const Corner* const corner[3] = {&a, &b, &c};
        for (std::size_t k = 0; k < 3; ++k) {
            if (!storage_.corner_uvs.empty()) storage_.corner_uvs[3 * std::size_t{i} + k] = corner[k]->texture;
            if (!storage_.corner_normals.empty()) storage_.corner_normals[3 * std::size_t{i} + k] = corner[k]->normal;
        }
    }

    bool store_triangle(const Corner& a, const Corner& b, const Corner& c) {
        if (result_.triangle_count == triangle_capacity_) return false;
        const std::uint32_t i = result_.triangle_count++;
        if (!storage_.face_materials.empty()) storage_.face_materials[i] = material_;
        if (!storage_.face_groups.empty()) storage_.face_groups[i] = group_;
        put_triangle(i, a, b, c);
        return true;
    }

    ObjStorage storage_;
    std::uint32_t vertex_capacity_;
    std::uint32_t triangle_capacity_;
    ObjResult result_{Status::ok, 0, 0, 0};
    std::uint16_t material_ = kNoCatalogMaterial;
    std::uint32_t group_ = 0;
};

}  // namespace

ObjCounts count_obj(std::string_view text) {
    ObjCounts counts{0, 0};
    LineReader lines(text);
    for (std::string_view line; lines.next(line);) {
        const ObjLine obj_line = classify(line);
        switch (obj_line.kind) {
        case LineKind::vertex:
            counts.vertices = saturating_add(counts.vertices, 1);
            if (count_tokens(obj_line.arguments) == 6) counts.colors = true;
            break;
        case LineKind::texcoord: counts.texcoords = saturating_add(counts.texcoords, 1); break;
        case LineKind::normal: counts.normals = saturating_add(counts.normals, 1); break;
        case LineKind::material: counts.materials = true; break;
        case LineKind::smoothing: {
            const Token t = next_token(obj_line.arguments);
            if (!t.token.empty() && t.token != "off" && t.token != "0") counts.groups = true;
            break;
        }
        case LineKind::face: {
            std::size_t corners = 0;
            for (Token t = next_token(obj_line.arguments); !t.token.empty(); t = next_token(t.rest)) {
                ++corners;
                if (counts.corner_uvs && counts.corner_normals) continue;
                const CornerKinds kinds = corner_kinds(t.token);
                counts.corner_uvs = counts.corner_uvs || kinds.uv;
                counts.corner_normals = counts.corner_normals || kinds.normal;
            }
            if (corners >= 3) counts.triangles = saturating_add(counts.triangles, corners - 2);
            break;
        }
        default: break;
        }
    }
    return counts;
}

std::int64_t largest_vertex_order(std::string_view text) {
    std::int64_t largest = kZeroOrder;
    LineReader lines(text);
    for (std::string_view line; lines.next(line);) {
        const ObjLine obj_line = classify(line);
        if (obj_line.kind != LineKind::vertex) continue;
        std::string_view arguments = skip_blanks(obj_line.arguments);
        for (int k = 0; k < 3 && !arguments.empty(); ++k, arguments = skip_blanks(arguments)) {
            const DecimalResult number = parse_decimal_q32(arguments);
            if (number.status == Status::bad_number) break;
            largest = std::max(largest, number.order);
            arguments.remove_prefix(number.length);
        }
    }
    return largest;
}

ObjResult parse_obj(std::string_view text, const ObjStorage& storage) {
    ObjReader reader(storage);
    LineReader lines(text);
    ObjExtras extras{};
    for (std::string_view line; lines.next(line);) {
        const ObjLine obj_line = classify(line);
        Status status = Status::ok;
        switch (obj_line.kind) {
        case LineKind::vertex: status = reader.read_vertex(obj_line.arguments); break;
        case LineKind::texcoord:
            if (storage.surface) status = reader.read_texcoord(obj_line.arguments);
            break;
        case LineKind::normal:
            status = storage.normals.empty() ? reader.count_normal() : reader.read_normal(obj_line.arguments);
            break;
        case LineKind::face: status = reader.read_face(obj_line.arguments); break;
        case LineKind::material:
            if (storage.surface) status = reader.read_material(obj_line.arguments);
            break;
        case LineKind::smoothing:
            if (storage.surface) status = reader.read_smoothing(obj_line.arguments);
            break;
        case LineKind::line_element: ++extras.line_elements; break;
        case LineKind::freeform: ++extras.freeform; break;
        case LineKind::other:
            if (extras.other++ == 0) extras.first_other_line = lines.number();
            break;
        case LineKind::known: break;
        }
        if (status != Status::ok) {
            ObjResult result = reader.result();
            result.status = status;
            result.line = lines.number();
            return result;
        }
    }
    ObjResult result = reader.result();
    result.extras.line_elements = extras.line_elements;
    result.extras.freeform = extras.freeform;
    result.extras.other = extras.other;
    result.extras.first_other_line = extras.first_other_line;
    if (result.vertex_count == 0) {
        result.status = Status::no_vertices;
    } else if (result.triangle_count == 0) {
        result.status = Status::no_faces;
    }
    return result;
}

FXR_END_NAMESPACE
