// The scene options that `fxr render`, `fxr compare` and `fxr-panel` share: the model, the frame
// size, the camera, the lights and the lighting model, the shading mode, culling, colours and how
// the body is prepared (winding, open parts). Parsed from the command line into an fxr::Scene.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fxr/body.hpp>
#include <fxr/color.hpp>
#include <fxr/scene.hpp>

#include "command_line.hpp"
#include "loaded_body.hpp"
#include "result.hpp"

namespace fxr::host {

// The command-line names of the shading modes, culling methods, winding and open-part policies, in
// their enums' order.
inline constexpr std::array<std::string_view, 4> kModeNames{"wire", "flat", "gouraud", "phong"};
inline constexpr std::array<std::string_view, 3> kCullNames{"scene", "screen", "none"};
inline constexpr std::array<std::string_view, 2> kWindingNames{"repair", "trust"};
inline constexpr std::array<std::string_view, 2> kOpenNames{"two-sided", "one-sided"};

struct SceneOptions {
    std::optional<std::string> model_path;  // none: the built-in body
    int width = 240;
    int height = 240;
    Scene scene{};  // the core's defaults: eye (2,1.5,3), a light at (-2,4,5), Gouraud, culled in the scene
    Rgb888 color = kDefaultSurface;  // the targets' defaults (color.hpp)
    Rgb888 background = kDefaultBackground;
    BodyOptions body{};         // --weld, --winding, --open, --normals, --crease
    TextureOptions textures{};  // --textures, --sampling, --wrap, --texture

    // What --light, --sun, --rgb and --specular gave, applied by finish_scene_options.
    struct GivenLight {
        Vec3q16 position;
        bool directional;
        std::optional<Rgb888> color;
    };
    struct GivenLighting {
        std::vector<GivenLight> lights;  // empty: the scene's own light(s) stay
        bool rgb = false;
        std::optional<Q15> specular_k;  // none: as the scene has it
        // After finish_scene_options: ka and kd before --color tinted them (RGB), for scenes, whose
        // bodies each carry their own colour as a material.
        Q15 ambient_k{}, diffuse_k{};
    } given;

    // --preset bench: fxr::bench_scene (the mode kept), 240x240, white on grey 40, open parts one-sided.
    void apply_bench_preset();
};

// The options of the frame size (fxr-panel takes it from the panel) and of the scene.
extern const OptionTable kSizeOptions;
extern const OptionTable kSceneOptions;

// Their help: kSizeOptions', and kSceneOptions' with the range of scene coordinates.
std::string size_help();
std::string scene_help();

// Applies an argument read against kSizeOptions or kSceneOptions, or an operand (the model's
// path). A failure's problem is the usage error ("bad value for --size: 'x' (WxH, ...)").
Result<> apply_scene_argument(const Argument& argument, SceneOptions& options);

// "cannot render: ..." for a failed render() of a scene with `camera`: status_text's words, and for
// bad_camera the one of its two causes this camera has (the eye at the view point; the view-up
// zero or along the view direction, with an --up that serves: a view from straight above or below
// needs one).
std::string cannot_render(Status status, const Camera& camera);

// After the last option: the lighting as the options describe it (given lights replace the
// scene's, colours make it RGB, the surface colour tints ka and kd under RGB).
void finish_scene_options(SceneOptions& options);

// After the body is loaded: a body with a surface (materials, vertex colours) takes its colours from
// them, not from --color, so under RGB lighting its ka and kd are the scene's untinted ones.
void fit_scene_to_body(SceneOptions& options, const Body& body);

// Parses `args` as size and scene options only; a failure's problem is the usage error.
Result<> parse_scene_options(std::span<const std::string_view> args, SceneOptions& options);

}  // namespace fxr::host
