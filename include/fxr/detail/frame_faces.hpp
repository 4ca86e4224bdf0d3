// A frame's faces (frame.hpp's second stage): back-face removal (6.1, 6.3), near-plane clipping,
// the vertices projected and lit on first use, and the polygon the rasteriser fills with the
// attributes the mode interpolates at its corners. kSurface: a body with a surface (surface.hpp),
// whose faces each bring a FaceSurface: their material's lighting and their texture.
#pragma once

#include <bit>
#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/render.hpp>

#include <fxr/detail/arithmetic.hpp>
#include <fxr/detail/clip.hpp>
#include <fxr/detail/cull.hpp>
#include <fxr/detail/frame_setup.hpp>
#include <fxr/detail/raster.hpp>
#include <fxr/detail/raster_textured.hpp>
#include <fxr/detail/texture_sampling.hpp>
#include <fxr/detail/view.hpp>
#include <fxr/detail/wide_multiply.hpp>

FXR_BEGIN_NAMESPACE
namespace detail::pipeline {

// The material's part of a FaceSurface (m's lighting made by use_material, tinted by `tint`).
inline void use_material_face(const Frame& f, const Material& m, Rgb888 tint, FaceSurface& face) {
    const SurfaceFrame& s = *f.surface;
    face.light = &s.light;
    face.directional = &s.directional;
    face.uses_point = s.uses_point;
    face.texture = texture_of(f.body, f.scene, m);
    const ShadeMode mode = f.scene.mode;
    face.lighting_attributes = mode == ShadeMode::gouraud ? s.channels
                               : mode == ShadeMode::phong
                                   ? static_cast<int>(s.uses_point ? kPhongAttributes : kPhongNormalAttributes)
                                   : 0;
    face.attributes = face.lighting_attributes;
    face.plain_texels = false;
    face.perspective = false;
    if (face.texture != nullptr) {
        face.source = TexelSource::of(*face.texture);
        face.fetch = TexelSource::fetch_of(*face.texture);
        face.plain_texels = s.unlit && grey(m.diffuse_k) && m.diffuse_k[0].raw == kOneQ15 &&
                            tint == Rgb888{255, 255, 255} && f.body.colors.empty();
        // The texel alone: one modulation of 256 at every corner, through the Gouraud textured shader
        // (no shader of its own: a build's textured code stays one shader a lighting mode).
        if (face.plain_texels) face.lighting_attributes = 1;
        face.attributes = face.lighting_attributes + 3;
    } else {
        face.perspective = kWithPerspective && f.scene.perspective_correct && face.lighting_attributes > 0;
    }
}

// Face i's FaceSurface, in the frame's one slot for it (SurfaceFrame::face): its material's part
// made again where the face's material or tint differs from the last face's, its texel frame.
inline const FaceSurface& face_surface(const Frame& f, std::size_t i) {
    const Body& body = f.body;
    const Material& m = material_of(body, i);
    const Rgb888 tint = face_tint(body, f.scene.mode, i);
    FaceSurface& face = f.surface->face;
    if (use_material(f, body.face_materials.empty() ? 0 : body.face_materials[i], m, tint))
        use_material_face(f, m, tint, face);
    if (face.texture != nullptr) {
        const Triangle& t = body.triangles[i];
        face.texels = face_texels(*face.texture, body.uvs[t.a], body.uvs[t.b], body.uvs[t.c]);
    }
    return face;
}

inline Vec3q14 negated(const Vec3q14& n) {
    return {static_cast<std::int16_t>(-n.x), static_cast<std::int16_t>(-n.y), static_cast<std::int16_t>(-n.z)};
}

// A face drawn from behind (a two-sided face, Body::two_sided) is lit with its normals turned.
// Only the frame's f.attributes are set: the position where the model uses the point; without it
// (DirectionalPhongShader) the normal carries kDirectionalNormalBias.
inline void phong_attributes(const Frame& f, std::uint32_t v, bool back, Attributes& a, bool uses_point) {
    const Vec3q14 n = back ? negated(f.body.vertex_normals[v]) : f.body.vertex_normals[v];
    const std::int32_t bias = uses_point ? 0 : kDirectionalNormalBias;
    a[0] = n.x * (1 << kPhongNormalShift) + bias, a[1] = n.y * (1 << kPhongNormalShift) + bias,
    a[2] = n.z * (1 << kPhongNormalShift) + bias;
    if (uses_point) {
        const Vec3q16& p = f.body.positions[v];
        a[3] = p.x, a[4] = p.y, a[5] = p.z;
    }
}

// Q8.8 -> Q8.22: at most level 255 (ranged_q8).
constexpr std::int32_t raster_intensity(std::uint16_t intensity_q8) { return std::int32_t{intensity_q8} << 14; }

// An intensity (Q8.8) tinted by a 0-255 colour channel: (I c + 127) / 255.
constexpr std::uint16_t tinted(std::uint16_t intensity_q8, std::uint8_t channel) {
    return static_cast<std::uint16_t>((std::uint32_t{intensity_q8} * channel + 127u) / 255u);
}

// Vertex v's intensities (Q8.8) from a shade, under the range policy, tinted by its colour where
// the body has vertex colours (kSurface).
template <bool kSurface>
inline std::uint16_t vertex_intensity(const Frame& f, std::uint32_t v, const Shade& shade, std::size_t c) {
    const std::uint16_t q8 = ranged_q8(shade.q8[c], f.range_scale_q16);
    if constexpr (kSurface) {
        if (!f.body.colors.empty()) {
            const Rgb888 color = f.body.colors[v];
            // One channel (a build without RGB): the colour's luma, as Gray8Target takes it.
            if (f.channels == 1) return tinted(q8, luma(color));
            return tinted(q8, c == 0 ? color.r : (c == 1 ? color.g : color.b));
        }
    }
    return q8;
}

// A Gouraud corner's attribute from its intensity: Q8.22, or for a textured face the modulation.
template <bool kSurface>
constexpr std::int32_t gouraud_attribute(std::uint16_t intensity_q8, const FaceSurface& face) {
    if constexpr (kSurface) {
        if (face.texture != nullptr) return gouraud_modulation_q22(intensity_q8);
    }
    return raster_intensity(intensity_q8);
}

// Gouraud intensities of vertex v lit from behind: not in the scratch, evaluated here.
template <bool kSurface = false>
inline void back_intensities(const Frame& f, std::uint32_t v, Attributes& a, const FaceSurface& face = kPlainFace) {
    const LightTerms& light = kSurface ? *face.light : f.light;
    const Shade shade = shade_q8(light, negated(f.body.vertex_normals[v]), f.body.positions[v]);
    for (std::size_t c = 0; c < static_cast<std::size_t>(f.channels); ++c) {
        a[c] = gouraud_attribute<kSurface>(vertex_intensity<kSurface>(f, v, shade, c), face);
    }
}

// The attributes the mode interpolates at vertex v (RasterVertex::attribute's formats) into `a`,
// for the face's front or back; wire and flat have none (a textured face's texels: texel_attributes).
template <bool kSurface = false>
FXR_FORCE_INLINE inline void vertex_attributes(const Frame& f, std::uint32_t v, bool back, Attributes& a,
                                               const FaceSurface& face = kPlainFace) {
    if (kSurface && face.plain_texels) {
        a[0] = gouraud_modulation_q22(kMaxIntensityQ8);  // the texel unchanged
    } else if (f.scene.mode == ShadeMode::gouraud) {
        const std::uint16_t* const intensity = f.scratch.intensity_q8.data();
        if (back) {
            back_intensities<kSurface>(f, v, a, face);
        } else if constexpr (kSurface) {
            const auto channels = static_cast<std::size_t>(f.channels);
            for (std::size_t c = 0; c < channels; ++c)
                a[c] = gouraud_attribute<true>(intensity[std::size_t{v} * channels + c], face);
        } else if (f.channels == 1) {
            a[0] = raster_intensity(intensity[v]);
        } else {
            for (std::size_t c = 0; c < kChannels; ++c)
                a[c] = raster_intensity(intensity[std::size_t{v} * kChannels + c]);
        }
    } else if (f.scene.mode == ShadeMode::phong) {
        phong_attributes(f, v, back, a, kSurface ? face.uses_point : f.uses_point);
    }
}

// A textured face's corner `corner` (0 .. 2: the triangle's a, b, c): its s and t after the
// lighting's attributes, q to come with the corner's depth (weight_texels).
inline void texel_attributes(const FaceSurface& face, int corner, Attributes& a) {
    const TexelPoint p = face.texels.corner[corner];
    const auto k = static_cast<std::size_t>(face.lighting_attributes);
    a[k] = p.s, a[k + 1] = p.t, a[k + 2] = 0;
}

// The rasteriser's corner at `s`: depth 0 .. 2^30 into its margins (d - d / 2^14 + 2^15,
// monotonic).
inline void place_corner(const ScreenVertex& s, RasterVertex& r) {
    r.x_q8 = s.x_q8;
    r.y_q8 = s.y_q8;
    r.depth_q30 = s.depth_q30 - (s.depth_q30 >> 14) + kDepthMarginQ30;
}

// w = near / z = 1 - d (1 - near / far) of a depth d (linear in 1/z), Q0.30.
inline std::int64_t weight_of_depth(const Frame& f, std::int32_t depth_q30) {
    return kOneQ30 - (mul_wide(depth_q30, f.one_minus_near_over_far_q30) >> kQ30);
}

// Perspective-correct interpolation: the corner's first `count` attributes (already in place) times
// w = near / z, followed by w itself.
inline void weight_attributes(const Frame& f, const ScreenVertex& s, RasterVertex& r, int count) {
    const std::int64_t w_q30 = weight_of_depth(f, s.depth_q30);
    for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k) {
        r.attribute[k] = static_cast<std::int32_t>(shift_round_bounded(r.attribute[k] * w_q30, kQ30));
    }
    r.attribute[static_cast<std::size_t>(count)] = static_cast<std::int32_t>(w_q30);
}

// A textured polygon's texel attributes at its corners of depths `depth_q30`: q, the corner's w
// shifted left so that the polygon's largest lies in [2^29, 2^30) (one shift for all: their
// ratios, which are the perspective, stay; every corner 2^29 where the texture maps linearly on the
// screen), held at kMaxWeight, and s q, t q (texture_sampling.hpp).
inline void weight_texels(const Frame& f, const FaceSurface& face, const std::int32_t* depth_q30, int count,
                          RasterVertex* corners) {
    const auto k = static_cast<std::size_t>(face.lighting_attributes);
    std::uint32_t w[kMaxClippedCorners];
    std::uint32_t largest = 1;
    for (int c = 0; c < count; ++c) {
        w[c] = f.surface->perspective_texels ? static_cast<std::uint32_t>(weight_of_depth(f, depth_q30[c]))
                                             : 1u;  // in [0, 2^30]
        largest = w[c] > largest ? w[c] : largest;
    }
    const int up = std::countl_zero(largest) - 2;  // -1 for w = 2^30 (a corner on the near plane)
    for (int c = 0; c < count; ++c) {
        const std::uint32_t shifted = up >= 0 ? w[c] << up : w[c] >> 1;
        constexpr auto kMax = static_cast<std::uint32_t>(kMaxWeight);
        const auto q = static_cast<std::int32_t>(shifted > kMax ? kMax : (shifted < 1 ? 1u : shifted));
        std::array<std::int32_t, kMaxRasterAttributes>& a = corners[c].attribute;
        a[k] = static_cast<std::int32_t>(mul_wide(a[k], q) >> kQ30);
        a[k + 1] = static_cast<std::int32_t>(mul_wide(a[k + 1], q) >> kQ30);
        a[k + 2] = q;
    }
}

// culled: a back face, or nothing of it in front of the near plane; clipped: drawn in part.
enum class Verdict : std::uint8_t { culled, rejected, drawn, clipped };

// A face as the rasteriser takes it: a convex polygon, counter-clockwise on the screen, filled as a
// fan from corners[0]: corners 0 1 2, and 0 2 3 where near-plane clipping left four, of twice the
// signed areas fan_area2 (the orientation test's, kept for the rasteriser). `back`: the face is
// seen from behind (two-sided faces, and any face with culling off) and its corners were put in
// reverse order (corners[0] kept first); two-sided ones are lit from behind.
struct FacePolygon {
    RasterVertex corners[kMaxClippedCorners];
    std::int64_t fan_area2[kMaxClippedCorners - 2];
    int count;
    bool back;
};

// Wire with shared edges: a face drawn whole (not clipped) is drawn from its screen vertices, edge
// by edge, without a polygon; a bit each records those drawn so far.
inline bool drawn_as_edges(const Frame& f, Verdict verdict) {
    return kWithWire && f.drawn_faces != nullptr && verdict == Verdict::drawn;
}
inline void note_drawn_whole(const Frame& f, std::size_t i, Verdict verdict) {
    if (drawn_as_edges(f, verdict)) f.drawn_faces[i / 32] |= std::uint32_t{1} << (i % 32);
}
inline bool drawn_whole(const Frame& f, std::uint32_t i) { return ((f.drawn_faces[i / 32] >> (i % 32)) & 1u) != 0; }

inline bool two_sided(const Frame& f, std::size_t i) { return !f.body.two_sided.empty() && f.body.two_sided[i] != 0; }

// A face of a nearly closed part p (kThroughHole + p) seen from behind whose box on the screen, a
// pixel wider, meets the box of none of p's holes: the part's own front faces hide it
// (docs/culling.md), so it is culled as a closed body's face is. Never with CullMode::none, which
// draws every face, nor for a part without a hole in Body::holes.
inline bool hidden_behind(const Frame& f, std::size_t i, const ScreenVertex& a, const ScreenVertex& b,
                          const ScreenVertex& c) {
    if (!f.holes_hide_backs || f.cull == CullMode::none || f.body.two_sided.empty() ||
        f.body.two_sided[i] < kThroughHole) {
        return false;
    }
    const std::uint32_t part = f.body.two_sided[i] - kThroughHole;
    constexpr std::int64_t kPixelQ8 = 256;
    const std::int64_t x0 = min3_i32(a.x_q8, b.x_q8, c.x_q8) - kPixelQ8,
                       x1 = max3_i32(a.x_q8, b.x_q8, c.x_q8) + kPixelQ8;
    const std::int64_t y0 = min3_i32(a.y_q8, b.y_q8, c.y_q8) - kPixelQ8,
                       y1 = max3_i32(a.y_q8, b.y_q8, c.y_q8) + kPixelQ8;
    bool has_hole = false;
    const std::size_t holes = f.body.holes.size() < kMaxHoles ? f.body.holes.size() : kMaxHoles;
    for (std::size_t h = 0; h < holes; ++h) {
        if (f.body.holes[h].part != part) continue;
        has_hole = true;
        const ScreenBox& box = f.hole_boxes[h];
        if (x1 >= box.x0 && x0 <= box.x1 && y1 >= box.y0 && y0 <= box.y1) return false;  // seen through it, perhaps
    }
    return has_hole;
}

// Reverses corners 1 .. count-1, so the fan's triangles come in reverse order, each turned over.
inline void face_the_viewer(FacePolygon& polygon) {
    for (int k = 1, m = polygon.count - 1; k < m; ++k, --m) {
        const RasterVertex swap = polygon.corners[k];
        polygon.corners[k] = polygon.corners[m];
        polygon.corners[m] = swap;
    }
    const int fan = polygon.count - 2;
    std::int64_t reversed[kMaxClippedCorners - 2];
    for (int k = 0; k < fan; ++k) reversed[k] = -polygon.fan_area2[fan - 1 - k];
    for (int k = 0; k < fan; ++k) polygon.fan_area2[k] = reversed[k];
}

// Twice the polygon's signed area on the screen (6.3 for the clipped face): the sum over its fan,
// whose triangles' areas it keeps.
inline std::int64_t polygon_area2(FacePolygon& polygon) {
    std::int64_t area2 = 0;
    for (int k = 1; k + 1 < polygon.count; ++k) {
        polygon.fan_area2[k - 1] = signed_area2(polygon.corners[0], polygon.corners[k], polygon.corners[k + 1]);
        area2 += polygon.fan_area2[k - 1];
    }
    return area2;
}

// How a face whose corners run clockwise on the screen is treated (`seen_from_behind`: the scene
// test, 6.1, said so already): culled, or drawn from behind.
inline bool draw_from_behind(const Frame& f, std::size_t i, bool seen_from_behind) {
    if (seen_from_behind) return true;  // a two-sided face the scene test found facing away
    switch (f.cull) {
    case CullMode::scene: return false;  // it passed the scene test: edge-on, within rounding
    case CullMode::screen: return two_sided(f, i);
    case CullMode::none: return true;
    }
    return false;
}

// A face with a corner that project() did not accept. If a corner is behind the near plane the
// face is clipped there (clip.hpp) and the part in front projected: `clipped`, or `culled` when no
// part is in front or it faces away on the screen (6.3, as for whole faces). A face that only
// leaves the guard band, or whose clipped part does, is `rejected`. `lit_back`: light the face from
// behind (the scene test found a two-sided face facing away).
template <bool kSurface = false>
inline Verdict clip_face(const Frame& f, std::size_t i, bool lit_back, FacePolygon& polygon,
                         const FaceSurface& face = kPlainFace) {
    const Triangle& t = f.body.triangles[i];
    const auto corner = [&](std::uint32_t v, int k) {
        ViewCorner view_corner{to_view_space(f.view, f.body.positions[v]), {}};
        vertex_attributes<kSurface>(f, v, lit_back, view_corner.attribute, face);
        if (kSurface && face.texture != nullptr) texel_attributes(face, k, view_corner.attribute);
        return view_corner;
    };
    const ViewCorner a = corner(t.a, 0), b = corner(t.b, 1), c = corner(t.c, 2);
    if (a.position.z >= kNearMinQ16 && b.position.z >= kNearMinQ16 && c.position.z >= kNearMinQ16) {
        return Verdict::rejected;
    }
    // A textured face's s and t are linear in view space, and clipped with the rest; its q follows
    // the clipped corners' depths.
    const bool textured = kSurface && face.texture != nullptr;
    const int clipped_attributes = kSurface ? (textured ? face.attributes - 1 : face.attributes) : f.attributes;
    const ClippedPolygon clipped = clip_to_near(a, b, c, kNearMinQ16, clipped_attributes);
    if (clipped.count < 3) return Verdict::culled;
    polygon.count = clipped.count;
    polygon.back = false;
    ScreenVertex screen[kMaxClippedCorners];
    for (int k = 0; k < clipped.count; ++k) {
        screen[k] = project_view_point(f.view, clipped.corners[k].position);
        if (!screen[k].drawable) return Verdict::rejected;
        place_corner(screen[k], polygon.corners[k]);
    }
    if (polygon_area2(polygon) <= 0) {
        if (!draw_from_behind(f, i, lit_back)) return Verdict::culled;
        // Found facing away on the screen only now: a two-sided face is lit from behind after all.
        if (!lit_back && two_sided(f, i)) return clip_face<kSurface>(f, i, true, polygon, face);
        polygon.back = true;
    }
    const bool perspective = kSurface ? face.perspective : f.perspective;
    const int weighted = kSurface ? face.lighting_attributes : f.attributes;
    for (int k = 0; k < clipped.count; ++k) {
        polygon.corners[k].attribute = clipped.corners[k].attribute;
        if (kWithPerspective && perspective) weight_attributes(f, screen[k], polygon.corners[k], weighted);
    }
    if (textured) {
        std::int32_t depth[kMaxClippedCorners];
        for (int k = 0; k < clipped.count; ++k) depth[k] = screen[k].depth_q30;
        weight_texels(f, face, depth, clipped.count, polygon.corners);
    }
    if (polygon.back) face_the_viewer(polygon);
    return Verdict::clipped;
}

// The attributes of a whole face's corners at `vertex` (vertex_attributes, weighted where the
// interpolation is perspective-correct, and a textured face's texels).
template <bool kSurface = false>
inline void corner_attributes(const Frame& f, const std::uint32_t (&vertex)[3], bool lit_back, FacePolygon& polygon,
                              const FaceSurface& face = kPlainFace) {
    const bool perspective = kSurface ? face.perspective : f.perspective;
    const int weighted = kSurface ? face.lighting_attributes : f.attributes;
    for (int k = 0; k < 3; ++k) {
        vertex_attributes<kSurface>(f, vertex[k], lit_back, polygon.corners[k].attribute, face);
        if (kWithPerspective && perspective)
            weight_attributes(f, f.scratch.screen[vertex[k]], polygon.corners[k], weighted);
    }
    if constexpr (kSurface) {
        if (face.texture != nullptr) {
            for (int k = 0; k < 3; ++k) texel_attributes(face, k, polygon.corners[k].attribute);
            const std::int32_t depth[3] = {f.scratch.screen[vertex[0]].depth_q30, f.scratch.screen[vertex[1]].depth_q30,
                                           f.scratch.screen[vertex[2]].depth_q30};
            weight_texels(f, face, depth, 3, polygon.corners);
        }
    }
}

// Vertex v's per-frame values, when a face kept past the scene test first uses it: its projection
// and (Gouraud) its intensities, lit (6.7-6.10 with the normals of 6.4) under the range policy, by
// the face's material and tinted by the vertex's colour (kSurface: a vertex's faces share their
// material, prepare_body splits a position where they do not). A vertex that only faces turned
// away use is neither projected nor lit: some half of a closed body's.
template <bool kSurface = false>
inline void first_use(const Frame& f, std::uint32_t v, const FaceSurface& face = kPlainFace) {
    f.scratch.screen[v] = project(f.view, f.body.positions[v]);
    if (f.scene.mode != ShadeMode::gouraud) return;
    const LightTerms& light = kSurface ? *face.light : f.light;
    const Shade shade = shade_q8(light, f.body.vertex_normals[v], f.body.positions[v]);
    const auto channels = static_cast<std::size_t>(f.channels);
    std::uint16_t* const intensity_q8 = f.scratch.intensity_q8.data() + std::size_t{v} * channels;
    for (std::size_t c = 0; c < channels; ++c) intensity_q8[c] = vertex_intensity<kSurface>(f, v, shade, c);
}

// Whether t's corners are all drawable, projecting those not projected yet (first_use).
template <bool kSurface = false>
inline bool corners_drawable(const Frame& f, const Triangle& t, const FaceSurface& face = kPlainFace) {
    const ScreenVertex* const s = f.scratch.screen.data();
    if (s[t.a].drawable && s[t.b].drawable && s[t.c].drawable) return true;
    for (const std::uint32_t v : {t.a, t.b, t.c}) {
        if (!projected(s[v])) first_use<kSurface>(f, v, face);
    }
    return s[t.a].drawable && s[t.b].drawable && s[t.c].drawable;
}

// Back-face removal (6.1 in the scene, 6.3 on the screen), near-plane clipping, and the polygon as
// the rasteriser takes it: counter-clockwise on the screen. A two-sided face (an open part) that
// faces away is drawn from behind, lit with its normals turned.
// kAttributes: also the corners' attributes (not needed to bin a face by band). kSurface: with the
// face's FaceSurface, made (make_face() into `face`) only for a face past the scene test (6.1): on a
// closed body half the faces never pay for their material and texels.
template <bool kAttributes = true, bool kSurface = false, typename MakeFace>
FXR_FORCE_INLINE inline Verdict classify(const Frame& f, std::size_t i, FacePolygon& polygon, const MakeFace& make_face,
                                         const FaceSurface*& face_made) {
    const Triangle& t = f.body.triangles[i];
    bool behind = false;
    if (f.cull == CullMode::scene && !faces_eye(f.body.face_normals[i], f.body.positions[t.a], f.scene.camera.eye)) {
        if (!two_sided(f, i)) return Verdict::culled;
        behind = true;
    }
    face_made = &make_face();
    const FaceSurface& face = *face_made;
    if (!corners_drawable<kSurface>(f, t, face)) return clip_face<kSurface>(f, i, behind, polygon, face);
    if (kWithWire && f.drawn_faces != nullptr) {  // wire with shared edges: drawn from the screen vertices, no polygon
        const ScreenVertex* const s = f.scratch.screen.data();
        const bool back = !faces_viewer(s[t.a], s[t.b], s[t.c]) || behind;
        return back && (!draw_from_behind(f, i, behind) || hidden_behind(f, i, s[t.a], s[t.b], s[t.c]))
                   ? Verdict::culled
                   : Verdict::drawn;
    }
    const std::uint32_t vertex[3] = {t.a, t.b, t.c};
    polygon.count = 3;
    for (int k = 0; k < 3; ++k) place_corner(f.scratch.screen[vertex[k]], polygon.corners[k]);
    polygon.fan_area2[0] = signed_area2(polygon.corners[0], polygon.corners[1], polygon.corners[2]);
    polygon.back = polygon.fan_area2[0] <= 0 || behind;  // faces_viewer (6.3)
    if (polygon.back && !draw_from_behind(f, i, behind)) return Verdict::culled;
    if (polygon.back && hidden_behind(f, i, f.scratch.screen[t.a], f.scratch.screen[t.b], f.scratch.screen[t.c])) {
        return Verdict::culled;
    }
    if constexpr (kSurface) {
        if (kAttributes && face.attributes > 0)
            corner_attributes<true>(f, vertex, polygon.back && two_sided(f, i), polygon, face);
    } else if (kAttributes && f.attributes > 0) {
        const bool lit_back = polygon.back && two_sided(f, i);
        if (f.intensity_attribute && !lit_back) {  // the common case inline: straight from the scratch
            const std::uint16_t* const intensity = f.scratch.intensity_q8.data();
            for (int k = 0; k < 3; ++k) polygon.corners[k].attribute[0] = raster_intensity(intensity[vertex[k]]);
        } else if (f.normal_attributes && !lit_back) {
            for (int k = 0; k < 3; ++k)
                phong_attributes(f, vertex[k], false, polygon.corners[k].attribute, f.uses_point);
        } else {
            corner_attributes(f, vertex, lit_back, polygon);
        }
    }
    if (polygon.back) face_the_viewer(polygon);
    return Verdict::drawn;
}

inline bool is_drawn(Verdict verdict) { return verdict == Verdict::drawn || verdict == Verdict::clipped; }

}  // namespace detail::pipeline
FXR_END_NAMESPACE
