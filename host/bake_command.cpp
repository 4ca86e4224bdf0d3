#include "bake_command.hpp"

#include <algorithm>
#include <ostream>
#include <vector>

#include "command_line.hpp"
#include "file_io.hpp"
#include "loaded_body.hpp"
#include "scene_options.hpp"

namespace fxr::host {

namespace {

constexpr OptionSpec kBakeOptions[] = {
    {"--output", "FILE", "header to write", "-o"},
    {"--name", "IDENT", "namespace name (default: the model's file name, made an identifier)"},
    {"--winding", "POLICY", "as fxr render (default repair)"},
    {"--open", "POLICY", "as fxr render (default two-sided)"},
    {"--weld", "", "as fxr render (default: weld when no face shares a vertex)"},
    {"--no-weld", "", "as fxr render"},
};

} // namespace

std::string bake_usage() {
    return "usage: fxr bake [MODEL.obj] -o BODY.hpp [--name IDENT] [--winding repair|trust] [--open two-sided|one-sided] [--weld|--no-weld]\n"
           "Writes MODEL.obj (default: the built-in cow), prepared as fxr render draws it (placed in [-1,1],\n"
           "wound, with its normals, two-sided flags and shared edges), as a C++ header of constexpr arrays\n"
           "and an fxr::Body in namespace fxr::baked::IDENT, for firmware.\n" +
           option_help(kBakeOptions);
}

namespace {

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

} // namespace

bool is_identifier(std::string_view name) {
    if (name.empty() || !is_letter(name[0])) return false;
    for (const char c : name) {
        if (!is_letter(c) && !is_digit(c)) return false;
    }
    return true;
}

std::string identifier_from_path(std::string_view path) {
    const std::size_t slash = path.find_last_of('/');
    std::string_view stem = slash == std::string_view::npos ? path : path.substr(slash + 1);
    stem = stem.substr(0, stem.find('.'));
    std::string name;
    for (const char c : stem) name += is_letter(c) || is_digit(c) ? c : '_';
    if (name.empty() || is_digit(name[0])) name.insert(0, "_");
    return name;
}

std::optional<std::string> parse_bake_options(std::span<const std::string_view> args, BakeOptions& options) {
    std::vector<Argument> arguments;
    if (auto problem = read_arguments(args, {kBakeOptions}, arguments)) return problem;
    for (const Argument& a : arguments) {
        if (a.option == nullptr) {
            if (options.model_path) return "more than one model given: " + std::string(a.value);
            options.model_path = std::string(a.value);
        } else if (a.is("--name")) {
            if (!is_identifier(a.value)) return a.bad_value() + " (a C++ identifier: letters, digits, _)";
            options.name = std::string(a.value);
        } else if (a.is("--winding")) {
            if (a.value != kWindingNames[0] && a.value != kWindingNames[1]) return a.bad_value() + " (repair or trust)";
            options.body.winding = a.value == kWindingNames[0] ? Winding::repair : Winding::trust;
        } else if (a.is("--open")) {
            if (a.value != kOpenNames[0] && a.value != kOpenNames[1]) return a.bad_value() + " (two-sided or one-sided)";
            options.body.open = a.value == kOpenNames[0] ? OpenParts::two_sided : OpenParts::one_sided;
        } else if (a.is("--weld") || a.is("--no-weld")) {
            options.body.weld = a.is("--weld") ? Weld::always : Weld::never;
        } else {
            if (a.value.empty()) return a.bad_value() + " (a file name)";
            options.output = std::string(a.value);
        }
    }
    if (options.output.empty()) return "no output given (-o BODY.hpp)";
    if (options.name.empty()) options.name = options.model_path ? identifier_from_path(*options.model_path) : "cow";
    return std::nullopt;
}

namespace {

template <typename T, int F>
void append_vec3(std::string& text, const Vec3<T, F>& v) {
    text += '{' + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + "},";
}

void append_triangle(std::string& text, const Triangle& t) {
    text += '{' + std::to_string(t.a) + ", " + std::to_string(t.b) + ", " + std::to_string(t.c) + "},";
}

// "inline constexpr TYPE NAME[COUNT] = {...};" with a few elements per line.
template <typename T, typename Append>
void append_array(std::string& text, std::string_view type, std::string_view name, std::string_view count,
                  std::span<const T> items, Append append) {
    constexpr std::size_t kPerLine = 4;
    text += "inline constexpr " + std::string(type) + ' ' + std::string(name) + '[' + std::string(count) + "] = {";
    for (std::size_t i = 0; i < items.size(); ++i) {
        text += i % kPerLine == 0 ? "\n    " : " ";
        append(text, items[i]);
    }
    text += "\n};\n\n";
}

} // namespace

std::string baked_header(const Body& body, std::string_view name, std::string_view source) {
    const bool two_sided = std::any_of(body.two_sided.begin(), body.two_sided.end(), [](std::uint8_t f) { return f != 0; });
    const bool neighbours = !body.neighbours.empty();
    const std::size_t bytes = body.positions.size() * (sizeof(Vec3q16) + sizeof(Vec3q14)) +
                              body.triangles.size() * (sizeof(Triangle) + sizeof(Vec3q14) + (two_sided ? 1 : 0) +
                                                       (neighbours ? 3 * sizeof(std::uint32_t) : 0));
    std::string text = "// Generated by `fxr bake` from " + std::string(source) +
                       "; do not edit.\n"
                       "// The body placed in [-1,1] (6.2) with its normals (4.9, 6.4), ready for fxr::render():\n"
                       "//   positions       Q16.16 (int32), one per vertex, within [-65536, 65536]\n"
                       "//   triangles       0-based vertex indices, counter-clockwise seen from outside\n"
                       "//   face_normals    Q1.14 (int16) unit normals, one per triangle\n"
                       "//   vertex_normals  Q1.14 (int16) unit normals, one per vertex\n" +
                       std::string(two_sided ? "//   two_sided       1 where a face of an open part is drawn from behind too\n" : "") +
                       std::string(neighbours ? "//   neighbours      the face across each edge, three per triangle\n" : "") +
                       "//   bounds          a sphere about the positions' box: centre Q16.16, radius Q16.16\n" +
                       "// " + std::to_string(body.positions.size()) + " vertices, " +
                       std::to_string(body.triangles.size()) + " triangles, " + std::to_string(bytes) +
                       " bytes of constant data.\n"
                       "#pragma once\n\n#include <cstddef>\n#include <cstdint>\n\n#include <fxr/body.hpp>\n\n"
                       "namespace fxr::baked::" + std::string(name) + " {\n\n"
                       "inline constexpr std::size_t vertex_count = " + std::to_string(body.positions.size()) + ";\n"
                       "inline constexpr std::size_t triangle_count = " + std::to_string(body.triangles.size()) + ";\n\n";
    append_array(text, "Vec3q16", "positions", "vertex_count", body.positions, append_vec3<std::int32_t, kQ16>);
    append_array(text, "Triangle", "triangles", "triangle_count", body.triangles, append_triangle);
    append_array(text, "Vec3q14", "face_normals", "triangle_count", body.face_normals, append_vec3<std::int16_t, kQ14>);
    append_array(text, "Vec3q14", "vertex_normals", "vertex_count", body.vertex_normals, append_vec3<std::int16_t, kQ14>);
    if (two_sided) {
        append_array(text, "std::uint8_t", "two_sided", "triangle_count", body.two_sided,
                     [](std::string& t, std::uint8_t f) { t += f != 0 ? "1," : "0,"; });
    }
    if (neighbours) {
        append_array(text, "std::uint32_t", "neighbours", "3 * triangle_count", body.neighbours,
                     [](std::string& t, std::uint32_t n) { t += std::to_string(n) + "u,"; });
    }
    const Bounds& b = body.bounds;
    text += std::string("inline constexpr Body body{positions, triangles, face_normals, vertex_normals, ") +
            (two_sided ? "two_sided" : "{}") + ", " + (neighbours ? "neighbours" : "{}") + ", {{" +
            std::to_string(b.centre.x) + ", " + std::to_string(b.centre.y) + ", " + std::to_string(b.centre.z) + "}, " +
            std::to_string(b.radius_q16) + "}};\n\n" +
            "} // namespace fxr::baked::" + std::string(name) + "\n";
    return text;
}

int run_bake(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    BakeOptions options;
    if (const auto problem = parse_bake_options(args, options)) return usage_error(err, "fxr bake", *problem);
    if (options.model_path) {
        if (auto over = overwrites_input(options.output, *options.model_path, "model")) {
            err << "fxr bake: " << *over << "\n";
            return 2;
        }
    }
    std::string source, error;
    LoadedBody body;  // the model prepared as fxr render draws it
    if (!load_model(options.model_path, options.body, body, source, error)) {
        err << "fxr bake: " << error << "\n";
        return 1;
    }
    if (body.body().triangles.empty()) {
        err << "fxr bake: " << source << ": no triangles to bake\n";
        return 1;
    }
    const std::string header = baked_header(body.body(), options.name, source);
    const std::vector<unsigned char> bytes(header.begin(), header.end());
    if (!write_file_atomic(options.output, bytes, error)) {
        err << "fxr bake: cannot write " << error << "\n";
        return 1;
    }
    out << "wrote " << options.output << ": " << source << ", " << body.body().positions.size() << " vertices, "
        << body.body().triangles.size() << " triangles as fxr::baked::" << options.name << "::body\n";
    if (!out.flush()) {
        err << "fxr bake: cannot write to standard output\n";
        return 1;
    }
    return 0;
}

} // namespace fxr::host
