// libFuzzer target: the whole pipeline with every scene option drawn from the input. libFuzzer's
// FuzzedDataProvider takes the choices from the input's end (pipeline_options below, in that order)
// and leaves the rest, from the start, as OBJ text: prepare_body's input, as `fxr render` reads
// it (winding, open parts, weld). tests/fuzz/make_pipeline_seeds.py writes seeds in this layout.
//
// The eye may be orbited about the view point (fxr-panel's --turn). One body, rendered whole
// (render) and in bands (render_bands), and a scene of 1-4 bodies from the same text with their
// scales and offsets, whole (render_scene) and in bands (render_scene_bands). The body may carry a
// surface of the fuzzer's own (SurfacePlan): 1-4 materials, 0-3 textures of 1-64 texels a side
// with random texels, sampling and wrap, texture coordinates within [0, 1], +-4 or up to +-32767
// units, vertex colours and face materials, drawn with any TextureUse, perspective or not; or the
// text's own texture coordinates and colours.
// Checks, besides the sanitizers':
//   - the same status whole and in bands; the frame in bands bit-identical to the whole frame, colour
//     and depth, and the same statistics;
//   - every face accounted for: culled + rejected + drawn = triangles (the body's faces), clipped <=
//     drawn; a scene's faces drawn plus skipped = the faces of all its bodies, its skipped bodies no
//     more than it has;
//   - the depth buffer: untouched (kDepthFar everywhere) in wire mode or with nothing drawn; else each
//     entry kDepthFar or a depth between the nearest and farthest corner drawn (the projected
//     vertices' depths, the near plane's where a face was clipped) on the rasteriser's Q0.16 scale;
//   - with the body's sphere wholly in front of the eye (its centre's view depth beyond the radius and
//     the near plane: then the eye is outside the sphere), no face clipped at the near plane;
//   - a surface: bad_texture exactly where a material names a texture that is missing or has no
//     texels (and the scene draws textures), out_of_range where a face names a material past the
//     list or a material's coefficient or exponent is beyond its range; Gouraud with one intensity
//     a vertex where lit_channels says three: storage_too_small; unlit with white materials, flat
//     and Gouraud the same colours (no vertex colours, the clamp policy, every face of one material).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <fuzzer/FuzzedDataProvider.h>

#include <fxr/fxr.hpp>

#include <fxr/detail/raster.hpp>
#include <fxr/detail/view.hpp>

namespace {

using namespace fxr;

// A coordinate: mostly near the body (+-8 units), else anywhere in the scene (+-1024), rarely any
// Q16.16 value (the core rejects those beyond the scene).
std::int32_t coordinate(FuzzedDataProvider& in) {
    switch (in.ConsumeIntegralInRange(0, 7)) {
    case 0: return in.ConsumeIntegralInRange(-kMaxSceneQ16, kMaxSceneQ16);
    case 1: return in.ConsumeIntegral<std::int32_t>();
    default: return in.ConsumeIntegralInRange(-8 * kOneQ16, 8 * kOneQ16);
    }
}
Vec3q16 point(FuzzedDataProvider& in) {
    const std::int32_t x = coordinate(in), y = coordinate(in);
    return {x, y, coordinate(in)};
}
// A value in [0, top], rarely just beyond it (out_of_range from the core).
std::int32_t up_to(FuzzedDataProvider& in, std::int32_t top) {
    return in.ConsumeIntegralInRange(0, top + top / 64 + 1);
}
Q15 coefficient(FuzzedDataProvider& in) { return {up_to(in, kOneQ15)}; }
ChannelLevels levels(FuzzedDataProvider& in) {
    const std::int32_t r = in.ConsumeIntegralInRange(0, 255), g = in.ConsumeIntegralInRange(0, 255);
    return {r, g, in.ConsumeIntegralInRange(0, 255)};
}
ChannelK coefficients(FuzzedDataProvider& in) {
    if (in.ConsumeBool()) return same_k(coefficient(in));
    const Q15 r = coefficient(in), g = coefficient(in);
    return {r, g, coefficient(in)};
}
Rgb888 colour(FuzzedDataProvider& in) {
    const auto c = in.ConsumeIntegral<std::uint32_t>();
    return {static_cast<std::uint8_t>(c >> 16), static_cast<std::uint8_t>(c >> 8), static_cast<std::uint8_t>(c)};
}

// A surface of the fuzzer's own over the body, drawn with the scene's choices (so from the input's
// end) and built once the body's counts are known (Surface): the materials whole, the textures'
// sizes and addressing, and a seed for the texels, texture coordinates, colours and face materials.
struct TexturePlan {
    int width = 1, height = 1;  // 1-64; 0 for a texture without texels (bad_texture where named)
    Sampling sampling = Sampling::nearest;
    Wrap wrap = Wrap::repeat;
};
struct SurfacePlan {
    bool own = false;  // else the body as the text gives it (its vt and colours, no materials)
    std::vector<Material> materials;
    std::vector<TexturePlan> textures;
    bool colors = false;
    bool face_materials = false;     // each face a material of the list (else all material 0)
    bool bad_face_material = false;  // one face of a material past the list (out_of_range)
    bool uvs = true;
    std::int32_t uv_reach = kOneQ16;  // texture coordinates within +-uv_reach (Q16.16)
    std::uint32_t seed = 0;
};

// Texture coordinates: within [0, 1] (a reach of one, made non-negative), +-4 units or any.
std::int32_t uv_reach(FuzzedDataProvider& in) {
    switch (in.ConsumeIntegralInRange(0, 3)) {
    case 0: return 4 * kOneQ16;
    case 1: return in.ConsumeIntegralInRange(1, kMaxTexCoordQ16);
    default: return kOneQ16;
    }
}

Material material(FuzzedDataProvider& in, std::size_t textures) {
    Material m;
    m.ambient_k = coefficients(in);
    m.diffuse_k = coefficients(in);
    m.own_specular = in.ConsumeBool();
    if (m.own_specular) {
        m.specular_k = coefficients(in);
        m.shininess = in.ConsumeIntegralInRange(0, kMaxShininess);
    }
    // A texture of the list, none, or rarely one past it (bad_texture).
    const int texture = in.ConsumeIntegralInRange(-1, static_cast<int>(textures));
    m.texture = texture < 0 ? kNoTexture : static_cast<std::uint16_t>(texture);
    return m;
}

SurfacePlan surface_plan(FuzzedDataProvider& in) {
    SurfacePlan p;
    p.own = in.ConsumeBool();
    if (!p.own) return p;
    const int textures = in.ConsumeIntegralInRange(0, 3);
    for (int k = 0; k < textures; ++k) {
        TexturePlan t;
        t.width = in.ConsumeIntegralInRange(in.ConsumeIntegralInRange(0, 15) == 0 ? 0 : 1, 64);
        t.height = in.ConsumeIntegralInRange(1, 64);
        t.sampling = in.ConsumeBool() ? Sampling::bilinear : Sampling::nearest;
        t.wrap = in.ConsumeBool() ? Wrap::clamp : Wrap::repeat;
        p.textures.push_back(t);
    }
    const int materials = in.ConsumeIntegralInRange(1, 4);
    for (int k = 0; k < materials; ++k) p.materials.push_back(material(in, p.textures.size()));
    p.colors = in.ConsumeBool();
    p.face_materials = in.ConsumeBool();
    p.bad_face_material = p.face_materials && in.ConsumeIntegralInRange(0, 31) == 0;
    p.uvs = in.ConsumeIntegralInRange(0, 7) != 0;
    p.uv_reach = uv_reach(in);
    p.seed = in.ConsumeIntegral<std::uint32_t>();
    return p;
}

// Everything `fxr render` and the core's Scene let a caller choose, in the order drawn.
struct PipelineOptions {
    BodyOptions body;
    Scene scene;
    int width = 1, height = 1, band_rows = 1;
    Rgb888 surface, background;
    std::vector<Placement> placements;  // the scene's bodies
    DrawOrder order = DrawOrder::nearest_first;
    bool count_writes = false;  // SceneScratch::depth_before (fxr render --scene --stats)
    SurfacePlan surface_plan;   // a surface of the fuzzer's own, or none
};

PipelineOptions pipeline_options(FuzzedDataProvider& in) {
    PipelineOptions o;
    o.body.winding = in.ConsumeBool() ? Winding::trust : Winding::repair;
    o.body.open = in.ConsumeBool() ? OpenParts::one_sided : OpenParts::two_sided;
    o.body.weld = static_cast<Weld>(in.ConsumeIntegralInRange(0, 2));
    o.body.shared_edges = in.ConsumeBool();
    Scene& s = o.scene;
    s.mode = static_cast<ShadeMode>(in.ConsumeIntegralInRange(0, 3));
    s.cull = static_cast<CullMode>(in.ConsumeIntegralInRange(0, 2));
    s.perspective_correct = in.ConsumeBool();
    s.camera.eye = point(in);
    s.camera.target = point(in);
    s.camera.up = point(in);
    switch (in.ConsumeIntegralInRange(0, 2)) {
    case 0: s.camera.projection = Projection::lab_fitted(); break;
    case 1: s.camera.projection = Projection::lab_window(Q16{in.ConsumeIntegralInRange(-1, kMaxSceneQ16 + 1)}); break;
    default:
        s.camera.projection = Projection::field_of_view(Q16{in.ConsumeIntegralInRange(kMinFovQ16 - 1, 180 * kOneQ16)});
    }
    // Size: up to 64 x 64, or a wide frame up to the largest side, a few rows high.
    if (in.ConsumeIntegralInRange(0, 15) == 0) {
        o.width = in.ConsumeIntegralInRange(1, kMaxFrameSide);
        o.height = in.ConsumeIntegralInRange(1, 3);
    } else {
        o.width = in.ConsumeIntegralInRange(1, 64);
        o.height = in.ConsumeIntegralInRange(1, 64);
    }
    o.band_rows = in.ConsumeIntegralInRange(1, o.height);
    Lighting& l = s.lighting;
    l.rgb = in.ConsumeBool();
    l.range = in.ConsumeBool() ? RangePolicy::frame_max : RangePolicy::clamp;
    l.ambient_level = levels(in);
    l.ambient_k = coefficients(in);
    l.diffuse_k = coefficients(in);
    l.specular_k = in.ConsumeBool() ? ChannelK{} : coefficients(in);
    l.shininess = up_to(in, kMaxShininess);
    if (in.ConsumeBool()) l.distance_k = Q16{up_to(in, kMaxSceneQ16)};
    l.light_count = in.ConsumeIntegralInRange(0, kMaxLights);
    for (std::int32_t k = 0; k < l.light_count; ++k) {
        const bool directional = in.ConsumeBool();
        const Vec3q16 where = point(in);
        const ChannelLevels level = levels(in);
        l.lights[static_cast<std::size_t>(k)] = directional ? directional_light(where, level)
                                                            : point_light(where, level);
    }
    o.surface = colour(in);
    o.background = colour(in);
    const int bodies = in.ConsumeIntegralInRange(1, 4);
    for (int k = 0; k < bodies; ++k) {
        Placement p;
        p.scale = Q16{in.ConsumeBool() ? in.ConsumeIntegralInRange(1, kMaxSceneQ16)
                                       : in.ConsumeIntegralInRange(kOneQ16 / 16, 4 * kOneQ16)};
        p.offset = point(in);
        o.placements.push_back(p);
    }
    o.order = in.ConsumeBool() ? DrawOrder::as_given : DrawOrder::nearest_first;
    o.count_writes = in.ConsumeBool();
    // fxr-panel's turning body (--turn): the eye orbited by any angle about the view point.
    if (in.ConsumeBool()) s.camera = orbited(s.camera, Q16{in.ConsumeIntegral<std::int32_t>()});
    // Textures and materials (fxr render's --textures, --texture-mapping; the body's surface).
    s.texturing.use = static_cast<TextureUse>(in.ConsumeIntegralInRange(0, 2));
    s.texturing.perspective = !in.ConsumeBool();
    o.surface_plan = surface_plan(in);
    // The normals (fxr render's --normals, --crease; smoothing groups as the text numbers them).
    o.body.normals = in.ConsumeBool() ? Normals::file : Normals::computed;
    if (in.ConsumeBool()) {
        o.body.crease = Q16{in.ConsumeIntegralInRange(0, 15) == 0 ? in.ConsumeIntegral<std::int32_t>()
                                                                  : in.ConsumeIntegralInRange(0, 180 * kOneQ16)};
    }
    o.body.smoothing_groups = !in.ConsumeBool();
    return o;
}

// splitmix64: the surface's arrays from the plan's seed.
struct Random {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15u);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
        return z ^ (z >> 31);
    }
    std::int32_t within(std::int32_t reach) {  // -reach .. reach
        const auto offset = static_cast<std::int64_t>(next() % (2 * static_cast<std::uint64_t>(reach) + 1));
        return static_cast<std::int32_t>(offset - reach);
    }
};

// The arrays of a SurfacePlan for a body, and the body with them.
struct Surface {
    std::vector<std::vector<std::uint16_t>> texels;
    std::vector<Texture> textures;
    std::vector<Material> materials;
    std::vector<TexCoord> uvs;
    std::vector<Rgb888> colors;
    std::vector<std::uint8_t> face_materials;

    Body over(Body body, const SurfacePlan& plan) {
        Random random{plan.seed};
        for (const TexturePlan& t : plan.textures) {
            texels.emplace_back(static_cast<std::size_t>(t.width) * static_cast<std::size_t>(t.height));
            for (std::uint16_t& texel : texels.back()) texel = static_cast<std::uint16_t>(random.next());
            textures.push_back({{}, t.width, t.height, t.sampling, t.wrap});
        }
        materials = plan.materials;
        if (plan.uvs) {
            const bool unit = plan.uv_reach == kOneQ16;  // [0, 1]: the reach's upper half
            for (std::size_t v = 0; v < body.positions.size(); ++v) {
                const std::int32_t u = random.within(plan.uv_reach), w = random.within(plan.uv_reach);
                uvs.push_back(unit ? TexCoord{Q16{(u + kOneQ16) / 2}, Q16{(w + kOneQ16) / 2}}
                                   : TexCoord{Q16{u}, Q16{w}});
            }
        }
        if (plan.colors) {
            for (std::size_t v = 0; v < body.positions.size(); ++v) {
                const std::uint64_t c = random.next();
                colors.push_back({static_cast<std::uint8_t>(c), static_cast<std::uint8_t>(c >> 8),
                                  static_cast<std::uint8_t>(c >> 16)});
            }
        }
        if (plan.face_materials) {
            for (std::size_t f = 0; f < body.triangles.size(); ++f) {
                face_materials.push_back(static_cast<std::uint8_t>(random.next() % materials.size()));
            }
            if (plan.bad_face_material && !face_materials.empty()) {
                face_materials[random.next() % face_materials.size()] = static_cast<std::uint8_t>(materials.size());
            }
        }
        for (std::size_t k = 0; k < textures.size(); ++k) textures[k].texels = texels[k];
        body.textures = textures;
        body.materials = materials;
        body.uvs = uvs;
        body.colors = colors;
        body.face_materials = face_materials;
        return body;
    }
};

// The status a surface makes the core return before any drawing, or ok.
Status surface_status(const Body& body, const Scene& scene) {
    for (const std::uint8_t m : body.face_materials) {
        if (m >= body.materials.size()) return Status::out_of_range;
    }
    // A material's coefficients in [0, 1] (Q1.15) and its exponent in 0..kMaxShininess (coefficient()
    // draws just beyond 1 at times).
    const auto unit = [](const ChannelK& k) {
        return std::all_of(k.begin(), k.end(), [](Q15 v) { return v.raw >= 0 && v.raw <= kOneQ15; });
    };
    for (const Material& m : body.materials) {
        if (!unit(m.ambient_k) || !unit(m.diffuse_k) || !unit(m.specular_k) || m.shininess < 0 ||
            m.shininess > kMaxShininess) {
            return Status::out_of_range;
        }
    }
    if (scene.texturing.use == TextureUse::off) return Status::ok;
    for (const Material& m : body.materials) {
        if (m.texture == kNoTexture) continue;
        if (m.texture >= body.textures.size() || body.textures[m.texture].width == 0) return Status::bad_texture;
    }
    return Status::ok;
}

// A broken check names its line, then aborts (a crash libFuzzer reports).
void check(bool holds, int line = __builtin_LINE()) {
    if (holds) return;
    std::fprintf(stderr, "check failed: %s:%d\n", __FILE__, line);
    std::abort();
}

void check_faces(const RenderStats& s) {
    check(s.culled + s.rejected + s.drawn == s.triangles);
    check(s.clipped <= s.drawn);
}

// Each band copied into its rows of a whole frame, colour and depth.
struct BandFrame {
    std::vector<std::uint16_t> pixels, depth;
    static Status deliver(void* context, const Rgb565Target& band) {
        auto& self = *static_cast<BandFrame*>(context);
        const std::size_t width = static_cast<std::size_t>(band.width);
        const std::size_t first = static_cast<std::size_t>(band.band.begin) * width;
        const std::size_t count = static_cast<std::size_t>(band.band.end - band.band.begin) * width;
        check(band.band.begin >= 0 && band.band.end > band.band.begin && band.band.end <= band.height);
        std::copy_n(band.pixels.begin(), count, self.pixels.begin() + static_cast<std::ptrdiff_t>(first));
        std::copy_n(band.depth.begin(), count, self.depth.begin() + static_cast<std::ptrdiff_t>(first));
        return Status::ok;
    }
};

bool all_far(const std::vector<std::uint16_t>& depth) {
    return std::all_of(depth.begin(), depth.end(), [](std::uint16_t d) { return d == kDepthFar; });
}

// A corner's depth (0 .. 2^30) on the depth buffer's scale: place_corner's margins, then Q0.16.
std::uint16_t corner_depth16(std::int32_t depth_q30) {
    return static_cast<std::uint16_t>((depth_q30 - (depth_q30 >> 14) + detail::kDepthMarginQ30) >> 14);
}

// floor(sqrt(n)).
std::uint64_t square_root(unsigned __int128 n) {
    std::uint64_t low = 0, high = std::uint64_t{1} << 40;  // n < 2^68 here
    while (low < high) {
        const std::uint64_t mid = (low + high + 1) / 2;
        if (static_cast<unsigned __int128>(mid) * mid <= n)
            low = mid;
        else
            high = mid - 1;
    }
    return low;
}

// The body's sphere wholly in front of the near plane: its centre's depth along the view, (C - O).(G - O)
// / |G - O|, beyond the radius plus the nearest near plane and a margin for the view basis' rounding.
bool sphere_in_front(const Camera& camera, const Bounds& bounds) {
    using Wide = __int128;
    const Vec3q16 &e = camera.eye, &g = camera.target, &c = bounds.centre;
    const Wide ax = Wide{g.x} - e.x, ay = Wide{g.y} - e.y, az = Wide{g.z} - e.z;  // below 2^33 each
    const Wide dot = (Wide{c.x} - e.x) * ax + (Wide{c.y} - e.y) * ay + (Wide{c.z} - e.z) * az;
    const Wide reach = Wide{bounds.radius_q16} + detail::kNearMinQ16 + kOneQ16 / 64;
    const Wide length = Wide{square_root(static_cast<unsigned __int128>(ax * ax + ay * ay + az * az))} + 1;
    return dot > reach * length;
}

void check_one_body(const Body& body, const PipelineOptions& o, const Palette& palette) {
    const std::size_t pixels = static_cast<std::size_t>(o.width) * static_cast<std::size_t>(o.height);
    const std::uint16_t background = pack_rgb565(o.background);
    std::vector<std::uint16_t> colour(pixels), depth(pixels);
    std::vector<ScreenVertex> screen(body.positions.size());
    std::vector<std::uint16_t> intensities(intensity_entries(body, o.scene));
    std::vector<std::uint32_t> drawn_faces(drawn_face_words(body.triangles.size()));
    const FrameScratch scratch{screen, intensities, drawn_faces};
    Rgb565Target whole{colour, depth, o.width, o.height, &palette, kEveryRow, background};
    whole.clear();
    RenderStats stats{};
    const Status status = render(body, o.scene, scratch, whole, stats);
    check(stats.triangles == body.triangles.size());
    if (has_surface(body)) {
        const Status expected = surface_status(body, o.scene);
        if (expected != Status::ok) check(status == expected || status == Status::not_built);
        // Unlit with white materials (Kd 1), the texel itself or white: flat and Gouraud draw the
        // same colours, without vertex colours (Gouraud tints at the vertices, flat by the face's
        // mean), with the clamp policy (frame-max scales by each mode's own peak) and with every
        // face of one material (Gouraud lights a vertex once, with the material of the first face
        // drawn there: prepare_body splits the vertices faces of two materials share, the fuzzer's
        // face materials do not). A material of another Kd modulates the texel, flat by its level,
        // Gouraud by the level interpolated in 2^-22 steps: a channel may round the other way.
        // Phong unlit draws the same texels (its own attributes are not read), and is checked too.
        const bool one_material = body.face_materials.empty() || body.materials.size() == 1;
        const bool white = std::all_of(body.materials.begin(), body.materials.end(),
                                       [](const Material& m) { return m.diffuse_k == same_k(Q15{kOneQ15}); });
        if (status == Status::ok && o.scene.texturing.use == TextureUse::unlit && body.colors.empty() && one_material &&
            white && o.scene.lighting.range == RangePolicy::clamp && o.scene.mode != ShadeMode::wire) {
            Scene other_mode = o.scene;
            other_mode.mode = o.scene.mode == ShadeMode::flat ? ShadeMode::gouraud : ShadeMode::flat;
            std::vector<ScreenVertex> other_screen(body.positions.size());
            std::vector<std::uint16_t> other_intensities(intensity_entries(body, other_mode)), other_colour(pixels),
                other_depth(pixels);
            Rgb565Target other{other_colour, other_depth, o.width, o.height, &palette, kEveryRow, background};
            other.clear();
            check(render(body, other_mode, {other_screen, other_intensities, {}}, other) == Status::ok);
            check(other_colour == colour);  // the depth may differ by a step: each mode's raster path rounds its own
        }
        // Gouraud with one intensity a vertex where the body is lit on three channels: refused
        // before anything is drawn (its own buffers all the same).
        if (status == Status::ok && o.scene.mode == ShadeMode::gouraud && lit_channels(body, o.scene) == kChannels &&
            !body.positions.empty()) {
            std::vector<ScreenVertex> other_screen(body.positions.size());
            std::vector<std::uint16_t> one_channel(body.positions.size()), other_colour(pixels), other_depth(pixels);
            Rgb565Target other{other_colour, other_depth, o.width, o.height, &palette, kEveryRow, background};
            check(render(body, o.scene, {other_screen, one_channel, {}}, other) == Status::storage_too_small);
        }
    }

    const std::size_t band_pixels = static_cast<std::size_t>(o.width) * static_cast<std::size_t>(o.band_rows);
    std::vector<std::uint16_t> band_colour(band_pixels), band_depth(band_pixels);
    std::vector<std::uint32_t> bins(band_bin_entries(body.triangles.size(), o.height, o.band_rows));
    Rgb565Target band{band_colour, band_depth, o.width, o.height, &palette, kEveryRow, background};
    BandFrame banded{std::vector<std::uint16_t>(pixels, background), std::vector<std::uint16_t>(pixels, kDepthFar)};
    RenderStats band_stats{};
    const Status band_status = render_bands(body, o.scene, {screen, intensities, drawn_faces, bins}, band, o.band_rows,
                                            {&banded, &BandFrame::deliver}, band_stats);
    check(band_status == status);
    if (status != Status::ok) return;
    check_faces(stats);
    check(band_stats.triangles == stats.triangles && band_stats.culled == stats.culled &&
          band_stats.rejected == stats.rejected && band_stats.drawn == stats.drawn &&
          band_stats.clipped == stats.clipped);
    check(banded.pixels == colour && banded.depth == depth);

    if (o.scene.mode == ShadeMode::wire || stats.drawn == 0) {
        check(all_far(depth));
    } else {
        // The corners drawn: the projected vertices, and the near plane's depth 0 where a face was cut.
        std::uint16_t nearest = 0xFFFF, farthest = 0;
        for (const ScreenVertex& s : screen) {
            if (!s.drawable) continue;
            nearest = std::min(nearest, corner_depth16(s.depth_q30));
            farthest = std::max(farthest, corner_depth16(s.depth_q30));
        }
        if (stats.clipped > 0) nearest = corner_depth16(0);
        // Within one step of the corners' range: the stepped planes lie off the exact plane by less
        // than 2^-4 of a step (raster.hpp's SteppedPlane), which can cross one rounding boundary.
        for (const std::uint16_t d : depth) check(d == kDepthFar || (d + 1 >= nearest && d <= farthest + 1));
    }
    if (sphere_in_front(o.scene.camera, o.scene.bounds.value_or(body.bounds))) check(stats.clipped == 0);
}

void check_scene(const Body& placed, const PipelineOptions& o, const Palette& palette) {
    const std::size_t count = o.placements.size();
    std::vector<std::vector<Vec3q16>> positions(count, std::vector<Vec3q16>(placed.positions.size()));
    std::vector<SceneBody> bodies;
    std::size_t faces = 0;
    for (std::size_t k = 0; k < count; ++k) {
        Body arranged{};
        if (arrange_body(placed, o.placements[k], positions[k], arranged) != Status::ok) continue;
        bodies.push_back({arranged, bounding_box_of(arranged.positions), k % 2 == 0 ? &palette : nullptr});
        faces += arranged.triangles.size();
    }
    const std::size_t pixels = static_cast<std::size_t>(o.width) * static_cast<std::size_t>(o.height);
    const std::uint16_t background = pack_rgb565(o.background);
    std::vector<ScreenVertex> screen(placed.positions.size());
    std::vector<std::uint16_t> intensities(intensity_entries(placed, o.scene));  // the bodies' surfaces are placed's
    std::vector<SceneBodyState> states(bodies.size());
    std::vector<std::uint32_t> order(bodies.size());
    std::vector<std::uint16_t> depth_before(o.count_writes ? pixels : 0);
    const SceneScratch scratch{{screen, intensities}, states, order, depth_before};
    std::vector<std::uint16_t> colour(pixels), depth(pixels);
    Rgb565Target whole{colour, depth, o.width, o.height, &palette, kEveryRow, background};
    whole.clear();
    SceneStats stats{};
    const Status status = render_scene(bodies, o.scene, o.order, scratch, whole, stats);

    const std::size_t band_pixels = static_cast<std::size_t>(o.width) * static_cast<std::size_t>(o.band_rows);
    std::vector<std::uint16_t> band_colour(band_pixels), band_depth(band_pixels),
        band_before(o.count_writes ? band_pixels : 0);
    const SceneScratch band_scratch{{screen, intensities}, states, order, band_before};
    Rgb565Target band{band_colour, band_depth, o.width, o.height, &palette, kEveryRow, background};
    BandFrame banded{std::vector<std::uint16_t>(pixels, background), std::vector<std::uint16_t>(pixels, kDepthFar)};
    SceneStats band_stats{};
    const Status band_status = render_scene_bands(bodies, o.scene, o.order, band_scratch, band, o.band_rows,
                                                  {&banded, &BandFrame::deliver}, band_stats);
    check(band_status == status);
    if (status != Status::ok) return;
    for (const SceneStats* s : {&stats, &band_stats}) {
        check_faces(s->faces);
        check(s->bodies == bodies.size() && s->bodies_skipped <= s->bodies);
        check(s->faces.triangles + s->faces_skipped == faces);
    }
    check(band_stats.faces.drawn == stats.faces.drawn && band_stats.bodies_skipped == stats.bodies_skipped);
    check(banded.pixels == colour && banded.depth == depth);
    if (o.scene.mode == ShadeMode::wire || stats.faces.drawn == 0) check(all_far(depth));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    FuzzedDataProvider input(data, size);
    const PipelineOptions options = pipeline_options(input);
    const std::string text = input.ConsumeRemainingBytesAsString();
    const BodyNeeds needs = body_needs(text, options.body);
    if (needs.status != Status::ok) return 0;
    std::vector<std::byte> arena(needs.arena_bytes);
    Body prepared{};
    if (prepare_body(text, arena, prepared, options.body).status != Status::ok) return 0;
    Surface surface;
    const Body body = options.surface_plan.own ? surface.over(prepared, options.surface_plan) : prepared;
    const Palette palette = make_palette(options.surface);
    check_one_body(body, options, palette);
    check_scene(body, options, palette);
    return 0;
}
