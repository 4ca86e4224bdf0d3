#include "render_command.hpp"

#include <algorithm>
#include <iterator>
#include <optional>
#include <vector>

#include <ostream>

#include "file_io.hpp"
#include "fixed.hpp"
#include "image_io.hpp"
#include "options.hpp"
#include "power.hpp"
#include "scene_file.hpp"
#include "target.hpp"

namespace fxr::host {

const char* const kSceneUsage =
    "  --size WxH            frame size in pixels, 1..4096 each (default 240x240)\n"
    "  --mode MODE           wire | flat | gouraud | phong (default gouraud)\n"
    "  --cull METHOD         scene (plane test, 6.1) | screen (orientation, 6.3) | none (default scene)\n"
    "  --eye X,Y,Z           eye O (default 1,1,3)\n"
    "  --target X,Y,Z        view point G (default 0,0,0)\n"
    "  --up X,Y,Z            view-up vector (default 0,1,0)\n"
    "  --fov DEG             vertical field of view as gluPerspective, instead of the lab's H = |O-G|\n"
    "  --light X,Y,Z[:RRGGBB] a point light (default -2,4,5); repeat for up to 8 lights. A colour\n"
    "                        makes the lighting RGB; without one the light is white at level II\n"
    "  --sun X,Y,Z[:RRGGBB]  a directional light shining from X,Y,Z (counts among the 8)\n"
    "  --ambient IA,KA       ambient intensity 0-255 and coefficient 0-1 (default 255,0.2)\n"
    "  --diffuse II,KD       light intensity 0-255 and coefficient 0-1 (default 255,0.8)\n"
    "  --specular KS,N       specular coefficient 0-1 and exponent n 0-1024 (6.8; default 0,1: none)\n"
    "  --distance K          weaken the lights with the distance r from the eye: (r0+K)/(r+K) (6.10)\n"
    "  --range POLICY        clamp (each channel at 255) | frame-max (scale the frame by its maximum;\n"
    "                        for still images: it flickers in animation) (default clamp)\n"
    "  --rgb                 light in three channels even if no light has a colour\n"
    "  --perspective         perspective-correct interpolation (gouraud, phong)\n"
    "  --color RRGGBB        surface colour (default e8b06a)\n"
    "  --background RRGGBB   background colour (default 1c222e)\n"
    "  --winding POLICY      repair (turn each closed part outward, make each part consistent) | trust\n"
    "                        (the faces as the file winds them) (default repair; see fxr info)\n"
    "  --open POLICY         two-sided (faces of open parts seen from behind are drawn, lit from\n"
    "                        behind) | one-sided (culled like a closed body's) (default two-sided)\n"
    "Scene coordinates must lie within +-1024.\n";

std::string render_usage() {
    return std::string("usage: fxr render [MODEL.obj] [options]\n"
                       "Renders MODEL.obj (default: a built-in cow) placed in [-1,1] to a PPM image.\n"
                       "  -o, --output FILE     image to write (default fxr.ppm; a name ending in .png writes PNG)\n"
                       "  --png                 also write a PNG beside the PPM (FILE with .png)\n"
                       "  --preset bench        the reference scene for comparisons (options after it still apply)\n"
                       "  --frames N            render the frame N times (for profilers), write the last\n"
                       "  --band-rows N         render in bands of N rows, each with band-sized colour and depth\n"
                       "                        buffers (strip rendering for small RAM; the same image)\n"
                       "  --scene FILE          render the bodies a scene file places (docs/scenes.md) instead of MODEL\n"
                       "  --stats               with --scene: also count the pixel writes a nearest-first order saves\n") +
           kSceneUsage;
}

Scene RenderOptions::default_scene() {
    Scene scene{};
    scene.camera = {{kOneQ16, kOneQ16, 3 * kOneQ16}, {0, 0, 0}, {0, kOneQ16, 0}, 0};
    scene.lighting = monochrome_lighting({-2 * kOneQ16, 4 * kOneQ16, 5 * kOneQ16}, false, 255, kOneQ15 / 5, 255, kOneQ15 * 4 / 5);
    scene.mode = ShadeMode::gouraud;
    scene.cull = CullMode::scene;
    return scene;
}

void RenderOptions::apply_bench_preset() {
    width = 240;
    height = 240;
    scene.camera = {{0, 0, 3 * kOneQ16}, {0, 0, 0}, {0, kOneQ16, 0}, 2733436};  // 41.709 degrees
    scene.lighting = monochrome_lighting({kOneQ16, kOneQ16, kOneQ16}, true, 255, kOneQ15 * 3 / 10, 255, kOneQ15 * 7 / 10);
    scene.cull = CullMode::scene;
    open = OpenParts::one_sided;
    color = {255, 255, 255};
    background = {40, 40, 40};
}

namespace {

// Level 0-255 and coefficient 0-1 from a Q16.16 pair.
bool to_light_term(std::pair<std::int32_t, std::int32_t> pair, std::int32_t& level, std::int32_t& k_q15) {
    if (pair.first < 0 || pair.first > 255 * kOneQ16 || (pair.first & (kOneQ16 - 1)) != 0) return false;
    if (pair.second < 0 || pair.second > kOneQ16) return false;
    level = pair.first >> kQ16;
    k_q15 = static_cast<std::int32_t>(shift_round(pair.second, kQ16 - kQ15));
    return true;
}

// The lights of --light / --sun as given, finished once every option is read (finish_lighting).
struct LightOption {
    Vec3q16 position;
    bool directional;
    std::optional<Rgb888> color;
};

struct LightingOptions {
    std::vector<LightOption> lights;  // empty: the scene's own light(s) stay
    bool rgb = false;
    std::int32_t specular_k_q15 = -1;  // -1: as the scene has it
};

// "X,Y,Z" or "X,Y,Z:RRGGBB".
std::optional<LightOption> parse_light(std::string_view value, bool directional) {
    const std::size_t colon = value.find(':');
    const auto position = parse_vec3(value.substr(0, colon));
    const auto in_range = [](std::int32_t c) { return c >= -kMaxSceneQ16 && c <= kMaxSceneQ16; };
    if (!position || !in_range(position->x) || !in_range(position->y) || !in_range(position->z)) return std::nullopt;
    if (directional && position->x == 0 && position->y == 0 && position->z == 0) return std::nullopt;
    LightOption light{*position, directional, std::nullopt};
    if (colon != std::string_view::npos) {
        light.color = parse_color(value.substr(colon + 1));
        if (!light.color) return std::nullopt;
    }
    return light;
}

// k * c / 255 rounded: a material coefficient tinted by a surface channel.
std::int32_t tinted_q15(std::int32_t k_q15, std::uint8_t channel) { return (k_q15 * channel + 127) / 255; }

// The lighting as the options describe it: the given lights replace the scene's, uncoloured ones
// white at the --diffuse level; with RGB the surface colour tints ka and kd (ks stays white, so
// highlights take the light's colour); without it, the palette applies the surface colour.
void finish_lighting(const LightingOptions& given, RenderOptions& options) {
    Lighting& l = options.scene.lighting;
    const std::int32_t ii = l.lights[0].level[0];
    if (!given.lights.empty()) {
        l.light_count = static_cast<std::int32_t>(given.lights.size());
        for (std::size_t i = 0; i < given.lights.size(); ++i) {
            const LightOption& g = given.lights[i];
            l.lights[i] = {g.position, g.directional, g.color ? ChannelLevels{g.color->r, g.color->g, g.color->b}
                                                              : ChannelLevels{ii, ii, ii}};
        }
    }
    bool any_color = false;
    for (const LightOption& g : given.lights) any_color = any_color || g.color.has_value();
    l.rgb = given.rgb || any_color;
    if (given.specular_k_q15 >= 0) l.specular_k_q15 = {given.specular_k_q15, given.specular_k_q15, given.specular_k_q15};
    if (l.rgb) {
        const std::uint8_t surface[kChannels] = {options.color.r, options.color.g, options.color.b};
        const std::int32_t ka = l.ambient_k_q15[0], kd = l.diffuse_k_q15[0];
        for (std::size_t c = 0; c < kChannels; ++c) {
            l.ambient_k_q15[c] = tinted_q15(ka, surface[c]);
            l.diffuse_k_q15[c] = tinted_q15(kd, surface[c]);
        }
    }
}

bool ends_with(std::string_view text, std::string_view suffix) {
    return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

std::string png_name_beside(const std::string& ppm) {
    return (ends_with(ppm, ".ppm") ? ppm.substr(0, ppm.size() - 4) : ppm) + ".png";
}

// The frame as the options ask: OUTPUT as PPM (or PNG by its name), and with --png a PNG beside it,
// all or nothing (write_files_atomic). False with `error` naming the file on failure.
bool write_frame(const Frame& frame, const RenderOptions& options, std::string& error) {
    const bool png_only = ends_with(options.output, ".png");
    std::vector<OutputFile> files{{options.output, png_only ? encode_png(frame.pixels, frame.width, frame.height)
                                                            : encode_ppm(frame.pixels, frame.width, frame.height)}};
    if (options.png_beside && !png_only) {
        files.push_back({png_name_beside(options.output), encode_png(frame.pixels, frame.width, frame.height)});
    }
    return write_files_atomic(files, error);
}

// "OUTPUT" or "OUTPUT and OUTPUT.png": what write_frame wrote.
std::string written_names(const RenderOptions& options) {
    const bool beside = options.png_beside && !ends_with(options.output, ".png");
    return options.output + (beside ? " and " + png_name_beside(options.output) : "");
}

} // namespace

std::optional<std::string> parse_render_options(std::span<const std::string_view> args, RenderOptions& options) {
    Scene& scene = options.scene;
    LightingOptions lighting;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view arg = args[i];
        if (arg == "--png" || arg == "--rgb" || arg == "--perspective") {
            (arg == "--png" ? options.png_beside : arg == "--rgb" ? lighting.rgb : scene.perspective_correct) = true;
            continue;
        }
        if (arg.empty() || arg[0] != '-') {
            if (options.model_path) return "more than one model given: " + std::string(arg);
            options.model_path = std::string(arg);
            continue;
        }
        constexpr std::string_view kValueOptions[] = {"-o",      "--output",  "--size",    "--mode",    "--cull",
                                                      "--eye",   "--target",  "--up",      "--light",   "--fov",
                                                      "--ambient", "--diffuse", "--color", "--background",
                                                      "--preset", "--frames", "--winding", "--band-rows",
                                                      "--sun", "--specular", "--distance", "--range", "--open"};
        if (std::find(std::begin(kValueOptions), std::end(kValueOptions), arg) == std::end(kValueOptions)) {
            return "unknown option " + std::string(arg);
        }
        if (i + 1 == args.size()) return "option " + std::string(arg) + " needs a value";
        const std::string_view value = args[++i];
        const auto bad = [&] { return "bad value for " + std::string(arg) + ": '" + std::string(value) + "'"; };
        if (arg == "-o" || arg == "--output") {
            if (value.empty()) return bad() + " (a file name)";
            options.output = std::string(value);
        } else if (arg == "--preset") {
            if (value != "bench") return bad() + " (bench)";
            options.apply_bench_preset();
        } else if (arg == "--frames") {
            const auto frames = parse_count(value);
            if (!frames || *frames < 1 || *frames > 1000000) return bad() + " (1..1000000)";
            options.frames = *frames;
        } else if (arg == "--band-rows") {
            const auto rows = parse_count(value);
            if (!rows || *rows < 1 || *rows > kMaxFrameSide) return bad() + " (1.." + std::to_string(kMaxFrameSide) + ")";
            options.band_rows = *rows;
        } else if (arg == "--size") {
            const auto size = parse_size(value);
            if (!size || size->first < 1 || size->second < 1 || size->first > kMaxFrameSide ||
                size->second > kMaxFrameSide) {
                return bad() + " (WxH, each 1.." + std::to_string(kMaxFrameSide) + ")";
            }
            options.width = size->first;
            options.height = size->second;
        } else if (arg == "--mode") {
            const auto name = std::find(kModeNames.begin(), kModeNames.end(), value);
            if (name == kModeNames.end()) return bad() + " (wire, flat, gouraud or phong)";
            scene.mode = static_cast<ShadeMode>(name - kModeNames.begin());
        } else if (arg == "--winding") {
            const auto name = std::find(kWindingNames.begin(), kWindingNames.end(), value);
            if (name == kWindingNames.end()) return bad() + " (repair or trust)";
            options.winding = static_cast<WindingPolicy>(name - kWindingNames.begin());
        } else if (arg == "--open") {
            const auto name = std::find(kOpenNames.begin(), kOpenNames.end(), value);
            if (name == kOpenNames.end()) return bad() + " (two-sided or one-sided)";
            options.open = static_cast<OpenParts>(name - kOpenNames.begin());
        } else if (arg == "--cull") {
            const auto name = std::find(kCullNames.begin(), kCullNames.end(), value);
            if (name == kCullNames.end()) return bad() + " (scene, screen or none)";
            scene.cull = static_cast<CullMode>(name - kCullNames.begin());
        } else if (arg == "--light" || arg == "--sun") {
            const auto light = parse_light(value, arg == "--sun");
            if (!light) return bad() + " (X,Y,Z within +-1024, optionally :RRGGBB" + (arg == "--sun" ? "; not 0,0,0)" : ")");
            if (lighting.lights.size() == kMaxLights) return "at most " + std::to_string(kMaxLights) + " lights (--light, --sun)";
            lighting.lights.push_back(*light);
        } else if (arg == "--specular") {
            const auto pair = parse_pair(value);
            if (!pair || pair->first < 0 || pair->first > kOneQ16 || pair->second < 0 ||
                pair->second > kMaxShininess * kOneQ16 || (pair->second & (kOneQ16 - 1)) != 0) {
                return bad() + " (KS,N: a coefficient 0-1 and an integer 0-" + std::to_string(kMaxShininess) + ")";
            }
            lighting.specular_k_q15 = static_cast<std::int32_t>(shift_round(pair->first, kQ16 - kQ15));
            scene.lighting.shininess = pair->second >> kQ16;
        } else if (arg == "--distance") {
            const auto k = parse_q16(value);
            if (!k || *k < 0 || *k > kMaxSceneQ16) return bad() + " (K: a distance 0-1024)";
            scene.lighting.distance_k_q16 = *k;
        } else if (arg == "--range") {
            if (value != "clamp" && value != "frame-max") return bad() + " (clamp or frame-max)";
            scene.lighting.range = value == "clamp" ? RangePolicy::clamp : RangePolicy::frame_max;
        } else if (arg == "--eye" || arg == "--target" || arg == "--up") {
            const auto v = parse_vec3(value);
            const auto in_range = [](std::int32_t c) { return c >= -kMaxSceneQ16 && c <= kMaxSceneQ16; };
            if (!v || !in_range(v->x) || !in_range(v->y) || !in_range(v->z)) return bad() + " (X,Y,Z within +-1024)";
            (arg == "--eye" ? scene.camera.eye : arg == "--target" ? scene.camera.target : scene.camera.up) = *v;
        } else if (arg == "--fov") {
            const auto fov = parse_q16(value);
            if (!fov || *fov < kMinFovQ16 || *fov >= 180 * kOneQ16) return bad() + " (degrees, 0.0625 up to 180)";
            scene.camera.fov_deg_q16 = *fov;
        } else if (arg == "--ambient" || arg == "--diffuse") {
            const auto pair = parse_pair(value);
            std::int32_t level = 0, k_q15 = 0;
            if (!pair || !to_light_term(*pair, level, k_q15)) return bad() + " (LEVEL,K: an integer 0-255 and a coefficient 0-1)";
            Lighting& l = scene.lighting;
            if (arg == "--ambient") {
                l.ambient_level = {level, level, level};
                l.ambient_k_q15 = {k_q15, k_q15, k_q15};
            } else {  // the level of every light without a colour of its own, and kd
                for (LightSource& source : l.lights) source.level = {level, level, level};
                l.diffuse_k_q15 = {k_q15, k_q15, k_q15};
            }
        } else if (arg == "--color" || arg == "--background") {
            const auto color = parse_color(value);
            if (!color) return bad() + " (RRGGBB in hexadecimal)";
            (arg == "--color" ? options.color : options.background) = *color;
        } else {
            return "unknown option " + std::string(arg);
        }
    }
    finish_lighting(lighting, options);
    return std::nullopt;
}

namespace {

// Strip rendering: each finished band is copied into its rows of the whole frame.
struct BandCopy {
    std::vector<std::uint16_t>& frame;
    static Status deliver(void* context, const Rgb565Target& band) {
        auto& self = *static_cast<BandCopy*>(context);
        const std::size_t first = static_cast<std::size_t>(band.band.begin) * static_cast<std::size_t>(band.width);
        const std::size_t count = static_cast<std::size_t>(band.band.end - band.band.begin) * static_cast<std::size_t>(band.width);
        std::copy_n(band.pixels.begin(), count, self.frame.begin() + static_cast<std::ptrdiff_t>(first));
        return Status::ok;
    }
};

std::optional<std::string> render_in_bands(const LoadedBody& body, const RenderOptions& options, const Palette& palette,
                                           Frame& frame) {
    const int band_rows = options.band_rows < options.height ? options.band_rows : options.height;
    const std::size_t band_pixels = static_cast<std::size_t>(options.width) * static_cast<std::size_t>(band_rows);
    std::vector<std::uint16_t> band_pixels_storage(band_pixels), band_depth(band_pixels);
    std::vector<std::uint32_t> bins(band_bin_entries(body.body().triangles.size(), options.height, band_rows));
    std::vector<ScreenVertex> screen(body.vertex_count());
    std::vector<std::uint16_t> intensities(intensity_entries(body.vertex_count(), options.scene.lighting));
    std::vector<std::uint32_t> drawn_faces(drawn_face_words(body.body().triangles.size()));
    const BandStorage storage{options.width, options.height, band_rows, band_pixels_storage, band_depth, bins,
                              &palette, pack_rgb565(options.background)};
    BandCopy copy{frame.pixels};
    const Status status = render_bands(body.body(), options.scene, {screen, intensities, drawn_faces}, storage,
                                       {&copy, &BandCopy::deliver}, frame.stats);
    if (status != Status::ok) return std::string("cannot render: ") + status_text(status);
    return std::nullopt;
}

} // namespace

std::optional<std::string> render_frame(const LoadedBody& body, const RenderOptions& options, Frame& frame) {
    const std::size_t pixels = static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height);
    frame.width = options.width;
    frame.height = options.height;
    frame.pixels.assign(pixels, 0);
    const Palette palette = make_palette(options.color);
    if (options.band_rows > 0) {
        for (int k = 0; k < options.frames; ++k) {
            if (auto problem = render_in_bands(body, options, palette, frame)) return problem;
        }
        return std::nullopt;
    }
    std::vector<std::uint16_t> depth(pixels);
    Rgb565Target target{frame.pixels, {depth}, options.width, options.height, &palette};
    for (int k = 0; k < options.frames; ++k) {
        target.clear(pack_rgb565(options.background));
        if (auto problem = render_into(body, options.scene, target, frame.stats)) return problem;
    }
    return std::nullopt;
}

bool load_model(const RenderOptions& options, LoadedBody& body, std::string& source, std::string& error) {
    std::string storage;
    std::string_view text = default_body_text();
    source = kDefaultBodyName;
    if (options.model_path) {
        if (!read_file(*options.model_path, storage, error)) return false;
        text = storage;
        source = *options.model_path;
    }
    return body.load(text, source, error, options.winding, options.open);
}

// ---- scenes of several bodies: fxr render --scene FILE (scene_file.hpp, docs/scenes.md) ----

namespace {

// --scene FILE and --stats, taken out of the arguments; the rest are the options of any render.
struct SceneArgs {
    std::optional<std::string> file;
    bool stats = false;
    std::vector<std::string_view> rest;
};

std::optional<std::string> take_scene_args(std::span<const std::string_view> args, SceneArgs& scene) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--stats") {
            scene.stats = true;
        } else if (args[i] != "--scene") {
            scene.rest.push_back(args[i]);
        } else if (i + 1 == args.size()) {
            return "option --scene needs a value";
        } else if (scene.file) {
            return "more than one --scene given";
        } else if (args[++i].empty()) {
            return "bad value for --scene: '' (a file name)";
        } else {
            scene.file = std::string(args[i]);
        }
    }
    if (scene.stats && !scene.file) return "--stats needs --scene";
    return std::nullopt;
}

// What the scene's options cannot be: a model beside the scene, or lighting that is per body where a
// scene needs it per frame.
std::optional<std::string> scene_option_problem(const RenderOptions& options) {
    if (options.model_path) return "a model and --scene given: the scene file names its models";
    if (options.scene.lighting.rgb) {
        return "--scene takes one-channel lighting (the bodies' colours are palettes): no coloured lights, no --rgb";
    }
    if (options.scene.lighting.range == RangePolicy::frame_max) {
        return "--scene with --range frame-max: the maximum would be each body's own, not the frame's";
    }
    return std::nullopt;
}

int run_render_scene(const SceneArgs& scene_args, std::ostream& out, std::ostream& err) {
    RenderOptions options;
    auto problem = parse_render_options(scene_args.rest, options);
    if (!problem) problem = scene_option_problem(options);
    if (problem) {
        err << "fxr render: " << *problem << "\n" << render_usage();
        return 2;
    }
    const std::string& file = *scene_args.file;
    std::string error;
    LoadedScene scene;
    if (!scene.load(file, options.color, options.winding, error)) {
        err << "fxr render: " << error << "\n";
        return 1;
    }
    Frame frame;
    SceneStats stats{}, as_given{};
    problem = render_scene_frame(scene, options, DrawOrder::nearest_first, scene_args.stats, frame, stats);
    if (!problem && scene_args.stats) {
        // The same frame in the file's order, for the pixel writes only.
        RenderOptions once = options;
        once.frames = 1;
        Frame unused;
        problem = render_scene_frame(scene, once, DrawOrder::as_given, true, unused, as_given);
    }
    if (problem) {
        err << "fxr render: " << file << ": " << *problem << "\n";
        return 1;
    }
    if (!write_frame(frame, options, error)) {
        err << "fxr render: cannot write " << error << "\n";
        return 1;
    }
    const RenderStats& f = stats.faces;
    out << "wrote " << written_names(options) << ": " << file << " (" << stats.bodies << " bodies), " << frame.width << "x" << frame.height << ", "
        << f.triangles + stats.faces_skipped << " faces: " << stats.faces_skipped << " skipped (" << stats.bodies_skipped
        << " bodies outside the view, " << stats.vertices_skipped << " vertices not projected), " << f.culled
        << " culled, " << f.rejected << " rejected (guard band), " << f.clipped << " clipped at the near plane, "
        << f.drawn << " drawn\n";
    if (options.band_rows > 0) {
        out << "bands: " << stats.band_passes << " body-band passes drawn, " << stats.band_passes_skipped
            << " skipped (their rectangle misses the band): " << stats.band_faces_skipped
            << " faces not projected and classified again\n";
    }
    if (scene_args.stats) {
        out << "pixel writes: " << stats.pixels_won << " nearest first, " << stats.pixels_overwritten
            << " of them overwritten by a later body; " << as_given.pixels_won << " in the file's order, "
            << as_given.pixels_overwritten << " overwritten: "
            << static_cast<std::int64_t>(as_given.pixels_won) - static_cast<std::int64_t>(stats.pixels_won)
            << " writes saved (depth tests: the same)\n";
    }
    if (!out.flush()) {
        err << "fxr render: cannot write to standard output\n";
        return 1;
    }
    return 0;
}

} // namespace

int run_render(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    SceneArgs scene_args;
    if (const auto problem = take_scene_args(args, scene_args)) {
        err << "fxr render: " << *problem << "\n" << render_usage();
        return 2;
    }
    if (scene_args.file) return run_render_scene(scene_args, out, err);
    RenderOptions options;
    if (const auto problem = parse_render_options(args, options)) {
        err << "fxr render: " << *problem << "\n" << render_usage();
        return 2;
    }
    std::string source, error;
    LoadedBody body;
    if (!load_model(options, body, source, error)) {
        err << "fxr render: " << error << "\n";
        return 1;
    }
    Frame frame;
    if (const auto problem = render_frame(body, options, frame)) {
        err << "fxr render: " << source << ": " << *problem << "\n";
        return 1;
    }
    if (!write_frame(frame, options, error)) {
        err << "fxr render: cannot write " << error << "\n";
        return 1;
    }
    out << "wrote " << written_names(options) << ": " << source << ", " << frame.width << "x" << frame.height << ", " << frame.stats.triangles
        << " faces: " << frame.stats.culled << " culled, " << frame.stats.rejected << " rejected (guard band), "
        << frame.stats.clipped << " clipped at the near plane, " << frame.stats.drawn << " drawn\n";
    if (!out.flush()) {
        err << "fxr render: cannot write to standard output\n";
        return 1;
    }
    return 0;
}

} // namespace fxr::host
