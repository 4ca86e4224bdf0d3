// A frame's set-up (frame.hpp's first stage): the checks of the inputs, the view and the lighting,
// the range policy's scale, and what the frame's faces share (Frame). A body with a surface
// (surface.hpp) also has a SurfaceFrame: the lighting of the material its faces use, made as they
// use it.
#pragma once

#include <array>
#include <cstdint>

#include <fxr/body.hpp>
#include <fxr/config.hpp>
#include <fxr/render.hpp>
#include <fxr/scene.hpp>
#include <fxr/surface.hpp>

#include <fxr/detail/arithmetic.hpp>
#include <fxr/detail/directional_phong.hpp>
#include <fxr/detail/raster_grid.hpp>
#include <fxr/detail/shade.hpp>
#include <fxr/detail/shading.hpp>
#include <fxr/detail/texture_sampling.hpp>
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

// What a face of a body with a surface is drawn with: its material's lighting (SurfaceFrame's, made
// for it) and texture, made again only where a face's material differs from the last face's, and
// each textured face's own texel frame of its corners' coordinates.
struct FaceSurface {
    const LightTerms* light = nullptr;
    const DirectionalTerms* directional = nullptr;
    bool uses_point = false;
    const Texture* texture = nullptr;  // null: untextured
    TexelSource source{};              // the texture's texels and axes
    TexelFetch fetch{};                // how its pixels read it
    bool plain_texels = false;         // unlit and white: the texel itself (a constant full modulation)
    bool perspective = false;          // the lighting's attributes perspective-correct (untextured)
    int lighting_attributes = 0;       // the mode's lighting, as make_frame counts them
    int attributes = 0;                // and s q, t q, q where textured
    FaceTexels texels{};               // the face's: where its corners' texel coordinates are taken from
};
// The argument where the body has no surface (kSurface false): never read.
inline constexpr FaceSurface kPlainFace{};

// A body with a surface: the lighting of the material its faces use, made when a face's material
// (or, flat and Phong with vertex colours, its colour) differs from the last face's.
struct SurfaceFrame {
    int channels;             // 1, or 3 where a surface colour or the lighting differs by channel
    bool textures;            // Texturing::use is not off
    bool unlit;               // Texturing::use is unlit
    bool perspective_texels;  // Texturing::perspective
    std::uint32_t material = 0xFFFFFFFFu;
    Rgb888 tint{255, 255, 255};
    LightTerms light{};              // material_light_terms of them
    bool uses_point = false;         // lighting_uses_point(light)
    DirectionalTerms directional{};  // Phong without the point: of light
    FaceSurface face{};              // the face being drawn's (face_surface)
};

// A box on the screen, 24.8 pixels, corners included.
struct ScreenBox {
    std::int32_t x0, y0, x1, y1;
};

// What one frame shares between its triangles: the body, the scene, the view, the lighting and
// how the mode interpolates.
struct Frame {
    const Body& body;
    const Scene& scene;
    const FrameScratch& scratch;
    LightTerms light;
    View view;
    std::int32_t range_scale_q16;  // the range policy's scale (light.hpp)
    int channels;                  // 1, or 3 with rgb lighting (a body with a surface: SurfaceFrame's)
    int attributes;                // per vertex: Gouraud one per channel, Phong the normal (and the position)
    bool uses_point;               // the lighting depends on the point (lighting_uses_point)
    bool perspective;              // perspective-correct interpolation of the attributes
    std::int32_t one_minus_near_over_far_q30;  // for perspective-correct weights, Q2.30
    std::uint32_t* drawn_faces;                // wire: the faces drawn whole (FrameScratch), or null
    bool intensity_attribute;                  // one-channel Gouraud, not perspective-correct: the one attribute
                                               // of a corner lit from the front is the scratch's intensity
    bool normal_attributes;                    // Phong without the point, not perspective-correct: a corner lit
                                               // from the front takes its vertex normal alone
    DirectionalTerms directional;              // Phong without the point: directional_phong.hpp's constants
    CullMode cull;                             // the scene's, but screen for scene under an orthographic view
                                               // (the eye at infinity: the orientation on the screen is the test)
    SurfaceFrame* surface = nullptr;           // a body with a surface (surface.hpp): its per-frame state
    // The box on the screen of each hole's corners (Body::holes), 24.8 pixels, and whether a face of
    // a nearly closed part is hidden from behind where its box misses its hole's (docs/culling.md):
    // only in the filled modes while the body's sphere lies wholly in front of the near plane (the
    // eye outside it, no face cut by the plane), else every two-sided face is drawn from behind.
    ScreenBox hole_boxes[kMaxHoles] = {};
    bool holes_hide_backs = false;
};

// The box of hole h's corners on the screen; the whole plane where a corner is not drawable (behind
// the near plane, or beyond the guard band) or not a vertex of the body.
inline ScreenBox hole_box(const Body& body, const View& view, const HoleRef& hole) {
    constexpr ScreenBox kEverywhere{INT32_MIN, INT32_MIN, INT32_MAX, INT32_MAX};
    if (hole.first > body.hole_vertices.size() || hole.count > body.hole_vertices.size() - hole.first)
        return kEverywhere;
    ScreenBox box{INT32_MAX, INT32_MAX, INT32_MIN, INT32_MIN};
    for (const std::uint32_t v : body.hole_vertices.subspan(hole.first, hole.count)) {
        if (v >= body.positions.size()) return kEverywhere;
        const ScreenVertex s = project(view, body.positions[v]);
        if (!s.drawable) return kEverywhere;
        box = {s.x_q8 < box.x0 ? s.x_q8 : box.x0, s.y_q8 < box.y0 ? s.y_q8 : box.y0, s.x_q8 > box.x1 ? s.x_q8 : box.x1,
               s.y_q8 > box.y1 ? s.y_q8 : box.y1};
    }
    return box;
}

// Frame::hole_boxes and holes_hide_backs, once a frame (a projection per hole corner). Not for the
// wireframe, which has no depth test: a back face's edges show through the front faces.
inline void see_holes(Frame& f) {
    const Body& body = f.body;
    if (body.holes.empty() || f.scene.mode == ShadeMode::wire) return;
    const std::int64_t nearest = std::int64_t{to_view_space(f.view, body.bounds.centre).z} - body.bounds.radius_q16;
    f.holes_hide_backs = nearest > kNearMinQ16;
    if (!f.holes_hide_backs) return;
    const std::size_t holes = body.holes.size() < kMaxHoles ? body.holes.size() : kMaxHoles;
    for (std::size_t h = 0; h < holes; ++h) f.hole_boxes[h] = hole_box(body, f.view, body.holes[h]);
}

inline Frame make_frame(const Body& body, const Scene& scene, const FrameScratch& scratch, const LightTerms& light,
                        const View& view, std::int32_t scale_q16) {
    const int channels = kWithRgb && scene.lighting.rgb ? kChannels : 1;
    const bool uses_point = lighting_uses_point(light);
    const int phong_count = static_cast<int>(uses_point ? kPhongAttributes : kPhongNormalAttributes);
    const int attributes = scene.mode == ShadeMode::gouraud ? channels
                           : scene.mode == ShadeMode::phong ? phong_count
                                                            : 0;
    // 1 - near / far, Q2.30: once a frame. An orthographic view's depth is linear in z, and so is
    // every attribute on the screen: w = 1 everywhere (0 here).
    const std::int32_t one_minus =
        view.orthographic ? 0
                          : static_cast<std::int32_t>(
                                kOneQ30 - floor_div(std::int64_t{view.near_q16} << kQ30, std::int64_t{view.far_q16}));
    const bool shared_edges = scene.mode == ShadeMode::wire && !body.neighbours.empty() && !scratch.drawn_faces.empty();
    Frame f{body,
            scene,
            scratch,
            light,
            view,
            scale_q16,
            channels,
            attributes,
            uses_point,
            scene.perspective_correct && attributes > 0,
            one_minus,
            shared_edges ? scratch.drawn_faces.data() : nullptr,
            scene.mode == ShadeMode::gouraud && channels == 1 && !(kWithPerspective && scene.perspective_correct),
            scene.mode == ShadeMode::phong && !uses_point && !(kWithPerspective && scene.perspective_correct),
            scene.mode == ShadeMode::phong && !uses_point ? directional_terms(light, scale_q16) : DirectionalTerms{},
            view.orthographic && scene.cull == CullMode::scene ? CullMode::screen : scene.cull};
    see_holes(f);
    return f;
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
            take(shade_q8(light, body.face_normals[i],
                          centroid(body.positions[t.a], body.positions[t.b], body.positions[t.c])));
        }
    } else {
        for (std::size_t v = 0; v < body.positions.size(); ++v)
            take(shade_q8(light, body.vertex_normals[v], body.positions[v]));
    }
    return peak;
}

// Whether the surface of a body is drawn, or left out by the build (FXR_WITH_TEXTURES) or absent:
// then the body renders in the target's one colour.
inline bool draws_surface(const Body& body) { return kWithTextures && has_surface(body); }

inline bool grey(const ChannelK& k) { return k[0] == k[1] && k[1] == k[2]; }

// The material of face i, and the colour that tints the whole face (flat and Phong: the mean of
// its corners' vertex colours; else white, Gouraud tinting each vertex).
inline const Material& material_of(const Body& body, std::size_t i) {
    if (body.materials.empty()) return kDefaultMaterial;
    return body.materials[body.face_materials.empty() ? 0 : body.face_materials[i]];
}
inline Rgb888 face_tint(const Body& body, ShadeMode mode, std::size_t i) {
    if (body.colors.empty() || mode == ShadeMode::gouraud) return {255, 255, 255};
    const Triangle& t = body.triangles[i];
    const Rgb888 a = body.colors[t.a], b = body.colors[t.b], c = body.colors[t.c];
    const auto mean = [](unsigned p, unsigned q, unsigned r) { return static_cast<std::uint8_t>((p + q + r + 1) / 3); };
    return {mean(a.r, b.r, c.r), mean(a.g, b.g, c.g), mean(a.b, b.b, c.b)};
}

// Face i's texture, where it is drawn textured: its material names one, the scene draws textures
// and the body has texture coordinates.
inline const Texture* texture_of(const Body& body, const Scene& scene, const Material& m) {
    if (scene.texturing.use == TextureUse::off || m.texture == kNoTexture || body.uvs.empty()) return nullptr;
    return &body.textures[m.texture];
}

// The SurfaceFrame's lighting for a face of material m (index `material`) tinted by `tint`, made
// again only where either differs from the last face's (then true).
inline bool use_material(const Frame& f, std::uint32_t material, const Material& m, Rgb888 tint) {
    SurfaceFrame& s = *f.surface;
    if (material == s.material && tint == s.tint) return false;
    s.material = material;
    s.tint = tint;
    s.light = material_light_terms(f.light, f.scene.lighting, m, s.channels, tint, s.unlit);
    s.uses_point = lighting_uses_point(s.light);
    if (f.scene.mode == ShadeMode::phong && !s.uses_point)
        s.directional = directional_terms(s.light, f.range_scale_q16);
    return true;
}

// The largest channel value over a body with a surface, as peak_q8 takes it, with each face's
// material and colours: at the corners of each face (Gouraud, Phong) or its centre (flat).
inline std::int32_t surface_peak_q8(const Frame& f) {
    const Body& body = f.body;
    std::int32_t peak = 0;
    const auto take = [&](const Shade& s, Rgb888 tint) {
        const std::uint8_t tints[kChannels] = {tint.r, tint.g, tint.b};
        for (std::size_t c = 0; c < f.surface->light.channels; ++c) {
            const std::int32_t v =
                static_cast<std::int32_t>((static_cast<std::uint32_t>(s.q8[c]) * tints[c] + 127u) / 255u);
            peak = v > peak ? v : peak;
        }
    };
    for (std::size_t i = 0; i < body.triangles.size(); ++i) {
        const Triangle& t = body.triangles[i];
        const std::uint32_t index = body.face_materials.empty() ? 0 : body.face_materials[i];
        use_material(f, index, material_of(body, i), face_tint(body, f.scene.mode, i));
        const LightTerms& light = f.surface->light;
        if (f.scene.mode == ShadeMode::flat) {
            take(shade_q8(light, body.face_normals[i],
                          centroid(body.positions[t.a], body.positions[t.b], body.positions[t.c])),
                 {255, 255, 255});
            continue;
        }
        for (const std::uint32_t v : {t.a, t.b, t.c}) {
            take(shade_q8(light, body.vertex_normals[v], body.positions[v]),
                 body.colors.empty() || f.scene.mode != ShadeMode::gouraud ? Rgb888{255, 255, 255} : body.colors[v]);
        }
    }
    return peak;
}

// Whether every texture the body's materials name is there and usable, where the scene draws them.
inline bool textures_valid(const Body& body, const Scene& scene) {
    if (scene.texturing.use == TextureUse::off) return true;
    for (const Material& m : body.materials) {
        if (m.texture != kNoTexture && (m.texture >= body.textures.size() || !texture_valid(body.textures[m.texture])))
            return false;
    }
    return true;
}

// Checks the inputs, builds the view, the lighting and its range policy's scale, and marks every
// vertex unprojected (first_use projects it). `channels`: the intensities per vertex Gouraud keeps.
inline Status prepare_frame(const Body& body, const Scene& scene, const FrameScratch& scratch, Viewport viewport,
                            LightTerms& light, View& view, std::int32_t& scale_q16, std::size_t channels) {
    const std::size_t vertices = body.positions.size();
    const bool gouraud = scene.mode == ShadeMode::gouraud;
    if (scratch.screen.size() < vertices || (gouraud && scratch.intensity_q8.size() < vertices * channels)) {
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

// A body with a surface: its checks (the surface's spans, the textures), the SurfaceFrame, and the
// frame made with it: the channels it is lit on and, for frame_max, the scale of its materials.
inline Status prepare_surface(const Body& body, const Scene& scene, SurfaceFrame& surface) {
    const std::size_t vertices = body.positions.size(), triangles = body.triangles.size();
    if ((!body.uvs.empty() && body.uvs.size() < vertices) || (!body.colors.empty() && body.colors.size() < vertices) ||
        (!body.face_materials.empty() && body.face_materials.size() < triangles) ||
        body.materials.size() > kMaxMaterials) {
        return Status::storage_too_small;
    }
    for (std::size_t i = 0; i < body.face_materials.size() && i < triangles; ++i) {
        if (body.face_materials[i] >= body.materials.size()) return Status::out_of_range;
    }
    for (const Material& m : body.materials) {
        if (!material_in_range(m)) return Status::out_of_range;
    }
    if (!textures_valid(body, scene)) return Status::bad_texture;
    surface = {lit_channels(body, scene), scene.texturing.use != TextureUse::off,
               scene.texturing.use == TextureUse::unlit, scene.texturing.perspective};
    return Status::ok;
}

}  // namespace detail::pipeline
FXR_END_NAMESPACE
