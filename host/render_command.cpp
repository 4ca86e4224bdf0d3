#include "render_command.hpp"

#include <algorithm>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "file_io.hpp"
#include "long_work.hpp"
#ifdef FXR_HAVE_GIF
#include "gif.hpp"
#endif
#include "options.hpp"
#include "png.hpp"
#include "scene_file.hpp"

namespace fxr::host {

namespace {

// render's own options, beside kSizeOptions and kSceneOptions.
constexpr OptionSpec kRenderOptions[] = {
    {"--output", "FILE",
     "image to write (default fxr.ppm; a name ending in .png writes PNG,\n"
     "in .gif an animation: --turntable)",
     "-o"},
    {"--png", "", "also write a PNG beside the PPM (FILE with .png)"},
    {"--frames", "N", "render the frame N times (for profilers), write the last"},
    {"--band-rows", "N",
     "render in bands of N rows, each with band-sized colour and depth\n"
     "buffers (strip rendering for small RAM; the same image)"},
    {"--turntable", "N",
     "N frames (2..3600) of a turn of the eye about the vertical axis through the\n"
     "view point, as a looping GIF at 25 frames a second (default output fxr.gif);\n"
     "prints each frame's --eye"},
    {"--pixels", "FORMAT",
     "rgb565 (default) | gray4 | gray4-bayer: the target rendered into; gray4 is\n"
     "4-bit grey (Gray4Target: each level to the nearest of 16, -bayer with the\n"
     "ordered 4x4 dither), written as grey 17 n for nibble n, as a grey-scale\n"
     "OLED shows it (--background's luma gives the background nibble)"},
    {"--turn", "DEG",
     "turn the body DEG degrees (-3600 to 3600) about the vertical through the view\n"
     "point, under lights that stay (fxr::turned_body, as fxr-panel turns it)"},
    {"--orbit", "DEG",
     "turn the eye DEG degrees (-3600 to 3600) about the vertical through the view point:\n"
     "the body seen from around, the lights turning with it (fxr::orbited)"},
    {"--turntable-turns", "WHAT",
     "body (default: the body turns under the lights, each frame a --turn) |\n"
     "eye (the eye goes round, each frame an --eye)"},
    {"--scene", "FILE", "render the bodies a scene file places (docs/scenes.md) instead of MODEL"},
    {"--stats", "", "with --scene: also count the pixel writes a nearest-first order saves"},
};

}  // namespace

std::string render_usage() {
    return "usage: fxr render [MODEL.obj] [options]\n"
           "Renders MODEL.obj (default: a built-in cow) placed in [-1,1] to a PPM image.\n" +
           option_help(kRenderOptions) + size_help() + scene_help();
}

namespace {

bool png_output(const RenderOptions& options) { return image_format(options.output) == ImageFormat::png; }

constexpr int kMaxTurntableFrames = 3600;
constexpr int kTurntableDelayCs = 4;  // hundredths of a second a frame: 25 frames a second

// OUTPUT.ppm -> OUTPUT.png (the extension in any case).
std::string png_name_beside(const std::string& ppm) { return ppm.substr(0, ppm.size() - 4) + ".png"; }

// The files a render writes: OUTPUT, and with --png (of a PPM) the PNG beside it.
std::vector<std::string> output_names(const RenderOptions& options) {
    std::vector<std::string> names{options.output};
    if (options.png_beside && !png_output(options)) names.push_back(png_name_beside(options.output));
    return names;
}

// A message when an output would be written over an input (the model, the scene file or a body it
// names): the check is on the files themselves, whatever their names.
Result<> check_not_inputs(const RenderOptions& options, std::span<const std::string> inputs, std::string_view role) {
    for (const std::string& output : output_names(options)) {
        for (const std::string& input : inputs) {
            if (auto r = check_not_input(output, input, role); !r) return r;
        }
    }
    return {};
}

// Packed 4-bit grey as 8-bit RGB: grey 17 n for nibble n (what the SSD0323 model shows).
std::vector<unsigned char> gray4_to_rgb888(std::span<const std::uint8_t> gray4, std::size_t pixels) {
    std::vector<unsigned char> rgb(3 * pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
        const std::uint8_t pair = gray4[i / 2];
        const unsigned char grey = static_cast<unsigned char>(17 * (i % 2 == 0 ? pair >> 4 : pair & 0x0F));
        rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = grey;
    }
    return rgb;
}

std::vector<unsigned char> encode_frame(const Frame& frame, ImageFormat format) {
    if (!frame.gray4.empty()) {
        const std::vector<unsigned char> rgb = gray4_to_rgb888(
            frame.gray4, static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height));
        return format == ImageFormat::png ? encode_png_rgb888(rgb, frame.width, frame.height)
                                          : encode_ppm_rgb888(rgb, frame.width, frame.height);
    }
    return format == ImageFormat::png ? encode_png(frame.pixels, frame.width, frame.height)
                                      : encode_ppm(frame.pixels, frame.width, frame.height);
}

// " (N two-sided: open parts, drawn from behind too; --open one-sided culls them)" where the body
// has such faces: the back-face test culls none of them, so a frame of an open body costs more.
std::string two_sided_note(const Body& body) {
    const auto two_sided = static_cast<std::size_t>(
        std::count_if(body.two_sided.begin(), body.two_sided.end(), [](std::uint8_t f) { return f != 0; }));
    if (two_sided == 0) return {};
    const auto through_holes = static_cast<std::size_t>(
        std::count_if(body.two_sided.begin(), body.two_sided.end(), [](std::uint8_t f) { return f >= kThroughHole; }));
    const std::string holes = through_holes == 0
                                  ? std::string()
                                  : ", " + std::to_string(through_holes) + " of them only where seen through " +
                                        std::to_string(body.holes.size()) +
                                        (body.holes.size() == 1 ? " hole" : " holes") + " of nearly closed parts";
    return " (" + std::to_string(two_sided) + " two-sided: open parts, drawn from behind too" + holes +
           "; --open one-sided culls them)";
}

// Writes `frame` as the options ask (the image, and its PNG beside it with --png), `report` on
// `out` before the renames (write_files_reporting).
int write_frame(const Frame& frame, const RenderOptions& options, const std::string& report, std::ostream& out,
                std::ostream& err) {
    const bool png_only = png_output(options);
    std::vector<OutputFile> files{
        {options.output, encode_frame(frame, png_only ? ImageFormat::png : ImageFormat::ppm)}};
    if (options.png_beside && !png_only)
        files.push_back({png_name_beside(options.output), encode_frame(frame, ImageFormat::png)});
    return write_files_reporting(files, report, out, err, "fxr render", "image") ? 0 : 1;
}

// "OUTPUT" or "OUTPUT and OUTPUT.png": what write_frame wrote.
std::string written_names(const RenderOptions& options) {
    const std::vector<std::string> names = output_names(options);
    return names.size() == 1 ? names[0] : names[0] + " and " + names[1];
}

}  // namespace

Result<> parse_render_options(std::span<const std::string_view> args, RenderOptions& options) {
    std::vector<Argument> arguments;
    if (auto r = read_arguments(args, {kRenderOptions, kSizeOptions, kSceneOptions}, arguments); !r) return r;
    bool output_given = false;
    for (const Argument& a : arguments) {
        if (a.is("--png")) {
            options.png_beside = true;
        } else if (a.is("--stats")) {
            options.scene_stats = true;
        } else if (a.is("--output")) {
            if (!image_format(a.value)) return fail(a.bad_value() + " (an image name ending in .ppm, .png or .gif)");
            options.output = std::string(a.value);
            output_given = true;
        } else if (a.is("--turntable")) {
            const auto frames = parse_count(a.value);
            if (!frames || *frames < 2 || *frames > kMaxTurntableFrames) {
                return fail(a.bad_value() + " (2.." + std::to_string(kMaxTurntableFrames) + " frames)");
            }
            options.turntable = *frames;
        } else if (a.is("--frames")) {
            const auto frames = parse_count(a.value);
            if (!frames || *frames < 1 || *frames > 1000000) return fail(a.bad_value() + " (1..1000000)");
            options.frames = *frames;
        } else if (a.is("--band-rows")) {
            const auto rows = parse_count(a.value);
            if (!rows || *rows < 1 || *rows > kMaxFrameSide)
                return fail(a.bad_value() + " (1.." + std::to_string(kMaxFrameSide) + ")");
            options.band_rows = *rows;
        } else if (a.is("--pixels")) {
            if (a.value == "rgb565")
                options.pixels = PixelFormat::rgb565;
            else if (a.value == "gray4")
                options.pixels = PixelFormat::gray4;
            else if (a.value == "gray4-bayer")
                options.pixels = PixelFormat::gray4_bayer;
            else
                return fail(a.bad_value() + " (rgb565, gray4 or gray4-bayer)");
        } else if (a.is("--orbit") || a.is("--turn")) {
            const auto degrees = parse_q16(a.value);  // ten turns either way: a symmetric range
            if (!degrees || *degrees < -3600 * 65536 || *degrees > 3600 * 65536)
                return fail(a.bad_value() + " (degrees, -3600 to 3600)");
            (a.is("--orbit") ? options.orbit_deg : options.turn_deg) = Q16{*degrees};
        } else if (a.is("--turntable-turns")) {
            if (a.value != "body" && a.value != "eye") return fail(a.bad_value() + " (body or eye)");
            options.turntable_turns_eye = a.value == "eye";
        } else if (a.is("--scene")) {
            if (options.scene_file) return fail("more than one --scene given");
            if (a.value.empty()) return fail(a.bad_value() + " (a file name)");
            options.scene_file = std::string(a.value);
        } else if (auto r = apply_scene_argument(a, options); !r) {
            return r;
        }
    }
    if (options.scene_stats && !options.scene_file) return fail("--stats needs --scene");
    if (options.turntable > 0 && !output_given) options.output = "fxr.gif";
    const bool gif = image_format(options.output) == ImageFormat::gif;
#ifndef FXR_HAVE_GIF
    if (options.turntable > 0)
        return fail("--turntable needs giflib, and this fxr was built without it (Debian's libgif-dev)");
#endif
    if (gif && options.turntable == 0) return fail("a .gif output is an animation: it needs --turntable N");
    if (!gif && options.turntable > 0) return fail("--turntable writes an animated GIF: the output must end in .gif");
    if (options.turntable > 0 && options.png_beside) return fail("--png is for a still image, not --turntable");
    if (options.turntable > 0 && options.scene_stats) return fail("--stats is for a still image, not --turntable");
    if (options.turntable > 0 && options.pixels != PixelFormat::rgb565)
        return fail("--turntable writes colour frames, not --pixels gray4");
    if (options.pixels != PixelFormat::rgb565 && options.scene_file)
        return fail("--pixels gray4 renders a model, not a --scene");
    if (options.pixels != PixelFormat::rgb565 && options.width % 2 != 0) {
        return fail("--pixels gray4 needs an even width (two pixels a byte)");
    }
    if (options.orbit_deg.raw != 0 && options.scene_file) return fail("--orbit turns a model's eye, not a --scene's");
    finish_scene_options(options);
    if (options.orbit_deg.raw != 0) options.scene.camera = orbited(options.scene.camera, options.orbit_deg);
    if (options.turn_deg.raw != 0) options.scene = turned_body(options.scene, options.turn_deg);
    return {};
}

namespace {

Result<> render_in_bands(const LoadedBody& body, const RenderOptions& options, const Palette& palette, Frame& frame) {
    const int band_rows = options.band_rows < options.height ? options.band_rows : options.height;
    const std::size_t band_pixels = static_cast<std::size_t>(options.width) * static_cast<std::size_t>(band_rows);
    std::vector<std::uint16_t> band_pixels_storage(band_pixels), band_depth(band_pixels);
    std::vector<std::uint32_t> bins(band_bin_entries(body.body().triangles.size(), options.height, band_rows));
    std::vector<ScreenVertex> screen(body.vertex_count());
    std::vector<std::uint16_t> intensities(intensity_entries(body.body(), options.scene));
    std::vector<std::uint32_t> drawn_faces(drawn_face_words(body.body().triangles.size()));
    Rgb565Target band = rgb565_target(options, palette, band_pixels_storage, band_depth);
    BandCopy copy{frame.pixels};
    const Status status = render_bands(body.body(), options.scene, {screen, intensities, drawn_faces, bins}, band,
                                       band_rows, {&copy, &BandCopy::deliver}, frame.stats);
    if (status != Status::ok) return fail(cannot_render(status, options.scene.camera));
    return {};
}

// The 4-bit grey frame (Gray4Target, dithered or not), whole or in bands copied into its rows.
Result<> render_gray4(const LoadedBody& body, const RenderOptions& options, Frame& frame) {
    const std::size_t width = static_cast<std::size_t>(options.width), row_bytes = width / 2;
    frame.gray4.assign(row_bytes * static_cast<std::size_t>(options.height), 0);
    const std::uint8_t background = gray4_nearest(luma(options.background));
    const bool dither = options.pixels == PixelFormat::gray4_bayer;
    if (options.band_rows == 0) {
        std::vector<std::uint16_t> depth(width * static_cast<std::size_t>(options.height));
        Gray4Target target{frame.gray4, depth, options.width, options.height, kEveryRow, background, dither};
        for (int k = 0; k < options.frames; ++k) {
            target.clear();
            if (auto r = render_into(body, options.scene, target, frame.stats); !r) return r;
        }
        return {};
    }
    const int band_rows = options.band_rows < options.height ? options.band_rows : options.height;
    std::vector<std::uint8_t> band_bytes(row_bytes * static_cast<std::size_t>(band_rows));
    std::vector<std::uint16_t> band_depth(width * static_cast<std::size_t>(band_rows));
    std::vector<std::uint32_t> bins(band_bin_entries(body.body().triangles.size(), options.height, band_rows));
    std::vector<ScreenVertex> screen(body.vertex_count());
    std::vector<std::uint16_t> intensities(intensity_entries(body.body(), options.scene));
    std::vector<std::uint32_t> drawn_faces(drawn_face_words(body.body().triangles.size()));
    Gray4Target band{band_bytes, band_depth, options.width, options.height, kEveryRow, background, dither};
    const auto copy_rows = [](void* context, const Gray4Target& finished) {
        auto& out = *static_cast<Frame*>(context);
        const std::size_t bytes_per_row = static_cast<std::size_t>(finished.width) / 2;
        const std::size_t rows = static_cast<std::size_t>(finished.band.end - finished.band.begin);
        std::copy_n(finished.bytes.begin(), rows * bytes_per_row,
                    out.gray4.begin() +
                        static_cast<std::ptrdiff_t>(static_cast<std::size_t>(finished.band.begin) * bytes_per_row));
        return Status::ok;
    };
    for (int k = 0; k < options.frames; ++k) {
        const Status status = render_bands(body.body(), options.scene, {screen, intensities, drawn_faces, bins}, band,
                                           band_rows, {&frame, copy_rows}, frame.stats);
        if (status != Status::ok) return fail(cannot_render(status, options.scene.camera));
    }
    return {};
}

}  // namespace

Result<> render_frame(const LoadedBody& body, const RenderOptions& options, Frame& frame) {
    const std::size_t pixels = static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height);
    frame.width = options.width;
    frame.height = options.height;
    if (options.pixels != PixelFormat::rgb565) return render_gray4(body, options, frame);
    frame.pixels.assign(pixels, 0);
    const Palette palette = make_palette(options.color);
    if (options.band_rows > 0) {
        for (int k = 0; k < options.frames; ++k) {
            if (auto r = render_in_bands(body, options, palette, frame); !r) return r;
        }
        return {};
    }
    std::vector<std::uint16_t> depth(pixels);
    Rgb565Target target = rgb565_target(options, palette, frame.pixels, depth);
    for (int k = 0; k < options.frames; ++k) {
        target.clear();
        if (auto r = render_into(body, options.scene, target, frame.stats); !r) return r;
    }
    return {};
}

namespace {

// --turntable's frame k of n: k * 360 / n degrees in Q16.16, rounded (k < n <= 3600, so
// k * 360 * 2^16 < 2^37).
#ifdef FXR_HAVE_GIF
Q16 turntable_degrees(int k, int n) {
    return Q16{static_cast<std::int32_t>((std::int64_t{k} * 360 * kOneQ16 + n / 2) / n)};
}
#endif

// --turntable N: the frames of the turn into one GIF, written whole or not at all: the body turned
// under the lights (turned_body), or the eye going round (orbited, --turntable-turns eye); each
// frame's --turn or --eye printed, so that `fxr render --turn ...` or `--eye ...` makes it a still.
// render_one(options, frame) renders the frame of `options` (a model's or a scene's).
template <typename RenderOne>
int run_turntable(const RenderOptions& options, RenderOne render_one, const std::string& name, std::ostream& out,
                  std::ostream& err) {
#ifndef FXR_HAVE_GIF
    (void)options, (void)render_one, (void)name, (void)out;
    err << "fxr render: --turntable needs giflib (Debian's libgif-dev)\n";  // parse_render_options refuses it first
    return 2;
#else
    std::unique_ptr<GifAnimation> gif;
    if (auto r = GifAnimation::start(options.width, options.height, kTurntableDelayCs, gif); !r) {
        err << "fxr render: " << r.error() << "\n";
        return 1;
    }
    std::string eyes;
    int quantised = 0;
    RenderStats first{};
    LongWork work(err, "fxr render", "frame", static_cast<std::size_t>(options.turntable));
    for (int k = 0; k < options.turntable; ++k) {
        if (!work.step(static_cast<std::size_t>(k))) {
            work.clear_line();
            err << "fxr render: " << work.stopped_message() << "\n";
            return 130;
        }
        RenderOptions turned = options;
        const Q16 degrees = turntable_degrees(k, options.turntable);
        if (options.turntable_turns_eye) {
            turned.scene.camera = orbited(options.scene.camera, degrees);
        } else {
            turned.scene = turned_body(options.scene, degrees);
        }
        Frame frame;
        Result<> drawn = render_one(turned, frame);
        bool exact = true;
        if (drawn) drawn = gif->add_frame(frame.pixels, exact);
        if (!drawn) {
            work.clear_line();
            err << "fxr render: " << name << ": frame " << k << ": " << drawn.error() << "\n";
            return 1;
        }
        if (k == 0) first = frame.stats;
        quantised += exact ? 0 : 1;
        const Vec3q16& eye = turned.scene.camera.eye;
        eyes += "frame " + std::to_string(k) + ": " +
                (options.turntable_turns_eye
                     ? "--eye " + q16_decimal(eye.x) + "," + q16_decimal(eye.y) + "," + q16_decimal(eye.z)
                     : "--turn " + q16_decimal(degrees.raw)) +
                (exact ? "\n" : " (reduced to 256 colours)\n");
    }
    if (!work.step(static_cast<std::size_t>(options.turntable))) {
        work.clear_line();
        err << "fxr render: " << work.stopped_message() << "\n";
        return 130;
    }
    work.clear_line();
    std::vector<unsigned char> bytes;
    if (auto r = gif->finish(bytes); !r) {
        err << "fxr render: " << r.error() << "\n";
        return 1;
    }
    std::ostringstream report;
    report << "wrote " << options.output << ": " << name << ", " << options.width << "x" << options.height << ", "
           << options.turntable << " frames of a turn, " << first.triangles << " faces, " << first.drawn
           << " drawn in the first frame; ";
    if (quantised == 0) {
        report << "every frame's colours exact\n";
    } else {
        report << quantised << " frames had more than 256 colours: reduced to 256 (not exact)\n";
    }
    report << eyes;
    const OutputFile gif_file{options.output, std::move(bytes)};
    return write_files_reporting({&gif_file, 1}, report.str(), out, err, "fxr render", "image") ? 0 : 1;
#endif
}

}  // namespace

// ---- scenes of several bodies: fxr render --scene FILE (scene_file.hpp, docs/scenes.md) ----

namespace {

// What the scene's options cannot be: a model beside the scene, or lighting that is per body where a
// scene needs it per frame.
Result<> check_scene_options(const RenderOptions& options) {
    if (options.model_path) return fail("a model and --scene given: the scene file names its models");
    if (options.scene.lighting.range == RangePolicy::frame_max) {
        return fail("--scene with --range frame-max: the maximum would be each body's own, not the frame's");
    }
    return {};
}

int run_render_scene(const RenderOptions& options, std::ostream& out, std::ostream& err) {
    if (auto r = check_scene_options(options); !r) return usage_error(err, "fxr render", r.error());
    const std::string& file = *options.scene_file;
    if (auto r = check_not_inputs(options, {&file, 1}, "scene file"); !r) {
        err << "fxr render: " << r.error() << "\n";
        return 2;
    }
    LoadedScene scene;
    if (auto r = scene.load(file, options.color, options.body, options.textures, options.scene.lighting.rgb); !r) {
        err << "fxr render: " << r.error() << "\n";
        return 1;
    }
    std::vector<std::string> paths;
    const std::vector<const LoadedBody*> prepared = scene.prepared_bodies(paths);
    for (std::size_t k = 0; k < prepared.size(); ++k) print_notes(err, "fxr render", paths[k], *prepared[k]);
    if (auto r = check_not_inputs(options, scene.model_paths(), "model"); !r) {
        err << "fxr render: " << r.error() << "\n";
        return 2;
    }
    if (options.turntable > 0) {
        return run_turntable(
            options,
            [&scene](const RenderOptions& turned, Frame& frame) {
                SceneStats unused{};
                return render_scene_frame(scene, turned, DrawOrder::nearest_first, false, frame, unused);
            },
            file, out, err);
    }
    Frame frame;
    SceneStats stats{}, as_given{};
    Result<> drawn = render_scene_frame(scene, options, DrawOrder::nearest_first, options.scene_stats, frame, stats);
    if (drawn && options.scene_stats) {
        // The same frame in the file's order, for the pixel writes only.
        RenderOptions once = options;
        once.frames = 1;
        Frame unused;
        drawn = render_scene_frame(scene, once, DrawOrder::as_given, true, unused, as_given);
    }
    if (!drawn) {
        err << "fxr render: " << file << ": " << drawn.error() << "\n";
        return 1;
    }
    const RenderStats& f = stats.faces;
    std::ostringstream report;
    report << "wrote " << written_names(options) << ": " << file << " (" << stats.bodies << " bodies), " << frame.width
           << "x" << frame.height << ", " << f.triangles + stats.faces_skipped << " faces: " << stats.faces_skipped
           << " skipped (" << stats.bodies_skipped << " bodies outside the view, " << stats.vertices_skipped
           << " vertices not projected), " << f.culled << " culled, " << f.rejected << " rejected (guard band), "
           << f.clipped << " clipped at the near plane, " << f.drawn << " drawn\n";
    if (options.band_rows > 0) {
        report << "bands: " << stats.band_passes << " body-band passes drawn, " << stats.band_passes_skipped
               << " skipped (their rectangle misses the band): " << stats.band_faces_skipped
               << " faces not projected and classified again\n";
    }
    if (options.scene_stats) {
        report << "pixel writes: " << stats.pixels_won << " nearest first, " << stats.pixels_overwritten
               << " of them overwritten by a later body; " << as_given.pixels_won << " in the file's order, "
               << as_given.pixels_overwritten << " overwritten: "
               << static_cast<std::int64_t>(as_given.pixels_won) - static_cast<std::int64_t>(stats.pixels_won)
               << " writes saved (depth tests: the same)\n";
    }
    return write_frame(frame, options, report.str(), out, err);
}

}  // namespace

int run_render(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    RenderOptions options;
    if (auto r = parse_render_options(args, options); !r) return usage_error(err, "fxr render", r.error());
    // An output that cannot be written is said before the work (a turntable can take minutes).
    for (const std::string& output : output_names(options)) {
        if (auto r = check_output(output); !r) {
            err << "fxr render: cannot write " << r.error() << "\n";
            return 1;
        }
    }
    if (options.scene_file) return run_render_scene(options, out, err);
    if (options.model_path) {
        if (auto r = check_not_inputs(options, {&*options.model_path, 1}, "model"); !r) {
            err << "fxr render: " << r.error() << "\n";
            return 2;
        }
    }
    std::string source;
    LoadedBody body;
    if (auto r = load_model(options.model_path, options.body, body, source, options.textures); !r) {
        err << "fxr render: " << r.error() << "\n";
        return 1;
    }
    print_notes(err, "fxr render", source, body);
    fit_scene_to_body(options, body.body());
    if (options.turntable > 0) {
        return run_turntable(
            options, [&body](const RenderOptions& turned, Frame& frame) { return render_frame(body, turned, frame); },
            source, out, err);
    }
    Frame frame;
    if (auto r = render_frame(body, options, frame); !r) {
        err << "fxr render: " << source << ": " << r.error() << "\n";
        return 1;
    }
    std::ostringstream report;
    report << "wrote " << written_names(options) << ": " << source << ", " << frame.width << "x" << frame.height << ", "
           << frame.stats.triangles << " faces" << two_sided_note(body.body()) << ": " << frame.stats.culled
           << " culled, " << frame.stats.rejected << " rejected (guard band), " << frame.stats.clipped
           << " clipped at the near plane, " << frame.stats.drawn << " drawn\n";
    return write_frame(frame, options, report.str(), out, err);
}

}  // namespace fxr::host
