// The float reference's frame (include/fxr/detail/frame.hpp's order): the scene test, near-plane
// clipping or guard-band rejection, the screen test, then wire, flat, Gouraud or Phong, and the
// final colours as the core's targets write them.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include <fxr/fxr.hpp>

#include "reference/mesh.hpp"

namespace fxr::host {

struct RenderOptions;

struct ReferenceFrame {
    int width = 0, height = 0;
    // Three channels a pixel: the scene's lighting has three, or the body is drawn with its surface
    // (materials, vertex colours, textures: a pixel's colour comes from them), as fxr compare
    // measures the core's frame then (Levels888Target).
    bool rgb = false;
    bool surface = false;          // the body has a surface (has_surface)
    std::vector<float> intensity;  // channel 0, 0..255 unquantised, after the range policy; NaN where background
    std::vector<float> channels;   // 3 a pixel: R, G, B as `intensity` (a one-channel frame repeats
                                   // channel 0; wire: 255); NaN where background
    std::vector<float> depth;      // the depth buffer, 0 near .. 1 far; 1 where nothing was filled (and in wire)
    // terminator_margin where the pixel's value was lit: at the pixel (Phong), the smallest of its
    // face's corners (Gouraud), at the face centre (flat); infinity in wire and where background.
    std::vector<float> terminator;
    // One channel, and wire: colour * I / 255 rounded once; rgb: each channel rounded to the nearest
    // level; a textured pixel: its 8-bit levels (expanded_levels of its fields) rounded.
    std::vector<std::uint8_t> rgb888;  // 3 bytes a pixel
    // One channel, and wire: I rounded to the nearest level, then the core's palette; rgb: the
    // channels' nearest levels packed (pack_rgb565); a textured pixel: its fields rounded, packed.
    std::vector<std::uint16_t> rgb565;
    // The pixel's colour as RGB565 fields (R 0-31, G 0-63, B 0-31), unrounded, 3 a pixel: a textured
    // pixel's sample times its level (texture.hpp); elsewhere the colour rgb888 rounds, times 31/255
    // (63/255 for green). NaN where background.
    std::vector<float> fields;
    // A textured pixel's texel holding its sample point (the texel nearest sampling takes; bilinear
    // weighs it with three neighbours), wrapped: x, y, 2 a pixel; -1 where not textured.
    std::vector<std::int32_t> texels;
    // The texture each face is drawn with (an index into ReferenceBody::textures), -1 where untextured.
    std::vector<std::int32_t> face_textures;
    std::vector<glm::dvec2> projected;  // per vertex, pixels; NaN when not drawable
    std::vector<std::uint32_t> face;    // the triangle shown at each pixel; kNoFace where background
    // The largest channel value of the model before the range policy, over every vertex (vertex
    // normal and position; Gouraud and Phong) or every face centre (face normal; flat) of the body,
    // visible or not; 0 in wire. range_scale: the range policy's scale from it.
    double peak = 0;
    double range_scale = 1;
    RenderStats stats{};
};

// Renders `body` with the core's scene (its fixed-point values converted exactly), in detail/frame.hpp's
// order: scene test, near-plane clipping (clip.hpp, in double) or guard-band rejection, screen test
// (or orientation swap for cull none), then wire / flat / Gouraud / Phong, clipped faces as fans.
//   flat     the model once per face, at its centroid with the face normal
//   gouraud  the model at the vertices (vertex normals), ranged, interpolated per pixel
//   phong    vertex normals and scene positions interpolated per pixel, the normal renormalised,
//            the model evaluated and ranged there (6.5)
// Interpolation is linear on the screen (barycentric weights w_i) or, with
// scene.perspective_correct, perspective-correct (weights w_i / z_i normalised, z the view depth).
// Corners made by near-plane clipping carry the attributes interpolated linearly along the edge in
// view space. Wire lines are walked unclipped (pixels off the frame skipped), where the core clips
// first and rounds the new ends.
// A body with a surface (surface.hpp) lights each face by its material and tint, Gouraud's
// vertices tinted by their colours after the range policy, under the frame_max scale of its
// materials; an untextured face's levels are its colour, a textured face's texture is sampled per
// pixel at its texture coordinates (perspective-correct by scene.texturing.perspective, its lighting
// linear on the screen as the core's) and modulated by the pixel's level (texture.hpp). Errors as
// make_reference_camera, and bad_texture (check_textures).
Status render_reference(const ReferenceBody& body, const Scene& scene, int width, int height, Rgb888 color,
                        Rgb888 background, ReferenceFrame& frame);
Status render_reference(const ReferenceBody& body, const RenderOptions& options, ReferenceFrame& frame);

}  // namespace fxr::host
