// The float reference's camera (src/view/camera.cpp, exercise 5): the lab's view transform as the
// matrices T1..T5, or glm::lookAt and glm::perspective for a field of view; the projection and the
// depth.
#pragma once

#include <glm/glm.hpp>

#include <fxr/scene.hpp>
#include <fxr/status.hpp>

namespace fxr::host {

struct ReferenceCameraSpec {
    glm::dvec3 eye, target, up;
    double fov_deg;          // 0: the lab's H = |O - G| form (or orthographic); otherwise gluPerspective's vertical fov
    double window_half = 0;  // lab, orthographic: the square's half-size; 0: fitted to the sphere
    // The sphere that sets the depth range and the fitted lab square (the core's Scene::bounds or
    // Body::bounds): the work space by default.
    glm::dvec3 bounds_centre{0.0};
    double bounds_radius = 1.7320508075688772;  // sqrt 3
    bool orthographic = false;                  // parallel projection along the view (Projection::orthographic)
};

// The core's Q16.16 camera as exact doubles.
ReferenceCameraSpec to_reference(const Camera& camera);
// The same with the sphere the core takes for the scene (Scene::bounds, else the body's
// `body_bounds`); the work space keeps its exact radius sqrt 3.
ReferenceCameraSpec to_reference(const Scene& scene, const Bounds& body_bounds);

// Exercise 5's view transform T = T5 T4 T3 T2 T1 (column vectors): T1 moves O to the origin, T2
// (about z) and T3 (about y) turn G - O onto +z, T4 (about z) turns view-up onto +y, T5 mirrors x
// so that x runs right on the screen (a left-handed view space, z forward).
glm::dmat4 lab_view_matrix(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up);

struct ReferenceCamera {
    bool lab;               // which of the two paths (orthographic: the lab's view space)
    bool orthographic;      // x' = x f, y' = y f; depth linear in z (src/view/camera.cpp)
    glm::dmat4 view;        // lab: lab_view_matrix (z forward); fov: glm::lookAt (OpenGL, z backward)
    glm::dmat4 projection;  // fov only: glm::perspective(fov, W/H, near, far)
    double focal_px;        // lab: pixels per unit of x / z (src/view/camera.cpp's f); orthographic: of x
    int width, height;
    double near_z, far_z;  // depth range: the work-space sphere (r = sqrt 3) along the view, near >= 1/64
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

}  // namespace fxr::host
