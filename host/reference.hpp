// The float reference: the integer core's pipeline redone in double with GLM, host only. It follows
// the core's conventions exactly (placement 6.2, normals 4.9/6.4, exercise 5's view and projection,
// culling 6.1/6.3, lighting 6.7, the top-left fill rule, LESS depth test, Bresenham wire) but rounds
// nothing until the final colours, so that `fxr compare` can measure how close the integer core gets.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "camera.hpp"
#include "color.hpp"
#include "loaded_body.hpp"
#include "mesh.hpp"
#include "render.hpp"
#include "status.hpp"
#include "target.hpp"

namespace fxr::host {

struct RenderOptions;

// ---- the body ----------------------------------------------------------------------------------

struct ReferenceBody {
    std::vector<glm::dvec3> positions;       // placed in [-1,1] (6.2)
    std::vector<Triangle> triangles;
    std::vector<glm::dvec3> face_normals;    // unit (4.9); zero for degenerate faces
    std::vector<glm::dvec3> vertex_normals;  // unit (6.4); zero where the face normals cancel or are none
};

// From raw Q32.32 coordinates (each raw / 2^32 as a double). Fails with no_vertices, no_faces,
// bad_index or zero_extent, as prepare_body does.
Status make_reference_body(const RawMesh& raw, ReferenceBody& body);

// Parses OBJ text with the core's parser, applies the winding policy as LoadedBody::load does (so
// both render the same triangles), then make_reference_body. On failure `error` is
// "SOURCE:LINE: message" (or "SOURCE: message"), as LoadedBody::load writes it.
bool load_reference_body(std::string_view text, const std::string& source, ReferenceBody& body, std::string& error,
                         WindingPolicy winding = WindingPolicy::repair);

// ---- the camera (exercise 5) -------------------------------------------------------------------

struct ReferenceCameraSpec {
    glm::dvec3 eye, target, up;
    double fov_deg;  // 0: the lab's H = |O - G| form; otherwise gluPerspective's vertical fov
};

// The core's Q16.16 camera as exact doubles.
ReferenceCameraSpec to_reference(const Camera& camera);

// Exercise 5's view transform T = T5 T4 T3 T2 T1 (column vectors): T1 moves O to the origin, T2
// (about z) and T3 (about y) turn G - O onto +z, T4 (about z) turns view-up onto +y, T5 mirrors x
// so that x runs right on the screen (a left-handed view space, z forward).
glm::dmat4 lab_view_matrix(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up);

struct ReferenceCamera {
    bool lab;                   // which of the two paths
    glm::dmat4 view;            // lab: lab_view_matrix (z forward); fov: glm::lookAt (OpenGL, z backward)
    glm::dmat4 projection;      // fov only: glm::perspective(fov, W/H, near, far)
    double h;                   // lab only: H = |O - G|
    int width, height;
    double near_z, far_z;       // depth range: the work-space sphere (r = sqrt 3) along the view, near >= 1/64
};

// Fails with bad_frame_size (sides 1..kMaxFrameSide), out_of_range (fov not in [0, 180)) or
// bad_camera (O = G, or view-up within 2^-16 rad of the view direction), as make_view does.
Status make_reference_camera(const ReferenceCameraSpec& spec, int width, int height, ReferenceCamera& camera);

struct ReferenceVertex {
    glm::dvec2 screen;  // pixels, x right, y down; pixel (x, y) covers [x, x+1) x [y, y+1)
    double view_z;      // distance along the view direction (> 0 in front of the eye)
    double depth;       // (1/n - 1/z) / (1/n - 1/f) with z clamped to [n, f]: 0 near .. 1 far
    bool drawable;      // view_z >= 1/64 and within kGuardPx of the viewport centre
};

// The core convention for the view space: x right, y up, z forward.
glm::dvec3 to_view_space(const ReferenceCamera& camera, const glm::dvec3& p);
ReferenceVertex project(const ReferenceCamera& camera, const glm::dvec3& p);
// The same for a point given in the core's view space (a corner made by near-plane clipping).
ReferenceVertex project_view_point(const ReferenceCamera& camera, const glm::dvec3& v);

// ---- the frame ---------------------------------------------------------------------------------

struct ReferenceFrame {
    int width = 0, height = 0;
    std::vector<float> intensity;   // 0..255 unquantised (6.7); NaN where background
    std::vector<float> depth;       // the depth buffer, 0 near .. 1 far; 1 where nothing was filled (and in wire)
    std::vector<std::uint8_t> rgb888;   // 3 bytes a pixel: colour * I / 255 rounded once
    std::vector<std::uint16_t> rgb565;  // I rounded to the nearest level, then the core's palette
    std::vector<glm::dvec2> projected;  // per vertex, pixels; NaN when not drawable
    std::vector<std::uint32_t> face;    // the triangle shown at each pixel; kNoFace where background
    RenderStats stats{};
};

// Renders `body` with the core's scene (its fixed-point values converted exactly), in render.cpp's
// order: scene test, near-plane clipping (clip.hpp, in double) or guard-band rejection, screen test
// (or orientation swap for cull none), then wire / flat / Gouraud, clipped faces as fans. Wire
// lines are walked unclipped (pixels off the frame skipped), where the core clips first and rounds
// the new ends. Errors as make_reference_camera.
Status render_reference(const ReferenceBody& body, const Scene& scene, int width, int height, Rgb888 color,
                        Rgb888 background, ReferenceFrame& frame);
Status render_reference(const ReferenceBody& body, const RenderOptions& options, ReferenceFrame& frame);

} // namespace fxr::host
