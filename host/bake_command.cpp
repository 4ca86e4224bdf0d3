#include "bake_command.hpp"

#include <algorithm>
#include <iterator>
#include <ostream>
#include <initializer_list>
#include <vector>

#include "command_line.hpp"
#include "file_io.hpp"
#include "loaded_body.hpp"
#include "options.hpp"
#include "scene_options.hpp"
#include "texture_image.hpp"
#include <fxr/render.hpp>

namespace fxr::host {

namespace {

constexpr OptionSpec kBakeOptions[] = {
    {"--output", "FILE", "header to write", "-o"},
    {"--name", "IDENT", "namespace name (default: the model's file name, made an identifier)"},
    {"--up-axis", "AXIS", "as fxr render: the model's own up, turned to +y (default y)"},
    {"--winding", "POLICY", "as fxr render (default repair)"},
    {"--open", "POLICY", "as fxr render (default two-sided)"},
    {"--weld", "", "as fxr render (default: weld when no face shares a vertex)"},
    {"--no-weld", "", "as fxr render"},
    {"--normals", "FROM", "as fxr render: computed | file (default computed)"},
    {"--crease", "DEG", "as fxr render"},
    {"--textures", "on|off",
     "on: the textures the materials name, as RGB565 arrays (default);\n"
     "off: none, no texture file read (the materials' colours)"},
    {"--texture", "FILE", "as fxr render: a texture on the body's own texture coordinates"},
    {"--sampling", "HOW", "as fxr render: nearest | bilinear, each texture's (default nearest)"},
    {"--wrap", "HOW", "as fxr render: repeat | clamp (default the MTL's -clamp, else repeat)"},
    {"--texture-size", "N",
     "resample each texture to at most N texels a side (1-4096; the aspect\n"
     "kept, a box filter): smaller flash, another frame"},
    {"--edges", "on|off",
     "on: Body::neighbours, 12 bytes a triangle, so that the wireframe draws an\n"
     "edge two faces share once (default); off: none, for a program without wire"},
};

}  // namespace

std::string bake_usage() {
    return "usage: fxr bake [MODEL.obj] -o BODY.hpp [--name IDENT] [--up-axis AXIS] [--winding repair|trust] [--open two-sided|one-sided]\n"
           "                [--weld|--no-weld]\n"
           "                [--normals computed|file] [--crease DEG] [--textures on|off] [--texture FILE]\n"
           "                [--sampling nearest|bilinear] [--wrap repeat|clamp] [--texture-size N]\n"
           "                [--edges on|off]\n"
           "Writes MODEL.obj (default: the built-in cow), prepared as fxr render draws it (placed in [-1,1],\n"
           "wound, with its normals, two-sided flags and shared edges; texture coordinates, vertex colours,\n"
           "materials and textures where it has them), as a C++ header of constexpr arrays and an fxr::Body\n"
           "in namespace fxr::baked::IDENT, for firmware. The header's comment states its flash and RAM.\n" +
           option_help(kBakeOptions);
}

namespace {

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

bool is_identifier(std::string_view name) {
    if (name.empty() || !is_letter(name[0])) return false;
    for (const char c : name) {
        if (!is_letter(c) && !is_digit(c)) return false;
    }
    return true;
}

namespace {

// C++20's keywords and alternative tokens, and GNU C++'s `typeof` (CMake's default -std=gnu++20).
constexpr std::string_view kKeywords[] = {
    "alignas",     "alignof",   "and",        "and_eq",    "asm",      "auto",         "bitand",
    "bitor",       "bool",      "break",      "case",      "catch",    "char",         "char8_t",
    "char16_t",    "char32_t",  "class",      "compl",     "concept",  "const",        "consteval",
    "constexpr",   "constinit", "const_cast", "continue",  "co_await", "co_return",    "co_yield",
    "decltype",    "default",   "delete",     "do",        "double",   "dynamic_cast", "else",
    "enum",        "explicit",  "export",     "extern",    "false",    "float",        "for",
    "friend",      "goto",      "if",         "inline",    "int",      "long",         "mutable",
    "namespace",   "new",       "noexcept",   "not",       "not_eq",   "nullptr",      "operator",
    "or",          "or_eq",     "private",    "protected", "public",   "register",     "reinterpret_cast",
    "requires",    "return",    "short",      "signed",    "sizeof",   "static",       "static_assert",
    "static_cast", "struct",    "switch",     "template",  "this",     "thread_local", "throw",
    "true",        "try",       "typedef",    "typeid",    "typename", "typeof",       "union",
    "unsigned",    "using",     "virtual",    "void",      "volatile", "wchar_t",      "while",
    "xor",         "xor_eq"};

// The names the header refers to unqualified inside its namespace, and the namespaces it names: a
// namespace fxr::baked::Body would hide fxr::Body from its own `Body body{...}`.
constexpr std::string_view kHeaderNames[] = {"std",      "fxr",      "baked",    "Body",      "Vec3q16",
                                             "Vec3q14",  "Triangle", "TexCoord", "Rgb888",    "Texture",
                                             "Material", "Sampling", "Wrap",     "kNoTexture"};

// Macros of the headers the baked header includes (<cstddef>, <cstdint>, fxr's FXR_*): the
// preprocessor would replace the name before the compiler sees the namespace. The <cstdint> ones:
// [U]INT{8,16,32,64,MAX,PTR,_LEAST8..64,_FAST8..64,}_{MAX,MIN,C}, {SIZE,PTRDIFF,SIG_ATOMIC,WCHAR,
// WINT}_{MAX,MIN}. (No std::regex: GCC 12 warns inside it under the sanitizers' -O1.)
bool is_included_macro(std::string_view name) {
    if (name == "NULL" || name == "offsetof" || name.starts_with("FXR_")) return true;
    const auto ends_in = [&](std::initializer_list<std::string_view> suffixes, std::string_view& stem) {
        for (const std::string_view suffix : suffixes) {
            if (name.size() > suffix.size() && name.ends_with(suffix)) {
                stem = name.substr(0, name.size() - suffix.size());
                return true;
            }
        }
        return false;
    };
    std::string_view stem;
    if (ends_in({"_MAX", "_MIN"}, stem)) {
        for (const std::string_view kind : {"SIZE", "PTRDIFF", "SIG_ATOMIC", "WCHAR", "WINT"}) {
            if (stem == kind) return true;
        }
    }
    if (!ends_in({"_MAX", "_MIN", "_C"}, stem)) return false;
    if (stem.starts_with("U")) stem.remove_prefix(1);
    if (!stem.starts_with("INT")) return false;
    stem.remove_prefix(3);
    for (const std::string_view width : {"", "8", "16", "32", "64", "MAX", "PTR", "_LEAST8", "_LEAST16", "_LEAST32",
                                         "_LEAST64", "_FAST8", "_FAST16", "_FAST32", "_FAST64"}) {
        if (stem == width) return true;
    }
    return false;
}

template <std::size_t N>
bool is_one_of(std::string_view name, const std::string_view (&names)[N]) {
    return std::find(std::begin(names), std::end(names), name) != std::end(names);
}

}  // namespace

Result<> check_namespace_name(std::string_view name) {
    if (!is_identifier(name)) return fail("not a C++ identifier: letters, digits, _, not a digit first");
    if (is_one_of(name, kKeywords)) return fail("a C++ keyword");
    if (is_one_of(name, kHeaderNames)) return fail("a name the header itself uses");
    if (name.find("__") != std::string_view::npos ||
        (name.size() > 1 && name[0] == '_' && name[1] >= 'A' && name[1] <= 'Z')) {
        return fail("reserved for the compiler (two underscores, or _ and a capital)");
    }
    if (is_included_macro(name)) return fail("a macro of the headers the header includes");
    return {};
}

namespace {

// identifier_from_path before its last step.
std::string stem_identifier(std::string_view path) {
    const std::size_t slash = path.find_last_of('/');
    std::string_view stem = slash == std::string_view::npos ? path : path.substr(slash + 1);
    stem = stem.substr(0, stem.find('.'));
    std::string name;
    for (const char c : stem) {
        const char kept = is_letter(c) || is_digit(c) ? c : '_';
        if (kept == '_' && !name.empty() && name.back() == '_') continue;  // "a__b" is reserved: "a_b"
        name += kept;
    }
    if (name.empty() || is_digit(name[0])) name.insert(0, "_");
    if (name.size() > 1 && name[0] == '_' && name[1] >= 'A' && name[1] <= 'Z') name.insert(0, "m");
    return name;
}

}  // namespace

std::string identifier_from_path(std::string_view path) {
    std::string name = stem_identifier(path);
    if (!check_namespace_name(name)) name += '_';  // "new" -> "new_", "std" -> "std_", "NULL" -> "NULL_"
    return name;
}

Result<> parse_bake_options(std::span<const std::string_view> args, BakeOptions& options) {
    std::vector<Argument> arguments;
    if (auto r = read_arguments(args, {kBakeOptions}, arguments); !r) return r;
    for (const Argument& a : arguments) {
        if (a.option == nullptr) {
            if (options.model_path) return fail("more than one model given: " + std::string(a.value));
            options.model_path = std::string(a.value);
        } else if (a.is("--name")) {
            if (auto r = check_namespace_name(a.value); !r) return fail(a.bad_value() + " (" + r.error() + ")");
            options.name = std::string(a.value);
        } else if (a.is("--winding")) {
            if (a.value != kWindingNames[0] && a.value != kWindingNames[1])
                return fail(a.bad_value() + " (repair or trust)");
            options.body.winding = a.value == kWindingNames[0] ? Winding::repair : Winding::trust;
        } else if (a.is("--open")) {
            if (a.value != kOpenNames[0] && a.value != kOpenNames[1])
                return fail(a.bad_value() + " (two-sided or one-sided)");
            options.body.open = a.value == kOpenNames[0] ? OpenParts::two_sided : OpenParts::one_sided;
        } else if (a.is("--weld") || a.is("--no-weld")) {
            options.body.weld = a.is("--weld") ? Weld::always : Weld::never;
        } else if (a.is("--textures")) {
            if (a.value != "on" && a.value != "off") return fail(a.bad_value() + " (on or off)");
            options.textures.load = a.value == "on";
        } else if (a.is("--edges")) {
            if (a.value != "on" && a.value != "off") return fail(a.bad_value() + " (on or off)");
            options.body.shared_edges = a.value == "on";
        } else if (a.is("--texture-size")) {
            const auto side = parse_count(a.value);
            if (!side || *side < 1 || *side > kMaxTextureSide) return fail(a.bad_value() + " (texels a side, 1-4096)");
            options.texture_size = *side;
        } else if (a.is("--normals") || a.is("--crease") || a.is("--texture") || a.is("--sampling") || a.is("--wrap") ||
                   a.is("--up-axis")) {
            SceneOptions scene;  // fxr render's parser and messages for the options the two share
            if (auto r = apply_scene_argument(a, scene); !r) return r;
            if (a.is("--normals")) options.body.normals = scene.body.normals;
            if (a.is("--crease")) options.body.crease = scene.body.crease;
            if (a.is("--up-axis")) options.body.up = scene.body.up;
            if (a.is("--texture")) options.textures.texture = scene.textures.texture;
            if (a.is("--sampling")) options.textures.sampling = scene.textures.sampling;
            if (a.is("--wrap")) options.textures.wrap = scene.textures.wrap;
        } else {
            if (a.value.empty()) return fail(a.bad_value() + " (a file name)");
            options.output = std::string(a.value);
        }
    }
    if (options.output.empty()) return fail("no output given (-o BODY.hpp)");
    if (options.name.empty() && options.model_path) {
        options.name = identifier_from_path(*options.model_path);
        const std::string stem = stem_identifier(*options.model_path);
        if (auto r = check_namespace_name(stem); !r) {
            options.name_note = "the name '" + stem + "' is " + r.error() + ": namespace fxr::baked::" + options.name +
                                " (--name sets another)";
        }
    }
    if (options.name.empty()) options.name = "cow";
    return {};
}

namespace {

// Text from outside (a path, a material's name) as it may stand in a // comment: a control
// character, which could end the comment and start code, as a C escape ("\n", "\x1b"), and a
// backslash doubled, since one at a line's end would continue the comment onto the next line.
std::string comment_text(std::string_view text) {
    constexpr char kHex[] = "0123456789abcdef";
    std::string escaped;
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '\\') {
            escaped += "\\\\";
        } else if (c == '\n') {
            escaped += "\\n";
        } else if (c == '\r') {
            escaped += "\\r";
        } else if (c == '\t') {
            escaped += "\\t";
        } else if (byte < 0x20 || byte == 0x7f) {
            escaped += "\\x";
            escaped += kHex[byte >> 4];
            escaped += kHex[byte & 0xF];
        } else {
            escaped += c;
        }
    }
    return escaped;
}

template <typename T, int F>
void append_vec3(std::string& text, const Vec3<T, F>& v) {
    text += '{' + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + "},";
}

void append_triangle(std::string& text, const Triangle& t) {
    text += '{' + std::to_string(t.a) + ", " + std::to_string(t.b) + ", " + std::to_string(t.c) + "},";
}

void append_uv(std::string& text, const TexCoord& t) {
    text += "{{" + std::to_string(t.u.raw) + "}, {" + std::to_string(t.v.raw) + "}},";
}

void append_color(std::string& text, const Rgb888& c) {
    text += '{' + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + "},";
}

void append_texel(std::string& text, std::uint16_t texel) {
    constexpr char kHex[] = "0123456789abcdef";
    text += "0x";
    for (int shift = 12; shift >= 0; shift -= 4) text += kHex[texel >> shift & 0xF];
    text += ',';
}

// "inline constexpr TYPE NAME[COUNT] = {...};" with `per_line` elements a line.
template <typename T, typename Append>
void append_array(std::string& text, std::string_view type, std::string_view name, std::string_view count,
                  std::span<const T> items, Append append, std::size_t per_line = 4) {
    text += "inline constexpr " + std::string(type) + ' ' + std::string(name) + '[' + std::string(count) + "] = {";
    for (std::size_t i = 0; i < items.size(); ++i) {
        text += i % per_line == 0 ? "\n    " : " ";
        append(text, items[i]);
    }
    text += "\n};\n\n";
}

std::string channel_k(const ChannelK& k) {
    return "{{{" + std::to_string(k[0].raw) + "}, {" + std::to_string(k[1].raw) + "}, {" + std::to_string(k[2].raw) +
           "}}}";
}

// One fxr::Material literal, its fields named (Q1.15 per channel: 32768 is 1).
std::string material_literal(const Material& m) {
    return "{.ambient_k = " + channel_k(m.ambient_k) + ", .diffuse_k = " + channel_k(m.diffuse_k) +
           ",\n     .specular_k = " + channel_k(m.specular_k) + ", .shininess = " + std::to_string(m.shininess) +
           ", .own_specular = " + (m.own_specular ? "true" : "false") +
           ", .texture = " + (m.texture == kNoTexture ? std::string("kNoTexture") : std::to_string(m.texture)) + "}";
}

std::string texture_literal(const Texture& t, std::size_t k) {
    return "{.texels = texels_" + std::to_string(k) + ", .width = " + std::to_string(t.width) +
           ", .height = " + std::to_string(t.height) +
           ", .sampling = Sampling::" + (t.sampling == Sampling::bilinear ? "bilinear" : "nearest") +
           ", .wrap = Wrap::" + (t.wrap == Wrap::clamp ? "clamp" : "repeat") + "}";
}

// The bytes of the constant arrays (flash), texels among them.
struct BakedBytes {
    std::size_t constant = 0;
    std::size_t texels = 0;
};
BakedBytes baked_bytes(const Body& body, bool two_sided, bool neighbours) {
    BakedBytes b;
    for (const Texture& t : body.textures) b.texels += t.texels.size() * sizeof(std::uint16_t);
    b.constant = body.positions.size() * (sizeof(Vec3q16) + sizeof(Vec3q14)) +
                 body.triangles.size() * (sizeof(Triangle) + sizeof(Vec3q14) + (two_sided ? 1 : 0) +
                                          (neighbours ? 3 * sizeof(std::uint32_t) : 0)) +
                 body.uvs.size() * sizeof(TexCoord) + body.colors.size() * sizeof(Rgb888) + body.face_materials.size() +
                 body.materials.size() * sizeof(Material) + body.holes.size() * sizeof(HoleRef) +
                 body.hole_vertices.size() * sizeof(std::uint32_t) + b.texels;
    return b;
}

// FrameScratchArrays<vertices, triangles, channels == 3>'s bytes: the screen vertices, the
// intensities, the drawn-face bits.
std::size_t scratch_bytes(std::size_t vertices, std::size_t triangles, int channels) {
    const std::size_t before_words = vertices * sizeof(ScreenVertex) +
                                     intensity_entries(vertices, channels == kChannels) * sizeof(std::uint16_t);
    constexpr std::size_t kWord = alignof(std::uint32_t);
    return (before_words + kWord - 1) / kWord * kWord + drawn_face_words(triangles) * sizeof(std::uint32_t);
}

std::string surface_legend(const Body& body) {
    std::string t;
    if (!body.uvs.empty())
        t += "//   uvs             texture coordinates u, v, Q16.16, one per vertex (v = 0: the image's bottom)\n";
    if (!body.colors.empty()) t += "//   colors          vertex colours, RGB888, one per vertex\n";
    if (!body.face_materials.empty()) t += "//   face_materials  each triangle's material, an index into materials\n";
    if (!body.materials.empty()) {
        t += "//   materials       Ka, Kd, Ks Q1.15 per channel (32768 = 1), Ns, Ks/Ns given (own_specular), the\n"
             "//                   texture (an index into textures, or kNoTexture)\n";
    }
    if (!body.textures.empty()) {
        t += "//   texels_K        texture K's texels, RGB565, row-major, row 0 the image's top\n"
             "//   textures        each texture's texels, size, sampling and wrap\n";
    }
    return t;
}

// The leading comment's sizes: flash (the arrays), RAM (the scratch a frame needs) and how to size it.
std::string sizes_comment(const Body& body, const BakedBytes& bytes, int channels) {
    const std::size_t v = body.positions.size(), t = body.triangles.size();
    std::string text =
        "// " + std::to_string(v) + " vertices, " + std::to_string(t) + " triangles, " +
        std::to_string(bytes.constant) + " bytes of constant data" +
        (bytes.texels > 0 ? " (flash; " + std::to_string(bytes.texels) + " of them texels)" : std::string(" (flash)")) +
        ".\n";
    text +=
        "// RAM a frame: the scratch (FrameScratchArrays, sized as lit_channels_one_channel_scene below says),\n// " +
        std::to_string(scratch_bytes(v, t, channels)) +
        " bytes (16 a vertex, 2 a vertex and lit channel, 4 per 32 triangles" +
        (channels == 1 ? "; " + std::to_string(scratch_bytes(v, t, kChannels)) + " in an RGB scene" : std::string()) +
        "),\n// and the target's pixels and depth (RGB565: 4 bytes a pixel; render_bands: a band's rows).\n";
    return text;
}

std::string channels_comment(const Body& body) {
    const bool plain = !has_surface(body);
    return std::string(
               "// The channels Gouraud's scratch holds for this body in a one-channel scene (Lighting::rgb false)\n") +
           (plain
                ? "// (a body of one colour: 1):\n"
                : "// drawing its textures (Texturing::use lit or unlit): fxr::lit_channels(body, scene), 3 where a\n"
                  "// material's colour or a vertex colour tints the body, 1 where every material is grey and textured:\n") +
           "//   static fxr::FrameScratchArrays<vertex_count, triangle_count, lit_channels_one_channel_scene == 3> scratch;\n"
           "// An RGB scene" +
           (plain ? "" : ", or Texturing::use off,") + " lights three channels: FrameScratchArrays<..., true>.\n";
}

void append_surface_arrays(std::string& text, const Body& body, const BakeComments& comments) {
    if (!body.uvs.empty()) append_array(text, "TexCoord", "uvs", "vertex_count", body.uvs, append_uv);
    if (!body.colors.empty()) append_array(text, "Rgb888", "colors", "vertex_count", body.colors, append_color, 6);
    if (!body.face_materials.empty()) {
        append_array(
            text, "std::uint8_t", "face_materials", "triangle_count", body.face_materials,
            [](std::string& t, std::uint8_t m) { t += std::to_string(m) + ","; }, 16);
    }
    for (std::size_t k = 0; k < body.textures.size(); ++k) {
        const Texture& t = body.textures[k];
        if (k < comments.textures.size()) text += "// " + comment_text(comments.textures[k]) + "\n";
        append_array(text, "std::uint16_t", "texels_" + std::to_string(k),
                     std::to_string(t.width) + " * " + std::to_string(t.height), t.texels, append_texel, 12);
    }
    if (!body.textures.empty()) {
        text += "inline constexpr Texture textures[texture_count] = {\n";
        for (std::size_t k = 0; k < body.textures.size(); ++k)
            text += "    " + texture_literal(body.textures[k], k) + ",\n";
        text += "};\n\n";
    }
    if (!body.materials.empty()) {
        text += "inline constexpr Material materials[material_count] = {\n";
        for (std::size_t k = 0; k < body.materials.size(); ++k) {
            if (k < comments.materials.size())
                text += "    // " + std::to_string(k) + ": " + comment_text(comments.materials[k]) + "\n";
            text += "    " + material_literal(body.materials[k]) + ",\n";
        }
        text += "};\n\n";
    }
}

// The Body's initialiser: its spans in declaration order, {} for those the header leaves out.
std::string body_literal(const Body& body, bool two_sided, bool neighbours) {
    const Bounds& b = body.bounds;
    std::string text = std::string("inline constexpr Body body{positions, triangles, face_normals, vertex_normals, ") +
                       (two_sided ? "two_sided" : "{}") + ", " + (neighbours ? "neighbours" : "{}") + ", {{" +
                       std::to_string(b.centre.x) + ", " + std::to_string(b.centre.y) + ", " +
                       std::to_string(b.centre.z) + "}, " + std::to_string(b.radius_q16) + "}";
    if (has_surface(body) || !body.holes.empty()) {
        text += std::string(",\n                              ") + (body.uvs.empty() ? "{}" : "uvs") + ", " +
                (body.colors.empty() ? "{}" : "colors") + ", " +
                (body.face_materials.empty() ? "{}" : "face_materials") + ", " +
                (body.materials.empty() ? "{}" : "materials") + ", " + (body.textures.empty() ? "{}" : "textures");
    }
    if (!body.holes.empty()) text += ", holes, hole_vertices";
    return text + "};\n\n";
}

}  // namespace

void bake_body(const Body& loaded, std::optional<int> texture_size, BakedBody& out) {
    out.body = loaded;
    out.materials.clear();
    out.textures.clear();
    out.texels.clear();
    const bool some_texture = std::any_of(loaded.materials.begin(), loaded.materials.end(),
                                          [](const Material& m) { return m.texture != kNoTexture; });
    if (loaded.uvs.empty() || loaded.textures.empty() || !some_texture) {
        // No face samples a texture: none baked, the materials untextured, and the texture
        // coordinates left out (alone they are no surface: has_surface, body.hpp; the loader's
        // note says they are read and not used).
        out.body.textures = {};
        out.materials.assign(loaded.materials.begin(), loaded.materials.end());
        for (Material& m : out.materials) m.texture = kNoTexture;
        out.body.materials = out.materials;
        out.body.uvs = {};
        return;
    }
    if (!texture_size) return;
    for (const Texture& t : loaded.textures) {
        TextureImage image;
        image.width = t.width;
        image.height = t.height;
        image.texels.assign(t.texels.begin(), t.texels.end());
        TextureImage smaller = downsampled(image, *texture_size);
        out.textures.push_back({{}, smaller.width, smaller.height, t.sampling, t.wrap});
        out.texels.push_back(std::move(smaller.texels));
    }
    for (std::size_t k = 0; k < out.textures.size(); ++k) out.textures[k].texels = out.texels[k];
    out.body.textures = out.textures;
}

std::string baked_header(const Body& body, std::string_view name, std::string_view source,
                         const BakeComments& comments) {
    const bool two_sided =
        std::any_of(body.two_sided.begin(), body.two_sided.end(), [](std::uint8_t f) { return f != 0; });
    const bool neighbours = !body.neighbours.empty();
    const int channels = lit_channels(body, Scene{});
    std::string text =
        "// Generated by `fxr bake` from " + comment_text(source) +
        "; do not edit.\n"
        "// The body placed in [-1,1] (6.2) with its normals (4.9, 6.4), ready for fxr::render():\n"
        "//   positions       Q16.16 (int32), one per vertex, within [-65536, 65536]\n"
        "//   triangles       0-based vertex indices, counter-clockwise seen from outside\n"
        "//   face_normals    Q1.14 (int16) unit normals, one per triangle\n"
        "//   vertex_normals  Q1.14 (int16) unit normals, one per vertex\n" +
        std::string(two_sided ? "//   two_sided       1 where a face of an open part is drawn from behind too, 2 + p\n"
                                "//                   where only through the holes of part p (nearly closed)\n"
                              : "") +
        std::string(!body.holes.empty()
                        ? "//   holes           the corners round each hole of a nearly closed part: a\n"
                          "//                   range of hole_vertices (indices into positions), its part\n"
                        : "") +
        std::string(neighbours ? "//   neighbours      the face across each edge, three per triangle\n" : "") +
        "//   bounds          a sphere about the positions' box: centre Q16.16, radius Q16.16\n" +
        surface_legend(body) + sizes_comment(body, baked_bytes(body, two_sided, neighbours), channels) +
        "#pragma once\n\n#include <cstddef>\n#include <cstdint>\n\n#include <fxr/body.hpp>\n\n"
        "namespace fxr::baked::" +
        std::string(name) +
        " {\n\n"
        "inline constexpr std::size_t vertex_count = " +
        std::to_string(body.positions.size()) +
        ";\n"
        "inline constexpr std::size_t triangle_count = " +
        std::to_string(body.triangles.size()) + ";\n";
    if (!body.materials.empty())
        text += "inline constexpr std::size_t material_count = " + std::to_string(body.materials.size()) + ";\n";
    if (!body.textures.empty())
        text += "inline constexpr std::size_t texture_count = " + std::to_string(body.textures.size()) + ";\n";
    if (!body.holes.empty()) {
        text += "inline constexpr std::size_t hole_count = " + std::to_string(body.holes.size()) + ";\n";
        text += "inline constexpr std::size_t hole_corner_count = " + std::to_string(body.hole_vertices.size()) + ";\n";
    }
    text += "\n";
    append_array(text, "Vec3q16", "positions", "vertex_count", body.positions, append_vec3<std::int32_t, kQ16>);
    append_array(text, "Triangle", "triangles", "triangle_count", body.triangles, append_triangle);
    append_array(text, "Vec3q14", "face_normals", "triangle_count", body.face_normals, append_vec3<std::int16_t, kQ14>);
    append_array(text, "Vec3q14", "vertex_normals", "vertex_count", body.vertex_normals,
                 append_vec3<std::int16_t, kQ14>);
    if (two_sided) {
        append_array(text, "std::uint8_t", "two_sided", "triangle_count", body.two_sided,
                     [](std::string& t, std::uint8_t f) { t += std::to_string(f) + ","; });
    }
    if (!body.holes.empty()) {
        append_array(text, "HoleRef", "holes", "hole_count", body.holes, [](std::string& t, const HoleRef& h) {
            t += "{" + std::to_string(h.first) + "u, " + std::to_string(h.count) + "u, " + std::to_string(h.part) +
                 "u},";
        });
        append_array(text, "std::uint32_t", "hole_vertices", "hole_corner_count", body.hole_vertices,
                     [](std::string& t, std::uint32_t v) { t += std::to_string(v) + "u,"; });
    }
    if (neighbours) {
        append_array(text, "std::uint32_t", "neighbours", "3 * triangle_count", body.neighbours,
                     [](std::string& t, std::uint32_t n) { t += std::to_string(n) + "u,"; });
    }
    append_surface_arrays(text, body, comments);
    text += body_literal(body, two_sided, neighbours);
    text += channels_comment(body) +
            "inline constexpr int lit_channels_one_channel_scene = " + std::to_string(channels) + ";\n\n";
    return text + "} // namespace fxr::baked::" + std::string(name) + "\n";
}

namespace {

// "red, three_materials.mtl:2" for each material, "numbered_cube.png, 192x128 (from 192x128)" for
// each texture.
BakeComments bake_comments(const LoadedBody& loaded, const Body& baked) {
    BakeComments c;
    const std::span<const MaterialInfo> infos = loaded.report().materials;
    for (std::size_t k = 0; k < baked.materials.size(); ++k) {
        if (k >= infos.size()) {
            c.materials.emplace_back("--texture's material");
        } else if (infos[k].library == kFromObj) {
            c.materials.emplace_back("the default material (faces before any usemtl)");
        } else {
            c.materials.push_back(std::string(infos[k].name) + ", " + loaded.library_paths()[infos[k].library] + ":" +
                                  std::to_string(infos[k].line));
        }
    }
    for (std::size_t k = 0; k < baked.textures.size(); ++k) {
        const Texture& from = loaded.body().textures[k];
        const Texture& t = baked.textures[k];
        std::string line = (k < loaded.texture_paths().size() ? loaded.texture_paths()[k] : std::string("texture")) +
                           ", " + std::to_string(t.width) + "x" + std::to_string(t.height);
        if (t.width != from.width || t.height != from.height)
            line += " (resampled from " + std::to_string(from.width) + "x" + std::to_string(from.height) + ")";
        c.textures.push_back(std::move(line));
    }
    return c;
}

// ", 3 materials, 1 texture (24576 bytes of texels)" for the command's summary line.
std::string surface_summary(const Body& body) {
    std::string t;
    if (!body.materials.empty())
        t += ", " + std::to_string(body.materials.size()) + (body.materials.size() == 1 ? " material" : " materials");
    std::size_t texels = 0;
    for (const Texture& texture : body.textures) texels += texture.texels.size() * sizeof(std::uint16_t);
    if (!body.textures.empty()) {
        t += ", " + std::to_string(body.textures.size()) + (body.textures.size() == 1 ? " texture (" : " textures (") +
             std::to_string(texels) + " bytes of texels)";
    }
    if (!body.colors.empty()) t += ", vertex colours";
    return t;
}

}  // namespace

int run_bake(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    BakeOptions options;
    if (auto r = parse_bake_options(args, options); !r) return usage_error(err, "fxr bake", r.error());
    if (options.model_path) {
        if (auto r = check_not_input(options.output, *options.model_path, "model"); !r) {
            err << "fxr bake: " << r.error() << "\n";
            return 2;
        }
    }
    std::string source;
    LoadedBody body;  // the model prepared as fxr render draws it
    if (auto r = load_model(options.model_path, options.body, body, source, options.textures); !r) {
        err << "fxr bake: " << r.error() << "\n";
        return 1;
    }
    print_notes(err, "fxr bake", source, body);
    if (!options.name_note.empty()) err << "fxr bake: " << source << ": " << options.name_note << "\n";
    if (body.body().triangles.empty()) {
        err << "fxr bake: " << source << ": no triangles to bake\n";
        return 1;
    }
    BakedBody baked;
    bake_body(body.body(), options.texture_size, baked);
    const std::string header = baked_header(baked.body, options.name, source, bake_comments(body, baked.body));
    // The report before the rename: a run whose standard output fails leaves no header.
    const std::string report = "wrote " + options.output + ": " + source + ", " +
                               std::to_string(baked.body.positions.size()) + " vertices, " +
                               std::to_string(baked.body.triangles.size()) + " triangles" +
                               surface_summary(baked.body) + " as fxr::baked::" + options.name + "::body\n";
    const OutputFile file{options.output, {header.begin(), header.end()}};
    return write_files_reporting({&file, 1}, report, out, err, "fxr bake", "header") ? 0 : 1;
}

}  // namespace fxr::host
