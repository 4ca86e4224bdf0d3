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
namespace detail {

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
    std::int64_t focal_q16;    // pixels per unit of x/z (orthographic: of x), Q16.16
    bool orthographic;         // Projection::Kind::orthographic: x' = x f, depth linear in z
    std::int32_t centre_x_q8;  // viewport centre, 24.8 (pixel i covers [i, i+1); centres at i+0.5)
    std::int32_t centre_y_q8;
    std::int32_t near_q16;  // depth range [near, far] of the depth buffer, Q16.16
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

// One view coordinate of d = p - O: round(axis . d / 2^30), halves away from zero, Q16.16, for an
// axis of the basis (Q2.30, components in [-2^31, 2^31)) and |d's components| <= 2^27 (points
// within 1024 units). In 32-bit words, for CPUs without a 32 x 32 -> 64-bit product
// (wide_multiply.hpp: the M0+, where the 64-bit form of the three coordinates took some 440
// instructions a point, these some 300): with
// axis components a = a_high 2^16 + a_low and d = d_high 2^14 + d_low (a_low < 2^16, d_low < 2^14,
// |a_high| <= 2^15, |d_high| <= 2^13), the dot product is
//   S = H 2^30 + A 2^16 + B 2^14 + L,  H = sum a_high d_high, A = sum a_high d_low,
//                                      B = sum a_low d_high, L = sum a_low d_low,
// twelve 32-bit products whose sums fit 32 bits (|H| < 3 2^28, |A|, |B| < 3 2^29, L < 3 2^30).
// With A and B split at 2^14 and 2^16 and L at 2^30, S = 2^30 K + R, R in [0, 3 2^30), and
// (S + 2^29 - [S < 0]) / 2^30 floored (shift_round_bounded) is K + (R + 2^29 - [S < 0]) / 2^30;
// S < 0 when its floor K + R / 2^30 is. The exact value of the 64-bit form, on every CPU.
constexpr std::int32_t view_coordinate_words(const Vec3q30& axis, const Vec3q16& d) {
    std::int32_t high = 0, high_by_low = 0, low_by_high = 0;
    std::uint32_t low = 0;
    const auto add = [&](std::int32_t a, std::int32_t c) {
        const std::int32_t a_high = a >> 16, a_low = a & 0xFFFF, c_high = c >> 14, c_low = c & 0x3FFF;
        high += a_high * c_high;
        high_by_low += a_high * c_low;
        low_by_high += a_low * c_high;
        low += static_cast<std::uint32_t>(a_low * c_low);
    };
    add(axis.x, d.x);
    add(axis.y, d.y);
    add(axis.z, d.z);
    const std::int32_t whole = high + (high_by_low >> 14) + (low_by_high >> 16) + static_cast<std::int32_t>(low >> 30);
    const std::uint32_t rest = ((static_cast<std::uint32_t>(high_by_low) & 0x3FFF) << 16) +
                               ((static_cast<std::uint32_t>(low_by_high) & 0xFFFF) << 14) + (low & 0x3FFFFFFF);
    const std::uint32_t negative = whole + static_cast<std::int32_t>(rest >> 30) < 0 ? 1u : 0u;
    return whole + static_cast<std::int32_t>((rest + (1u << 29) - negative) >> 30);
}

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

}  // namespace detail
FXR_END_NAMESPACE
