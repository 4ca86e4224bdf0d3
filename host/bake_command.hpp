// `fxr bake`: a body, parsed and prepared by the core on the host, written as a C++ header that a
// firmware compiles into flash, so that the board needs no OBJ text and no parsing: the placed
// positions (Q16.16), the triangles, the face and vertex normals (Q1.14), the two-sided flags of
// open parts and the shared edges as constexpr arrays, and an fxr::Body over them. No binary blob:
// the header is the whole interface. The body is exactly the one fxr render draws with the same
// --winding and --open.
#pragma once

#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <fxr/body.hpp>

namespace fxr::host {

struct BakeOptions {
    std::optional<std::string> model_path;  // none: the built-in body
    std::string output;                     // the header to write (required)
    std::string name;                       // C++ identifier; empty: from the model's file name
    BodyOptions body{};                     // --winding, --open
};

// Parses the arguments after `bake`. Returns an error message, or nothing on success.
std::optional<std::string> parse_bake_options(std::span<const std::string_view> args, BakeOptions& options);

// Whether `name` can be a C++ namespace name: [A-Za-z_][A-Za-z0-9_]*.
bool is_identifier(std::string_view name);

// The default name for a model file: its stem, every character outside [A-Za-z0-9_] made '_', and
// a leading '_' before a digit ("fer/tsd00.obj" -> "tsd00", "my-body.obj" -> "my_body").
std::string identifier_from_path(std::string_view path);

// The header text: namespace fxr::baked::NAME with vertex_count, triangle_count, positions,
// triangles, face_normals, vertex_normals, two_sided (where a face is two-sided), neighbours (where
// the body has them) and body. `source` goes into the leading comment. The body must have at least
// one triangle (C++ has no empty arrays).
std::string baked_header(const Body& body, std::string_view name, std::string_view source);

// The whole command: exit status 0 on success, 1 on a runtime failure, 2 on bad usage.
int run_bake(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
std::string bake_usage();

} // namespace fxr::host
