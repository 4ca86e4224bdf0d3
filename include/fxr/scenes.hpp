// Scenes of several bodies (end of lab 6.2): each body arranged into the scene (arrange_body: scaled
// and moved) and drawn by render() into one target, whose depth buffer they share, with the minimax
// checks (lab 6.1.2) skipping the work their rectangles show to be unneeded.
//
// The depth buffer's range is the scene's sphere along the view (Scene::bounds, see scene_bounds),
// as the work space's is for one body.
#pragma once

#include <fxr/config.hpp>  // first: below C++20 it stops with what fxr needs

#include <cstdint>
#include <span>

#include <fxr/body.hpp>
#include <fxr/color.hpp>
#include <fxr/render.hpp>
#include <fxr/scene.hpp>
#include <fxr/status.hpp>
#include <fxr/vec.hpp>

#include <fxr/detail/minimax.hpp>

FXR_BEGIN_NAMESPACE

// A body's place in the scene: turned by `turn` degrees about the vertical (+y) through the work
// space's origin (the placed body's centre; counter-clockwise seen from above), scaled by s and
// moved by t: p' = s R p + t. s in (0, 1024], t within +-1024 units, the turn any value.
struct Placement {
    Q16 scale = 1_q16;
    Vec3q16 offset{};
    Q16 turn{};
};

// The caller's storage of an arranged body: a position per vertex; for a turned body (a turn that
// is not a whole number of turns) also a face normal per triangle and a vertex normal per vertex,
// which turn with it.
struct ArrangedStorage {
    std::span<Vec3q16> positions;
    std::span<Vec3q14> face_normals = {};
    std::span<Vec3q14> vertex_normals = {};
};

// The placed body moved into the scene: positions s R p + t, the turn and the product each rounded
// to Q16.16 (half away from zero) before t is added; normals R n rounded to Q1.14 where turned (a
// uniform scale by s > 0 and a translation leave unit normals as they are, so unturned they are
// the placed body's); the triangles, the two-sided flags and the neighbours are the placed body's
// own. Errors: out_of_range (s or t beyond their range, or a moved position beyond 1024 units),
// storage_too_small (a span shorter than the body needs; the normals' only when turned).
Status arrange_body(const Body& placed, const Placement& placement, const ArrangedStorage& storage, Body& arranged);
// An unturned body, whose normals need no storage.
Status arrange_body(const Body& placed, const Placement& placement, std::span<Vec3q16> positions, Body& arranged);

struct SceneBody {
    Body body;                         // arranged into the scene (arrange_body)
    Box3 box;                          // bounding_box_of(body.positions): the minimax checks trust it to hold them
    const Palette* palette = nullptr;  // its colours in an Rgb565Target; nullptr: the target's own
};

enum class DrawOrder : std::uint8_t {
    // Filled modes: bodies sorted by the nearest view depth of their boxes (ties as given), so that
    // the pixels of farther bodies behind nearer ones fail the depth test instead of being written
    // and overwritten. Wire draws without the depth buffer (the last line drawn shows where lines
    // cross), so wire keeps the order as given.
    nearest_first,
    as_given,
};

namespace detail {
// What a frame knows of each body: its extent (detail/minimax.hpp), whether that lies outside the
// frame (the body is skipped), whether it has been drawn (bands: its rectangle is then its
// vertices').
struct SceneBodyState {
    BodyExtent extent;
    bool outside;
    bool drawn;
};
}  // namespace detail

// The element of SceneScratch::bodies: opaque to a program, which only sizes a buffer of them (one
// per body); its fields are the pipeline's own (detail::SceneBodyState).
using SceneBodyState = detail::SceneBodyState;

// Per-frame scratch from the caller.
struct SceneScratch {
    FrameScratch frame;                // one entry per vertex of the largest body
    std::span<SceneBodyState> bodies;  // one per body
    std::span<std::uint32_t> order;    // one per body: the order drawn
    // Optional, for measuring: one entry per pixel of the target (of a band) to count the pixels each
    // body writes (SceneStats::pixels_won); empty: not counted.
    std::span<std::uint16_t> depth_before;
};

struct SceneStats {
    RenderStats faces;               // summed over the bodies drawn (each body's faces once)
    std::uint32_t bodies;            // in the scene
    std::uint32_t bodies_skipped;    // rectangle outside the frame, or wholly behind the near plane
    std::uint32_t faces_skipped;     // their faces: faces.triangles + faces_skipped = all faces
    std::uint32_t vertices_skipped;  // their vertices: never projected nor lit
    // Strip rendering (render_scene_bands): each band draws the bodies whose rectangle meets it.
    std::uint32_t band_passes;          // (body, band) pairs drawn
    std::uint32_t band_passes_skipped;  // (body, band) pairs whose rectangle misses the band
    std::uint64_t band_faces_skipped;   // the faces those passes would have projected and classified
    // With SceneScratch::depth_before, filled modes: over the bodies, the pixels each body wrote
    // (lowered the depth of; a pixel a body writes twice counts once), and of those the ones a body
    // drawn later wrote again: writes that a nearer-first order avoids.
    std::uint64_t pixels_won;
    std::uint64_t pixels_overwritten;
};

// The sphere a scene is drawn in (render_scene sets Scene::bounds to it, so every body gets the same
// depth mapping and none is clamped): about the union of the bodies' boxes (bounding_sphere);
// kWorkSpaceBounds for no bodies. Its radius must be within 1024 units, as make_view requires.
Bounds scene_bounds(std::span<const SceneBody> bodies);

// Renders every body into `target` (Rgb565Target, Intensity8Target, Levels888Target or FaceIdTarget,
// the whole frame or a band of it), over what it holds (the caller clears it: render.hpp's clearing
// contract). A FaceIdTarget gets scene-wide face numbers: the
// faces of body k follow those of bodies 0..k-1 as given (fewer than 2^31 - 1 faces in all).
// Errors: render()'s (out_of_range for a scene sphere beyond 1024 units); out_of_range for 2^31 - 1
// faces or more; storage_too_small.
template <Target T>
Status render_scene(std::span<const SceneBody> bodies, const Scene& scene, DrawOrder order, const SceneScratch& scratch,
                    T& target, SceneStats& stats);

// Strip rendering of a scene (as render_bands for one body): the frame in bands of `band_rows` rows
// in the band-sized `target` (cleared before each), drawn with the bodies whose rectangle meets the
// band, and handed to the sink. Bit-identical to render_scene. A body's rectangle is its box's until
// it is first drawn, then that of its projected vertices, so later bands skip it more often. Each
// pass projects the body again: the cost of a body is its passes, and what the minimax check saves
// is the rest.
template <BandTarget T>
Status render_scene_bands(std::span<const SceneBody> bodies, const Scene& scene, DrawOrder order,
                          const SceneScratch& scratch, T& target, int band_rows, const BandSink<T>& sink,
                          SceneStats& stats);

// The built-in targets' scene renderers are compiled into the library (config.hpp says which).
#define FXR_DETAIL_EXTERN_RENDER_SCENE_BANDS(TARGET)                                                              \
    extern template Status render_scene(std::span<const SceneBody>, const Scene&, DrawOrder, const SceneScratch&, \
                                        TARGET&, SceneStats&);                                                    \
    extern template Status render_scene_bands(std::span<const SceneBody>, const Scene&, DrawOrder,                \
                                              const SceneScratch&, TARGET&, int, const BandSink<TARGET>&, SceneStats&)
#if FXR_TARGET_RGB565
FXR_DETAIL_EXTERN_RENDER_SCENE_BANDS(Rgb565Target);
#endif
#if FXR_TARGET_GRAY8
FXR_DETAIL_EXTERN_RENDER_SCENE_BANDS(Gray8Target);
#endif
#if FXR_TARGET_GRAY4
FXR_DETAIL_EXTERN_RENDER_SCENE_BANDS(Gray4Target);
#endif
#undef FXR_DETAIL_EXTERN_RENDER_SCENE_BANDS

FXR_END_NAMESPACE
