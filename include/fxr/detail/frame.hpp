// The frame's pipeline as templates over the target (render.hpp declares them): per frame the
// checks, the projection and the per-vertex lighting; per face back-face removal (6.1, 6.3),
// near-plane clipping and the polygon the rasteriser fills; per band the binning. The library
// instantiates it for the built-in targets; custom_target.hpp includes it for yours.
#pragma once

#include <fxr/config.hpp>
#include <fxr/render.hpp>
#include <fxr/target.hpp>

#include <fxr/detail/arithmetic.hpp>
#include <fxr/detail/clip.hpp>
#include <fxr/detail/cull.hpp>
#include <fxr/detail/line.hpp>
#include <fxr/detail/raster.hpp>
#include <fxr/detail/shade.hpp>
#include <fxr/detail/shading.hpp>
#include <fxr/detail/view.hpp>

FXR_BEGIN_NAMESPACE
namespace detail::pipeline {

// The mean of three placed positions (|c| <= 2^26 in a scene of 1024 units, so the sums fit 32
// bits and a 32-bit CPU divides them itself), rounded half away from zero.
inline Vec3q16 centroid(const Vec3q16& a, const Vec3q16& b, const Vec3q16& c) {
    const auto mean = [](std::int32_t p, std::int32_t q, std::int32_t r) {
        const std::int32_t sum = p + q + r;
        return sum >= 0 ? (sum + 1) / 3 : -((-sum + 1) / 3);
    };
    return {mean(a.x, b.x, c.x), mean(a.y, b.y, c.y), mean(a.z, b.z, c.z)};
}

using Attributes = std::array<std::int32_t, kMaxRasterAttributes>;

// What one frame shares between its triangles: the body, the scene, the view, the lighting and
// how the mode interpolates.
struct Frame {
    const Body& body;
    const Scene& scene;
    const FrameScratch& scratch;
    LightTerms light;
    View view;
    std::int32_t range_scale_q16;  // the range policy's scale (light.hpp)
    int channels;                  // 1, or 3 with rgb lighting
    int attributes;                // per vertex: Gouraud one per channel, Phong the normal (and the position)
    bool uses_point;               // the lighting depends on the point (lighting_uses_point)
    bool perspective;              // perspective-correct interpolation of the attributes
    std::int32_t one_minus_near_over_far_q30;  // for perspective-correct weights, Q2.30
    std::uint32_t* drawn_faces;    // wire: the faces drawn whole (FrameScratch), or null
    bool intensity_attribute;      // one-channel Gouraud, not perspective-correct: the one attribute
                                   // of a corner lit from the front is the scratch's intensity
    bool normal_attributes;        // Phong without the point, not perspective-correct: a corner lit
                                   // from the front takes its vertex normal alone
    DirectionalTerms directional;  // Phong without the point: directional_phong.hpp's constants
};

inline Frame make_frame(const Body& body, const Scene& scene, const FrameScratch& scratch, const LightTerms& light,
                 const View& view, std::int32_t scale_q16) {
    const int channels = kWithRgb && scene.lighting.rgb ? kChannels : 1;
    const bool uses_point = lighting_uses_point(light);
    const int phong_count = static_cast<int>(uses_point ? kPhongAttributes : kPhongNormalAttributes);
    const int attributes = scene.mode == ShadeMode::gouraud ? channels : scene.mode == ShadeMode::phong ? phong_count : 0;
    // 1 - near / far, Q2.30: once a frame.
    const std::int32_t one_minus = static_cast<std::int32_t>(
        kOneQ30 - floor_div(std::int64_t{view.near_q16} << kQ30, std::int64_t{view.far_q16}));
    const bool shared_edges = scene.mode == ShadeMode::wire && !body.neighbours.empty() && !scratch.drawn_faces.empty();
    return {body,       scene, scratch, light, view, scale_q16, channels, attributes, uses_point, scene.perspective_correct && attributes > 0,
            one_minus, shared_edges ? scratch.drawn_faces.data() : nullptr,
            scene.mode == ShadeMode::gouraud && channels == 1 && !(kWithPerspective && scene.perspective_correct),
            scene.mode == ShadeMode::phong && !uses_point && !(kWithPerspective && scene.perspective_correct),
            scene.mode == ShadeMode::phong && !uses_point ? directional_terms(light, scale_q16) : DirectionalTerms{}};
}

// The largest channel value of the model over the body: at the vertices (Gouraud, Phong) or at the
// face centres (flat), for the frame_max range policy.
inline std::int32_t peak_q8(const Body& body, const LightTerms& light, ShadeMode mode) {
    std::int32_t peak = 0;
    const auto take = [&](const Shade& s) {
        for (std::size_t c = 0; c < light.channels; ++c) peak = s.q8[c] > peak ? s.q8[c] : peak;
    };
    if (mode == ShadeMode::flat) {
        for (std::size_t i = 0; i < body.triangles.size(); ++i) {
            const Triangle& t = body.triangles[i];
            take(shade_q8(light, body.face_normals[i], centroid(body.positions[t.a], body.positions[t.b], body.positions[t.c])));
        }
    } else {
        for (std::size_t v = 0; v < body.positions.size(); ++v) take(shade_q8(light, body.vertex_normals[v], body.positions[v]));
    }
    return peak;
}

// Checks the inputs, builds the view, the lighting and its range policy's scale, and marks every
// vertex unprojected (first_use projects it).
inline Status prepare_frame(const Body& body, const Scene& scene, const FrameScratch& scratch, Viewport viewport,
                     LightTerms& light, View& view, std::int32_t& scale_q16) {
    const std::size_t vertices = body.positions.size();
    const bool gouraud = scene.mode == ShadeMode::gouraud;
    if (scratch.screen.size() < vertices || (gouraud && scratch.intensity_q8.size() < intensity_entries(vertices, scene.lighting))) {
        return Status::storage_too_small;
    }
    const std::size_t triangles = body.triangles.size();
    if (!body.neighbours.empty() && body.neighbours.size() < 3 * triangles) return Status::storage_too_small;
    if (!scratch.drawn_faces.empty()) {
        if (scratch.drawn_faces.size() < drawn_face_words(triangles)) return Status::storage_too_small;
        for (std::uint32_t& word : scratch.drawn_faces.first(drawn_face_words(triangles))) word = 0;
    }
    if (!lighting_in_range(scene.lighting)) return Status::out_of_range;
    const Status status = make_view(scene.camera, viewport, scene.bounds.value_or(body.bounds), view);
    if (status != Status::ok) return status;
    light = light_terms(scene.lighting, scene.camera.eye, scene.camera.target);
    scale_q16 = scene.mode == ShadeMode::wire || scene.lighting.range == RangePolicy::clamp
                    ? kOneQ16
                    : range_scale_q16(scene.lighting.range, peak_q8(body, light, scene.mode));
    for (ScreenVertex& s : scratch.screen.first(vertices)) s = kUnprojected;  // projected on first use
    return Status::ok;
}

inline Vec3q14 negated(const Vec3q14& n) {
    return {static_cast<std::int16_t>(-n.x), static_cast<std::int16_t>(-n.y), static_cast<std::int16_t>(-n.z)};
}

// A face drawn from behind (a two-sided face, Body::two_sided) is lit with its normals turned.
// Only the frame's f.attributes are set: the position where the model uses the point; without it
// (DirectionalPhongShader) the normal carries kDirectionalNormalBias.
inline void phong_attributes(const Frame& f, std::uint32_t v, bool back, Attributes& a) {
    const Vec3q14 n = back ? negated(f.body.vertex_normals[v]) : f.body.vertex_normals[v];
    const std::int32_t bias = f.uses_point ? 0 : kDirectionalNormalBias;
    a[0] = n.x * (1 << kPhongNormalShift) + bias, a[1] = n.y * (1 << kPhongNormalShift) + bias, a[2] = n.z * (1 << kPhongNormalShift) + bias;
    if (f.uses_point) {
        const Vec3q16& p = f.body.positions[v];
        a[3] = p.x, a[4] = p.y, a[5] = p.z;
    }
}

// Q8.8 -> Q8.22: at most level 255 (ranged_q8).
constexpr std::int32_t raster_intensity(std::uint16_t intensity_q8) { return std::int32_t{intensity_q8} << 14; }

// Gouraud intensities of vertex v lit from behind: not in the scratch, evaluated here.
inline void back_intensities(const Frame& f, std::uint32_t v, Attributes& a) {
    const Shade shade = shade_q8(f.light, negated(f.body.vertex_normals[v]), f.body.positions[v]);
    for (std::size_t c = 0; c < static_cast<std::size_t>(f.channels); ++c) {
        a[c] = raster_intensity(ranged_q8(shade.q8[c], f.range_scale_q16));
    }
}

// The attributes the mode interpolates at vertex v (RasterVertex::attribute's formats) into `a`,
// for the face's front or back; wire and flat have none.
FXR_FORCE_INLINE inline void vertex_attributes(const Frame& f, std::uint32_t v, bool back, Attributes& a) {
    if (f.scene.mode == ShadeMode::gouraud) {
        const std::uint16_t* const intensity = f.scratch.intensity_q8.data();
        if (back) {
            back_intensities(f, v, a);
        } else if (f.channels == 1) {
            a[0] = raster_intensity(intensity[v]);
        } else {
            for (std::size_t c = 0; c < kChannels; ++c) a[c] = raster_intensity(intensity[std::size_t{v} * kChannels + c]);
        }
    } else if (f.scene.mode == ShadeMode::phong) {
        phong_attributes(f, v, back, a);
    }
}

// The rasteriser's corner at `s`: depth 0 .. 2^30 into its margins (d - d / 2^14 + 2^15,
// monotonic).
inline void place_corner(const ScreenVertex& s, RasterVertex& r) {
    r.x_q8 = s.x_q8;
    r.y_q8 = s.y_q8;
    r.depth_q30 = s.depth_q30 - (s.depth_q30 >> 14) + kDepthMarginQ30;
}

// Perspective-correct interpolation: the corner's attributes (already in place) times w = near / z
// = 1 - d (1 - near / far) (the depth d is linear in 1/z), followed by w itself.
inline void weight_attributes(const Frame& f, const ScreenVertex& s, RasterVertex& r) {
    const std::int64_t w_q30 = kOneQ30 - ((std::int64_t{s.depth_q30} * f.one_minus_near_over_far_q30) >> kQ30);
    for (std::size_t k = 0; k < static_cast<std::size_t>(f.attributes); ++k) {
        r.attribute[k] = static_cast<std::int32_t>(shift_round_bounded(r.attribute[k] * w_q30, kQ30));
    }
    r.attribute[static_cast<std::size_t>(f.attributes)] = static_cast<std::int32_t>(w_q30);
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
inline bool drawn_as_edges(const Frame& f, Verdict verdict) { return kWithWire && f.drawn_faces != nullptr && verdict == Verdict::drawn; }
inline void note_drawn_whole(const Frame& f, std::size_t i, Verdict verdict) {
    if (drawn_as_edges(f, verdict)) f.drawn_faces[i / 32] |= std::uint32_t{1} << (i % 32);
}
inline bool drawn_whole(const Frame& f, std::uint32_t i) { return ((f.drawn_faces[i / 32] >> (i % 32)) & 1u) != 0; }

// The edges of face i (drawn whole) but those a face drawn whole before it shares, which drew them:
// each edge of the mesh once, with the pixels of either face's (draw_line orders its ends).
// Flattened: the lines' set-up inlined, without a call per line.
template <typename Target>
[[gnu::flatten]] void draw_shared_outline(Target& target, const Frame& f, std::size_t i) {
    target.begin_face(static_cast<std::uint32_t>(i));
    const Triangle& t = f.body.triangles[i];
    const std::uint32_t corner[3] = {t.a, t.b, t.c};
    const ScreenVertex* const screen = f.scratch.screen.data();
    for (std::size_t k = 0; k < 3; ++k) {
        const std::uint32_t across = f.body.neighbours[3 * i + k];
        if (across < i && drawn_whole(f, across)) continue;
        const ScreenVertex& from = screen[corner[k]];
        const ScreenVertex& to = screen[corner[k == 2 ? 0 : k + 1]];
        draw_line(target, from.x_q8, from.y_q8, to.x_q8, to.y_q8, 255);
    }
}

inline bool two_sided(const Frame& f, std::size_t i) { return !f.body.two_sided.empty() && f.body.two_sided[i] != 0; }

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
    switch (f.scene.cull) {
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
inline Verdict clip_face(const Frame& f, std::size_t i, bool lit_back, FacePolygon& polygon) {
    const Triangle& t = f.body.triangles[i];
    const auto corner = [&](std::uint32_t v) {
        ViewCorner view_corner{to_view_space(f.view, f.body.positions[v]), {}};
        vertex_attributes(f, v, lit_back, view_corner.attribute);
        return view_corner;
    };
    const ViewCorner a = corner(t.a), b = corner(t.b), c = corner(t.c);
    if (a.position.z >= kNearMinQ16 && b.position.z >= kNearMinQ16 && c.position.z >= kNearMinQ16) {
        return Verdict::rejected;
    }
    const ClippedPolygon clipped = clip_to_near(a, b, c, kNearMinQ16, f.attributes);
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
        if (!lit_back && two_sided(f, i)) return clip_face(f, i, true, polygon);
        polygon.back = true;
    }
    for (int k = 0; k < clipped.count; ++k) {
        polygon.corners[k].attribute = clipped.corners[k].attribute;
        if (kWithPerspective && f.perspective) weight_attributes(f, screen[k], polygon.corners[k]);
    }
    if (polygon.back) face_the_viewer(polygon);
    return Verdict::clipped;
}

// The attributes of a whole face's corners at `vertex` (vertex_attributes, weighted where the
// interpolation is perspective-correct).
inline void corner_attributes(const Frame& f, const std::uint32_t (&vertex)[3], bool lit_back, FacePolygon& polygon) {
    for (int k = 0; k < 3; ++k) {
        vertex_attributes(f, vertex[k], lit_back, polygon.corners[k].attribute);
        if (kWithPerspective && f.perspective) weight_attributes(f, f.scratch.screen[vertex[k]], polygon.corners[k]);
    }
}

// Vertex v's per-frame values, when a face kept past the scene test first uses it: its projection
// and (Gouraud) its intensities, lit (6.7-6.10 with the normals of 6.4) under the range policy. A
// vertex that only faces turned away use is neither projected nor lit: some half of a closed
// body's.
inline void first_use(const Frame& f, std::uint32_t v) {
    f.scratch.screen[v] = project(f.view, f.body.positions[v]);
    if (f.scene.mode != ShadeMode::gouraud) return;
    const Shade shade = shade_q8(f.light, f.body.vertex_normals[v], f.body.positions[v]);
    const auto channels = static_cast<std::size_t>(f.channels);
    std::uint16_t* const intensity_q8 = f.scratch.intensity_q8.data() + std::size_t{v} * channels;
    for (std::size_t c = 0; c < channels; ++c) intensity_q8[c] = ranged_q8(shade.q8[c], f.range_scale_q16);
}

// Whether t's corners are all drawable, projecting those not projected yet (first_use).
inline bool corners_drawable(const Frame& f, const Triangle& t) {
    const ScreenVertex* const s = f.scratch.screen.data();
    if (s[t.a].drawable && s[t.b].drawable && s[t.c].drawable) return true;
    for (const std::uint32_t v : {t.a, t.b, t.c}) {
        if (!projected(s[v])) first_use(f, v);
    }
    return s[t.a].drawable && s[t.b].drawable && s[t.c].drawable;
}

// Back-face removal (6.1 in the scene, 6.3 on the screen), near-plane clipping, and the polygon as
// the rasteriser takes it: counter-clockwise on the screen. A two-sided face (an open part) that
// faces away is drawn from behind, lit with its normals turned.
// kAttributes: also the corners' attributes (not needed to bin a face by band).
template <bool kAttributes = true>
FXR_FORCE_INLINE inline Verdict classify(const Frame& f, std::size_t i, FacePolygon& polygon) {
    const Triangle& t = f.body.triangles[i];
    bool behind = false;
    if (f.scene.cull == CullMode::scene && !faces_eye(f.body.face_normals[i], f.body.positions[t.a], f.scene.camera.eye)) {
        if (!two_sided(f, i)) return Verdict::culled;
        behind = true;
    }
    if (!corners_drawable(f, t)) return clip_face(f, i, behind, polygon);
    if (kWithWire && f.drawn_faces != nullptr) {  // wire with shared edges: drawn from the screen vertices, no polygon
        const ScreenVertex* const s = f.scratch.screen.data();
        const bool back = !faces_viewer(s[t.a], s[t.b], s[t.c]) || behind;
        return back && !draw_from_behind(f, i, behind) ? Verdict::culled : Verdict::drawn;
    }
    const std::uint32_t vertex[3] = {t.a, t.b, t.c};
    polygon.count = 3;
    for (int k = 0; k < 3; ++k) place_corner(f.scratch.screen[vertex[k]], polygon.corners[k]);
    polygon.fan_area2[0] = signed_area2(polygon.corners[0], polygon.corners[1], polygon.corners[2]);
    polygon.back = polygon.fan_area2[0] <= 0 || behind;  // faces_viewer (6.3)
    if (polygon.back && !draw_from_behind(f, i, behind)) return Verdict::culled;
    if (kAttributes && f.attributes > 0) {
        const bool lit_back = polygon.back && two_sided(f, i);
        if (f.intensity_attribute && !lit_back) {  // the common case inline: straight from the scratch
            const std::uint16_t* const intensity = f.scratch.intensity_q8.data();
            for (int k = 0; k < 3; ++k) polygon.corners[k].attribute[0] = raster_intensity(intensity[vertex[k]]);
        } else if (f.normal_attributes && !lit_back) {
            for (int k = 0; k < 3; ++k) phong_attributes(f, vertex[k], false, polygon.corners[k].attribute);
        } else {
            corner_attributes(f, vertex, lit_back, polygon);
        }
    }
    if (polygon.back) face_the_viewer(polygon);
    return Verdict::drawn;
}

inline bool is_drawn(Verdict verdict) { return verdict == Verdict::drawn || verdict == Verdict::clipped; }

// The polygon as a fan from corner 0, each triangle through `shader`, or through the perspective
// correction around it.
template <typename Target, typename Shader>
void fill_polygon(Target& target, const Frame& f, const FacePolygon& polygon, const Shader& shader) {
    const RasterVertex* const v = polygon.corners;
    if (kWithPerspective && f.perspective) {
        const PerspectiveShader<Shader> corrected{shader};
        for (int k = 1; k + 1 < polygon.count; ++k) fill_triangle(target, v[0], v[k], v[k + 1], corrected, polygon.fan_area2[k - 1]);
    } else {
        for (int k = 1; k + 1 < polygon.count; ++k) fill_triangle(target, v[0], v[k], v[k + 1], shader, polygon.fan_area2[k - 1]);
    }
}

template <typename Target>
void draw_polygon(Target& target, const Frame& f, std::size_t i, const FacePolygon& polygon) {
    target.begin_face(static_cast<std::uint32_t>(i));
    const RasterVertex* const v = polygon.corners;
    const bool rgb = f.channels == kChannels;
    // Each mode and each channel count compiled only where config.hpp keeps it (render() refused
    // a scene asking for one left out).
    switch (f.scene.mode) {
    case ShadeMode::wire:
        if constexpr (kWithWire) {
            // The polygon's outline: a clipped face shows its edge along the near plane.
            for (int k = 0; k < polygon.count; ++k) {
                const RasterVertex& from = v[k];
                const RasterVertex& to = v[k + 1 < polygon.count ? k + 1 : 0];
                draw_line(target, from.x_q8, from.y_q8, to.x_q8, to.y_q8, 255);
            }
        }
        break;
    case ShadeMode::flat:
        if constexpr (kWithFlat) {
            // Constant shading: the model once per face, at the face's centre (where the point matters).
            const Triangle& t = f.body.triangles[i];
            const Vec3q16 centre = f.uses_point ? centroid(f.body.positions[t.a], f.body.positions[t.b], f.body.positions[t.c]) : Vec3q16{0, 0, 0};
            const Vec3q14& normal = f.body.face_normals[i];
            const Shade shade = shade_q8(f.light, polygon.back && two_sided(f, i) ? negated(normal) : normal, centre);
            const auto level = [&](std::size_t c) { return level_of(ranged_q8(shade.q8[c], f.range_scale_q16)); };
            if (kWithRgb && rgb) {
                fill_polygon(target, f, polygon, FlatColorShader{{level(0), level(1), level(2)}});
            } else {
                fill_polygon(target, f, polygon, FlatShader{level(0)});
            }
        }
        break;
    case ShadeMode::gouraud:
        if constexpr (kWithGouraud) {
            if (kWithRgb && rgb) {
                fill_polygon(target, f, polygon, GouraudRgbShader{});
            } else {
                fill_polygon(target, f, polygon, GouraudShader{});
            }
        }
        break;
    case ShadeMode::phong:
        if constexpr (kWithPhong) {
            // The position interpolated only where the model needs it (make_frame's attributes).
            const bool point = f.attributes == static_cast<int>(kPhongAttributes);
            if (kWithRgb && rgb) {
                if (point) {
                    fill_polygon(target, f, polygon, PhongShader<true>{&f.light, f.range_scale_q16});
                } else {
                    fill_polygon(target, f, polygon, DirectionalPhongShader<true>{{&f.light, f.range_scale_q16}, &f.directional});
                }
            } else if (point) {
                fill_polygon(target, f, polygon, PhongShader<false>{&f.light, f.range_scale_q16});
            } else {
                fill_polygon(target, f, polygon, DirectionalPhongShader<false>{{&f.light, f.range_scale_q16}, &f.directional});
            }
        }
        break;
    }
}

// A drawn face: its polygon, or (wire with shared edges, a face drawn whole) its edges.
template <typename Target>
FXR_FORCE_INLINE inline void draw(Target& target, const Frame& f, std::size_t i, const FacePolygon& polygon,
                                  Verdict verdict) {
    if (drawn_as_edges(f, verdict)) {
        draw_shared_outline(target, f, i);
    } else {
        draw_polygon(target, f, i, polygon);
    }
}

inline void count(RenderStats& stats, Verdict verdict) {
    switch (verdict) {
    case Verdict::culled: ++stats.culled; break;
    case Verdict::rejected: ++stats.rejected; break;
    case Verdict::drawn: ++stats.drawn; break;
    case Verdict::clipped:
        ++stats.drawn;
        ++stats.clipped;
        break;
    }
}

// The rows of a drawn face's corners' pixels, which hold every pixel its fill or its edges can
// write: the polygon's corners, or the screen vertices' where classify() left no polygon.
struct RowSpan {
    std::int32_t top, bottom;  // frame rows, not clipped
};
FXR_FORCE_INLINE inline RowSpan row_span(const Frame& f, std::size_t i, const FacePolygon& polygon, Verdict verdict) {
    const auto row = [](std::int32_t y_q8) { return y_q8 >> kSubpixelBits; };
    const auto take = [&](RowSpan& span, std::int32_t y_q8) {
        const std::int32_t y = row(y_q8);
        span.top = y < span.top ? y : span.top;
        span.bottom = y > span.bottom ? y : span.bottom;
    };
    if (drawn_as_edges(f, verdict)) {
        const Triangle& t = f.body.triangles[i];
        const ScreenVertex* const screen = f.scratch.screen.data();
        RowSpan span{row(screen[t.a].y_q8), row(screen[t.a].y_q8)};
        take(span, screen[t.b].y_q8);
        take(span, screen[t.c].y_q8);
        return span;
    }
    RowSpan span{row(polygon.corners[0].y_q8), row(polygon.corners[0].y_q8)};
    for (int k = 1; k < polygon.count; ++k) take(span, polygon.corners[k].y_q8);
    return span;
}
// The bands a drawn face touches: its rows clipped to the frame.
struct BandSpan {
    std::uint32_t first, last;  // last < first: no row of the frame
};
inline BandSpan band_span(const Frame& f, std::size_t i, const FacePolygon& polygon, Verdict verdict, int height, int band_rows) {
    const RowSpan rows = row_span(f, i, polygon, verdict);
    std::int32_t top = rows.top, bottom = rows.bottom;
    if (top < 0) top = 0;
    if (bottom >= height) bottom = height - 1;
    if (bottom < top) return {1, 0};
    return {static_cast<std::uint32_t>(top / band_rows), static_cast<std::uint32_t>(bottom / band_rows)};
}

// What the scene asks for that this build of the core leaves out (config.hpp).
inline bool built_for(const Scene& scene) {
    const Lighting& l = scene.lighting;
    bool specular = false;
    for (const Q15 ks : l.specular_k) specular = specular || ks.raw != 0;
    switch (scene.mode) {
    case ShadeMode::wire: if (!kWithWire) return false; break;
    case ShadeMode::flat: if (!kWithFlat) return false; break;
    case ShadeMode::gouraud: if (!kWithGouraud) return false; break;
    case ShadeMode::phong: if (!kWithPhong) return false; break;
    }
    return (kWithPerspective || !scene.perspective_correct) && (kWithRgb || !l.rgb) && (kWithSpecular || !specular) &&
           (kWithDistance || !l.distance_k.has_value());
}

// The target holds `rows` rows of `width` pixels, colour and depth.
template <typename Target>
bool holds_rows(const Target& target, int rows) {
    return static_cast<std::size_t>(target.width) * static_cast<std::size_t>(rows > 0 ? rows : 0) <= target.pixels_held();
}

} // namespace detail::pipeline

template <typename Target>
Status render(const Body& body, const Scene& scene, const FrameScratch& scratch, Target& target, RenderStats& stats) {
    using namespace detail::pipeline;
    stats = {static_cast<std::uint32_t>(body.triangles.size()), 0, 0, 0, 0};
    if (!built_for(scene)) return Status::not_built;
    LightTerms light;
    View view;
    std::int32_t scale_q16 = kOneQ16;
    const Status status = prepare_frame(body, scene, scratch, {target.width, target.height}, light, view, scale_q16);
    if (status != Status::ok) return status;
    const RowRange rows = rows_held(target);
    if (rows.begin < 0 || !holds_rows(target, rows.end - rows.begin)) return Status::storage_too_small;
    const Frame frame = make_frame(body, scene, scratch, light, view, scale_q16);
    RenderStats counted = stats;  // a local: no reference to follow for each face's count
    for (std::size_t i = 0; i < body.triangles.size(); ++i) {
        FacePolygon polygon;
        const Verdict verdict = classify(frame, i, polygon);
        count(counted, verdict);
        note_drawn_whole(frame, i, verdict);
        if (is_drawn(verdict)) draw(target, frame, i, polygon, verdict);
    }
    stats = counted;
    return Status::ok;
}

template <typename Target>
Status render_bands(const Body& body, const Scene& scene, const FrameScratch& scratch, Target& target,
                    const BandLayout& layout, const BandSink<Target>& sink, RenderStats& stats) {
    using namespace detail::pipeline;
    stats = {static_cast<std::uint32_t>(body.triangles.size()), 0, 0, 0, 0};
    if (!built_for(scene)) return Status::not_built;
    const int width = target.width, height = target.height, band_rows = layout.rows;
    if (band_rows < 1 || band_rows > height) return Status::bad_frame_size;
    LightTerms light;
    View view;
    std::int32_t scale_q16 = kOneQ16;
    Status status = prepare_frame(body, scene, scratch, {width, height}, light, view, scale_q16);
    if (status != Status::ok) return status;
    const std::size_t triangles = body.triangles.size();
    if (!holds_rows(target, band_rows) || layout.bins.size() < band_bin_entries(triangles, height, band_rows) ||
        triangles > 0xFFFFFFFEu) {
        return Status::storage_too_small;
    }
    const Frame frame = make_frame(body, scene, scratch, light, view, scale_q16);
    const std::uint32_t bands = static_cast<std::uint32_t>((height + band_rows - 1) / band_rows);

    // Binning: the drawn triangles by their first band (a counting sort, so each bucket keeps the
    // triangles in the body's order). The arena holds bands + 1 bucket offsets, the buckets, and two
    // lists of the triangles active in a band.
    const std::span<std::uint32_t> offsets = layout.bins.first(bands + 1);
    const std::span<std::uint32_t> buckets = layout.bins.subspan(bands + 1, triangles);
    std::span<std::uint32_t> active = layout.bins.subspan(bands + 1 + triangles, triangles);
    std::span<std::uint32_t> next_active = layout.bins.subspan(bands + 1 + 2 * triangles, triangles);
    // The first band of each triangle (kNotBinned: none) waits in the first active list.
    constexpr std::uint32_t kNotBinned = 0xFFFFFFFF;
    for (std::uint32_t& o : offsets) o = 0;
    for (std::size_t i = 0; i < triangles; ++i) {
        FacePolygon polygon;
        const Verdict verdict = classify<false>(frame, i, polygon);
        count(stats, verdict);
        note_drawn_whole(frame, i, verdict);
        active[i] = kNotBinned;
        if (!is_drawn(verdict)) continue;
        const BandSpan span = band_span(frame, i, polygon, verdict, height, band_rows);
        if (span.first > span.last) continue;
        active[i] = span.first;
        ++offsets[span.first + 1];
    }
    for (std::uint32_t band = 0; band < bands; ++band) offsets[band + 1] += offsets[band];
    for (std::size_t i = 0; i < triangles; ++i) {
        if (active[i] != kNotBinned) buckets[offsets[active[i]]++] = static_cast<std::uint32_t>(i);
    }
    // offsets[band] is now where bucket band + 1 starts: bucket band is [offsets[band - 1], offsets[band]).

    std::size_t active_count = 0;
    for (std::uint32_t band = 0; band < bands; ++band) {
        // The triangles of this band in the body's order: those still active from the band above,
        // merged with the bucket of triangles that start here.
        const std::uint32_t bucket_begin = band == 0 ? 0 : offsets[band - 1], bucket_end = offsets[band];
        std::size_t merged = 0, kept = 0;
        std::uint32_t from_bucket = bucket_begin;
        while (kept < active_count || from_bucket < bucket_end) {
            const bool take_bucket = kept == active_count || (from_bucket < bucket_end && buckets[from_bucket] < active[kept]);
            next_active[merged++] = take_bucket ? buckets[from_bucket++] : active[kept++];
        }
        const std::span<std::uint32_t> swap = active;
        active = next_active;
        next_active = swap;
        active_count = merged;

        const int first_row = static_cast<int>(band) * band_rows;
        target.band = {first_row, first_row + band_rows > height ? height : first_row + band_rows};
        target.clear();
        std::size_t still_active = 0;
        for (std::size_t k = 0; k < active_count; ++k) {
            const std::uint32_t i = active[k];
            // The same verdict and polygon as when it was binned; a face drawn whole with shared
            // edges needs no polygon.
            FacePolygon polygon;
            const Verdict verdict =
                frame.drawn_faces != nullptr && drawn_whole(frame, i) ? Verdict::drawn : classify(frame, i, polygon);
            draw(target, frame, i, polygon, verdict);
            if (row_span(frame, i, polygon, verdict).bottom >= target.band.end) active[still_active++] = i;  // a band below
        }
        active_count = still_active;
        status = sink.deliver(sink.context, target);
        if (status != Status::ok) return status;
    }
    return Status::ok;
}

FXR_END_NAMESPACE
