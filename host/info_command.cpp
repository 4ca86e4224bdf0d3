#include "info_command.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <ostream>
#include <vector>

#include "command_line.hpp"
#include "json.hpp"
#include "options.hpp"  // q32_decimal, q15_decimal
#include "scene_options.hpp"
#include "texture_image.hpp"
#include <fxr/fixed.hpp>

namespace fxr::host {

namespace {

constexpr OptionSpec kInfoOptions[] = {
    {"--weld", "", "weld vertices at equal positions always (default: when no face shares a vertex)"},
    {"--no-weld", "", "never weld: the vertices as the file gives them"},
    {"--normals", "FROM", "as fxr render: computed (the file's vn not read) | file (default computed)"},
    {"--crease", "DEG", "as fxr render: the split of the vertices at creases"},
    {"--json", "", "one line of JSON listing every part (the text lists the first 20)"},
};

}  // namespace

std::string info_usage() {
    return "usage: fxr info [MODEL.obj] [--json] [--weld|--no-weld] [--normals computed|file] [--crease DEG]\n"
           "Reports what MODEL.obj (default: the built-in cow) holds and what winding repair (the default\n"
           "of fxr render and fxr compare, --winding repair) does to it:\n"
           "  vertices, triangles, bounds (the file's coordinates)\n"
           "  degenerate faces: a repeated corner index (in no part), or zero area (collinear corners)\n"
           "  edges: boundary (one face), non-manifold (three or more faces), inconsistent (two faces of\n"
           "    a part that run it the same way whichever way the part is turned)\n"
           "  parts: faces connected through edges that two faces share; each closed (every edge used\n"
           "    by two of its faces) or open, and wound outward / inward / zero (signed volume of a\n"
           "    closed part), consistent (open), non-orientable, or mixed (faces of the file disagree)\n"
           "  repair: faces turned over; inward closed parts turned outward, mixed parts made consistent\n"
           "  polygons: faces of four or more corners, and how many were concave (split by ear clipping,\n"
           "    where a fan would fill a notch), non-simple (edges crossing) or flat\n"
           "  welded: vertices at equal positions merged where no face shared a vertex (as from STL)\n"
           "  per-corner data: texture coordinates (vt), normals (vn), coloured vertices, smoothing\n"
           "    groups, and the vertices before and after the split at seams, creases and materials\n"
           "  materials: each the faces use, with its library file:line, faces, Ka, Kd, Ks, Ns, texture\n"
           "  textures: each a material names, its size, sampling and wrap, or why it cannot be read\n"
           "    (info reads a missing library or texture as missing, where fxr render stops)\n"
           "  read and not used: what the file holds that the frame does not use, counted\n" +
           option_help(kInfoOptions);
}

Result<> parse_info_options(std::span<const std::string_view> args, InfoOptions& options) {
    std::vector<Argument> arguments;
    if (auto r = read_arguments(args, {kInfoOptions}, arguments); !r) return r;
    for (const Argument& a : arguments) {
        if (a.is("--json")) {
            options.json = true;
        } else if (a.is("--weld") || a.is("--no-weld")) {
            options.body.weld = a.is("--weld") ? Weld::always : Weld::never;
        } else if (a.is("--normals") || a.is("--crease")) {
            SceneOptions scene;  // fxr render's parser and messages
            if (auto r = apply_scene_argument(a, scene); !r) return r;
            if (a.is("--normals")) options.body.normals = scene.body.normals;
            if (a.is("--crease")) options.body.crease = scene.body.crease;
        } else if (options.model_path) {
            return fail("more than one model given: " + std::string(a.value));
        } else {
            options.model_path = std::string(a.value);
        }
    }
    return {};
}

std::string part_winding_text(const WindingPart& part) {
    if (!part.orientable) return "non-orientable";
    std::string text = !part.closed                          ? "consistent"
                       : part.volume == VolumeSign::positive ? "outward"
                       : part.volume == VolumeSign::negative ? "inward"
                                                             : "zero";
    return part.disagreeing_faces != 0 ? text + ", mixed" : text;
}

namespace {

// A Q32.32 value as a JSON number: an integer when whole, else the double of its shortest decimal
// (q32_decimal), which the JSON writer prints as that decimal when it has at most 15 digits.
// A raw position's coordinate in the file's unit: raw / 2^32 / 10^shift (BodyReport::decimal_shift),
// written as the shortest decimal that reads back, with an exponent where the body was shifted.
std::string file_decimal(std::int64_t raw, std::int64_t shift) {
    return shift == 0 || raw == 0 ? q32_decimal(raw) : q32_decimal(raw) + "e" + std::to_string(-shift);
}

Json decimal_number(std::int64_t raw, std::int64_t shift) {
    if (shift == 0 && (raw & ((std::int64_t{1} << kQ32) - 1)) == 0) return raw >> kQ32;
    return std::strtod(file_decimal(raw, shift).c_str(), nullptr);
}

Json decimal_array(const Vec3q32& v, std::int64_t shift) {
    return Json::array({decimal_number(v.x, shift), decimal_number(v.y, shift), decimal_number(v.z, shift)});
}

std::string n(std::uint32_t v) { return std::to_string(v); }

// The columns of the part table: each value right-aligned to its heading's width, the winding left.
struct Column {
    const char* heading;
    bool left;
};
constexpr Column kPartColumns[] = {{"part", false},         {"first_face", false},       {"faces", false},
                                   {"closed", false},       {"winding          ", true}, {"boundary", false},
                                   {"non-manifold", false}, {"zero-area", false},        {"flipped", false}};

std::string table_row(const std::string (&cells)[std::size(kPartColumns)]) {
    std::string row;
    for (std::size_t i = 0; i < std::size(kPartColumns); ++i) {
        const std::size_t width = std::string_view(kPartColumns[i].heading).size();
        const std::string pad(cells[i].size() < width ? width - cells[i].size() : 0, ' ');
        row += (i == 0 ? "" : "  ") + (kPartColumns[i].left ? cells[i] + pad : pad + cells[i]);
    }
    while (!row.empty() && row.back() == ' ') row.pop_back();
    return row + "\n";
}

// The JSON value of a part's volume sign: null where it is undefined (open or non-orientable).
Json volume_json(VolumeSign sign) {
    switch (sign) {
    case VolumeSign::positive: return "outward";
    case VolumeSign::negative: return "inward";
    case VolumeSign::zero: return "zero";
    case VolumeSign::undefined: break;
    }
    return nullptr;
}

// After the vertex count: what welding did.
std::string weld_text(const WeldReport& w) {
    if (!w.welded) return "";
    return " (welded from " + n(w.vertices_before) +
           (w.unshared ? ": no face shared a vertex; --no-weld keeps them)" : ": --weld)");
}

std::string polygon_text(const PolygonReport& p) {
    if (p.polygons == 0) return "";
    return "polygons: " + n(p.polygons) + " of four or more corners: " + n(p.concave) + " concave (ear-clipped), " +
           n(p.non_simple) + " non-simple, " + n(p.flat) + " flat, " + n(p.unchecked) +
           " of over 64 corners (fan-split)\n";
}

// ---- The surface: per-corner data, materials, textures, and what is read and not used ----

// A texture a material names, as info finds its file: the size where it reads, else why not.
struct TextureCheck {
    std::string path;          // beside its library
    std::string named_at;      // LIBRARY:LINE of its map_Kd
    Wrap wrap = Wrap::repeat;  // as the MTL says (-clamp on: clamp)
    bool missing = false;      // no file at the path
    std::string problem;       // the file is there and cannot be read as a texture (or is missing)
    int width = 0, height = 0;
    bool transparent = false;  // transparent texels, drawn opaque
    bool readable() const { return problem.empty(); }
};

// "PATH: reason" of the texture reader, without the path.
std::string reason_of(const std::string& error, const std::string& path) {
    return error.rfind(path + ": ", 0) == 0 ? error.substr(path.size() + 2) : error;
}

std::vector<TextureCheck> check_textures(const LoadedBody& body) {
    std::vector<TextureCheck> checks;
    const std::span<const TextureRef> refs = body.report().textures;
    const std::span<const std::string> paths = body.texture_paths();
    for (std::size_t k = 0; k < refs.size() && k < paths.size(); ++k) {
        TextureCheck c;
        c.path = paths[k];
        c.named_at = body.library_paths()[refs[k].library] + ":" + std::to_string(refs[k].line);
        c.wrap = refs[k].clamp ? Wrap::clamp : Wrap::repeat;
        std::error_code ec;
        c.missing = !std::filesystem::exists(c.path, ec);
        if (const Result<TextureImage> image = read_texture_image(c.path)) {
            c.width = image->width;
            c.height = image->height;
            c.transparent = image->alpha_ignored;
        } else {
            c.problem = reason_of(image.error(), c.path);
        }
        checks.push_back(std::move(c));
    }
    return checks;
}

std::string texture_state(const TextureCheck& c) {
    if (c.missing) return "missing";
    return c.readable() ? "found" : "unreadable";
}

const char* sampling_name(Sampling s) { return s == Sampling::bilinear ? "bilinear" : "nearest"; }
const char* wrap_name(Wrap w) { return w == Wrap::clamp ? "clamp" : "repeat"; }

// Whether the faces sample textures: a material has one and the corners have texture coordinates.
bool textured(const Body& body) {
    if (body.uvs.empty()) return false;
    return std::any_of(body.materials.begin(), body.materials.end(),
                       [](const Material& m) { return m.texture != kNoTexture; });
}

// Ka, Kd, Ks: one number where the three channels agree (MTL's grey), else three.
std::string channels_text(const ChannelK& k) {
    if (k[0] == k[1] && k[1] == k[2]) return q15_decimal(k[0]);
    return q15_decimal(k[0]) + " " + q15_decimal(k[1]) + " " + q15_decimal(k[2]);
}
Json channels_json(const ChannelK& k) {
    Json j = Json::array();
    for (const Q15 c : k) j.push_back(std::strtod(q15_decimal(c).c_str(), nullptr));
    return j;
}

// Where a material is defined: "LIBRARY:LINE", or the default material's words.
std::string defined_at(const LoadedBody& body, const MaterialInfo& info) {
    if (info.library == kFromObj) return "";
    return body.library_paths()[info.library] + ":" + std::to_string(info.line);
}

std::string material_line(const LoadedBody& body, std::size_t k) {
    const Material& m = body.body().materials[k];
    const MaterialInfo& info = body.report().materials[k];
    std::string t = "  " + std::to_string(k) + " ";
    t += info.library == kFromObj ? std::string("(default: faces before any usemtl)")
                                  : std::string(info.name) + " (" + defined_at(body, info) + ")";
    t += ": " + n(info.faces) + (info.faces == 1 ? " face" : " faces") + ", Ka " + channels_text(m.ambient_k) +
         ", Kd " + channels_text(m.diffuse_k);
    t += m.own_specular ? ", Ks " + channels_text(m.specular_k) + ", Ns " + std::to_string(m.shininess)
                        : std::string(", the scene's Ks and Ns");
    t += m.texture == kNoTexture ? std::string(", no texture") : ", texture " + std::to_string(m.texture);
    if (info.clamped > 0) t += " (" + n(info.clamped) + " values clamped)";
    return t + "\n";
}

std::string texture_line(const TextureCheck& c, std::size_t k) {
    std::string t = "  " + std::to_string(k) + " " + c.path + " (" + c.named_at + "): ";
    if (c.missing) return t + "missing\n";
    if (!c.readable()) return t + "unreadable: " + c.problem + "\n";
    t += std::to_string(c.width) + "x" + std::to_string(c.height) + ", " + sampling_name(Sampling::nearest) + ", " +
         wrap_name(c.wrap);
    return t + (c.transparent ? " (transparent texels drawn opaque)\n" : "\n");
}

// Whether the file has any per-corner data worth a line.
bool has_corner_data(const CornerReport& c) {
    return c.texcoords > 0 || c.normals > 0 || c.colored_vertices > 0 || c.smoothing_groups ||
           c.vertices_before != c.vertices_after;
}

// Whether the core read the file's vn lines: with --normals file (and corners naming them).
bool normals_read(const LoadedBody& body) { return body.report().corners.normals_used; }

std::string corners_text(const LoadedBody& body) {
    const CornerReport& c = body.report().corners;
    if (!has_corner_data(c)) return "";
    // The vn lines are read with --normals file only (CornerReport::normals is 0 otherwise).
    const std::string normals = normals_read(body) ? n(c.normals) + " normals (vn)"
                                                   : std::string("normals (vn) not read");
    std::string t = "per-corner data: " + n(c.texcoords) + " texture coordinates (vt), " + normals + ", " +
                    n(c.colored_vertices) + " coloured vertices, smoothing groups " +
                    (c.smoothing_groups ? "yes" : "no") + "\n";
    t += "  texture coordinates: ";
    t += textured(body.body())
             ? "used" + (c.corners_without_uv > 0 ? " (" + n(c.corners_without_uv) + " corners without one, at 0,0)"
                                                  : std::string())
         : !body.body().uvs.empty() ? std::string("every corner names one, no material has a texture")
                                    : std::string("not used");
    t += "; normals: ";
    t += c.normals_used
             ? "the file's" + (c.corners_without_normal > 0 ? " (" + n(c.corners_without_normal) + " corners computed)"
                                                            : std::string())
             : std::string("computed from the faces (--normals file reads the file's)");
    t += "\n  vertices: " + n(c.vertices_before) + " before the split, " + n(c.vertices_after) +
         " after (one for each position, vt, normal and material its corners meet; positions no face uses dropped)\n";
    return t;
}

std::string libraries_text(const LoadedBody& body) {
    const std::span<const MaterialLibrary> libraries = body.libraries();
    if (libraries.empty()) return "";
    std::string t = "material libraries: " + std::to_string(libraries.size()) + "\n";
    for (std::size_t k = 0; k < libraries.size(); ++k) {
        t += "  " + body.library_paths()[k] + (libraries[k].found ? "\n" : ": missing\n");
    }
    return t;
}

std::string surface_text(const LoadedBody& body) {
    std::string t = corners_text(body) + libraries_text(body);
    const std::size_t materials = body.body().materials.size();
    if (materials > 0) {
        t += "materials: " + std::to_string(materials) + "\n";
        for (std::size_t k = 0; k < materials; ++k) t += material_line(body, k);
    }
    const std::vector<TextureCheck> textures = check_textures(body);
    if (!textures.empty()) {
        t += "textures: " + std::to_string(textures.size()) + "\n";
        for (std::size_t k = 0; k < textures.size(); ++k) t += texture_line(textures[k], k);
    }
    if (!body.notes().empty()) {
        t += "read and not used: " + std::to_string(body.notes().size()) + "\n";
        for (const std::string& note : body.notes()) t += "  " + note + "\n";
    }
    return t;
}

Json corners_json(const LoadedBody& body) {
    const CornerReport& c = body.report().corners;
    return {{"texcoords", c.texcoords},
            {"normals", normals_read(body) ? Json(c.normals) : Json(nullptr)},  // null: not read (--normals computed)
            {"colored_vertices", c.colored_vertices},
            {"colors_clamped", c.colors_clamped},
            {"smoothing_groups", c.smoothing_groups},
            {"uvs", !body.body().uvs.empty()},
            {"textured", textured(body.body())},
            {"normals_used", c.normals_used},
            {"corners_without_uv", c.corners_without_uv},
            {"corners_without_normal", c.corners_without_normal},
            {"vertices_before_split", c.vertices_before},
            {"vertices_after_split", c.vertices_after}};
}

Json libraries_json(const LoadedBody& body) {
    Json list = Json::array();
    const std::span<const MaterialLibrary> libraries = body.libraries();
    for (std::size_t k = 0; k < libraries.size(); ++k) {
        list.push_back({{"name", std::string(libraries[k].name)},
                        {"path", body.library_paths()[k]},
                        {"found", libraries[k].found}});
    }
    return list;
}

Json materials_json(const LoadedBody& body) {
    Json list = Json::array();
    for (std::size_t k = 0; k < body.body().materials.size(); ++k) {
        const Material& m = body.body().materials[k];
        const MaterialInfo& info = body.report().materials[k];
        const bool from_library = info.library != kFromObj;
        list.push_back({{"name", from_library ? Json(std::string(info.name)) : Json(nullptr)},
                        {"library", from_library ? Json(body.library_paths()[info.library]) : Json(nullptr)},
                        {"line", from_library ? Json(info.line) : Json(nullptr)},
                        {"faces", info.faces},
                        {"ka", channels_json(m.ambient_k)},
                        {"kd", channels_json(m.diffuse_k)},
                        {"ks", m.own_specular ? channels_json(m.specular_k) : Json(nullptr)},
                        {"ns", m.own_specular ? Json(m.shininess) : Json(nullptr)},
                        {"texture", m.texture == kNoTexture ? Json(nullptr) : Json(m.texture)},
                        {"clamped", info.clamped}});
    }
    return list;
}

Json textures_json(const LoadedBody& body) {
    Json list = Json::array();
    for (const TextureCheck& c : check_textures(body)) {
        list.push_back({{"path", c.path},
                        {"named_at", c.named_at},
                        {"file", texture_state(c)},
                        {"problem", c.readable() ? Json(nullptr) : Json(c.problem)},
                        {"width", c.readable() ? Json(c.width) : Json(nullptr)},
                        {"height", c.readable() ? Json(c.height) : Json(nullptr)},
                        {"sampling", sampling_name(Sampling::nearest)},
                        {"wrap", wrap_name(c.wrap)},
                        {"transparent", c.transparent}});
    }
    return list;
}

// What is read and not used, counted (LoadedBody::notes says each in words, "notes").
Json unused_json(const LoadedBody& body) {
    const BodyReport& r = body.report();
    const CornerReport& c = r.corners;
    const ObjExtras& e = r.extras;
    std::uint32_t clamped = 0;
    for (const MaterialInfo& info : r.materials) clamped += info.clamped;
    Json statements = Json::array();
    for (int k = 0; k < kMtlKeywords; ++k) {
        if ((r.material_libraries.ignored >> k & 1u) != 0)
            statements.push_back(mtl_keyword_name(static_cast<MtlKeyword>(k)));
    }
    Json missing = Json::array();
    for (std::size_t k = 0; k < body.libraries().size(); ++k) {
        if (!body.libraries()[k].found) missing.push_back(body.library_paths()[k]);
    }
    Json notes = Json::array();
    for (const std::string& note : body.notes()) notes.push_back(note);
    return {{"texcoords", textured(body.body()) ? 0 : c.texcoords},
            {"normals", normals_read(body) ? Json(0) : Json(nullptr)},  // read only where used; null: not read
            {"corners_without_uv", textured(body.body()) ? c.corners_without_uv : 0},
            {"corners_without_normal", c.normals_used ? c.corners_without_normal : 0},
            {"colors_clamped", c.colors_clamped},
            {"usemtl_unresolved", e.usemtl_unresolved},
            {"line_elements", e.line_elements},
            {"freeform", e.freeform},
            {"unknown_lines", e.other},
            {"first_unknown_line", e.first_other_line},
            {"extra_numbers", e.extra_numbers},
            {"unchecked_polygons", r.polygons.unchecked},
            {"material_statements", statements},
            {"material_statement_lines", r.material_libraries.ignored_lines},
            {"material_unknown_lines", r.material_libraries.unknown_lines},
            {"material_values_clamped", clamped},
            {"missing_libraries", missing},
            {"notes", notes}};
}

}  // namespace

std::string info_text(const LoadedBody& body, const std::string& source, std::size_t listed_parts) {
    const WindingReport& r = body.winding();
    const std::span<const WindingPart> parts = body.parts();
    const Box<std::int64_t, kQ32> b = bounding_box_of(body.raw_positions());
    std::string t = "model: " + source + "\n";
    t += "vertices: " + std::to_string(body.vertex_count()) + weld_text(body.weld()) +
         "\ntriangles: " + n(r.triangles) + "\n";
    t += polygon_text(body.polygons());
    const std::int64_t shift = body.report().decimal_shift;
    const auto d = [shift](std::int64_t raw) { return file_decimal(raw, shift); };
    t += "bounds: x " + d(b.min.x) + " .. " + d(b.max.x) + ", y " + d(b.min.y) + " .. " + d(b.max.y) + ", z " +
         d(b.min.z) + " .. " + d(b.max.z) + "\n";
    t += "degenerate faces: " + n(r.repeated_index_faces) + " repeated index, " + n(r.zero_area_faces) + " zero area\n";
    t += "edges: " + n(r.boundary_edges) + " boundary, " + n(r.nonmanifold_edges) + " non-manifold, " +
         n(r.inconsistent_edges) + " inconsistent\n";
    t += "parts: " + n(r.parts) + " (" + n(r.closed_parts) + " closed, " + n(r.parts - r.closed_parts) + " open), " +
         n(r.inward_parts) + " inward, " + n(r.mixed_parts) + " mixed, " + n(r.nonorientable_parts) +
         " non-orientable\n";
    t += "repair: " + n(r.flipped_faces) + " faces turned over (" + n(r.inward_parts) +
         " inward parts turned outward, " + n(r.mixed_parts) + " mixed parts made consistent, " +
         n(r.nonorientable_parts) + " non-orientable parts left)\n";
    std::string headings[std::size(kPartColumns)];
    for (std::size_t i = 0; i < std::size(kPartColumns); ++i) headings[i] = kPartColumns[i].heading;
    t += table_row(headings);
    for (std::size_t i = 0; i < std::min(listed_parts, parts.size()); ++i) {
        const WindingPart& p = parts[i];
        t += table_row({std::to_string(i), n(p.first_face), n(p.faces), p.closed ? "yes" : "no", part_winding_text(p),
                        n(p.boundary_edges), n(p.nonmanifold_edges), n(p.zero_area_faces), n(p.flipped_faces)});
    }
    if (parts.size() > listed_parts)
        t += "... " + std::to_string(parts.size() - listed_parts) + " more parts (--json lists every part)\n";
    return t + surface_text(body);
}

std::string info_json(const LoadedBody& body, const std::string& source) {
    const WindingReport& r = body.winding();
    const Box<std::int64_t, kQ32> b = bounding_box_of(body.raw_positions());
    Json j;
    j["model"] = source;
    j["vertices"] = body.vertex_count();
    j["triangles"] = r.triangles;
    const std::int64_t shift = body.report().decimal_shift;
    j["bounds"] = {{"min", decimal_array(b.min, shift)}, {"max", decimal_array(b.max, shift)}};
    j["degenerate"] = {{"repeated_index", r.repeated_index_faces}, {"zero_area", r.zero_area_faces}};
    j["edges"] = {
        {"boundary", r.boundary_edges}, {"nonmanifold", r.nonmanifold_edges}, {"inconsistent", r.inconsistent_edges}};
    j["parts"] = {{"count", r.parts},         {"closed", r.closed_parts}, {"open", r.parts - r.closed_parts},
                  {"inward", r.inward_parts}, {"mixed", r.mixed_parts},   {"nonorientable", r.nonorientable_parts}};
    j["repair"] = {{"flipped_faces", r.flipped_faces},
                   {"inward_parts_turned", r.inward_parts},
                   {"mixed_parts_made_consistent", r.mixed_parts}};
    const PolygonReport& polygons = body.polygons();
    j["polygons"] = {{"count", polygons.polygons},
                     {"concave", polygons.concave},
                     {"non_simple", polygons.non_simple},
                     {"flat", polygons.flat},
                     {"unchecked", polygons.unchecked}};
    const WeldReport& weld = body.weld();
    j["weld"] = {{"welded", weld.welded},
                 {"unshared", weld.unshared},
                 {"vertices_before", weld.vertices_before},
                 {"vertices_after", weld.vertices_after}};
    Json& part_list = j["part_list"] = Json::array();
    for (const WindingPart& p : body.parts()) {
        part_list.push_back({{"first_face", p.first_face},
                             {"faces", p.faces},
                             {"closed", p.closed},
                             {"orientable", p.orientable},
                             {"volume", volume_json(p.volume)},
                             {"winding", part_winding_text(p)},
                             {"boundary_edges", p.boundary_edges},
                             {"nonmanifold_edges", p.nonmanifold_edges},
                             {"inconsistent_edges", p.inconsistent_edges},
                             {"zero_area_faces", p.zero_area_faces},
                             {"disagreeing_faces", p.disagreeing_faces},
                             {"flipped_faces", p.flipped_faces}});
    }
    j["corners"] = corners_json(body);
    j["material_libraries"] = libraries_json(body);
    j["materials"] = materials_json(body);
    j["textures"] = textures_json(body);
    j["unused"] = unused_json(body);
    return dump_json(j);
}

int run_info(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    InfoOptions options;
    if (auto r = parse_info_options(args, options); !r) return usage_error(err, "fxr info", r.error());
    std::string source;
    LoadedBody body;  // repaired, open parts two-sided (the defaults): info reports what repair changes
    const BodyOptions& body_options = options.body;
    TextureOptions textures;
    textures.decode = false;  // info checks each texture file itself: a missing one is reported, not fatal
    if (auto r = load_model(options.model_path, body_options, body, source, textures); !r) {
        err << "fxr info: " << r.error() << "\n";
        return 1;
    }
    constexpr std::size_t kListedParts = 20;
    out << (options.json ? info_json(body, source) + "\n" : info_text(body, source, kListedParts));
    if (!out.flush()) {
        err << "fxr info: cannot write to standard output\n";
        return 1;
    }
    return 0;
}

}  // namespace fxr::host
