// A body read from OBJ text, owning the arena the core prepared it in (fxr::prepare_body), the
// material libraries its mtllib lines name and the textures they name (as RGB565 texels); and the
// model a program's options name: a file, or the built-in body.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fxr/body.hpp>
#include <fxr/surface.hpp>

#include "result.hpp"

namespace fxr::host {

// How a model's textures are loaded (the scene options --textures, --sampling, --wrap, --texture).
struct TextureOptions {
    bool load = true;                      // read the materials' texture files (off: their colours only)
    std::optional<Sampling> sampling{};    // every texture's, instead of nearest
    std::optional<Wrap> wrap{};            // every texture's, instead of the MTL's (-clamp on: clamp; else repeat)
    std::optional<std::string> texture{};  // a texture file for the body's vt of its own, over any material's
    std::optional<int> max_side{};         // each texture resampled to at most this many texels a side
                                           // (texture_image.hpp's downsampled: as fxr bake --texture-size)
    // Read the texture files into Body::textures. Off (fxr info, which checks each file itself): the
    // files are not read, Body::textures stays empty (the body is not for rendering), texture_paths()
    // names the files the materials name, and a material library that is not found is a note, not
    // an error. The notes are those of a load that read them.
    bool decode = true;
};

class LoadedBody {
public:
    LoadedBody() = default;
    LoadedBody(const LoadedBody&) = delete;  // the body's spans point into this object's storage
    LoadedBody& operator=(const LoadedBody&) = delete;
    LoadedBody(LoadedBody&&) = default;  // the storage moves with it: the spans stay valid
    LoadedBody& operator=(LoadedBody&&) = default;

    // Prepares the body of `text` with `options` in an arena of body_needs(text).arena_bytes, with
    // its material libraries read beside `source` (their textures beside each library). A failure's
    // problem is "SOURCE:LINE: message" (or "SOURCE: message" where no line applies; "SOURCE: out of
    // memory: ... needs N MB" when the arena cannot be allocated; for a library or texture
    // "LIBRARY:LINE: ..." of the line that names what failed).
    Result<> load(std::string_view text, const std::string& source, const BodyOptions& options = {},
                  const TextureOptions& textures = {});

    const Body& body() const { return body_; }
    // The bytes of the arena the body was prepared in (body_needs), which the body's spans view.
    std::size_t arena_bytes() const { return arena_bytes_; }
    // Keeps the body's arrays and drops the rest of the arena (the preparation's scratch and the
    // report's parts and raw positions, about three quarters of it: docs/errors.md): for a body
    // kept to render, as a scene keeps its bodies. Afterwards report().parts and raw_positions()
    // are empty and split_text() is; body(), the notes and the rest of the report stay.
    void keep_body_only();
    std::size_t vertex_count() const { return body_.positions.size(); }
    // The positions as the file gives them (Q32.32), for the float reference.
    std::span<const Vec3q32> raw_positions() const { return report_.raw_positions; }
    // The file's winding before repair, and what repair changed (or would change, under trust).
    const WindingReport& winding() const { return report_.winding; }
    std::span<const WindingPart> parts() const { return report_.parts; }
    // How the file's polygons were split, and what welding did.
    const PolygonReport& polygons() const { return report_.polygons; }
    const WeldReport& weld() const { return report_.weld; }
    // The whole preparation report: per-corner data, what the file holds that is not drawn, the
    // materials and their textures.
    const BodyReport& report() const { return report_; }
    // The libraries as they were given to the core (names as the mtllib lines write them), and
    // their paths (beside the model); the texture files loaded (Body::textures' order; with
    // TextureOptions::decode off, BodyReport::textures' order, not read), each with its path.
    std::span<const MaterialLibrary> libraries() const { return library_views_; }
    std::span<const std::string> library_paths() const { return library_paths_; }
    std::span<const std::string> texture_paths() const { return texture_paths_; }
    // Read and not used, or fallen back on: one line each ("spot.obj: 3,225 texture coordinates
    // (vt) not used: no material has a texture"), for the commands to print.
    std::span<const std::string> notes() const { return notes_; }
    // The OBJ text and the options it was prepared with, kept where per-corner data (texture
    // coordinates, materials, smoothing groups, a crease, file normals) may have split its positions
    // into several vertices each (prepare_body's split): the float reference prepares the text again
    // without them to find each vertex's position (reference/mesh.hpp). Empty text: not split, the
    // vertices are the positions.
    std::string_view split_text() const { return split_text_; }
    const BodyOptions& options() const { return options_; }

private:
    Result<> load_libraries(std::string_view text, const std::string& source, const TextureOptions& textures);
    Result<> load_textures(const std::string& source, const TextureOptions& textures);
    void note_unused(const BodyOptions& options, const TextureOptions& textures);
    // "SOURCE:LINE: message" of a failed prepare_body (load_messages.hpp's words).
    std::string load_error(std::string_view text, const std::string& source) const;

    // Not cleared (prepare_body writes every byte it reads): pages the preparation never reaches,
    // such as the winding's per-part arrays past a closed body's one part, are never made resident.
    std::unique_ptr<std::byte[]> arena_;
    std::size_t arena_bytes_ = 0;
    std::size_t body_bytes_ = 0;  // the arena's first part, which the body's arrays take (body_needs)
    Body body_{};
    BodyReport report_{};
    std::vector<std::string> library_names_, library_paths_, library_texts_;
    std::vector<MaterialLibrary> library_views_;
    std::vector<std::string> texture_paths_;
    std::vector<std::vector<std::uint16_t>> texels_;
    std::vector<Texture> textures_;
    std::vector<Material> materials_;  // the body's own, where --texture puts one over its faces
    std::vector<std::string> notes_;
    std::string split_text_;
    BodyOptions options_{};
};

// The built-in default body (real/cow.obj, CGAL sample mesh, CC0-1.0), embedded at build time.
std::string_view default_body_text();
inline constexpr const char* kDefaultBodyName = "<built-in cow>";

inline constexpr const char* kStdinName = "<stdin>";

// Reads and prepares the model at `path` (none: the built-in body; "-": standard input, named
// <stdin>, its material libraries looked for in the current directory); `source` names it for
// messages. A failure's problem is "SOURCE:LINE: message" where a line applies (LoadedBody::load's).
Result<> load_model(const std::optional<std::string>& path, const BodyOptions& options, LoadedBody& body,
                    std::string& source, const TextureOptions& textures = {});

// Writes the body's notes (LoadedBody::notes) as one line to `err`: "PROGRAM: SOURCE: read and
// not used: NOTE; NOTE", or nothing where there are none.
void print_notes(std::ostream& err, std::string_view program, const std::string& source, const LoadedBody& body);

// The directory part of a path, with its slash ("" for a bare name): where a file it names is
// looked for.
std::string directory_of(const std::string& path);

}  // namespace fxr::host
