// fxr compare: its options, the core's levels and the reference's frame, one scene or a grid of eyes,
// the run; the figures are compare_metrics.cpp's, the JSON report compare_json.cpp's.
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
    // One line, before the comparison: a build without OpenGL (1), a scene GL cannot draw so (2),
    // a machine without OSMesa or GLU (1; loaded here, the first command that needs them).
    if (auto r = check_reference(options.reference, opengl_reference_built(), reference, options.render.scene); !r) {
        err << "fxr compare: " << r.error() << "\n";
        return opengl_reference_built() ? 2 : 1;
    }
    if (options.reference == ReferenceKind::opengl) {
        if (auto r = load_opengl(); !r) {
            err << "fxr compare: --reference opengl: " << r.error() << "\n";
            return 1;
        }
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
