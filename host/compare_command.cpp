#include "compare_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <ostream>
#include <unistd.h>

#include <fxr/detail/arithmetic.hpp>
#include <fxr/detail/view.hpp>
#include <fxr/fxr.hpp>

#include "bitmap_font.hpp"
#include "file_io.hpp"
#include "long_work.hpp"
#include "json.hpp"
#include "measure/measure_targets.hpp"
#include "options.hpp"
#include "png.hpp"
#include "reference/opengl.hpp"

namespace fxr::host {

const char* const kCompareHeadUsage =
    "usage: fxr compare [MODEL.obj] [scene options] [--diff FILE [--panels]] [--grid N] [--reference float|opengl]\n"
    "Renders MODEL.obj (default: the built-in cow) with the integer core and with the float reference\n"
    "(the same pipeline in double), or with --reference opengl with OpenGL (Mesa's OSMesa), and prints\n"
    "one line of JSON comparing them (covered_float and the like: the reference's, whichever it is):\n"
    "  covered_int, covered_float, coverage_mismatch (pixels covered by exactly one), mismatch_ratio\n"
    "    (coverage_mismatch / covered_int), coverage_iou (pixels both cover / pixels either covers);\n"
    "    coverage: the depth buffer in flat/gouraud, the lines in wire\n"
    "  max_abs_err, mean_abs_err, within_1: the core's 0-255 levels against the reference's intensities\n"
    "    rounded to the nearest level, over the pixels both cover (bad_pixels: mismatches + pixels > 1 off)\n"
    "  face_mismatch (not in wire mode): pixels both cover that show another face in each (an edge\n"
    "    on the other side of the pixel centre, or two surfaces ordered the other way);\n"
    "    max_abs_err_same_face and within_1_same_face: the level figures over the pixels that show\n"
    "    the same face (the shading); max_abs_err_shading, within_1_shading, mean_abs_err_shading:\n"
    "    the same without faces thinner than half a pixel and pixels lit within 2^-9 of a terminator\n"
    "    with a specular term\n"
    "  coverage_mismatch_1px: coverage mismatches with nothing of the other within one pixel (wire)\n"
    "  psnr_levels_db: the shading error as a PSNR, the core's 0-255 levels against the reference's\n"
    "    unrounded intensities over the pixels both cover (null when equal)\n"
    "  within_565: fraction of all pixels whose RGB565 fields are equal or one step apart (core against\n"
    "    the reference's RGB565 image); psnr_rgb565_db: the core's RGB565 image against the reference's\n"
    "    8-bit image not rounded to RGB565, all pixels: mostly the RGB565 rounding (null when equal)\n"
    "  vertex_err_px, vertex_err_mean_px: the largest and the mean distance between a vertex projected\n"
    "    by the core and by the reference (opengl: gluProject with GL's matrices)\n"
    "  eye, and with --grid worst_eye's positions: arrays [x, y, z]\n"
    "  rgb lighting: the level figures take each pixel's worst channel; channels: R, G, B each alone\n"
    "  a body with a surface (materials, vertex colours, textures): three channels, and surface, fields\n"
    "    (the core's RGB565 pixels against the reference's unrounded fields, in steps of each field,\n"
    "    over the pixels the *_shading figures are over: pixels, max_step, mean_step, within_1),\n"
    "    textured_fields (the same where both sample points fall in the same texel) and, textured,\n"
    "    texels (pixels showing the same textured face; other_ratio: their share whose sample point\n"
    "    falls in another texel than the reference's, far_ratio: more than one texel step away)\n"
    "Scene options, as for fxr render:\n";

namespace {

constexpr OptionSpec kCompareOptions[] = {
    {"--diff", "FILE",
     "write a heat map (.ppm or .png): black equal, grey brighter with the level\n"
     "error (64 a level), magenta where only one of the two covers the pixel"},
    {"--grid", "N",
     "N eyes (1..1024) orbiting the target at the distance of --eye: azimuths\n"
     "360k/N degrees about up, elevation sines 0.9(1-(2k+1)/N); prints the worst\n"
     "of each figure (covered_*: the fewest) and worst_eye, the eye of each;\n"
     "--diff then maps the position with the most bad pixels"},
    {"--panels", "",
     "the --diff file shows core | reference | heat map side by side, labelled\n"
     "fxr | float or opengl | |error| in their top-left corners"},
    {"--reference", "WHICH",
     "float (default): the float reference, the core's pipeline in double;\n"
     "opengl: the scene drawn by OpenGL (Mesa's OSMesa, fixed-function GL: the\n"
     "lab's matrices loaded, or gluLookAt + gluPerspective with --fov; the float\n"
     "reference's lighting per vertex or face); wire, flat and gouraud, no\n"
     "textures. GL interpolates colours perspective-correct: --perspective makes\n"
     "the core's gouraud the same (docs/opengl.md)"},
};

constexpr std::string_view kWritesNoFrame = "is not for fxr compare: it writes no frame (see --diff)";
constexpr RefusedOption kFrameOptions[] = {
    {"-o", kWritesNoFrame}, {"--output", kWritesNoFrame}, {"--png", kWritesNoFrame}};

}  // namespace

std::string compare_usage() {
    return kCompareHeadUsage + size_help() + scene_help() + "Compare options:\n" + option_help(kCompareOptions);
}

namespace {

constexpr int kMaxGrid = 1024;

std::uint8_t nearest_level(float intensity) {
    return static_cast<std::uint8_t>(std::clamp(std::floor(static_cast<double>(intensity) + 0.5), 0.0, 255.0));
}

std::int32_t to_q16(double v) {
    const double limit = static_cast<double>(kMaxSceneQ16) + 1;
    return static_cast<std::int32_t>(std::lround(std::clamp(v * kOneQ16, -limit, limit)));
}

std::string eye_text(const Vec3q16& v) { return q16_decimal(v.x) + "," + q16_decimal(v.y) + "," + q16_decimal(v.z); }

}  // namespace

// ---- the core's levels ----

Result<> render_levels(const LoadedBody& body, const RenderOptions& options, LevelFrame& frame) {
    const std::size_t pixels = static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height);
    frame.width = options.width;
    frame.height = options.height;
    frame.channels = three_channels(body, options) ? kChannels : 1;
    frame.levels.assign(pixels * static_cast<std::size_t>(frame.channels), 0);
    std::vector<std::uint16_t> depth(pixels);
    frame.faces.assign(pixels, kNoFace);
    FaceIdTarget faces{frame.faces, depth, options.width, options.height};
    faces.clear();
    RenderStats face_stats{};
    if (auto r = render_into(body, options.scene, faces, face_stats); !r) return r;
    // The levels last, so that `depth` is theirs for the coverage below.
    if (frame.channels == kChannels) {
        Levels888Target target{frame.levels, depth, options.width, options.height};
        target.clear();
        if (auto r = render_into(body, options.scene, target, frame.stats); !r) return r;
    } else {
        Intensity8Target target{frame.levels, depth, options.width, options.height};
        target.clear();
        if (auto r = render_into(body, options.scene, target, frame.stats); !r) return r;
    }
    frame.covered.assign(pixels, 0);
    const bool wire = options.scene.mode == ShadeMode::wire;
    const auto channels = static_cast<std::size_t>(frame.channels);
    for (std::size_t i = 0; i < pixels; ++i) {
        // Wire lines are level 255 in every channel.
        frame.covered[i] = (wire ? frame.levels[channels * i] != 0 : depth[i] != kDepthFar) ? 1 : 0;
    }
    return {};
}

bool three_channels(const LoadedBody& body, const RenderOptions& options) {
    return options.scene.lighting.rgb || (kWithTextures && has_surface(body.body()));
}

void reference_levels(const ReferenceFrame& frame, std::vector<std::uint8_t>& levels,
                      std::vector<std::uint8_t>& covered) {
    const std::size_t pixels = frame.intensity.size();
    const std::size_t channels = frame.rgb ? kChannels : 1;
    levels.assign(channels * pixels, 0);
    covered.assign(pixels, 0);
    for (std::size_t i = 0; i < pixels; ++i) {
        if (std::isnan(frame.intensity[i])) continue;
        covered[i] = 1;
        if (!frame.rgb) {
            levels[i] = nearest_level(frame.intensity[i]);
            continue;
        }
        for (std::size_t c = 0; c < channels; ++c)
            levels[channels * i + c] = nearest_level(frame.channels[channels * i + c]);
    }
}

// ---- the metrics ----

namespace {

// Whether any pixel in the 3x3 neighbourhood of pixel i (itself included) is covered.
bool covered_near(std::span<const std::uint8_t> covered, int width, int height, std::size_t i) {
    const long x = static_cast<long>(i % static_cast<std::size_t>(width));
    const long y = static_cast<long>(i / static_cast<std::size_t>(width));
    for (long ny = std::max(0L, y - 1); ny <= std::min(long{height} - 1, y + 1); ++ny) {
        for (long nx = std::max(0L, x - 1); nx <= std::min(long{width} - 1, x + 1); ++nx) {
            if (covered[static_cast<std::size_t>(ny * width + nx)] != 0) return true;
        }
    }
    return false;
}

}  // namespace

namespace {

// The error of pixel i: the largest over the channels, or one channel's.
int level_error(const LevelView& core, const LevelView& reference, std::size_t i, std::optional<int> channel) {
    const auto channels = static_cast<std::size_t>(core.channels);
    int error = 0;
    for (std::size_t c = 0; c < channels; ++c) {
        if (channel && static_cast<std::size_t>(*channel) != c) continue;
        const std::size_t k = channels * i + c;
        error = std::max(error, std::abs(int{core.levels[k]} - int{reference.levels[k]}));
    }
    return error;
}

}  // namespace

LevelMetrics compare_levels(int width, int height, const LevelView& core, const LevelView& reference,
                            const IllConditioned& left_out, std::optional<int> channel) {
    LevelMetrics m;
    std::size_t within = 0, same_face = 0, within_same_face = 0, shading = 0, within_shading = 0;
    std::uint64_t error_sum = 0, shading_error_sum = 0;
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    if (core.channels < 1 || core.channels != reference.channels) return m;
    if (channel && (*channel < 0 || *channel >= core.channels)) return m;
    const std::size_t levels = n * static_cast<std::size_t>(core.channels);
    for (const LevelView* view : {&core, &reference}) {
        if (view->levels.size() < levels || view->covered.size() < n || view->faces.size() < n) return m;
    }
    for (std::size_t i = 0; i < n; ++i) {
        const bool a = core.covered[i] != 0, b = reference.covered[i] != 0;
        m.covered_int += a ? 1 : 0;
        m.covered_float += b ? 1 : 0;
        if (a != b) {
            ++m.coverage_mismatch;
            const LevelView& other = a ? reference : core;
            if (!covered_near(other.covered, width, height, i)) ++m.coverage_mismatch_1px;
            continue;
        }
        if (!a) continue;
        ++m.both_covered;
        const int error = level_error(core, reference, i, channel);
        m.max_abs_err = std::max(m.max_abs_err, error);
        error_sum += static_cast<std::uint64_t>(error);
        within += error <= 1 ? 1 : 0;
        if (core.faces[i] != reference.faces[i]) {
            ++m.face_mismatch;
            continue;
        }
        ++same_face;
        m.max_abs_err_same_face = std::max(m.max_abs_err_same_face, error);
        within_same_face += error <= 1 ? 1 : 0;
        const std::uint32_t face = core.faces[i];
        if (face < left_out.faces.size() && left_out.faces[face] != 0) continue;
        if (i < left_out.pixels.size() && left_out.pixels[i] != 0) continue;
        ++shading;
        m.max_abs_err_shading = std::max(m.max_abs_err_shading, error);
        within_shading += error <= 1 ? 1 : 0;
        shading_error_sum += static_cast<std::uint64_t>(error);
    }
    if (m.both_covered > 0) {
        m.mean_abs_err = static_cast<double>(error_sum) / static_cast<double>(m.both_covered);
        m.within_1 = static_cast<double>(within) / static_cast<double>(m.both_covered);
    }
    if (same_face > 0) m.within_1_same_face = static_cast<double>(within_same_face) / static_cast<double>(same_face);
    if (shading > 0) {
        m.within_1_shading = static_cast<double>(within_shading) / static_cast<double>(shading);
        m.mean_abs_err_shading = static_cast<double>(shading_error_sum) / static_cast<double>(shading);
    }
    m.bad_pixels = m.coverage_mismatch + (m.both_covered - within);
    const std::size_t either = m.both_covered + m.coverage_mismatch;
    if (either > 0) m.coverage_iou = static_cast<double>(m.both_covered) / static_cast<double>(either);
    return m;
}

std::vector<std::uint8_t> thin_faces(const ReferenceBody& body, const ReferenceFrame& frame) {
    std::vector<std::uint8_t> thin(body.triangles.size(), 0);
    for (std::size_t i = 0; i < body.triangles.size(); ++i) {
        const Triangle& t = body.triangles[i];
        const glm::dvec2 a = frame.projected[t.a], b = frame.projected[t.b], c = frame.projected[t.c];
        // The smallest altitude: twice the area over the longest side.
        const double area2 = std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
        const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
        thin[i] = area2 < 0.5 * longest ? 1 : 0;  // NaN corners (not drawable) compare false: not drawn
    }
    return thin;
}

std::vector<std::uint8_t> terminator_pixels(const ReferenceFrame& frame) {
    std::vector<std::uint8_t> marked(frame.terminator.size(), 0);
    for (std::size_t i = 0; i < marked.size(); ++i) marked[i] = frame.terminator[i] < kTerminatorMargin ? 1 : 0;
    return marked;
}

namespace {

// Whether pixel i shows the same face in both, a face not left out, at a pixel not left out.
bool same_face_shading(std::span<const std::uint32_t> core_faces, const ReferenceFrame& frame,
                       const IllConditioned& left_out, std::size_t i) {
    const std::uint32_t face = frame.face[i];
    if (face == kNoFace || core_faces[i] != face) return false;
    if (face < left_out.faces.size() && left_out.faces[face] != 0) return false;
    return !(i < left_out.pixels.size() && left_out.pixels[i] != 0);
}

// Steps between two texel indices along an axis of `size` texels: under repeat the shorter way
// round (the texture's last texel is next to its first).
int texel_steps(int a, int b, int size, Wrap wrap) {
    const int d = std::abs(a - b);
    return wrap == Wrap::repeat ? std::min(d, size - d) : d;
}

}  // namespace

FieldMetrics compare_fields(std::span<const std::uint16_t> core565, std::span<const std::uint32_t> core_faces,
                            const ReferenceFrame& frame, const IllConditioned& left_out, FieldPixels which,
                            std::span<const std::int32_t> core_texels) {
    FieldMetrics m;
    const std::size_t n = frame.face.size();
    if (core565.size() < n || core_faces.size() < n || frame.fields.size() < 3 * n || frame.texels.size() < 2 * n)
        return m;
    if (!core_texels.empty() && core_texels.size() < 2 * n) return m;
    const auto same_texel = [&](std::size_t i) {
        return core_texels.empty() ||
               (core_texels[2 * i] == frame.texels[2 * i] && core_texels[2 * i + 1] == frame.texels[2 * i + 1]);
    };
    double sum = 0;
    std::size_t within = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!same_face_shading(core_faces, frame, left_out, i)) continue;
        if (which == FieldPixels::textured && (frame.texels[2 * i] < 0 || !same_texel(i))) continue;
        const std::uint16_t c = core565[i];
        const double core[3] = {static_cast<double>(c >> 11), static_cast<double>((c >> 5) & 0x3F),
                                static_cast<double>(c & 0x1F)};
        bool near = true;
        for (std::size_t k = 0; k < 3; ++k) {
            const double step = std::abs(core[k] - static_cast<double>(frame.fields[3 * i + k]));
            m.max_step = std::max(m.max_step, step);
            sum += step;
            near = near && step <= 1;
        }
        ++m.pixels;
        within += near ? 1 : 0;
    }
    if (m.pixels > 0) {
        m.mean_step = sum / (3.0 * static_cast<double>(m.pixels));
        m.within_1 = static_cast<double>(within) / static_cast<double>(m.pixels);
    }
    return m;
}

namespace {

// Textures of the body's sizes and wraps whose texels are their own indices (x + y W), sampled
// nearest; false where one has more than 65536 texels. `texels` holds what `textures` point into.
bool index_textures(const Body& core, std::vector<std::vector<std::uint16_t>>& texels, std::vector<Texture>& textures) {
    texels.clear();
    textures.clear();
    for (const Texture& texture : core.textures) {
        const std::size_t count = static_cast<std::size_t>(texture.width) * static_cast<std::size_t>(texture.height);
        if (count > 0x10000) return false;
        texels.emplace_back(count);
        for (std::size_t k = 0; k < count; ++k) texels.back()[k] = static_cast<std::uint16_t>(k);
        textures.push_back({texels.back(), texture.width, texture.height, Sampling::nearest, texture.wrap});
    }
    return true;
}

// The scene lit by the ambient term of level 255 alone: on a white material every pixel's level is
// 255, whose modulation (256) keeps the texel as it is, in every mode. (Not TextureUse::unlit:
// its Phong path reads the normals' attributes as texture coordinates, accuracy_textures_test.cpp's
// TexturedAccuracyKnownIssue.)
Scene texel_scene(const Scene& given) {
    Scene scene = given;
    scene.texturing.use = TextureUse::lit;
    scene.lighting = Lighting{};
    scene.lighting.ambient_level = same_level(255);
    scene.lighting.ambient_k = same_k(Q15{kOneQ15});
    scene.lighting.light_count = 0;
    return scene;
}

}  // namespace

Result<> core_texels(const LoadedBody& body, const RenderOptions& options, std::span<const std::uint32_t> faces,
                     std::vector<std::int32_t>& texels, bool& measured) {
    measured = false;
    texels.clear();
    const Body& core = body.body();
    if (core.textures.empty() || core.uvs.empty() || options.scene.texturing.use == TextureUse::off) return {};
    std::vector<std::vector<std::uint16_t>> indices;
    std::vector<Texture> textures;
    if (!index_textures(core, indices, textures)) return {};
    // The same faces, every material white with its texture, no vertex colours.
    std::vector<Material> white;
    for (const Material& m : core.materials) {
        Material w = kDefaultMaterial;
        w.texture = m.texture;
        white.push_back(w);
    }
    Body index_body = core;
    index_body.colors = {};
    index_body.materials = white;
    index_body.textures = textures;
    const std::size_t pixels = static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height);
    std::vector<std::uint16_t> index(pixels), depth(pixels);
    Rgb565Target target{index, depth, options.width, options.height};
    target.clear();
    RenderStats stats{};
    if (auto r = render_into(index_body, texel_scene(options.scene), target, stats); !r) return r;
    // Each textured pixel's index, by the width of its face's texture.
    texels.assign(2 * pixels, -1);
    for (std::size_t i = 0; i < pixels && i < faces.size(); ++i) {
        const std::uint32_t face = faces[i];
        if (depth[i] == kDepthFar || face >= core.triangles.size() || core.materials.empty()) continue;
        const Material& m = core.materials[core.face_materials.empty() ? 0 : core.face_materials[face]];
        if (m.texture == kNoTexture || m.texture >= core.textures.size()) continue;
        const Texture& texture = core.textures[m.texture];
        if (index[i] >= texture.width * texture.height)
            return fail("the core's texel index " + std::to_string(index[i]) + " is beyond its texture");
        texels[2 * i] = index[i] % texture.width;
        texels[2 * i + 1] = index[i] / texture.width;
    }
    measured = true;
    return {};
}

TexelMetrics compare_texels(std::span<const std::int32_t> core_texels, std::span<const std::uint32_t> core_faces,
                            const ReferenceFrame& frame, const ReferenceBody& reference,
                            std::span<const std::uint8_t> thin) {
    TexelMetrics m;
    const std::size_t n = frame.face.size();
    if (core_texels.size() < 2 * n || core_faces.size() < n || frame.texels.size() < 2 * n) return m;
    const IllConditioned thin_faces_only{thin, {}};
    for (std::size_t i = 0; i < n; ++i) {
        if (!same_face_shading(core_faces, frame, thin_faces_only, i)) continue;
        const std::int32_t rx = frame.texels[2 * i], ry = frame.texels[2 * i + 1];
        const std::int32_t cx = core_texels[2 * i], cy = core_texels[2 * i + 1];
        const std::uint32_t face = frame.face[i];
        if (rx < 0 || cx < 0 || face >= frame.face_textures.size() || frame.face_textures[face] < 0) continue;
        const ReferenceTexture& texture = reference.textures[static_cast<std::size_t>(frame.face_textures[face])];
        const int dx = texel_steps(cx, rx, texture.width, texture.wrap),
                  dy = texel_steps(cy, ry, texture.height, texture.wrap);
        ++m.pixels;
        m.other += dx > 0 || dy > 0 ? 1 : 0;
        m.far += dx > 1 || dy > 1 ? 1 : 0;
    }
    return m;
}

ImageMetrics compare_images(std::span<const std::uint16_t> core565, std::span<const std::uint16_t> ref565,
                            std::span<const std::uint8_t> ref888) {
    ImageMetrics m;
    const std::size_t n = std::min({core565.size(), ref565.size(), ref888.size() / 3});
    if (n == 0) return m;
    std::size_t within = 0;
    std::uint64_t squared = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const auto step = [&](int shift, int mask) {
            return std::abs(((core565[i] >> shift) & mask) - ((ref565[i] >> shift) & mask));
        };
        if (step(11, 0x1F) <= 1 && step(5, 0x3F) <= 1 && step(0, 0x1F) <= 1) ++within;
        const Rgb888 c = expand_rgb565(core565[i]);
        for (int k = 0; k < 3; ++k) {
            const int d = int{k == 0 ? c.r : k == 1 ? c.g : c.b} - int{ref888[3 * i + static_cast<std::size_t>(k)]};
            squared += static_cast<std::uint64_t>(d * d);
        }
    }
    m.within_565 = static_cast<double>(within) / static_cast<double>(n);
    if (squared > 0) {
        const double mse = static_cast<double>(squared) / (3.0 * static_cast<double>(n));
        m.psnr_rgb565_db = 10 * std::log10(255.0 * 255.0 / mse);
    }
    return m;
}

std::optional<double> levels_psnr_db(const LevelView& core, const ReferenceFrame& frame) {
    const std::span<const float> values = frame.rgb ? frame.channels : frame.intensity;
    const auto channels = static_cast<std::size_t>(core.channels);
    const std::size_t pixels = std::min(core.covered.size(), frame.intensity.size());
    if (channels != (frame.rgb ? kChannels : 1) || core.levels.size() < channels * pixels ||
        values.size() < channels * pixels) {
        return std::nullopt;
    }
    double squared = 0;
    std::size_t compared = 0;
    for (std::size_t i = 0; i < pixels; ++i) {
        if (core.covered[i] == 0 || std::isnan(frame.intensity[i])) continue;
        for (std::size_t c = 0; c < channels; ++c) {
            const std::size_t k = channels * i + c;
            const double d = core.levels[k] - std::clamp(static_cast<double>(values[k]), 0.0, 255.0);
            squared += d * d;
            ++compared;
        }
    }
    if (compared == 0 || squared == 0) return std::nullopt;
    return 10 * std::log10(255.0 * 255.0 / (squared / static_cast<double>(compared)));
}

double vertex_error_px(const LoadedBody& body, const Scene& scene, int width, int height, const ReferenceFrame& frame,
                       std::size_t& compared, std::size_t& drawable_mismatch, double* mean_px) {
    compared = 0;
    drawable_mismatch = 0;
    if (mean_px != nullptr) *mean_px = 0;
    detail::View view{};
    if (detail::make_view(scene.camera, {width, height}, scene.bounds.value_or(body.body().bounds), view) != Status::ok)
        return 0;
    double worst = 0, sum = 0;
    const std::span<const Vec3q16> positions = body.body().positions;
    for (std::size_t v = 0; v < positions.size() && v < frame.projected.size(); ++v) {
        const ScreenVertex s = detail::project(view, positions[v]);
        const glm::dvec2 r = frame.projected[v];
        const bool reference_drawable = !std::isnan(r.x) && !std::isnan(r.y);
        if (s.drawable != reference_drawable) ++drawable_mismatch;
        if (!s.drawable || !reference_drawable) continue;
        ++compared;
        // Screen coordinates carry kSubpixelBits fractional bits (24.8).
        const double distance =
            std::hypot(std::ldexp(s.x_q8, -kSubpixelBits) - r.x, std::ldexp(s.y_q8, -kSubpixelBits) - r.y);
        worst = std::max(worst, distance);
        sum += distance;
    }
    if (mean_px != nullptr && compared > 0) *mean_px = sum / static_cast<double>(compared);
    return worst;
}

std::vector<std::uint8_t> diff_image(std::span<const std::uint8_t> int_levels,
                                     std::span<const std::uint8_t> int_covered,
                                     std::span<const std::uint8_t> float_levels,
                                     std::span<const std::uint8_t> float_covered, int channels) {
    const auto per_pixel = static_cast<std::size_t>(std::max(channels, 1));
    const std::size_t n = std::min(
        {int_levels.size() / per_pixel, int_covered.size(), float_levels.size() / per_pixel, float_covered.size()});
    std::vector<std::uint8_t> rgb(3 * n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const bool a = int_covered[i] != 0, b = float_covered[i] != 0;
        if (a != b) {
            rgb[3 * i] = 0xFF;
            rgb[3 * i + 2] = 0xFF;
        } else if (a) {
            int error = 0;
            for (std::size_t c = 0; c < per_pixel; ++c) {
                const std::size_t k = per_pixel * i + c;
                error = std::max(error, std::abs(int{int_levels[k]} - int{float_levels[k]}));
            }
            const auto grey = static_cast<std::uint8_t>(std::min(255, 64 * error));
            rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = grey;
        }
    }
    return rgb;
}

// ---- one scene, a grid of scenes ----

int panel_label_scale(int height) { return std::clamp(height / 100, 1, 4); }

void label_panels(std::span<std::uint8_t> panels, int width, int height, ReferenceKind against) {
    const std::string_view labels[] = {"fxr", kReferenceNames[static_cast<std::size_t>(against)], kHeatMapLabel};
    const int scale = panel_label_scale(height);
    for (int k = 0; k < 3; ++k) {
        draw_label(panels, 3 * width, height, k * width + scale, scale, (k + 1) * width, labels[k], scale);
    }
}

Result<> check_reference(ReferenceKind kind, bool opengl_built, const ReferenceBody& body, const Scene& scene) {
    if (kind != ReferenceKind::opengl) return {};
    if (!opengl_built) return fail("--reference opengl: " + std::string(kNoOpenGLReference));
    return check_opengl_support(body, scene);
}

Result<> compare_scene(const LoadedBody& body, const ReferenceBody& reference, const RenderOptions& options,
                       CompareResult& result, std::vector<std::uint8_t>* diff, bool panels, ReferenceKind against) {
    Frame frame;
    if (auto r = render_frame(body, options, frame); !r) return r;
    LevelFrame levels;
    if (auto r = render_levels(body, options, levels); !r) return r;
    ReferenceFrame float_frame, gl_frame;
    const Status status = render_reference(reference, options, float_frame);
    if (status != Status::ok) return fail(std::string("cannot render the reference: ") + status_text(status));
    result.renderer.clear();
    if (against == ReferenceKind::opengl) {
        if (auto r = render_opengl(reference, options, float_frame, gl_frame, &result.renderer); !r) return r;
    }
    const ReferenceFrame& ref = against == ReferenceKind::opengl ? gl_frame : float_frame;
    std::vector<std::uint8_t> ref_levels, ref_covered;
    reference_levels(ref, ref_levels, ref_covered);
    const int channels = levels.channels;
    const LevelView core_view{levels.levels, levels.covered, levels.faces, channels};
    const LevelView reference_view{ref_levels, ref_covered, ref.face, ref.rgb ? kChannels : 1};
    const std::vector<std::uint8_t> thin = thin_faces(reference, ref), terminator = terminator_pixels(ref);
    const IllConditioned left_out{thin, terminator};
    result.levels = compare_levels(options.width, options.height, core_view, reference_view, left_out);
    result.channel_levels.clear();
    for (int c = 0; channels > 1 && c < channels; ++c) {
        result.channel_levels.push_back(
            compare_levels(options.width, options.height, core_view, reference_view, left_out, c));
    }
    result.psnr_levels_db = levels_psnr_db(core_view, ref);
    result.image = compare_images(frame.pixels, ref.rgb565, ref.rgb888);
    result.vertex_err_px = vertex_error_px(body, options.scene, options.width, options.height, ref,
                                           result.vertices_compared, result.vertex_drawable_mismatch,
                                           &result.vertex_err_mean_px);
    result.surface = ref.surface && options.scene.mode != ShadeMode::wire;
    if (result.surface) {
        result.fields = compare_fields(frame.pixels, levels.faces, ref, left_out, FieldPixels::all);
        std::vector<std::int32_t> texels;
        if (auto r = core_texels(body, options, levels.faces, texels, result.texels_measured); !r) return r;
        if (result.texels_measured) result.texels = compare_texels(texels, levels.faces, ref, reference, thin);
        result.textured_fields =
            compare_fields(frame.pixels, levels.faces, ref, left_out, FieldPixels::textured, texels);
    }
    if (diff == nullptr) return {};
    const std::vector<std::uint8_t> heat = diff_image(levels.levels, levels.covered, ref_levels, ref_covered, channels);
    if (!panels) {
        *diff = heat;
        return {};
    }
    const std::vector<unsigned char> core_rgb = to_rgb888(frame.pixels);
    const std::size_t row = 3 * static_cast<std::size_t>(options.width);
    const std::vector<std::uint8_t>* const pictures[] = {&core_rgb, &ref.rgb888, &heat};
    diff->clear();
    for (std::size_t y = 0; y < static_cast<std::size_t>(options.height); ++y) {
        for (const std::vector<std::uint8_t>* picture : pictures) {
            diff->insert(diff->end(), picture->begin() + static_cast<long>(y * row),
                         picture->begin() + static_cast<long>((y + 1) * row));
        }
    }
    label_panels(*diff, options.width, options.height, against);
    return {};
}

std::vector<Vec3q16> grid_eyes(const Camera& camera, int n) {
    const glm::dvec3 eye = from_q16(camera.eye), target = from_q16(camera.target);
    glm::dvec3 up = from_q16(camera.up);
    up = glm::length(up) > 0 ? glm::normalize(up) : glm::dvec3(0, 1, 0);
    const glm::dvec3 offset = eye - target;
    const double distance = glm::length(offset);
    // The azimuth origin: the eye's offset with its component along up removed, or any
    // perpendicular to up when the eye sits on the up axis.
    glm::dvec3 a = offset - glm::dot(offset, up) * up;
    if (glm::length(a) <= 1e-9 * std::max(distance, 1.0)) {
        a = glm::cross(up, std::abs(up.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0));
    }
    a = glm::normalize(a);
    const glm::dvec3 b = glm::cross(up, a);
    const double pi = std::acos(-1.0);
    std::vector<Vec3q16> eyes;
    for (int k = 0; k < n; ++k) {
        const double azimuth = 2 * pi * k / n;
        const double sine = 0.9 * (1 - (2.0 * k + 1) / n);
        const double cosine = std::sqrt(1 - sine * sine);
        const glm::dvec3 p = target + distance * (cosine * (std::cos(azimuth) * a + std::sin(azimuth) * b) + sine * up);
        eyes.push_back({to_q16(p.x), to_q16(p.y), to_q16(p.z)});
    }
    return eyes;
}

Result<> parse_compare_options(std::span<const std::string_view> args, CompareOptions& options) {
    std::vector<Argument> arguments;
    if (auto r = read_arguments(args, {kCompareOptions, kSizeOptions, kSceneOptions}, arguments, kFrameOptions); !r) {
        return r;
    }
    for (const Argument& a : arguments) {
        if (a.is("--panels")) {
            options.panels = true;
        } else if (a.is("--diff")) {
            const auto format = image_format(a.value);
            if (!format || *format == ImageFormat::gif)
                return fail(a.bad_value() + " (an image name ending in .ppm or .png)");
            options.diff = std::string(a.value);
        } else if (a.is("--reference")) {
            const auto* name = std::find(std::begin(kReferenceNames), std::end(kReferenceNames), a.value);
            if (name == std::end(kReferenceNames)) return fail(a.bad_value() + " (float or opengl)");
            options.reference = static_cast<ReferenceKind>(name - std::begin(kReferenceNames));
        } else if (a.is("--grid")) {
            const auto n = parse_count(a.value);
            if (!n || *n < 1 || *n > kMaxGrid)
                return fail(a.bad_value() + " (a count, 1.." + std::to_string(kMaxGrid) + ")");
            options.grid = *n;
        } else if (auto r = apply_scene_argument(a, options.render); !r) {
            return r;
        }
    }
    finish_scene_options(options.render);
    return {};
}

Result<> run_comparison(const LoadedBody& body, const ReferenceBody& reference, const CompareOptions& options,
                        CompareSummary& summary, std::vector<std::uint8_t>* diff, std::ostream* progress) {
    const std::vector<Vec3q16> eyes = options.grid > 0 ? grid_eyes(options.render.scene.camera, options.grid)
                                                       : std::vector<Vec3q16>{options.render.scene.camera.eye};
    std::optional<LongWork> work;
    if (progress != nullptr) work.emplace(*progress, "fxr compare", "eye", eyes.size());
    summary = CompareSummary{};
    summary.positions = static_cast<int>(eyes.size());
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double psnr_levels = kInf, psnr_rgb565 = kInf;
    CompareSummary::Eyes& at = summary.worst_eye;
    for (std::size_t k = 0; k < eyes.size(); ++k) {
        if (work && !work->step(k)) {
            work->clear_line();
            return fail(work->stopped_message());  // "stopped by signal ..."
        }
        RenderOptions position = options.render;
        position.scene.camera.eye = eyes[k];
        CompareResult r;
        std::vector<std::uint8_t> heat;
        if (auto compared = compare_scene(body, reference, position, r, diff != nullptr ? &heat : nullptr,
                                          options.panels, options.reference);
            !compared) {
            return fail(options.grid > 0 ? "at eye " + eye_text(eyes[k]) + ": " + compared.error() : compared.error());
        }
        const bool first = k == 0;
        const Vec3q16& eye = eyes[k];
        const auto most = [&](auto value, auto& worst, Vec3q16& where) {
            if (first || value > worst) {
                worst = value;
                where = eye;
            }
        };
        const auto least = [&](double value, double& worst, Vec3q16& where) {
            if (first || value < worst) {
                worst = value;
                where = eye;
            }
        };
        const double ratio = static_cast<double>(r.levels.coverage_mismatch) /
                             static_cast<double>(std::max<std::size_t>(r.levels.covered_int, 1));
        summary.covered_int = first ? r.levels.covered_int : std::min(summary.covered_int, r.levels.covered_int);
        summary.covered_float = first ? r.levels.covered_float
                                      : std::min(summary.covered_float, r.levels.covered_float);
        most(r.levels.coverage_mismatch, summary.coverage_mismatch, at.coverage_mismatch);
        most(ratio, summary.mismatch_ratio, at.mismatch_ratio);
        least(r.levels.coverage_iou, summary.coverage_iou, at.coverage_iou);
        most(r.levels.max_abs_err, summary.max_abs_err, at.max_abs_err);
        most(r.levels.mean_abs_err, summary.mean_abs_err, at.mean_abs_err);
        least(r.levels.within_1, summary.within_1, at.within_1);
        most(r.levels.face_mismatch, summary.face_mismatch, at.face_mismatch);
        most(r.levels.max_abs_err_same_face, summary.max_abs_err_same_face, at.max_abs_err_same_face);
        most(r.levels.max_abs_err_shading, summary.max_abs_err_shading, at.max_abs_err_shading);
        least(r.levels.within_1_shading, summary.within_1_shading, at.within_1_shading);
        most(r.levels.mean_abs_err_shading, summary.mean_abs_err_shading, at.mean_abs_err_shading);
        least(r.levels.within_1_same_face, summary.within_1_same_face, at.within_1_same_face);
        most(r.levels.coverage_mismatch_1px, summary.coverage_mismatch_1px, at.coverage_mismatch_1px);
        least(r.image.within_565, summary.within_565, at.within_565);
        least(r.psnr_levels_db.value_or(kInf), psnr_levels, at.psnr_levels_db);
        least(r.image.psnr_rgb565_db.value_or(kInf), psnr_rgb565, at.psnr_rgb565_db);
        most(r.vertex_err_px, summary.vertex_err_px, at.vertex_err_px);
        summary.vertex_err_mean_px = std::max(summary.vertex_err_mean_px, r.vertex_err_mean_px);
        if (first) summary.renderer = r.renderer;
        summary.vertex_drawable_mismatch = std::max(summary.vertex_drawable_mismatch, r.vertex_drawable_mismatch);
        summary.channels = r.channel_levels.empty() ? 1 : static_cast<int>(r.channel_levels.size());
        for (std::size_t c = 0; c < r.channel_levels.size() && c < summary.channel.size(); ++c) {
            const LevelMetrics& m = r.channel_levels[c];
            CompareSummary::Channel& worst = summary.channel[c];
            worst.max_abs_err = std::max(worst.max_abs_err, m.max_abs_err);
            worst.mean_abs_err = std::max(worst.mean_abs_err, m.mean_abs_err);
            worst.within_1 = std::min(worst.within_1, m.within_1);
            worst.max_abs_err_same_face = std::max(worst.max_abs_err_same_face, m.max_abs_err_same_face);
            worst.max_abs_err_shading = std::max(worst.max_abs_err_shading, m.max_abs_err_shading);
            worst.within_1_shading = std::min(worst.within_1_shading, m.within_1_shading);
            worst.mean_abs_err_shading = std::max(worst.mean_abs_err_shading, m.mean_abs_err_shading);
        }
        if (r.surface) {
            summary.surface = true;
            const auto worst_fields = [&](const FieldMetrics& m, CompareSummary::Fields& worst) {
                worst.pixels = first ? m.pixels : std::min(worst.pixels, m.pixels);
                most(m.max_step, worst.max_step, worst.max_step_eye);
                most(m.mean_step, worst.mean_step, worst.mean_step_eye);
                least(m.within_1, worst.within_1, worst.within_1_eye);
            };
            worst_fields(r.fields, summary.fields);
            worst_fields(r.textured_fields, summary.textured_fields);
            summary.texels_measured = (first || summary.texels_measured) && r.texels_measured;
            if (r.texels_measured) {
                const auto share = [&](std::size_t count) {
                    return static_cast<double>(count) / static_cast<double>(std::max<std::size_t>(r.texels.pixels, 1));
                };
                summary.texel_pixels = first ? r.texels.pixels : std::min(summary.texel_pixels, r.texels.pixels);
                most(share(r.texels.other), summary.texel_other_ratio, summary.texel_other_eye);
                most(share(r.texels.far), summary.texel_far_ratio, summary.texel_far_eye);
            }
        }
        if (first || r.levels.bad_pixels > summary.bad_pixels) {
            summary.bad_pixels = r.levels.bad_pixels;
            at.bad_pixels = eye;
            if (diff != nullptr) *diff = std::move(heat);
        }
    }
    if (psnr_levels < kInf) summary.psnr_levels_db = psnr_levels;
    if (psnr_rgb565 < kInf) summary.psnr_rgb565_db = psnr_rgb565;
    return {};
}

namespace {

// A figure as JSON: 9 significant digits (the double nearest the 9-digit decimal, which the JSON
// writer prints in at most 9 digits); null where it is not finite, as JSON has no NaN or infinity.
Json figure(double v) {
    if (!std::isfinite(v)) return nullptr;
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", v);
    return std::strtod(text, nullptr);
}

Json figure(const std::optional<double>& v) { return v ? figure(*v) : Json(nullptr); }

// A Q16.16 coordinate as a JSON number: an integer when whole, else the double, which holds it exactly.
Json q16_number(std::int32_t v) {
    if ((v & (kOneQ16 - 1)) == 0) return v >> kQ16;
    return std::ldexp(static_cast<double>(v), -kQ16);
}

Json eye_array(const Vec3q16& v) { return Json::array({q16_number(v.x), q16_number(v.y), q16_number(v.z)}); }

}  // namespace

std::string summary_json(const std::string& model, const CompareOptions& options, const CompareSummary& s, int indent) {
    const RenderOptions& r = options.render;
    const Lighting& lighting = r.scene.lighting;
    const bool wire = r.scene.mode == ShadeMode::wire;
    Json j;
    j["model"] = model;
    j["reference"] = kReferenceNames[static_cast<std::size_t>(options.reference)];
    if (!s.renderer.empty()) j["renderer"] = s.renderer;
    j["mode"] = kModeNames[static_cast<std::size_t>(r.scene.mode)];
    j["cull"] = kCullNames[static_cast<std::size_t>(r.scene.cull)];
    j["winding"] = kWindingNames[static_cast<std::size_t>(r.body.winding)];
    j["size"] = std::to_string(r.width) + "x" + std::to_string(r.height);
    j["rgb"] = lighting.rgb;
    j["lights"] = lighting.light_count;
    j["range"] = lighting.range == RangePolicy::frame_max ? "frame-max" : "clamp";
    j["perspective_correct"] = r.scene.perspective_correct;
    j["eye"] = eye_array(r.scene.camera.eye);
    j["positions"] = s.positions;
    j["covered_int"] = s.covered_int;
    j["covered_float"] = s.covered_float;
    j["coverage_mismatch"] = s.coverage_mismatch;
    j["mismatch_ratio"] = figure(s.mismatch_ratio);
    j["coverage_iou"] = figure(s.coverage_iou);
    j["max_abs_err"] = s.max_abs_err;
    j["mean_abs_err"] = figure(s.mean_abs_err);
    j["within_1"] = figure(s.within_1);
    if (!wire) j["face_mismatch"] = s.face_mismatch;
    j["max_abs_err_same_face"] = s.max_abs_err_same_face;
    j["max_abs_err_shading"] = s.max_abs_err_shading;
    j["within_1_same_face"] = figure(s.within_1_same_face);
    j["within_1_shading"] = figure(s.within_1_shading);
    j["mean_abs_err_shading"] = figure(s.mean_abs_err_shading);
    j["coverage_mismatch_1px"] = s.coverage_mismatch_1px;
    j["bad_pixels"] = s.bad_pixels;
    j["within_565"] = figure(s.within_565);
    j["psnr_levels_db"] = figure(s.psnr_levels_db);
    j["psnr_rgb565_db"] = figure(s.psnr_rgb565_db);
    j["vertex_err_px"] = figure(s.vertex_err_px);
    j["vertex_err_mean_px"] = figure(s.vertex_err_mean_px);
    j["vertex_drawable_mismatch"] = s.vertex_drawable_mismatch;
    if (s.channels > 1) {
        Json& channels = j["channels"] = Json::array();
        for (const CompareSummary::Channel& m : s.channel) {
            channels.push_back({{"max_abs_err", m.max_abs_err},
                                {"mean_abs_err", figure(m.mean_abs_err)},
                                {"within_1", figure(m.within_1)},
                                {"max_abs_err_same_face", m.max_abs_err_same_face},
                                {"max_abs_err_shading", m.max_abs_err_shading},
                                {"within_1_shading", figure(m.within_1_shading)},
                                {"mean_abs_err_shading", figure(m.mean_abs_err_shading)}});
        }
    }
    if (s.surface) {
        j["surface"] = true;
        const auto fields = [](const CompareSummary::Fields& f) {
            return Json{{"pixels", f.pixels},
                        {"max_step", figure(f.max_step)},
                        {"mean_step", figure(f.mean_step)},
                        {"within_1", figure(f.within_1)}};
        };
        j["fields"] = fields(s.fields);
        j["textured_fields"] = fields(s.textured_fields);
        if (s.texels_measured) {
            j["texels"] = {{"pixels", s.texel_pixels},
                           {"other_ratio", figure(s.texel_other_ratio)},
                           {"far_ratio", figure(s.texel_far_ratio)}};
        }
    }
    if (options.grid > 0) {
        const CompareSummary::Eyes& e = s.worst_eye;
        Json& eyes = j["worst_eye"];
        eyes["coverage_mismatch"] = eye_array(e.coverage_mismatch);
        eyes["mismatch_ratio"] = eye_array(e.mismatch_ratio);
        eyes["coverage_iou"] = eye_array(e.coverage_iou);
        eyes["max_abs_err"] = eye_array(e.max_abs_err);
        eyes["mean_abs_err"] = eye_array(e.mean_abs_err);
        eyes["within_1"] = eye_array(e.within_1);
        if (!wire) eyes["face_mismatch"] = eye_array(e.face_mismatch);
        eyes["max_abs_err_same_face"] = eye_array(e.max_abs_err_same_face);
        eyes["max_abs_err_shading"] = eye_array(e.max_abs_err_shading);
        eyes["within_1_same_face"] = eye_array(e.within_1_same_face);
        eyes["within_1_shading"] = eye_array(e.within_1_shading);
        eyes["mean_abs_err_shading"] = eye_array(e.mean_abs_err_shading);
        eyes["coverage_mismatch_1px"] = eye_array(e.coverage_mismatch_1px);
        eyes["bad_pixels"] = eye_array(e.bad_pixels);
        eyes["within_565"] = eye_array(e.within_565);
        eyes["psnr_levels_db"] = eye_array(e.psnr_levels_db);
        eyes["psnr_rgb565_db"] = eye_array(e.psnr_rgb565_db);
        eyes["vertex_err_px"] = eye_array(e.vertex_err_px);
        if (s.surface) {
            eyes["fields_max_step"] = eye_array(s.fields.max_step_eye);
            eyes["fields_mean_step"] = eye_array(s.fields.mean_step_eye);
            eyes["fields_within_1"] = eye_array(s.fields.within_1_eye);
            eyes["textured_fields_max_step"] = eye_array(s.textured_fields.max_step_eye);
            eyes["textured_fields_mean_step"] = eye_array(s.textured_fields.mean_step_eye);
            eyes["textured_fields_within_1"] = eye_array(s.textured_fields.within_1_eye);
            if (s.texels_measured) {
                eyes["texels_other_ratio"] = eye_array(s.texel_other_eye);
                eyes["texels_far_ratio"] = eye_array(s.texel_far_eye);
            }
        }
    }
    return dump_json(j, indent);
}

const char* const kCompareFiguresNote =
    "max_abs_err counts every pixel both cover, edges included: a pixel whose centre one renderer\n"
    "puts in another face than the other shows two faces' levels, far apart (face_mismatch counts\n"
    "them). The shading alone is max_abs_err_shading and within_1_shading; fxr compare --help says\n"
    "what each figure is.\n";

int run_compare(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    CompareOptions options;
    if (auto r = parse_compare_options(args, options); !r) return usage_error(err, "fxr compare", r.error());
    if (options.diff && options.render.model_path) {
        if (auto r = check_not_input(*options.diff, *options.render.model_path, "model"); !r) {
            err << "fxr compare: " << r.error() << "\n";
            return 2;
        }
    }
    if (options.diff) {
        if (auto r = check_output(*options.diff); !r) {  // said before the comparison, which can take long
            err << "fxr compare: cannot write " << r.error() << "\n";
            return 1;
        }
    }
    std::string source;
    LoadedBody body;
    ReferenceBody reference;
    if (auto r = load_model(options.render.model_path, options.render.body, body, source, options.render.textures);
        !r) {
        err << "fxr compare: " << r.error() << "\n";
        return 1;
    }
    print_notes(err, "fxr compare", source, body);
    fit_scene_to_body(options.render, body.body());
    // The reference renders the very triangles the core does, after the winding policy.
    if (const Status status = reference_body_of(body, reference); status != Status::ok) {
        err << "fxr compare: " << source << ": " << status_text(status) << "\n";
        return 1;
    }
    // One line, before the comparison: a build without OpenGL (1), a scene GL cannot draw so (2).
    if (auto r = check_reference(options.reference, opengl_reference_built(), reference, options.render.scene); !r) {
        err << "fxr compare: " << r.error() << "\n";
        return opengl_reference_built() ? 2 : 1;
    }
    CompareSummary summary;
    std::vector<std::uint8_t> heat;
    if (auto r = run_comparison(body, reference, options, summary, options.diff ? &heat : nullptr, &err); !r) {
        if (r.error().starts_with(kStoppedBySignal)) {
            err << "fxr compare: " << r.error() << "\n";
            return 130;
        }
        err << "fxr compare: " << source << ": " << r.error() << "\n";
        return 1;
    }
    if (options.diff) {
        const int w = options.render.width * (options.panels ? 3 : 1), h = options.render.height;
        const auto encoded = image_format(*options.diff) == ImageFormat::png ? encode_png_rgb888(heat, w, h)
                                                                             : encode_ppm_rgb888(heat, w, h);
        // The report before the rename: a run whose standard output fails leaves no picture.
        const OutputFile picture{*options.diff, {encoded.begin(), encoded.end()}};
        return write_files_reporting({&picture, 1}, summary_json(source, options, summary) + "\n", out, err,
                                     "fxr compare", "picture")
                   ? 0
                   : 1;
    }
    // A terminal gets the JSON indented and a word on its first figures; a pipe one line.
    const bool terminal = &out == &std::cout && ::isatty(STDOUT_FILENO) == 1;
    out << summary_json(source, options, summary, terminal ? 2 : -1) << "\n";
    if (terminal) err << kCompareFiguresNote;
    if (!out.flush()) {
        err << "fxr compare: cannot write to standard output\n";
        return 1;
    }
    return 0;
}

}  // namespace fxr::host
