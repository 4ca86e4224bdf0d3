// One frame: the whole pipeline from a prepared body to a target.
#pragma once

#include <cstdint>
#include <span>

#include "body.hpp"
#include "camera.hpp"
#include "light.hpp"
#include "status.hpp"
#include "target.hpp"

namespace fxr {

enum class ShadeMode : std::uint8_t {
    wire,     // edges of the faces that survive culling, in the full surface colour
    flat,     // constant shading: one intensity (6.7) per face, from its centre
    gouraud,  // intensities (6.7) at the vertices, interpolated over each face
    phong,    // normals (6.4) at the vertices, interpolated and renormalised per pixel, where the
              // lighting model is evaluated (6.5)
};

enum class CullMode : std::uint8_t {
    scene,   // the eye in the face's plane equation (6.1)
    screen,  // the orientation of the projected corners (6.3)
    none,    // every face drawn; the depth buffer alone decides
};

struct Scene {
    Camera camera;
    Lighting lighting;
    ShadeMode mode;
    CullMode cull;
    // Gouraud and Phong: interpolate intensities / normals and positions linearly in view space
    // (perspective-correct, by 1/z) instead of linearly on the screen.
    bool perspective_correct = false;
    // A sphere holding everything drawn (it sets the depth range): the work space of one placed
    // body, or the scene of several (scene_render.hpp).
    Bounds bounds = kWorkSpaceBounds;
};

// Per-frame scratch from the caller, per vertex of the body.
struct FrameScratch {
    std::span<ScreenVertex> screen;          // one per vertex
    std::span<std::uint16_t> intensity_q8;   // Gouraud: one per vertex, three (R, G, B) with rgb lighting
    // Wire, with Body::neighbours: a bit per triangle (drawn_face_words), the faces drawn whole so
    // far, so that an edge two drawn faces share is drawn once. Empty: every face draws each edge.
    std::span<std::uint32_t> drawn_faces = {};
};

// Words of FrameScratch::drawn_faces a body of `triangles` triangles needs.
constexpr std::size_t drawn_face_words(std::size_t triangles) { return (triangles + 31) / 32; }

// Entries of FrameScratch::intensity_q8 a body of `vertices` vertices needs under `lighting`.
constexpr std::size_t intensity_entries(std::size_t vertices, const Lighting& lighting) {
    return vertices * (lighting.rgb ? kChannels : 1u);
}

struct RenderStats {
    std::uint32_t triangles;  // faces of the body
    std::uint32_t culled;     // removed as back faces, or wholly behind the near plane (clip.hpp)
    std::uint32_t rejected;   // a corner outside the guard band (after near-plane clipping)
    std::uint32_t drawn;      // handed to the rasteriser: culled + rejected + drawn == triangles
    std::uint32_t clipped = 0;  // of the drawn, those cut at the near plane and drawn in part
};

// Renders `body` into `target` (Rgb565Target, Intensity8Target or FaceIdTarget), which the caller
// has cleared.
// Filled modes test and write the target's depth buffer; wire draws without it.
template <typename Target>
Status render(const Body& body, const Scene& scene, const FrameScratch& scratch, Target& target, RenderStats& stats);

// Strip rendering for small RAM: the frame in bands of `band_rows` rows, each drawn into one
// band-sized colour and depth buffer and handed to a sink (a PPM writer, a panel) when finished.
// Every band is bit-identical to the same rows of the whole frame. Triangles are binned by band
// once per frame, so each band draws only the triangles that touch it.
struct BandStorage {
    int width, height;   // the frame
    int band_rows;       // rows per band, 1 .. height (the last band may be shorter)
    std::span<std::uint16_t> pixels;  // width * band_rows RGB565 pixels
    std::span<std::uint16_t> depth;   // width * band_rows depth values
    std::span<std::uint32_t> bins;    // band_bin_entries(...) entries
    const Palette* palette;
    std::uint16_t background;         // RGB565 each band is cleared to
};

// Entries of BandStorage::bins for a body of `triangles` triangles: 3 per triangle plus one per band
// and one (bucket offsets, buckets, two active lists). 4 bytes each.
std::size_t band_bin_entries(std::size_t triangles, int height, int band_rows);

// Receives each finished band: `band.band` says which frame rows it holds, row-major from
// `band.pixels[0]`. A status other than ok stops the frame and is returned.
struct BandSink {
    void* context;
    Status (*deliver)(void* context, const Rgb565Target& band);
};

Status render_bands(const Body& body, const Scene& scene, const FrameScratch& scratch, const BandStorage& storage,
                    const BandSink& sink, RenderStats& stats);

} // namespace fxr
