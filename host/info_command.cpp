#include "info_command.hpp"

#include <algorithm>
#include <cstdlib>
#include <iterator>
#include <ostream>
#include <vector>

#include "command_line.hpp"
#include "json.hpp"
#include "options.hpp"  // q32_decimal
#include <fxr/fixed.hpp>

namespace fxr::host {

namespace {

constexpr OptionSpec kInfoOptions[] = {
    {"--weld", "", "weld vertices at equal positions always (default: when no face shares a vertex)"},
    {"--no-weld", "", "never weld: the vertices as the file gives them"},
    {"--json", "", "one line of JSON listing every part (the text lists the first 20)"},
};

} // namespace

std::string info_usage() {
    return "usage: fxr info [MODEL.obj] [--json]\n"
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
           "  welded: vertices at equal positions merged where no face shared a vertex (as from STL)\n" +
           option_help(kInfoOptions);
}

std::optional<std::string> parse_info_options(std::span<const std::string_view> args, InfoOptions& options) {
    std::vector<Argument> arguments;
    if (auto problem = read_arguments(args, {kInfoOptions}, arguments)) return problem;
    for (const Argument& a : arguments) {
        if (a.is("--json")) {
            options.json = true;
        } else if (a.is("--weld") || a.is("--no-weld")) {
            options.weld = a.is("--weld") ? Weld::always : Weld::never;
        } else if (options.model_path) {
            return "more than one model given: " + std::string(a.value);
        } else {
            options.model_path = std::string(a.value);
        }
    }
    return std::nullopt;
}

std::string part_winding_text(const WindingPart& part) {
    if (!part.orientable) return "non-orientable";
    std::string text = !part.closed                           ? "consistent"
                       : part.volume == VolumeSign::positive ? "outward"
                       : part.volume == VolumeSign::negative ? "inward"
                                                             : "zero";
    return part.disagreeing_faces != 0 ? text + ", mixed" : text;
}

namespace {

// A Q32.32 value as a JSON number: an integer when whole, else the double of its shortest decimal
// (q32_decimal), which the JSON writer prints as that decimal when it has at most 15 digits.
Json decimal_number(std::int64_t raw) {
    if ((raw & ((std::int64_t{1} << kQ32) - 1)) == 0) return raw >> kQ32;
    return std::strtod(q32_decimal(raw).c_str(), nullptr);
}

Json decimal_array(const Vec3q32& v) { return Json::array({decimal_number(v.x), decimal_number(v.y), decimal_number(v.z)}); }

std::string n(std::uint32_t v) { return std::to_string(v); }

// The columns of the part table: each value right-aligned to its heading's width, the winding left.
struct Column {
    const char* heading;
    bool left;
};
constexpr Column kPartColumns[] = {{"part", false},     {"first_face", false}, {"faces", false},
                                   {"closed", false},   {"winding          ", true}, {"boundary", false},
                                   {"non-manifold", false}, {"zero-area", false}, {"flipped", false}};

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
    return " (welded from " + n(w.vertices_before) + (w.unshared ? ": no face shared a vertex; --no-weld keeps them)" : ": --weld)");
}

std::string polygon_text(const PolygonReport& p) {
    if (p.polygons == 0) return "";
    return "polygons: " + n(p.polygons) + " of four or more corners: " + n(p.concave) + " concave (ear-clipped), " +
           n(p.non_simple) + " non-simple, " + n(p.flat) + " flat, " + n(p.unchecked) + " of over 64 corners (fan-split)\n";
}

} // namespace

std::string info_text(const LoadedBody& body, const std::string& source, std::size_t listed_parts) {
    const WindingReport& r = body.winding();
    const std::span<const WindingPart> parts = body.parts();
    const Box<std::int64_t, kQ32> b = bounding_box_of(body.raw_positions());
    std::string t = "model: " + source + "\n";
    t += "vertices: " + std::to_string(body.vertex_count()) + weld_text(body.weld()) + "\ntriangles: " + n(r.triangles) + "\n";
    t += polygon_text(body.polygons());
    t += "bounds: x " + q32_decimal(b.min.x) + " .. " + q32_decimal(b.max.x) + ", y " + q32_decimal(b.min.y) + " .. " +
         q32_decimal(b.max.y) + ", z " + q32_decimal(b.min.z) + " .. " + q32_decimal(b.max.z) + "\n";
    t += "degenerate faces: " + n(r.repeated_index_faces) + " repeated index, " + n(r.zero_area_faces) + " zero area\n";
    t += "edges: " + n(r.boundary_edges) + " boundary, " + n(r.nonmanifold_edges) + " non-manifold, " +
         n(r.inconsistent_edges) + " inconsistent\n";
    t += "parts: " + n(r.parts) + " (" + n(r.closed_parts) + " closed, " + n(r.parts - r.closed_parts) + " open), " +
         n(r.inward_parts) + " inward, " + n(r.mixed_parts) + " mixed, " + n(r.nonorientable_parts) +
         " non-orientable\n";
    t += "repair: " + n(r.flipped_faces) + " faces turned over (" + n(r.inward_parts) + " inward parts turned outward, " +
         n(r.mixed_parts) + " mixed parts made consistent, " + n(r.nonorientable_parts) + " non-orientable parts left)\n";
    std::string headings[std::size(kPartColumns)];
    for (std::size_t i = 0; i < std::size(kPartColumns); ++i) headings[i] = kPartColumns[i].heading;
    t += table_row(headings);
    for (std::size_t i = 0; i < std::min(listed_parts, parts.size()); ++i) {
        const WindingPart& p = parts[i];
        t += table_row({std::to_string(i), n(p.first_face), n(p.faces), p.closed ? "yes" : "no", part_winding_text(p),
                        n(p.boundary_edges), n(p.nonmanifold_edges), n(p.zero_area_faces), n(p.flipped_faces)});
    }
    if (parts.size() > listed_parts) t += "... " + std::to_string(parts.size() - listed_parts) + " more parts (--json lists every part)\n";
    return t;
}

std::string info_json(const LoadedBody& body, const std::string& source) {
    const WindingReport& r = body.winding();
    const Box<std::int64_t, kQ32> b = bounding_box_of(body.raw_positions());
    Json j;
    j["model"] = source;
    j["vertices"] = body.vertex_count();
    j["triangles"] = r.triangles;
    j["bounds"] = {{"min", decimal_array(b.min)}, {"max", decimal_array(b.max)}};
    j["degenerate"] = {{"repeated_index", r.repeated_index_faces}, {"zero_area", r.zero_area_faces}};
    j["edges"] = {{"boundary", r.boundary_edges}, {"nonmanifold", r.nonmanifold_edges}, {"inconsistent", r.inconsistent_edges}};
    j["parts"] = {{"count", r.parts},           {"closed", r.closed_parts},     {"open", r.parts - r.closed_parts},
                  {"inward", r.inward_parts},   {"mixed", r.mixed_parts},       {"nonorientable", r.nonorientable_parts}};
    j["repair"] = {{"flipped_faces", r.flipped_faces},
                   {"inward_parts_turned", r.inward_parts},
                   {"mixed_parts_made_consistent", r.mixed_parts}};
    const PolygonReport& polygons = body.polygons();
    j["polygons"] = {{"count", polygons.polygons}, {"concave", polygons.concave},    {"non_simple", polygons.non_simple},
                     {"flat", polygons.flat},      {"unchecked", polygons.unchecked}};
    const WeldReport& weld = body.weld();
    j["weld"] = {{"welded", weld.welded}, {"unshared", weld.unshared},
                 {"vertices_before", weld.vertices_before}, {"vertices_after", weld.vertices_after}};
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
    return dump_json(j);
}

int run_info(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    InfoOptions options;
    if (const auto problem = parse_info_options(args, options)) return usage_error(err, "fxr info", *problem);
    std::string source, error;
    LoadedBody body;  // repaired, open parts two-sided (the defaults): info reports what repair changes
    BodyOptions body_options;
    body_options.weld = options.weld;
    if (!load_model(options.model_path, body_options, body, source, error)) {
        err << "fxr info: " << error << "\n";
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

} // namespace fxr::host
