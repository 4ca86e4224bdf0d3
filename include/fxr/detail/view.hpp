// The view transform and perspective projection (lab exercise 5) of a Camera (scene.hpp).
#pragma once

#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/render.hpp>
#include <fxr/scene.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include <fxr/status.hpp>
#include <fxr/vec.hpp>

FXR_BEGIN_NAMESPACE

struct Viewport {
    int width;
    int height;
};

// Everything one frame's projection needs, derived once per frame.
struct View {
    Vec3q16 eye;
    // The view basis (exercise 5: T2..T5 folded into one rotation), Q2.30: x to the right of the
    // screen, y up, z from the eye towards G. View coordinates are left-handed; a point in front of
    // the eye has z > 0.
    Vec3q30 right, up, forward;
    std::int64_t focal_q16;    // pixels per unit of x/z, Q16.16
    std::int32_t centre_x_q8;  // viewport centre, 24.8 (pixel i covers [i, i+1); centres at i+0.5)
    std::int32_t centre_y_q8;
    std::int32_t near_q16;     // depth range [near, far] of the depth buffer, Q16.16
    std::int32_t far_q16;
    SmallQuotientDivisor depth_span;  // far - near: (z - near) / (far - near) per vertex, no division
};

// Builds the frame's view. The lab form maps a square of the projection plane (through G,
// perpendicular to the view direction) onto the largest centred square of the viewport: the one
// the sphere `bounds` fills seen from the eye, with a margin (fitted), or [-w, w]^2 for a fixed
// window_half w (scene.hpp). The field-of-view form is gluPerspective's: the viewport height spans
// the vertical field of view.
// Errors: bad_camera (O = G, or up parallel to G - O), out_of_range (a value beyond 1024 units, fov
// not in [1/16, 180), a negative window), bad_frame_size.
Status make_view(const Camera& camera, Viewport viewport, Bounds bounds, View& view);

// View-space coordinates of a scene point, Q16.16: rotation of p - O by the view basis.
Vec3q16 to_view_space(const View& view, const Vec3q16& p);

// Nearest view depth a vertex may have; closer vertices make their triangles undrawable (they are
// rejected, not clipped), as are vertices beyond kGuardPx from the viewport centre.
inline constexpr std::int32_t kNearMinQ16 = 1 << 10;  // 1/64 unit
inline constexpr std::int64_t kGuardPx = 1 << 13;

// The projection x' = x*f/z, y' = y*f/z onto the viewport, and the depth 1/z mapped to [0, 2^30],
// of a scene point: project_view_point(view, to_view_space(view, p)).
ScreenVertex project(const View& view, const Vec3q16& p);

// The same of a point given in view space (the clipper's new corners, clip.hpp).
ScreenVertex project_view_point(const View& view, const Vec3q16& v);

FXR_END_NAMESPACE
