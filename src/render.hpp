// One frame: the whole pipeline from a prepared body to a target.
#pragma once

#include <cstdint>
#include <span>

#include "body.hpp"
#include "camera.hpp"
#include "light.hpp"
#include "status.hpp"

namespace fxr {

enum class ShadeMode : std::uint8_t {
    wire,     // edges of the faces that survive culling, in the full surface colour
    flat,     // constant shading: one intensity (6.7) per face, from its centre
    gouraud,  // intensities (6.7) at the vertices, interpolated over each face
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
};

// Per-frame scratch from the caller, one entry per vertex of the body.
struct FrameScratch {
    std::span<ScreenVertex> screen;
    std::span<std::uint16_t> intensity_q8;  // vertex intensities, used by gouraud
};

struct RenderStats {
    std::uint32_t triangles;  // faces of the body
    std::uint32_t culled;     // removed as back faces
    std::uint32_t rejected;   // a corner behind the near plane or outside the guard band
    std::uint32_t drawn;      // handed to the rasteriser
};

// Renders `body` into `target` (Rgb565Target, Intensity8Target or FaceIdTarget), which the caller
// has cleared.
// Filled modes test and write the target's depth buffer; wire draws without it.
template <typename Target>
Status render(const Body& body, const Scene& scene, const FrameScratch& scratch, Target& target, RenderStats& stats);

} // namespace fxr
