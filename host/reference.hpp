// The float reference: the integer core's pipeline redone in double with GLM, host only. It follows
// the core's conventions exactly (placement 6.2, normals 4.9/6.4, exercise 5's view and projection,
// culling 6.1/6.3, the lighting model 6.7-6.10 with both range policies, flat, Gouraud and Phong
// shading 6.5, linear or perspective-correct interpolation, the top-left fill rule, LESS depth test,
// Bresenham wire) but rounds nothing until the final colours, so that `fxr compare` can measure how
// close the integer core gets.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include <fxr/fxr.hpp>
#include <fxr/detail/shade.hpp>
#include <fxr/detail/view.hpp>

#include "loaded_body.hpp"
#include "measure/measure_targets.hpp"
#include "mesh/raw_mesh.hpp"

namespace fxr::host {

struct RenderOptions;

// ---- the body ----------------------------------------------------------------------------------

struct ReferenceBody {
    std::vector<glm::dvec3> positions;       // placed in [-1,1] (6.2)
    std::vector<Triangle> triangles;
    std::vector<glm::dvec3> face_normals;    // unit (4.9); zero for degenerate faces
    std::vector<glm::dvec3> vertex_normals;  // unit (6.4); zero where the face normals cancel or are none
    std::vector<std::uint8_t> two_sided;     // as Body::two_sided: empty, or per triangle
};

// From raw Q32.32 coordinates (each raw / 2^32 as a double). Fails with no_vertices, no_faces,
// bad_index or zero_extent, as prepare_body does.
Status make_reference_body(const RawMesh& raw, ReferenceBody& body);

// Prepares OBJ text with the core (LoadedBody: the same triangles, wound and two-sided as the core
// draws them), then make_reference_body of its raw positions. On
// failure `error` is "SOURCE:LINE: message" (or "SOURCE: message"), as LoadedBody::load writes it.
bool load_reference_body(std::string_view text, const std::string& source, ReferenceBody& body, std::string& error,
                         const BodyOptions& options = {});

// ---- the camera (exercise 5) -------------------------------------------------------------------

struct ReferenceCameraSpec {
    glm::dvec3 eye, target, up;
    double fov_deg;  // 0: the lab's H = |O - G| form; otherwise gluPerspective's vertical fov
    // The sphere that sets the depth range (the core's Scene::bounds): the work space by default.
    glm::dvec3 bounds_centre{0.0};
    double bounds_radius = 1.7320508075688772;  // sqrt 3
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

// ---- the lighting model (light.hpp: 6.7-6.10) --------------------------------------------------

struct ReferenceLight {
    glm::dvec3 position;  // a point light's position, or a directional light's direction towards it
    bool directional;
    glm::dvec3 diffuse;   // Ii kd per channel
    glm::dvec3 specular;  // Ii ks per channel
};

// The core's Lighting as exact doubles. A one-channel scene (rgb false) has channel 0's values in
// all three channels, so that every channel of a shade is the lab's one intensity.
struct ReferenceLighting {
    glm::dvec3 ambient;                 // Ia ka per channel
    std::vector<ReferenceLight> lights;
    int shininess;                      // n
    glm::dvec3 eye;                     // O, for V and r
    std::optional<double> distance_k;   // (6.10)'s k; none: f = 1
    double r0;                          // |O - G|
    bool rgb;
    RangePolicy range;
};

// `eye` and `view_point` are the camera's O and G.
ReferenceLighting to_reference(const Lighting& lighting, const glm::dvec3& eye, const glm::dvec3& view_point);

// (6.10): f(r) = (r0 + k) / (r + k) with r = |O - point|, at most kMaxDistanceFactor; 1 without
// the distance term.
double distance_factor(const ReferenceLighting& lighting, const glm::dvec3& point);

// The model at `point` with unit normal `normal`, per channel, before the range policy:
//   Ia ka + sum over lights of f(r) Ii (kd max(0, L.N) + ks max(0, R.V)^n)   (6.8)-(6.10)
// R = 2 (L.N) N - L (6.9), V = unit(O - point), the specular term only where L.N > 0. A zero normal
// gives the ambient term alone, a point light at the point (L zero) none of its terms.
glm::dvec3 shade(const ReferenceLighting& lighting, const glm::dvec3& normal, const glm::dvec3& point);

// Where the model is discontinuous: with a specular term (some ks > 0) it jumps from
// f Ii ks max(0, R.V)^n to 0 as L.N falls through 0 (the light passes behind the surface), so a
// renderer whose L.N differs by its rounding may take either side. The smallest |L.N| over the
// lights at `point` with `normal`; infinity without a specular term or lights.
double terminator_margin(const ReferenceLighting& lighting, const glm::dvec3& normal, const glm::dvec3& point);

// The range policy's scale: 255 / peak for frame_max when the peak exceeds 255, otherwise 1.
double range_scale(RangePolicy range, double peak);
// A shade after the range policy: each channel times `scale`, then at most 255.
glm::dvec3 ranged(const glm::dvec3& shade, double scale);

// ---- the frame ---------------------------------------------------------------------------------

struct ReferenceFrame {
    int width = 0, height = 0;
    bool rgb = false;               // the scene's lighting has three channels
    std::vector<float> intensity;   // channel 0, 0..255 unquantised, after the range policy; NaN where background
    std::vector<float> channels;    // 3 a pixel: R, G, B as `intensity` (a one-channel frame repeats
                                    // channel 0; wire: 255); NaN where background
    std::vector<float> depth;       // the depth buffer, 0 near .. 1 far; 1 where nothing was filled (and in wire)
    // terminator_margin where the pixel's value was lit: at the pixel (Phong), the smallest of its
    // face's corners (Gouraud), at the face centre (flat); infinity in wire and where background.
    std::vector<float> terminator;
    // One channel, and wire: colour * I / 255 rounded once; rgb: each channel rounded to the nearest level.
    std::vector<std::uint8_t> rgb888;   // 3 bytes a pixel
    // One channel, and wire: I rounded to the nearest level, then the core's palette; rgb: the
    // channels' nearest levels packed (pack_rgb565).
    std::vector<std::uint16_t> rgb565;
    std::vector<glm::dvec2> projected;  // per vertex, pixels; NaN when not drawable
    std::vector<std::uint32_t> face;    // the triangle shown at each pixel; kNoFace where background
    // The largest channel value of the model before the range policy, over every vertex (vertex
    // normal and position; Gouraud and Phong) or every face centre (face normal; flat) of the body,
    // visible or not; 0 in wire. range_scale: the range policy's scale from it.
    double peak = 0;
    double range_scale = 1;
    RenderStats stats{};
};

// Renders `body` with the core's scene (its fixed-point values converted exactly), in render.cpp's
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
// first and rounds the new ends. Errors as make_reference_camera.
Status render_reference(const ReferenceBody& body, const Scene& scene, int width, int height, Rgb888 color,
                        Rgb888 background, ReferenceFrame& frame);
Status render_reference(const ReferenceBody& body, const RenderOptions& options, ReferenceFrame& frame);

} // namespace fxr::host
