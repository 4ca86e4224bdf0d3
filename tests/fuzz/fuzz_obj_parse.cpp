// libFuzzer target: the OBJ reader on arbitrary bytes. Besides the sanitizers' checks it holds
// parse_obj to its contract, for a body of one colour (positions and faces only) and with the
// per-corner data stored (texture coordinates, normals, vertex colours, each triangle corner's vt
// and vn, face materials from a small catalog, smoothing groups):
//   - counts within the storage count_obj sized; a documented status, line 0 exactly on success;
//   - every stored index in range: triangle corners below the vertices read, corner vt and vn
//     indices below the vt and vn read (or kNoReference), face materials within the catalog (or
//     kNoCatalogMaterial); texture coordinates within +-32767 units, normals unit or zero;
//   - what count_obj said the text has: no corner vt, vn, colour, usemtl or smoothing group stored
//     where it found none; corners without a vt counted where one is stored;
//   - unknown_material only where every library of a catalog was found; usemtl lines counted as
//     unresolved otherwise;
//   - the surface read agrees with the plain one: where it succeeds, the plain read does too, with
//     the same vertices and triangles;
//   - the same result and the same stored data from a second parse;
//   - the loader's message for an error (obj_problem, with a library defining the catalog's names):
//     one line, of a bounded length.
// The catalog (three materials) is given found, partly missing or absent by the input's size mod 3,
// so that the corpus needs no header.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "load_messages.hpp"
#include "mesh/obj_parse.hpp"

namespace {

using namespace fxr;

// A broken check names its line, then aborts (a crash libFuzzer reports).
void check(bool holds, int line = __builtin_LINE()) {
    if (holds) return;
    std::fprintf(stderr, "check failed: %s:%d\n", __FILE__, line);
    std::abort();
}

// The storage of one parse, sized by count_obj.
struct Stored {
    std::vector<Vec3q32> vertices;
    std::vector<Triangle> triangles;
    std::vector<TexCoord> texcoords;
    std::vector<Vec3q14> normals;
    std::vector<Rgb888> colors;
    std::vector<std::uint32_t> corner_uvs, corner_normals, face_groups;
    std::vector<std::uint16_t> face_materials;

    Stored(const ObjCounts& c, bool surface)
        : vertices(c.vertices),
          triangles(c.triangles),
          texcoords(surface ? c.texcoords : 0),
          normals(surface ? c.normals : 0),
          colors(surface ? c.vertices : 0),
          corner_uvs(surface ? 3 * std::size_t{c.triangles} : 0),
          corner_normals(surface ? 3 * std::size_t{c.triangles} : 0),
          face_groups(surface ? c.triangles : 0),
          face_materials(surface ? c.triangles : 0) {}

    ObjStorage storage(const MaterialCatalog& catalog, bool surface) {
        ObjStorage s{vertices, triangles};
        s.texcoords = texcoords;
        s.normals = normals;
        s.colors = colors;
        s.corner_uvs = corner_uvs;
        s.corner_normals = corner_normals;
        s.face_materials = face_materials;
        s.face_groups = face_groups;
        s.catalog = catalog;
        s.surface = surface;
        return s;
    }
    friend bool operator==(const Stored&, const Stored&) = default;
};

bool documented(Status s) {
    switch (s) {
    case Status::ok:
    case Status::bad_number:
    case Status::number_out_of_range:
    case Status::missing_coordinate:
    case Status::bad_corner:
    case Status::bad_index:
    case Status::bad_texture_index:
    case Status::bad_normal_index:
    case Status::unknown_material:
    case Status::too_few_corners:
    case Status::too_many_vertices:
    case Status::too_many_faces:
    case Status::no_vertices:
    case Status::no_faces: return true;
    default: return false;
    }
}

// Lines as text_lines.hpp counts them: at most one per LF or CR, and one more.
std::uint32_t line_bound(std::string_view text) {
    std::uint32_t ends = 1;
    for (const char c : text) ends += c == '\n' || c == '\r' ? 1 : 0;
    return ends;
}

void check_common(std::string_view text, const ObjCounts& counts, const ObjResult& r) {
    check(documented(r.status));
    check(r.vertex_count <= counts.vertices && r.triangle_count <= counts.triangles);
    if (r.status == Status::ok) {
        check(r.line == 0);
    } else if (r.status != Status::no_vertices && r.status != Status::no_faces) {
        check(r.line >= 1 && r.line <= line_bound(text));
    }
}

void check_triangles(const Stored& s, const ObjResult& r) {
    for (std::size_t i = 0; i < r.triangle_count; ++i) {
        const Triangle& t = s.triangles[i];
        check(t.a < r.vertex_count && t.b < r.vertex_count && t.c < r.vertex_count);
    }
}

bool unit_or_zero(const Vec3q14& n) {
    const std::int64_t x = n.x, y = n.y, z = n.z, length2 = x * x + y * y + z * z;
    constexpr std::int64_t kLow = (kOneQ14 - 2) * (kOneQ14 - 2), kHigh = (kOneQ14 + 2) * (kOneQ14 + 2);
    return length2 == 0 || (length2 >= kLow && length2 <= kHigh);
}

// The per-corner data of a successful surface read.
void check_surface(const Stored& s, const ObjCounts& counts, const ObjResult& r, std::size_t catalog_size) {
    check(r.texcoord_count <= counts.texcoords && r.normal_count <= counts.normals);
    check(r.colored_vertices <= r.vertex_count && (counts.colors || r.colored_vertices == 0));
    for (std::size_t t = 0; t < r.texcoord_count; ++t) {
        const TexCoord& uv = s.texcoords[t];
        check(uv.u.raw >= -kMaxTexCoordQ16 && uv.u.raw <= kMaxTexCoordQ16 && uv.v.raw >= -kMaxTexCoordQ16 &&
              uv.v.raw <= kMaxTexCoordQ16);
    }
    for (std::size_t n = 0; n < r.normal_count; ++n) check(unit_or_zero(s.normals[n]));
    bool some_corner_without_uv = false;
    for (std::size_t k = 0; k < 3 * std::size_t{r.triangle_count}; ++k) {
        const std::uint32_t uv = s.corner_uvs[k], normal = s.corner_normals[k];
        check(uv == kNoReference || uv < r.texcoord_count);
        check(normal == kNoReference || normal < r.normal_count);
        check(counts.corner_uvs || uv == kNoReference);
        check(counts.corner_normals || normal == kNoReference);
        some_corner_without_uv = some_corner_without_uv || uv == kNoReference;
    }
    if (some_corner_without_uv) check(r.corners_without_uv > 0);
    for (std::size_t i = 0; i < r.triangle_count; ++i) {
        const std::uint16_t m = s.face_materials[i];
        check(m == kNoCatalogMaterial || m < catalog_size);
        check(counts.materials || m == kNoCatalogMaterial);
        check(counts.groups || s.face_groups[i] == 0);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const ObjCounts counts = count_obj(text);

    // A body of one colour: positions and faces.
    Stored plain(counts, false);
    const ObjResult result = parse_obj(text, plain.storage({}, false));
    check_common(text, counts, result);
    check(result.status != Status::bad_texture_index && result.status != Status::unknown_material);
    if (result.status == Status::ok) check_triangles(plain, result);
    Stored plain_again(counts, false);
    const ObjResult again = parse_obj(text, plain_again.storage({}, false));
    check(again.status == result.status && again.line == result.line && again.vertex_count == result.vertex_count &&
          again.triangle_count == result.triangle_count && plain_again == plain);

    // With the per-corner data and a catalog: found (a usemtl naming none of it is an error), one
    // library missing (counted), or no library at all (counted).
    MtlMaterial materials[3]{};
    materials[0].name = "red";
    materials[1].name = "numbers";
    materials[2].name = "a b";
    const int catalog_kind = static_cast<int>(size % 3);
    const MaterialCatalog catalog{
        catalog_kind == 2 ? std::span<const MtlMaterial>() : std::span<const MtlMaterial>(materials), catalog_kind == 1,
        catalog_kind != 2};
    Stored surface(counts, true);
    const ObjResult read = parse_obj(text, surface.storage(catalog, true));
    check_common(text, counts, read);
    if (read.status == Status::unknown_material) check(catalog.any && !catalog.some_missing);
    if (read.status == Status::ok) {
        check_triangles(surface, read);
        check_surface(surface, counts, read, catalog.materials.size());
        // usemtl lines: an unknown name is an error where every library was found, counted where
        // one is missing; with no library every one is counted.
        check(read.extras.usemtl_unresolved == 0 || counts.materials);
        if (catalog_kind == 0) check(read.extras.usemtl_unresolved == 0);
        if (catalog_kind == 2) check((read.extras.usemtl_unresolved > 0) == counts.materials);
        // The plain read skips what the surface read checks: it succeeds too, with the same faces.
        check(result.status == Status::ok && result.vertex_count == read.vertex_count &&
              result.triangle_count == read.triangle_count);
        check(std::equal(plain.triangles.begin(), plain.triangles.begin() + read.triangle_count,
                         surface.triangles.begin()));
        check(std::equal(plain.vertices.begin(), plain.vertices.begin() + read.vertex_count, surface.vertices.begin()));
    }
    Stored surface_again(counts, true);
    const ObjResult second = parse_obj(text, surface_again.storage(catalog, true));
    check(second.status == read.status && second.line == read.line && second.vertex_count == read.vertex_count &&
          second.triangle_count == read.triangle_count && second.texcoord_count == read.texcoord_count &&
          second.normal_count == read.normal_count && surface_again == surface);
    if (read.status != Status::ok) {
        const std::string_view names[] = {"fuzz.mtl"}, texts[] = {"newmtl red\nnewmtl numbers\nnewmtl a b\n"};
        const std::string message = host::obj_problem(read.status, text, read.line, names, texts);
        check(!message.empty() && message.size() <= 1000 && message.find_first_of("\r\n") == std::string::npos);
    }
    return 0;
}
