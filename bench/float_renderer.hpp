// The float twin: the core's pipeline (render.hpp) redone in single-precision float, written for
// speed the way a renderer for an MCU with an FPU usually is, so that the core's time can be set
// against a fair float opponent (host/reference/, GLM double with face ids and unquantised
// outputs, is built for accuracy, not speed).
//
//   core (detail/frame.hpp)                  twin (here)
//   make_view: Q2.30 basis, Q16.16 focal     one float 4x4 matrix: view, projection, viewport, depth
//   project: int64 per coordinate            4x4 times (x, y, z, 1), one reciprocal of z per vertex
//   intensity_q8 (6.7): Q1.14 dot, Q8.8      float dot, float intensity 0..255
//   24.8 screen positions                    the same 24.8, rounded from float pixels
//   fill_triangle: int64 edge functions,     int64 edge functions with the same top-left rule and
//     top-left rule, Q2.30 depth, Q8.22 I      pixel ranges; depth and intensity stepped in float
//   draw_line (wire)                         the same fxr::draw_line_px (integer Bresenham)
//   RGB565 through the palette, 16-bit depth the same
//
// Culling (scene 6.1, screen 6.3, none), near and guard-band rejection and the statistics follow
// detail/frame.hpp step by step, so the two draw the same faces and nearly the same pixels
// (tests/bench/float_renderer_test.cpp pins how nearly).
#pragma once

//
// It needs no host library (no GLM, no heap): firmware/fxr-m3 builds it for the Cortex-M too,
// with a body baked by bench/bake_twin_body.cpp; the host makes its bodies with float_body.hpp.
#include <cstdint>
#include <span>

#include <fxr/body.hpp>
#include <fxr/render.hpp>
#include <fxr/status.hpp>

namespace fxr::bench {

struct Float3 {
    float x, y, z;
};
struct Float2 {
    float u, v;
};

// A texture as the twin samples it: the core's RGB565 texels (surface.hpp's Texture), the texture
// coordinates per vertex in float. Nearest or bilinear, repeat or clamp, as tgx's textured shader
// does it: u/z, v/z and 1/z interpolated, one float division a pixel.
struct FloatTexture {
    std::span<const std::uint16_t> texels;  // width * height, row 0 the image's top
    int width = 0;
    int height = 0;
    bool bilinear = false;
    bool clamp = false;
};

// A body ready for the twin: the same placement (6.2), triangles and normals (4.9, 6.4) as the
// core's, in float, in the caller's storage (float_body.hpp's FloatBodyStorage on the host, arrays
// in flash on a board).
struct FloatBody {
    std::span<const Float3> positions;  // placed in [-1,1]
    std::span<const Triangle> triangles;
    std::span<const Float3> face_normals;    // unit; zero for degenerate faces
    std::span<const Float3> vertex_normals;  // unit; zero where the face normals cancel
    Float3 bounds_centre{0, 0, 0};           // the core body's sphere (Body::bounds): depth and the fit
    float bounds_radius = 1.7320508f;
    // A textured body (one texture over every face, as the bench's spot): its texture coordinates
    // per vertex and the texture; empty: untextured.
    std::span<const Float2> uvs = {};
    FloatTexture texture{};
};

struct FloatScreenVertex {
    std::int32_t x_q8;  // 24.8 pixels, x right (as the core's ScreenVertex)
    std::int32_t y_q8;  // 24.8 pixels, y down
    float depth;        // (1/n - 1/z) / (1/n - 1/f), clamped to [0, 1]: linear on the screen
    bool drawable;      // z >= 1/64 and within the guard band (the core's kGuardPx)
    float inv_z = 0;    // 1/z: what textures interpolate perspective-correctly by
};

// Per-frame scratch from the caller, one entry per vertex of the body.
struct FloatScratch {
    std::span<FloatScreenVertex> screen;
    std::span<float> intensity;  // vertex intensities 0..255, used by gouraud
};

// Renders `body` with the core's scene into `target` (FloatRgb565Target or FloatLevelTarget, see
// float_target.hpp), which the caller has cleared. Errors: storage_too_small, bad_frame_size,
// out_of_range (fov) and bad_camera, as the core reports them.
template <typename Target>
Status render_float(const FloatBody& body, const Scene& scene, const FloatScratch& scratch, Target& target,
                    RenderStats& stats);

}  // namespace fxr::bench
