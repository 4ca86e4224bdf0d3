// Scenes of several bodies for `fxr render --scene FILE`: the scene file's text, the bodies it names
// loaded, placed in [-1,1] and arranged into the scene (arrange_body), and the frame rendered by
// the core (render_scene, scenes.hpp). The format is in docs/scenes.md:
//
//   # comment (from '#' to the end of the line)
//   body PATH [scale S] [at X,Y,Z] [turn DEG] [color RRGGBB]
//
// one body a line, PATH relative to the scene file's directory (or absolute, without blanks), S in
// (0, 1024] (default 1), X,Y,Z within +-1024 (default 0,0,0), DEG within +-3600 (default 0: turned
// about its own vertical, under the scene's lights), the colour by default --color.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>
#include <sys/types.h>

#include <fxr/fxr.hpp>

#include "loaded_body.hpp"
#include "render_command.hpp"
#include "result.hpp"

namespace fxr::host {

inline constexpr std::size_t kMaxSceneBodies = 256;

// One `body` line.
struct SceneFileBody {
    std::string path;   // as the line gives it
    std::string model;  // the file to read: relative paths from the scene file's directory
    int line = 0;       // 1-based, in the scene file
    Placement placement{};
    std::optional<Rgb888> color;
};

// Parses the text of a scene file; `file` names it in messages and gives the directory of relative
// model paths. A failure's problem is "FILE:LINE: message" ("FILE: message" for a scene without
// bodies).
Result<> parse_scene(std::string_view text, const std::string& file, std::vector<SceneFileBody>& bodies);

// The bodies of a scene file, loaded and arranged, owning the storage the core's spans point into.
class LoadedScene {
public:
    // Reads and parses `file`, prepares each model with `options` and `textures` (the colour of a
    // body without one: `color`) and arranges it. Under RGB lighting (`rgb`) a body without materials
    // of its own gets its colour as one (Ka = Kd = the colour: surface.hpp), so that the colour
    // tints its coefficients and no other body's; one-channel lighting colours it by its palette.
    // A failure's problem is "FILE:LINE: message" (a model's own problem after the line).
    Result<> load(const std::string& file, Rgb888 color, const BodyOptions& options, const TextureOptions& textures,
                  bool rgb);

    std::span<const SceneBody> bodies() const { return bodies_; }
    const std::vector<SceneFileBody>& lines() const { return lines_; }
    // The files the bodies were read from.
    std::vector<std::string> model_paths() const;
    std::size_t max_vertices() const;
    std::size_t triangles() const;
    // Each distinct file's prepared body once (a file several lines name is prepared once and
    // shared), with its path in `paths`: for their notes.
    std::vector<const LoadedBody*> prepared_bodies(std::vector<std::string>& paths) const;
    // The memory the scene holds: the prepared bodies' arenas and each line's arranged positions
    // (and a turned line's normals).
    std::size_t held_bytes() const;

private:
    struct Prepared {
        dev_t device;
        ino_t inode;
        std::string path;
        std::shared_ptr<const LoadedBody> body;
    };
    struct Entry {
        std::shared_ptr<const LoadedBody> placed;           // shared between the lines naming one file
        std::vector<Vec3q16> positions;                     // arranged: 12 bytes a vertex, per line
        std::vector<Vec3q14> face_normals, vertex_normals;  // a turned line's: 6 bytes a face and a vertex
        Palette palette;
        Material colour;  // RGB lighting: the body's colour, where it has no materials
    };
    std::vector<Prepared> prepared_;
    std::vector<std::unique_ptr<Entry>> entries_;  // stable addresses: bodies_ points into them
    std::vector<SceneBody> bodies_;
    std::vector<SceneFileBody> lines_;
};

// Renders the scene with the size, mode, camera and lighting of `options` (its --band-rows through
// render_scene_bands, its --frames times) into `frame` (frame.stats: the faces of the bodies drawn).
// `count_writes` gives SceneScratch::depth_before, for SceneStats' pixel writes. Fails with the
// message ("cannot render: ...").
Result<> render_scene_frame(const LoadedScene& scene, const RenderOptions& options, DrawOrder order, bool count_writes,
                            Frame& frame, SceneStats& stats);

}  // namespace fxr::host
