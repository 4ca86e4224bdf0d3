// The twin's camera: the core's view transform and projection (camera.hpp, exercise 5) folded
// into one float 4x4 matrix, applied to each vertex with one reciprocal.
#pragma once

#include <fxr/detail/view.hpp>
#include "float_renderer.hpp"
#include <fxr/status.hpp>

namespace fxr::bench {

// Rows applied to (x, y, z, 1) of a scene point, with z_v its view depth (along G - O) and f the
// focal length in pixels:
//   row 0: X = f x_v + cx z_v      so that X / z_v is the pixel column (x right)
//   row 1: Y = cy z_v - f y_v      ... the pixel row (y down)
//   row 2: D = A z_v - B           ... the depth A - B / z_v = (1/n - 1/z_v) / (1/n - 1/f_far)
//   row 3: W = z_v
struct FloatView {
    float m[4][4];
    float centre_x, centre_y;  // viewport centre, pixels
    Float3 eye;
};

// As make_view: the lab form maps a square of the plane through G onto the largest centred square
// of the viewport (fitted to the sphere, or the fixed window), the fov form is gluPerspective's;
// near and far are the sphere's extent along the view, near no closer than 1/64. Errors:
// bad_frame_size, out_of_range (fov not in [1/16, 180) degrees), bad_camera (O = G, or up along G - O).
Status make_float_view(const Camera& camera, int width, int height, const Float3& bounds_centre, float bounds_radius,
                       FloatView& view);

FloatScreenVertex project(const FloatView& view, const Float3& p);

}  // namespace fxr::bench
