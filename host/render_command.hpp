// `fxr render`: one frame of a body to a PPM (and PNG) file.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fxr/fxr.hpp>

#include "loaded_body.hpp"
#include "scene_options.hpp"
#include "result.hpp"

namespace fxr::host {

// The scene options (scene_options.hpp) and render's own.
// The frame's pixels: the core's target it is rendered into.
enum class PixelFormat { rgb565, gray4, gray4_bayer };

struct RenderOptions : SceneOptions {
    std::string output = "fxr.ppm";
    PixelFormat pixels = PixelFormat::rgb565;  // --pixels
    Q16 orbit_deg{0};                          // --orbit: the eye turned this much about +y (orbited)
    Q16 turn_deg{0};                        // --turn: the body turned this much about +y, the lights kept (turned_body)
    bool png_beside = false;                // also write OUTPUT with .png in place of .ppm
    int frames = 1;                         // render the frame this many times (for profilers); the last one is written
    int band_rows = 0;                      // > 0: strip rendering in bands of this many rows (render_bands)
    std::optional<std::string> scene_file;  // --scene: the bodies a scene file places, instead of a model
    bool scene_stats = false;               // --stats: with --scene, the pixel writes nearest-first saves
    int turntable = 0;                 // > 0: this many frames of a turn about the vertical axis, as an animated GIF
    bool turntable_turns_eye = false;  // --turntable-turns eye: the eye goes round (orbited), else the body
};

// Parses the arguments after `render`; a failure's problem is the usage error.
Result<> parse_render_options(std::span<const std::string_view> args, RenderOptions& options);

struct Frame {
    int width = 0;
    int height = 0;
    std::vector<std::uint16_t> pixels;  // RGB565, row-major (PixelFormat::rgb565)
    std::vector<std::uint8_t> gray4;    // else: 4-bit grey, two pixels a byte, left one high (Gray4Target)
    RenderStats stats{};
};

// Renders `body` into `target` (cleared by the caller) with per-frame scratch of its own. Fails with
// the message ("cannot render: ...").
template <typename Target>
Result<> render_into(const Body& body, const Scene& scene, Target& target, RenderStats& stats) {
    std::vector<ScreenVertex> screen(body.positions.size());
    std::vector<std::uint16_t> intensities(intensity_entries(body, scene));
    std::vector<std::uint32_t> drawn_faces(drawn_face_words(body.triangles.size()));
    const Status status = render(body, scene, {screen, intensities, drawn_faces}, target, stats);
    if (status != Status::ok) return fail(cannot_render(status, scene.camera));
    return {};
}
template <typename Target>
Result<> render_into(const LoadedBody& body, const Scene& scene, Target& target, RenderStats& stats) {
    return render_into(body.body(), scene, target, stats);
}

// The RGB565 target of the frame `options` describe (its size, --background; `palette`, made from
// --color, outlives it) over `pixels` and `depth`: the whole frame's, or a band's for render_bands.
Rgb565Target rgb565_target(const RenderOptions& options, const Palette& palette, std::span<std::uint16_t> pixels,
                           std::span<std::uint16_t> depth);

// Strip rendering: the band sink that copies each finished band into its rows of the whole frame
// ({&copy, &BandCopy::deliver}).
struct BandCopy {
    std::vector<std::uint16_t>& frame;
    static Status deliver(void* context, const Rgb565Target& band);
};

// Renders the scene of `options` (size, colours, scene) of `body` into `frame`. Fails with the
// message ("cannot render: ...").
Result<> render_frame(const LoadedBody& body, const RenderOptions& options, Frame& frame);

// The whole command: exit status 0 on success, 1 on a runtime failure, 2 on bad usage.
int run_render(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

std::string render_usage();

}  // namespace fxr::host
