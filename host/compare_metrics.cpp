// fxr compare's figures: the core's frame against the reference's, pixel by pixel (coverage, levels,
// faces, the shading without thin faces and terminators, surfaces and texels, PSNR), and the diff
// image; compare_command.hpp states what each is.
#include "compare_command.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fxr/detail/arithmetic.hpp>
#include <fxr/fxr.hpp>

#include "measure/measure_targets.hpp"

namespace fxr::host {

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

}  // namespace fxr::host
