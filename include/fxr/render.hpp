// One frame: the whole pipeline from a prepared body (body.hpp) and a scene (scene.hpp) to a target
// (target.hpp), whole or in bands of rows. The caller provides every buffer: the target's pixels and
// depth, and a little scratch per vertex (FrameScratch, or a FrameScratchArrays for static storage).
//
// Clearing, the one contract of every render function (here and in scenes.hpp): a target is cleared
// by whoever owns its contents for the frame. render() and render_scene() draw over what the whole
// target holds, so the caller clears it (target.clear()) before a new frame, or draws several calls
// into one frame; render_bands() and render_scene_bands() own the one band buffer they reuse and clear
// it before each band.
#pragma once

#include <fxr/config.hpp>  // first: below C++20 it stops with what fxr needs

#include <cstddef>
#include <cstdint>
#include <span>

#include <fxr/body.hpp>
#include <fxr/scene.hpp>
#include <fxr/status.hpp>
#include <fxr/target.hpp>

FXR_BEGIN_NAMESPACE

namespace detail {
// A vertex on the screen, as the pipeline keeps it between projection and rasterisation.
struct ScreenVertex {
    std::int32_t x_q8;       // 24.8 pixels, x to the right
    std::int32_t y_q8;       // 24.8 pixels, y down
    std::int32_t depth_q30;  // 0 at near ... 2^30 at far, linear in 1/z (so linear on the screen)
    bool drawable;           // in front of the near plane and inside the guard band
};
// Not projected this frame: not drawable, at a depth no projection gives. render() projects a
// vertex when the first face it keeps past the scene test (6.1) uses it; a vertex only faces turned
// away use stays kUnprojected.
inline constexpr ScreenVertex kUnprojected{0, 0, -1, false};
constexpr bool projected(const ScreenVertex& s) { return s.drawable || s.depth_q30 >= 0; }
}  // namespace detail

// The element of FrameScratch::screen: opaque to a program, which only sizes a buffer of them (one
// per vertex); its fields are the pipeline's own (detail::ScreenVertex).
using ScreenVertex = detail::ScreenVertex;

// Words of FrameScratch::drawn_faces a body of `triangles` triangles needs.
constexpr std::size_t drawn_face_words(std::size_t triangles) { return (triangles + 31) / 32; }

// Entries of FrameScratch::intensity_q8 a body of `vertices` vertices needs, with `rgb` lighting.
constexpr std::size_t intensity_entries(std::size_t vertices, bool rgb) { return vertices * (rgb ? kChannels : 1u); }
constexpr std::size_t intensity_entries(std::size_t vertices, const Lighting& lighting) {
    return intensity_entries(vertices, lighting.rgb);
}

// The channels `body` is lit on under `scene`: three where the lighting is RGB; for a body with a
// surface (surface.hpp) also where vertex colours or a material's colour tint it, so that each
// face's colour shows whatever the target's palette; one where every material is grey and textured
// (the texel then colours the one level). A body without a surface: the scene's. A build without
// RGB (FXR_WITH_RGB 0): one.
constexpr int lit_channels(const Body& body, const Scene& scene) {
    if (!kWithRgb) return 1;  // a build without RGB: every body on one channel (a material's colour: its luma)
    if (scene.lighting.rgb) return kChannels;
    if (!kWithTextures || !has_surface(body)) return 1;
    if (!body.colors.empty() || body.materials.empty() || scene.texturing.use == TextureUse::off) return kChannels;
    const auto grey = [](const ChannelK& k) { return k[0] == k[1] && k[1] == k[2]; };
    for (const Material& m : body.materials) {
        if (m.texture == kNoTexture || body.uvs.empty() || !grey(m.ambient_k) || !grey(m.diffuse_k) ||
            (m.own_specular && !grey(m.specular_k))) {
            return kChannels;
        }
    }
    return 1;
}
// Entries of FrameScratch::intensity_q8 `body` needs under `scene`: one per vertex and lit channel.
constexpr std::size_t intensity_entries(const Body& body, const Scene& scene) {
    return body.positions.size() * static_cast<std::size_t>(lit_channels(body, scene));
}

// Per-frame scratch, per vertex and per face of the body.
struct FrameScratch {
    std::span<ScreenVertex> screen;         // one per vertex
    std::span<std::uint16_t> intensity_q8;  // Gouraud: intensity_entries(...) (Q8.8); else may be empty
    // Wire, with Body::neighbours: drawn_face_words(...) words, so that an edge two drawn faces share
    // is drawn once. Empty: every face draws each of its edges.
    std::span<std::uint32_t> drawn_faces = {};
    // render_bands: band_bin_entries(triangles, height, band_rows) entries (the triangles binned by
    // band); else may be empty.
    std::span<std::uint32_t> band_bins = {};
};

// The scratch of FrameScratch as arrays, for static storage sized by a baked body's counts:
//   static fxr::FrameScratchArrays<teddy::vertex_count, teddy::triangle_count> scratch;
template <std::size_t kVertices, std::size_t kTriangles, bool kRgb = false>
struct FrameScratchArrays {
    ScreenVertex screen[kVertices];
    std::uint16_t intensity_q8[intensity_entries(kVertices, kRgb)];
    std::uint32_t drawn_faces[drawn_face_words(kTriangles)];
    operator FrameScratch() { return {screen, intensity_q8, drawn_faces}; }
};

struct RenderStats {
    std::uint32_t triangles = 0;  // faces of the body
    std::uint32_t culled = 0;     // removed as back faces, or wholly behind the near plane
    std::uint32_t rejected = 0;   // a corner outside the guard band (after near-plane clipping)
    std::uint32_t drawn = 0;      // handed to the rasteriser: culled + rejected + drawn == triangles
    std::uint32_t clipped = 0;    // of the drawn, those cut at the near plane and drawn in part
};

// Renders `body` into `target`, over what it holds (the caller clears it: see the top of this file).
// Filled modes test and write the target's depth buffer; wire draws without it. Errors: bad_frame_size, bad_camera,
// out_of_range (a scene value or a material's beyond its range, a face's material past
// Body::materials), bad_texture (a texture a drawn material names missing or unusable),
// storage_too_small (a buffer short: storage_shortfall says which), not_built (the scene asks for a
// feature config.hpp left out).
template <Target T>
Status render(const Body& body, const Scene& scene, const FrameScratch& scratch, T& target, RenderStats& stats);

template <Target T>
Status render(const Body& body, const Scene& scene, const FrameScratch& scratch, T& target) {
    RenderStats stats;
    return render(body, scene, scratch, target, stats);
}

// Strip rendering for small RAM: the frame in bands of `band_rows` rows (1 .. height; the last band
// may be shorter), each drawn into the same band-sized target (its pixels and depth hold width *
// band_rows entries; width and height are the frame's), cleared before each band and handed to the
// sink when finished. Every band is bit-identical to the same rows of the whole frame. Triangles
// are binned by band once per frame (in FrameScratch::band_bins), so each band draws only the
// triangles that touch it.

// Entries of FrameScratch::band_bins for a body of `triangles` triangles: 3 per triangle plus one per
// band and one (bucket offsets, buckets, two active lists).
constexpr std::size_t band_bin_entries(std::size_t triangles, int height, int band_rows) {
    const std::size_t bands = band_rows < 1 ? 0 : static_cast<std::size_t>((height + band_rows - 1) / band_rows);
    return 3 * triangles + bands + 1;
}

// FrameScratchArrays with the bins render_bands needs for a frame `kHeight` rows high in bands of
// `kBandRows` rows, for static storage:
//   static fxr::BandScratchArrays<teapot::vertex_count, teapot::triangle_count, 240, 16> scratch;
template <std::size_t kVertices, std::size_t kTriangles, int kHeight, int kBandRows, bool kRgb = false>
struct BandScratchArrays : FrameScratchArrays<kVertices, kTriangles, kRgb> {
    std::uint32_t band_bins[band_bin_entries(kTriangles, kHeight, kBandRows)];
    operator FrameScratch() { return {this->screen, this->intensity_q8, this->drawn_faces, band_bins}; }
};

// Receives each finished band: `band.band` says which frame rows it holds, row-major from its first
// pixel. A status other than ok (sink_failed, say, where the display did not take it) stops the
// frame and is returned.
template <typename Target>
struct BandSink {
    void* context;
    Status (*deliver)(void* context, const Target& band);
};

template <BandTarget T>
Status render_bands(const Body& body, const Scene& scene, const FrameScratch& scratch, T& band, int band_rows,
                    const BandSink<T>& sink, RenderStats& stats);

// Which buffer Status::storage_too_small found short, with the entries it needs and has: what a
// program prints beside status_text (render() and render_bands() check exactly these, in this
// order, and return storage_too_small for the first short one).
enum class Storage : std::uint8_t {
    none,               // every buffer suffices
    body_surface,       // Body::uvs or colors (one a vertex), face_materials (one a triangle), materials (at most 256)
    scratch_screen,     // FrameScratch::screen: one a vertex
    scratch_intensity,  // FrameScratch::intensity_q8 in Gouraud: intensity_entries(body, scene)
    body_neighbours,    // Body::neighbours, where given: three a triangle
    scratch_drawn_faces,  // FrameScratch::drawn_faces, where given: drawn_face_words(triangles)
    target_pixels,        // the target's colour plane and depth: width times the rows it holds (a band's rows)
    band_bins,            // FrameScratch::band_bins: band_bin_entries(triangles, height, band_rows)
};
struct StorageShortfall {
    Storage buffer = Storage::none;
    std::size_t needed = 0;  // entries (for materials: at most this many)
    std::size_t given = 0;
};
// The buffer's name as a program's message gives it ("FrameScratch::intensity_q8").
const char* storage_name(Storage buffer);

// The first buffer render() (or, given `band_rows` > 0, render_bands()) finds short for `body` under
// `scene` with `scratch` and `target`; Storage::none where all suffice.
template <typename Target>
constexpr StorageShortfall storage_shortfall(const Body& body, const Scene& scene, const FrameScratch& scratch,
                                             const Target& target, int band_rows = 0) {
    const std::size_t vertices = body.positions.size(), triangles = body.triangles.size();
    const auto short_of = [](Storage buffer, std::size_t needed, std::size_t given) {
        return given < needed ? StorageShortfall{buffer, needed, given} : StorageShortfall{};
    };
    if (kWithTextures && has_surface(body)) {
        if (!body.uvs.empty() && body.uvs.size() < vertices) return {Storage::body_surface, vertices, body.uvs.size()};
        if (!body.colors.empty() && body.colors.size() < vertices)
            return {Storage::body_surface, vertices, body.colors.size()};
        if (!body.face_materials.empty() && body.face_materials.size() < triangles) {
            return {Storage::body_surface, triangles, body.face_materials.size()};
        }
        if (body.materials.size() > static_cast<std::size_t>(kMaxMaterials)) {
            return {Storage::body_surface, static_cast<std::size_t>(kMaxMaterials), body.materials.size()};
        }
    }
    if (const StorageShortfall s = short_of(Storage::scratch_screen, vertices, scratch.screen.size());
        s.buffer != Storage::none)
        return s;
    if (scene.mode == ShadeMode::gouraud) {
        const StorageShortfall s =
            short_of(Storage::scratch_intensity, intensity_entries(body, scene), scratch.intensity_q8.size());
        if (s.buffer != Storage::none) return s;
    }
    if (!body.neighbours.empty() && body.neighbours.size() < 3 * triangles)
        return {Storage::body_neighbours, 3 * triangles, body.neighbours.size()};
    if (!scratch.drawn_faces.empty() && scratch.drawn_faces.size() < drawn_face_words(triangles)) {
        return {Storage::scratch_drawn_faces, drawn_face_words(triangles), scratch.drawn_faces.size()};
    }
    const RowRange rows = rows_held(target);
    const bool bands = band_rows > 0;
    const int held_rows = bands ? band_rows : rows.end - rows.begin;
    const std::size_t width = target.width > 0 ? static_cast<std::size_t>(target.width) : 0;
    const std::size_t pixels = width * static_cast<std::size_t>(held_rows > 0 ? held_rows : 0);
    if (!bands && rows.begin < 0) return {Storage::target_pixels, pixels, 0};
    if (const StorageShortfall s = short_of(Storage::target_pixels, pixels, target.pixels_held());
        s.buffer != Storage::none)
        return s;
    if (bands) {
        return short_of(Storage::band_bins, band_bin_entries(triangles, target.height, band_rows),
                        scratch.band_bins.size());
    }
    return {};
}

// The built-in targets' renderers are compiled into the library (config.hpp says which).
#define FXR_DETAIL_EXTERN_RENDER_BANDS(TARGET)                                                            \
    extern template Status render(const Body&, const Scene&, const FrameScratch&, TARGET&, RenderStats&); \
    extern template Status render_bands(const Body&, const Scene&, const FrameScratch&, TARGET&, int,     \
                                        const BandSink<TARGET>&, RenderStats&)
#if FXR_TARGET_RGB565
FXR_DETAIL_EXTERN_RENDER_BANDS(Rgb565Target);
#endif
#if FXR_TARGET_GRAY8
FXR_DETAIL_EXTERN_RENDER_BANDS(Gray8Target);
#endif
#if FXR_TARGET_GRAY4
FXR_DETAIL_EXTERN_RENDER_BANDS(Gray4Target);
#endif
#undef FXR_DETAIL_EXTERN_RENDER_BANDS

FXR_END_NAMESPACE
