// The view transform and perspective projection (lab exercise 5).
#pragma once

#include <cstdint>

#include "fixed.hpp"
#include "status.hpp"
#include "vec.hpp"

namespace fxr {

inline constexpr int kMaxFrameSide = 4096;  // pixels; with the guard band, 24.8 stays below 2^22

// Eye O, view point G and view-up, Q16.16, each within +-kMaxSceneQ16 (1024 units).
struct Camera {
    Vec3q16 eye;
    Vec3q16 target;
    Vec3q16 up;
    // 0: the lab's projection, x*H/z and y*H/z with H = |O - G| (see make_view for the pixel
    // mapping). Otherwise the vertical field of view in degrees, Q16.16, in [1/16, 180): the projection
    // of gluPerspective(fov, width/height) with gluLookAt(eye, target, up).
    std::int32_t fov_deg_q16;
};

struct Viewport {
    int width;
    int height;
};

// A sphere that holds everything to be drawn; it sets the depth range. The placed body fits in
// the sphere of radius sqrt(3) about the origin.
struct Bounds {
    Vec3q16 centre;
    std::int32_t radius_q16;
};
inline constexpr Bounds kWorkSpaceBounds{{0, 0, 0}, 113512};  // sqrt(3) in Q16.16, rounded up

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
};

// Builds the frame's view. The lab form maps the square [-1.5, 1.5]^2 of the projection plane
// (through G, perpendicular to the view direction) onto the largest centred square of the viewport:
// a placed body (extent 2) seen from any distance fills about two thirds of the shorter side. The
// field-of-view form is gluPerspective's: the viewport height spans the vertical field of view.
// Errors: bad_camera (O = G, or up parallel to G - O), out_of_range (a value beyond 1024 units, fov
// not in [1/16, 180)), bad_frame_size.
Status make_view(const Camera& camera, Viewport viewport, Bounds bounds, View& view);

// View-space coordinates of a scene point, Q16.16: rotation of p - O by the view basis.
Vec3q16 to_view_space(const View& view, const Vec3q16& p);

// A vertex on the screen.
struct ScreenVertex {
    std::int32_t x_q8;      // 24.8 pixels, x to the right
    std::int32_t y_q8;      // 24.8 pixels, y down
    std::int32_t depth_q30; // 0 at near ... 2^30 at far, linear in 1/z (so linear on the screen)
    bool drawable;          // in front of the near plane and inside the guard band
};

// Nearest view depth a vertex may have; closer vertices make their triangles undrawable (they are
// rejected, not clipped), as are vertices beyond kGuardPx from the viewport centre.
inline constexpr std::int32_t kNearMinQ16 = 1 << 10;  // 1/64 unit
inline constexpr std::int64_t kGuardPx = 1 << 13;
inline constexpr std::int32_t kMinFovQ16 = 1 << 12;  // 1/16 degree: focal below 2^31 px at 4096 px

// The projection x' = x*f/z, y' = y*f/z onto the viewport, and the depth 1/z mapped to [0, 2^30],
// of a scene point: project_view_point(view, to_view_space(view, p)).
ScreenVertex project(const View& view, const Vec3q16& p);

// The same of a point given in view space (the clipper's new corners, clip.hpp).
ScreenVertex project_view_point(const View& view, const Vec3q16& v);

} // namespace fxr
