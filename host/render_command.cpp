#include "render_command.hpp"

#include <algorithm>
#include <iterator>

#include <ostream>

#include "file_io.hpp"
#include "fixed.hpp"
#include "image_io.hpp"
#include "options.hpp"
#include "target.hpp"

namespace fxr::host {

const char* const kSceneUsage =
    "  --size WxH            frame size in pixels, 1..4096 each (default 240x240)\n"
    "  --mode MODE           wire | flat | gouraud (default gouraud)\n"
    "  --cull METHOD         scene (plane test, 6.1) | screen (orientation, 6.3) | none (default scene)\n"
    "  --eye X,Y,Z           eye O (default 1,1,3)\n"
    "  --target X,Y,Z        view point G (default 0,0,0)\n"
    "  --up X,Y,Z            view-up vector (default 0,1,0)\n"
    "  --fov DEG             vertical field of view as gluPerspective, instead of the lab's H = |O-G|\n"
    "  --light X,Y,Z         point light position (default -2,4,5)\n"
    "  --ambient IA,KA       ambient intensity 0-255 and coefficient 0-1 (default 255,0.2)\n"
    "  --diffuse II,KD       light intensity 0-255 and coefficient 0-1 (default 255,0.8)\n"
    "  --color RRGGBB        surface colour (default e8b06a)\n"
    "  --background RRGGBB   background colour (default 1c222e)\n"
    "  --winding POLICY      repair (turn each closed part outward, make each part consistent) | trust\n"
    "                        (the faces as the file winds them) (default repair; see fxr info)\n"
    "Scene coordinates must lie within +-1024.\n";

std::string render_usage() {
    return std::string("usage: fxr render [MODEL.obj] [options]\n"
                       "Renders MODEL.obj (default: a built-in cow) placed in [-1,1] to a PPM image.\n"
                       "  -o, --output FILE     image to write (default fxr.ppm; a name ending in .png writes PNG)\n"
                       "  --png                 also write a PNG beside the PPM (FILE with .png)\n"
                       "  --preset bench        the reference scene for comparisons (options after it still apply)\n"
                       "  --frames N            render the frame N times (for profilers), write the last\n"
                       "  --band-rows N         render in bands of N rows, each with band-sized colour and depth\n"
                       "                        buffers (strip rendering for small RAM; the same image)\n") +
           kSceneUsage;
}

Scene RenderOptions::default_scene() {
    Scene scene{};
    scene.camera = {{kOneQ16, kOneQ16, 3 * kOneQ16}, {0, 0, 0}, {0, kOneQ16, 0}, 0};
    scene.lighting = {{-2 * kOneQ16, 4 * kOneQ16, 5 * kOneQ16}, 255, kOneQ15 / 5, 255, kOneQ15 * 4 / 5};
    scene.mode = ShadeMode::gouraud;
    scene.cull = CullMode::scene;
    return scene;
}

void RenderOptions::apply_bench_preset() {
    width = 240;
    height = 240;
    scene.camera = {{0, 0, 3 * kOneQ16}, {0, 0, 0}, {0, kOneQ16, 0}, 2733436};  // 41.709 degrees
    scene.lighting = {{kOneQ16, kOneQ16, kOneQ16}, 255, kOneQ15 * 3 / 10, 255, kOneQ15 * 7 / 10, true};
    scene.cull = CullMode::scene;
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

bool ends_with(std::string_view text, std::string_view suffix) {
    return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

std::string png_name_beside(const std::string& ppm) {
    return (ends_with(ppm, ".ppm") ? ppm.substr(0, ppm.size() - 4) : ppm) + ".png";
}

} // namespace

std::optional<std::string> parse_render_options(std::span<const std::string_view> args, RenderOptions& options) {
    Scene& scene = options.scene;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view arg = args[i];
        if (arg == "--png") {
            options.png_beside = true;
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
                                                      "--preset", "--frames", "--winding", "--band-rows"};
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
            if (name == kModeNames.end()) return bad() + " (wire, flat or gouraud)";
            scene.mode = static_cast<ShadeMode>(name - kModeNames.begin());
        } else if (arg == "--winding") {
            const auto name = std::find(kWindingNames.begin(), kWindingNames.end(), value);
            if (name == kWindingNames.end()) return bad() + " (repair or trust)";
            options.winding = static_cast<WindingPolicy>(name - kWindingNames.begin());
        } else if (arg == "--cull") {
            const auto name = std::find(kCullNames.begin(), kCullNames.end(), value);
            if (name == kCullNames.end()) return bad() + " (scene, screen or none)";
            scene.cull = static_cast<CullMode>(name - kCullNames.begin());
        } else if (arg == "--eye" || arg == "--target" || arg == "--up" || arg == "--light") {
            const auto v = parse_vec3(value);
            const auto in_range = [](std::int32_t c) { return c >= -kMaxSceneQ16 && c <= kMaxSceneQ16; };
            if (!v || !in_range(v->x) || !in_range(v->y) || !in_range(v->z)) return bad() + " (X,Y,Z within +-1024)";
            (arg == "--eye" ? scene.camera.eye : arg == "--target" ? scene.camera.target
                            : arg == "--up" ? scene.camera.up : scene.lighting.light_position) = *v;
        } else if (arg == "--fov") {
            const auto fov = parse_q16(value);
            if (!fov || *fov < kMinFovQ16 || *fov >= 180 * kOneQ16) return bad() + " (degrees, 0.0625 up to 180)";
            scene.camera.fov_deg_q16 = *fov;
        } else if (arg == "--ambient" || arg == "--diffuse") {
            const auto pair = parse_pair(value);
            const bool ok = pair && (arg == "--ambient"
                                         ? to_light_term(*pair, scene.lighting.ambient_level, scene.lighting.ambient_k_q15)
                                         : to_light_term(*pair, scene.lighting.diffuse_level, scene.lighting.diffuse_k_q15));
            if (!ok) return bad() + " (LEVEL,K: an integer 0-255 and a coefficient 0-1)";
        } else if (arg == "--color" || arg == "--background") {
            const auto color = parse_color(value);
            if (!color) return bad() + " (RRGGBB in hexadecimal)";
            (arg == "--color" ? options.color : options.background) = *color;
        } else {
            return "unknown option " + std::string(arg);
        }
    }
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
    std::vector<std::uint16_t> intensities(body.vertex_count());
    const BandStorage storage{options.width, options.height, band_rows, band_pixels_storage, band_depth, bins,
                              &palette, pack_rgb565(options.background)};
    BandCopy copy{frame.pixels};
    const Status status = render_bands(body.body(), options.scene, {screen, intensities}, storage,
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
    return body.load(text, source, error, options.winding);
}

int run_render(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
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
    const bool png_only = ends_with(options.output, ".png");
    std::vector<OutputFile> files{{options.output, png_only ? encode_png(frame.pixels, frame.width, frame.height)
                                                            : encode_ppm(frame.pixels, frame.width, frame.height)}};
    if (options.png_beside && !png_only) {
        files.push_back({png_name_beside(options.output), encode_png(frame.pixels, frame.width, frame.height)});
    }
    if (!write_files_atomic(files, error)) {
        err << "fxr render: cannot write " << error << "\n";
        return 1;
    }
    out << "wrote " << options.output << (options.png_beside && !png_only ? " and " + png_name_beside(options.output) : "")
        << ": " << source << ", " << frame.width << "x" << frame.height << ", " << frame.stats.triangles
        << " faces: " << frame.stats.culled << " culled, " << frame.stats.rejected << " rejected (guard band), "
        << frame.stats.clipped << " clipped at the near plane, " << frame.stats.drawn << " drawn\n";
    if (!out.flush()) {
        err << "fxr render: cannot write to standard output\n";
        return 1;
    }
    return 0;
}

} // namespace fxr::host
