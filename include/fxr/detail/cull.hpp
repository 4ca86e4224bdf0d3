// Back-face removal, both methods of lab 6.1.1.
#pragma once

#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/detail/raster.hpp>
#include <fxr/vec.hpp>

FXR_BEGIN_NAMESPACE

// In the scene (6.1): the eye put into the face's plane equation A x + B y + C z + D, with
// (A, B, C) the outward unit normal and D = -N.V1, i.e. N.(O - V1). Positive: the eye is on the
// outer side and the face is visible; equivalently the angle between the normal and the vector from
// the face to the eye is below 90 degrees. Q1.14 x Q16.16: |result| < 2^45.
constexpr std::int64_t eye_in_plane(const Vec3q14& normal, const Vec3q16& point_on_face, const Vec3q16& eye) {
    return dot64(normal, eye - point_on_face);
}

constexpr bool faces_eye(const Vec3q14& normal, const Vec3q16& point_on_face, const Vec3q16& eye) {
    return eye_in_plane(normal, point_on_face, eye) > 0;
}

// In the projection plane (6.3): the projected corners run counter-clockwise as the viewer sees
// them (positive signed area), as the outside of a counter-clockwise face does.
template <typename Point>
constexpr bool faces_viewer(const Point& a, const Point& b, const Point& c) {
    return signed_area2(a, b, c) > 0;
}

FXR_END_NAMESPACE
