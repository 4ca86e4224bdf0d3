// Back-face removal, both methods of lab 6.1.1.
#pragma once

#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/detail/raster.hpp>
#include <fxr/vec.hpp>
#include <fxr/detail/wide_multiply.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {

// In the scene (6.1): the eye put into the face's plane equation A x + B y + C z + D, with
// (A, B, C) the outward unit normal and D = -N.V1, i.e. N.(O - V1). Positive: the eye is on the
// outer side and the face is visible; equivalently the angle between the normal and the vector from
// the face to the eye is below 90 degrees. Q1.14 x Q16.16: |result| < 2^45.
constexpr std::int64_t eye_in_plane(const Vec3q14& normal, const Vec3q16& point_on_face, const Vec3q16& eye) {
    return dot64(normal, eye - point_on_face);
}

// Whether N.d > 0, exactly, from 32-bit products, for |N_i| <= 2^15 and |d_i| <= 2^27 (d = O - V1
// with the eye and the face within the scene's +-1024 units, kMaxSceneQ16). With d_i = h_i 2^13 +
// l_i, 0 <= l_i < 2^13: N.d = 2^13 H + L, H = sum N_i h_i (|H| <= 3 2^29), L = sum N_i l_i (|L| <
// 3 2^28), i.e. 2^13 (H + floor(L / 2^13)) + (L mod 2^13): positive where the bracket is, or where
// it is zero and L mod 2^13 is not. For CPUs without a 32 x 32 -> 64-bit multiply (eye_in_plane
// would take three wide products in words).
constexpr bool positive_dot_words(const Vec3q14& normal, const Vec3q16& d) {
    constexpr int kSplit = 13;
    constexpr std::int32_t kLowMask = (1 << kSplit) - 1;
    const std::int32_t high = normal.x * (d.x >> kSplit) + normal.y * (d.y >> kSplit) + normal.z * (d.z >> kSplit);
    const std::int32_t low = normal.x * (d.x & kLowMask) + normal.y * (d.y & kLowMask) + normal.z * (d.z & kLowMask);
    const std::int32_t bracket = high + (low >> kSplit);
    return bracket > 0 || (bracket == 0 && (low & kLowMask) != 0);
}

constexpr bool faces_eye(const Vec3q14& normal, const Vec3q16& point_on_face, const Vec3q16& eye) {
    if (kNativeWideMultiply) return eye_in_plane(normal, point_on_face, eye) > 0;
    return positive_dot_words(normal, eye - point_on_face);
}

// In the projection plane (6.3): the projected corners run counter-clockwise as the viewer sees
// them (positive signed area), as the outside of a counter-clockwise face does.
template <typename Point>
constexpr bool faces_viewer(const Point& a, const Point& b, const Point& c) {
    return signed_area2(a, b, c) > 0;
}

}  // namespace detail
FXR_END_NAMESPACE
