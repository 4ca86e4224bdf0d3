#include "scene_options.hpp"

#include <algorithm>

#include <fxr/fixed.hpp>

#include "options.hpp"

namespace fxr::host {

namespace {

constexpr OptionSpec kSizeOptionList[] = {
    {"--size", "WxH", "frame size in pixels, 1..4096 each (default 240x240)"},
};

constexpr OptionSpec kSceneOptionList[] = {
    {"--mode", "MODE", "wire | flat | gouraud | phong (default gouraud)"},
    {"--cull", "METHOD", "scene (plane test, 6.1) | screen (orientation, 6.3) | none (default scene)"},
    {"--eye", "X,Y,Z", "eye O (default 2,1.5,3)"},
    {"--target", "X,Y,Z",
     "view point G (default 0,0,0, the body's centre: the default square is\n"
     "fitted about it, so a G off the centre can move part of the body out)"},
    {"--up", "X,Y,Z", "the camera's view-up vector (default 0,1,0)"},
    {"--up-axis", "AXIS",
     "the model's own up: y | z | x | -y | -z | -x, turned to +y as it is\n"
     "placed (default y; z for most CAD and scan files, seen from below as y)"},
    {"--window", "HALF",
     "the lab's projection x H/z, y H/z (H = |O-G|) with the square\n"
     "[-HALF,HALF]^2 of the plane through G on the frame's shorter side, instead\n"
     "of the square fitted to the body's sphere (the default: the whole body\n"
     "shows, with a margin, from any --eye; nearer strengthens the perspective,\n"
     "farther flattens it, neither zooms). A fixed square grows with H: a\n"
     "smaller HALF zooms in; moving the eye does not zoom"},
    {"--ortho", "HALF",
     "orthographic (parallel) projection of the square [-HALF,HALF]^2 of view\n"
     "space on the frame's shorter side, as a CAD or isometric view; 0: fitted to\n"
     "the body's sphere, an eighth to spare"},
    {"--fov", "DEG",
     "vertical field of view as gluPerspective, instead of the lab's projection:\n"
     "moving --eye nearer zooms in, farther zooms out"},
    {"--light", "X,Y,Z[:RRGGBB]",
     "a point light (default -2,4,5); repeat for up to 8 lights. A colour\n"
     "makes the lighting RGB; without one the light is white at level II"},
    {"--sun", "X,Y,Z[:RRGGBB]", "a directional light shining from X,Y,Z (counts among the 8)"},
    {"--ambient", "IA,KA", "ambient intensity 0-255 and coefficient 0-1 (default 255,0.2)"},
    {"--diffuse", "II,KD", "light intensity 0-255 and coefficient 0-1 (default 255,0.8)"},
    {"--specular", "KS,N", "specular coefficient 0-1 and exponent n 0-1024 (6.8; default 0,1: none)"},
    {"--distance", "K", "weaken the lights with the distance r from the eye: (r0+K)/(r+K) (6.10)"},
    {"--range", "POLICY",
     "clamp (each channel at 255) | frame-max (scale the frame by its maximum;\n"
     "for still images: it flickers in animation) (default clamp)"},
    {"--rgb", "", "light in three channels even if no light has a colour"},
    {"--perspective", "", "perspective-correct interpolation (gouraud, phong)"},
    {"--color", "RRGGBB", "surface colour (default e8b06a)"},
    {"--background", "RRGGBB", "background colour (default 1c222e)"},
    {"--winding", "POLICY",
     "repair (turn each closed part outward, make each part consistent) | trust\n"
     "(the faces as the file winds them) (default repair; see fxr info)"},
    {"--weld", "",
     "merge vertices at equal positions always (default: when no face shares a\n"
     "vertex, as in meshes converted from STL; see fxr info)"},
    {"--no-weld", "", "never merge them: the vertices as the file gives them"},
    {"--open", "POLICY",
     "two-sided (faces of open parts seen from behind are drawn, lit from\n"
     "behind) | one-sided (culled like a closed body's) (default two-sided)"},
    {"--textures", "USE",
     "lit (the texel times the lighting) | unlit (every surface its colour, no\n"
     "light) | off (the materials' colours, no texture files read) (default lit)"},
    {"--sampling", "HOW", "nearest | bilinear: every texture's sampling (default nearest)"},
    {"--wrap", "HOW", "repeat | clamp: every texture's, outside [0,1] (default the MTL's -clamp, else repeat)"},
    {"--texture", "FILE", "a PNG or PPM texture on the body's texture coordinates (vt), over its materials'"},
    {"--texture-size", "N", "each texture resampled to at most N texels a side (1-4096), as fxr bake --texture-size"},
    {"--texture-mapping", "HOW",
     "perspective (texture coordinates by 1/z) | linear (on the screen) (default\n"
     "perspective)"},
    {"--normals", "FROM",
     "computed (from the faces, 6.4, split by smoothing groups and --crease) | file\n"
     "(the file's vn where every corner names one) (default computed)"},
    {"--crease", "DEG", "computed normals: faces more than DEG degrees apart (0-180) do not smooth into each other"},
    {"--preset", "bench", "the reference scene for comparisons (options after it still apply)"},
};

}  // namespace

const OptionTable kSizeOptions = kSizeOptionList;
const OptionTable kSceneOptions = kSceneOptionList;

std::string size_help() { return option_help(kSizeOptions); }

std::string scene_help() { return option_help(kSceneOptions) + "Scene coordinates must lie within +-1024.\n"; }

void SceneOptions::apply_bench_preset() {
    width = 240;
    height = 240;
    const Scene bench = bench_scene(scene.mode);
    scene.camera = bench.camera;
    scene.lighting = bench.lighting;
    scene.cull = bench.cull;
    body.open = OpenParts::one_sided;
    color = kBenchSurface;
    background = kBenchBackground;
}

namespace {

bool in_scene(const Vec3q16& v) {
    const auto ok = [](std::int32_t c) { return c >= -kMaxSceneQ16 && c <= kMaxSceneQ16; };
    return ok(v.x) && ok(v.y) && ok(v.z);
}

// "LEVEL,K": a whole level 0-255 and a coefficient 0-1 (rounded once to Q1.15, as the literal
// K_q15 is).
bool parse_light_term(std::string_view value, std::int32_t& level, Q15& k) {
    const auto fields = split_pair(value);
    if (!fields) return false;
    const auto whole = parse_q16(fields->first);
    const auto coefficient = parse_q15(fields->second);
    if (!whole || !coefficient || *whole < 0 || *whole > 255 * kOneQ16 || (*whole & (kOneQ16 - 1)) != 0) return false;
    level = *whole >> kQ16;
    k = *coefficient;
    return true;
}

// "X,Y,Z" or "X,Y,Z:RRGGBB".
std::optional<SceneOptions::GivenLight> parse_light(std::string_view value, bool directional) {
    const std::size_t colon = value.find(':');
    const auto position = parse_vec3(value.substr(0, colon));
    if (!position || !in_scene(*position)) return std::nullopt;
    if (directional && position->x == 0 && position->y == 0 && position->z == 0) return std::nullopt;
    SceneOptions::GivenLight light{*position, directional, std::nullopt};
    if (colon != std::string_view::npos) {
        light.color = parse_color(value.substr(colon + 1));
        if (!light.color) return std::nullopt;
    }
    return light;
}

// k * c / 255 rounded: a material coefficient tinted by a surface channel.
Q15 tinted(Q15 k, std::uint8_t channel) { return {(k.raw * channel + 127) / 255}; }

template <typename Enum, std::size_t N>
std::optional<Enum> named(const std::array<std::string_view, N>& names, std::string_view value) {
    const auto name = std::find(names.begin(), names.end(), value);
    if (name == names.end()) return std::nullopt;
    return static_cast<Enum>(name - names.begin());
}

}  // namespace

std::string cannot_render(Status status, const Camera& camera) {
    if (status != Status::bad_camera) return std::string("cannot render: ") + status_text(status);
    const Vec3q16& e = camera.eye;
    const Vec3q16& u = camera.up;
    const std::int64_t dx = std::int64_t{camera.target.x} - e.x, dy = std::int64_t{camera.target.y} - e.y,
                       dz = std::int64_t{camera.target.z} - e.z;
    if (dx == 0 && dy == 0 && dz == 0) return "cannot render: the eye equals the view point (--eye, --target)";
    if (u.x == 0 && u.y == 0 && u.z == 0) return "cannot render: the view-up is zero (--up)";
    const std::string up = q16_decimal(u.x) + "," + q16_decimal(u.y) + "," + q16_decimal(u.z);
    const auto magnitude = [](std::int64_t v) { return v < 0 ? -v : v; };
    const bool vertical = magnitude(dy) >= magnitude(dx) && magnitude(dy) >= magnitude(dz);
    // Seen from above, -z at the top of the frame (the default eye's far side); from below, +z.
    const std::string hint = vertical
                                 ? (dy < 0 ? " (a view from above: --up 0,0,-1)" : " (a view from below: --up 0,0,1)")
                                 : " (another --up, not along the line from the eye to the view point)";
    return "cannot render: the view-up " + up + " is parallel to the view direction" + hint;
}

Result<> apply_scene_argument(const Argument& argument, SceneOptions& options) {
    if (argument.option == nullptr) {
        if (options.model_path) return fail("more than one model given: " + std::string(argument.value));
        options.model_path = std::string(argument.value);
        return {};
    }
    const std::string_view arg = argument.option->name, value = argument.value;
    Scene& scene = options.scene;
    Lighting& l = scene.lighting;
    if (arg == "--rgb") {
        options.given.rgb = true;
    } else if (arg == "--perspective") {
        scene.perspective_correct = true;
    } else if (arg == "--weld" || arg == "--no-weld") {
        options.body.weld = arg == "--weld" ? Weld::always : Weld::never;
    } else if (arg == "--preset") {
        if (value != "bench") return fail(argument.bad_value() + " (bench)");
        options.apply_bench_preset();
    } else if (arg == "--size") {
        const auto size = parse_size(value);
        if (!size || size->first < 1 || size->second < 1 || size->first > kMaxFrameSide ||
            size->second > kMaxFrameSide) {
            return fail(argument.bad_value() + " (WxH, each 1.." + std::to_string(kMaxFrameSide) + ")");
        }
        options.width = size->first;
        options.height = size->second;
    } else if (arg == "--mode") {
        const auto mode = named<ShadeMode>(kModeNames, value);
        if (!mode) return fail(argument.bad_value() + " (wire, flat, gouraud or phong)");
        scene.mode = *mode;
    } else if (arg == "--up-axis") {
        const auto up = named<UpAxis>(kUpAxisNames, value);
        if (!up) return fail(argument.bad_value() + " (y, z, x, -y, -z or -x)");
        options.body.up = *up;
    } else if (arg == "--winding") {
        const auto winding = named<Winding>(kWindingNames, value);
        if (!winding) return fail(argument.bad_value() + " (repair or trust)");
        options.body.winding = *winding;
    } else if (arg == "--open") {
        const auto open = named<OpenParts>(kOpenNames, value);
        if (!open) return fail(argument.bad_value() + " (two-sided or one-sided)");
        options.body.open = *open;
    } else if (arg == "--cull") {
        const auto cull = named<CullMode>(kCullNames, value);
        if (!cull) return fail(argument.bad_value() + " (scene, screen or none)");
        scene.cull = *cull;
    } else if (arg == "--light" || arg == "--sun") {
        const auto light = parse_light(value, arg == "--sun");
        if (!light)
            return fail(argument.bad_value() + " (X,Y,Z within +-1024, optionally :RRGGBB" +
                        (arg == "--sun" ? "; not 0,0,0)" : ")"));
        if (options.given.lights.size() == static_cast<std::size_t>(kMaxLights)) {
            return fail("at most " + std::to_string(kMaxLights) + " lights (--light, --sun)");
        }
        options.given.lights.push_back(*light);
    } else if (arg == "--specular") {
        const auto fields = split_pair(value);
        const auto ks = fields ? parse_q15(fields->first) : std::nullopt;
        const auto n = fields ? parse_q16(fields->second) : std::nullopt;
        if (!ks || !n || *n < 0 || *n > kMaxShininess * kOneQ16 || (*n & (kOneQ16 - 1)) != 0) {
            return fail(argument.bad_value() + " (KS,N: a coefficient 0-1 and an integer 0-" +
                        std::to_string(kMaxShininess) + ")");
        }
        options.given.specular_k = *ks;
        l.shininess = *n >> kQ16;
    } else if (arg == "--distance") {
        const auto k = parse_q16(value);
        if (!k || *k < 0 || *k > kMaxSceneQ16) return fail(argument.bad_value() + " (K: a distance 0-1024)");
        l.distance_k = Q16{*k};
    } else if (arg == "--range") {
        if (value != "clamp" && value != "frame-max") return fail(argument.bad_value() + " (clamp or frame-max)");
        l.range = value == "clamp" ? RangePolicy::clamp : RangePolicy::frame_max;
    } else if (arg == "--eye" || arg == "--target" || arg == "--up") {
        const auto v = parse_vec3(value);
        if (!v || !in_scene(*v)) return fail(argument.bad_value() + " (X,Y,Z within +-1024)");
        (arg == "--eye" ? scene.camera.eye : arg == "--target" ? scene.camera.target : scene.camera.up) = *v;
    } else if (arg == "--window") {
        const auto half = parse_q16(value);
        if (!half || *half <= 0 || *half > kMaxSceneQ16)
            return fail(argument.bad_value() + " (HALF: a size above 0, up to 1024)");
        scene.camera.projection = Projection::lab_window(Q16{*half});
    } else if (arg == "--ortho") {
        const auto half = parse_q16(value);
        if (!half || *half < 0 || *half > kMaxSceneQ16)
            return fail(argument.bad_value() + " (HALF: a size 0-1024; 0 fits the body)");
        scene.camera.projection = Projection::orthographic(Q16{*half});
    } else if (arg == "--fov") {
        const auto fov = parse_q16(value);
        if (!fov || *fov < kMinFovQ16 || *fov >= 180 * kOneQ16)
            return fail(argument.bad_value() + " (degrees, 0.0625 up to 180)");
        scene.camera.projection = Projection::field_of_view(Q16{*fov});
    } else if (arg == "--ambient" || arg == "--diffuse") {
        std::int32_t level = 0;
        Q15 k{};
        if (!parse_light_term(value, level, k))
            return fail(argument.bad_value() + " (LEVEL,K: an integer 0-255 and a coefficient 0-1)");
        if (arg == "--ambient") {
            l.ambient_level = same_level(level);
            l.ambient_k = same_k(k);
        } else {  // the level of every light without a colour of its own, and kd
            for (LightSource& source : l.lights) source.level = same_level(level);
            l.diffuse_k = same_k(k);
        }
    } else if (arg == "--textures") {
        if (value != "lit" && value != "on" && value != "unlit" && value != "off")
            return fail(argument.bad_value() + " (lit, unlit or off)");
        scene.texturing.use = value == "off" ? TextureUse::off : value == "unlit" ? TextureUse::unlit : TextureUse::lit;
        options.textures.load = value != "off";
    } else if (arg == "--sampling") {
        if (value != "nearest" && value != "bilinear") return fail(argument.bad_value() + " (nearest or bilinear)");
        options.textures.sampling = value == "nearest" ? Sampling::nearest : Sampling::bilinear;
    } else if (arg == "--wrap") {
        if (value != "repeat" && value != "clamp") return fail(argument.bad_value() + " (repeat or clamp)");
        options.textures.wrap = value == "repeat" ? Wrap::repeat : Wrap::clamp;
    } else if (arg == "--texture") {
        options.textures.texture = std::string(value);
    } else if (arg == "--texture-size") {
        const auto side = parse_q16(value);
        if (!side || *side < kOneQ16 || *side > kMaxTextureSide * kOneQ16 || (*side & (kOneQ16 - 1)) != 0) {
            return fail(argument.bad_value() + " (N: a whole number of texels 1-" + std::to_string(kMaxTextureSide) +
                        ")");
        }
        options.textures.max_side = *side >> kQ16;
    } else if (arg == "--texture-mapping") {
        if (value != "perspective" && value != "linear") return fail(argument.bad_value() + " (perspective or linear)");
        scene.texturing.perspective = value == "perspective";
    } else if (arg == "--normals") {
        if (value != "computed" && value != "file") return fail(argument.bad_value() + " (computed or file)");
        options.body.normals = value == "file" ? Normals::file : Normals::computed;
    } else if (arg == "--crease") {
        const auto degrees = parse_q16(value);
        if (!degrees || *degrees < 0 || *degrees > 180 * kOneQ16)
            return fail(argument.bad_value() + " (degrees, 0-180)");
        options.body.crease = Q16{*degrees};
    } else if (arg == "--color" || arg == "--background") {
        const auto color = parse_color(value);
        if (!color) return fail(argument.bad_value() + " (RRGGBB in hexadecimal)");
        (arg == "--color" ? options.color : options.background) = *color;
    }
    return {};
}

void finish_scene_options(SceneOptions& options) {
    Lighting& l = options.scene.lighting;
    const SceneOptions::GivenLighting& given = options.given;
    const std::int32_t ii = l.lights[0].level[0];
    if (!given.lights.empty()) {
        l.light_count = static_cast<std::int32_t>(given.lights.size());
        for (std::size_t i = 0; i < given.lights.size(); ++i) {
            const SceneOptions::GivenLight& g = given.lights[i];
            const ChannelLevels level = g.color ? levels_of(*g.color) : same_level(ii);
            l.lights[i] = g.directional ? directional_light(g.position, level) : point_light(g.position, level);
        }
    }
    bool any_color = false;
    for (const SceneOptions::GivenLight& g : given.lights) any_color = any_color || g.color.has_value();
    l.rgb = given.rgb || any_color;
    if (given.specular_k) l.specular_k = same_k(*given.specular_k);
    options.given.ambient_k = l.ambient_k[0];
    options.given.diffuse_k = l.diffuse_k[0];
    if (l.rgb) {
        const std::uint8_t surface[kChannels] = {options.color.r, options.color.g, options.color.b};
        const Q15 ka = l.ambient_k[0], kd = l.diffuse_k[0];
        for (std::size_t c = 0; c < kChannels; ++c) {
            l.ambient_k[c] = tinted(ka, surface[c]);
            l.diffuse_k[c] = tinted(kd, surface[c]);
        }
    }
}

void fit_scene_to_body(SceneOptions& options, const Body& body) {
    Lighting& l = options.scene.lighting;
    if (!l.rgb || !kWithTextures || !has_surface(body)) return;
    l.ambient_k = same_k(options.given.ambient_k);
    l.diffuse_k = same_k(options.given.diffuse_k);
}

Result<> parse_scene_options(std::span<const std::string_view> args, SceneOptions& options) {
    std::vector<Argument> arguments;
    if (auto r = read_arguments(args, {kSizeOptions, kSceneOptions}, arguments); !r) return r;
    for (const Argument& argument : arguments) {
        if (auto r = apply_scene_argument(argument, options); !r) return r;
    }
    finish_scene_options(options);
    return {};
}

}  // namespace fxr::host
