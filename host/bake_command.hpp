// `fxr bake`: a body, parsed and prepared by the core on the host, written as a C++ header that a
// firmware compiles into flash, so that the board needs no OBJ text and no parsing: the placed
// positions (Q16.16), the triangles, the face and vertex normals (Q1.14), the two-sided flags of
// open parts and the shared edges as constexpr arrays, and an fxr::Body over them; for a body with
// a surface (surface.hpp) also its texture coordinates, vertex colours, face materials, materials
// and textures (RGB565 texels). No binary blob: the header is the whole interface. The body is
// exactly the one fxr render draws with the same --winding, --open, --normals, --crease,
// --textures, --sampling, --wrap and --texture (--texture-size aside, which resamples the textures).
#pragma once

#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fxr/body.hpp>

#include "loaded_body.hpp"
#include "result.hpp"

namespace fxr::host {

struct BakeOptions {
    std::optional<std::string> model_path;  // none: the built-in body
    std::string output;                     // the header to write (required)
    std::string name;                       // the namespace's name; empty: from the model's file name
    std::string name_note;                  // why the name from the file name was changed, if it was
    BodyOptions body{};                     // --winding, --open, --weld, --normals, --crease
    TextureOptions textures{};              // --textures on|off, --sampling, --wrap, --texture
    std::optional<int> texture_size{};      // --texture-size: each texture resampled to at most N a side
};

// Parses the arguments after `bake`; a failure's problem is the usage error.
Result<> parse_bake_options(std::span<const std::string_view> args, BakeOptions& options);

// Whether `name` can be a C++ namespace name: [A-Za-z_][A-Za-z0-9_]*.
bool is_identifier(std::string_view name);

// Whether `name` can be NAME in the header's `namespace fxr::baked::NAME`: a failure says why not (a
// C++ keyword, a name the header itself uses such as std or Body, a reserved identifier, a macro of
// the headers it includes).
Result<> check_namespace_name(std::string_view name);

// The default name for a model file: its stem, every character outside [A-Za-z0-9_] made '_' (a
// run of them one), a leading '_' before a digit and an 'm' before "_X"; and a '_' after a name
// check_namespace_name refuses ("fer/tsd00.obj" -> "tsd00", "my-body.obj" -> "my_body",
// "new.obj" -> "new_"). Always a usable name.
std::string identifier_from_path(std::string_view path);

// Words for the leading comment and the arrays' comments: where each material and texture came from.
struct BakeComments {
    std::vector<std::string> materials;  // one per Body::materials ("red, three_materials.mtl:2")
    std::vector<std::string> textures;   // one per Body::textures ("numbered_cube.png, 192x128")
};

// The header text: namespace fxr::baked::NAME with vertex_count, triangle_count, positions,
// triangles, face_normals, vertex_normals, two_sided (where a face is two-sided), neighbours (where
// the body has them), for a body with a surface uvs, colors, face_materials, materials and
// texels_K / textures (where it has them), body, and lit_channels_one_channel_scene (the scratch's
// channels: fxr::lit_channels of the body in a one-channel scene drawing its textures). The
// leading comment names `source` and states the flash and RAM sizes. The body must have at least
// one triangle (C++ has no empty arrays).
std::string baked_header(const Body& body, std::string_view name, std::string_view source,
                         const BakeComments& comments = {});

// The body as `fxr bake` writes it: `loaded` with the data no frame of it reads left out (texture
// coordinates where no face is textured, unless they are its only surface; textures where no face
// samples them, their materials then untextured) and, with `texture_size`, each texture resampled
// to at most that many texels a side (texture_image.hpp's downsampled) into `texels`, which the
// body's textures then view. Rendered, it gives the frames of `loaded` (texture_size aside).
struct BakedBody {
    BakedBody() = default;
    BakedBody(const BakedBody&) = delete;  // the body views the vectors below
    BakedBody& operator=(const BakedBody&) = delete;
    Body body{};
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<std::vector<std::uint16_t>> texels;
};
void bake_body(const Body& loaded, std::optional<int> texture_size, BakedBody& out);

// The whole command: exit status 0 on success, 1 on a runtime failure, 2 on bad usage.
int run_bake(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
std::string bake_usage();

}  // namespace fxr::host
