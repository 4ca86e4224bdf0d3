// `fxr render`: one frame of a body to a PPM (and PNG) file.
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "color.hpp"
#include "loaded_body.hpp"
#include "render.hpp"

namespace fxr::host {

// The command-line names of the shading modes and culling methods, in the enums' order.
inline constexpr std::array<std::string_view, 4> kModeNames{"wire", "flat", "gouraud", "phong"};
inline constexpr std::array<std::string_view, 3> kCullNames{"scene", "screen", "none"};
// The names of the winding policies (--winding), in WindingPolicy's order.
inline constexpr std::array<std::string_view, 2> kWindingNames{"repair", "trust"};
// The names of the open-part policies (--open), in OpenParts' order.
inline constexpr std::array<std::string_view, 2> kOpenNames{"two-sided", "one-sided"};

struct RenderOptions {
    std::optional<std::string> model_path;  // none: the built-in body
    std::string output = "fxr.ppm";
    bool png_beside = false;  // also write OUTPUT with .png in place of .ppm
    int width = 240;
    int height = 240;
    Scene scene = default_scene();
    Rgb888 color{0xE8, 0xB0, 0x6A};
    Rgb888 background{0x1C, 0x22, 0x2E};
    int frames = 1;  // render the frame this many times (for profilers); the last one is written
    int band_rows = 0;  // > 0: strip rendering in bands of this many rows (render_bands)
    WindingPolicy winding = WindingPolicy::repair;  // --winding: turn the file's faces outward, or trust it
    OpenParts open = OpenParts::two_sided;          // --open: open parts seen from both sides, or culled

    // The reference scene for comparisons with other renderers (--preset bench): eye (0,0,3)
    // looking at the origin, up +y, the frustum +-(1/3)(8/7) at near 1 (a vertical field of view
    // of 2 atan(8/21) = 41.709 degrees), a directional light from (1,1,1), white, intensity
    // 0.3 + 0.7 max(0, N.L), back faces culled (open parts' too), 240x240, grey 40 background.
    // The mode is kept.
    void apply_bench_preset();

    // Eye (1,1,3) looking at the origin as the lab suggests, up +y, light above and to the left of
    // the eye, Ia*ka = 255*0.2 and Ii*kd = 255*0.8, Gouraud, culling in the scene.
    static Scene default_scene();
};

// Parses the arguments after `render`. Returns an error message, or nothing on success.
std::optional<std::string> parse_render_options(std::span<const std::string_view> args, RenderOptions& options);

struct Frame {
    int width = 0;
    int height = 0;
    std::vector<std::uint16_t> pixels;  // RGB565, row-major
    RenderStats stats{};
};

// Reads and loads the model the options name (or the built-in body) under their winding policy;
// `source` names it for messages. On failure returns false and sets `error` ("SOURCE:LINE: message"
// where a line applies).
bool load_model(const RenderOptions& options, LoadedBody& body, std::string& source, std::string& error);

// Renders `body` into `target` (cleared by the caller) with per-frame scratch of its own. Returns
// an error message, or nothing on success.
template <typename Target>
std::optional<std::string> render_into(const LoadedBody& body, const Scene& scene, Target& target, RenderStats& stats) {
    std::vector<ScreenVertex> screen(body.vertex_count());
    std::vector<std::uint16_t> intensities(intensity_entries(body.vertex_count(), scene.lighting));
    std::vector<std::uint32_t> drawn_faces(drawn_face_words(body.body().triangles.size()));
    const Status status = render(body.body(), scene, {screen, intensities, drawn_faces}, target, stats);
    if (status != Status::ok) return std::string("cannot render: ") + status_text(status);
    return std::nullopt;
}

// Renders the scene of `options` (size, colours, scene) of `body` into `frame`. Returns an error
// message, or nothing on success.
std::optional<std::string> render_frame(const LoadedBody& body, const RenderOptions& options, Frame& frame);

// The whole command: exit status 0 on success, 1 on a runtime failure, 2 on bad usage.
int run_render(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

// The help texts: the scene options (shared by every command that renders) and render's own.
extern const char* const kSceneUsage;
std::string render_usage();

} // namespace fxr::host
