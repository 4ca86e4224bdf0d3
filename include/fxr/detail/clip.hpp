// Near-plane clipping of one triangle in view space, so that faces crossing the plane z = near (the
// eye close to or inside the body) are drawn in part instead of being rejected.
//
// The plane is kNearMinQ16 (1/64 unit), the nearest view depth project() accepts: a triangle whose
// corners are all in front of it is drawn as before, unclipped. View::near_q16 (the depth buffer's
// 0) is the near end of the bounding sphere clamped at kNearMinQ16, so whenever a corner lies
// behind kNearMinQ16 (the eye inside or beside the body), near_q16 is kNearMinQ16 itself and the
// clipped corners land exactly on depth 0.
// The far plane is not clipped: View::far_q16 is the far end of the bounding sphere, which holds
// every placed vertex, so a corner lies beyond it only by the rounding of view space (a few 2^-16)
// and project() clamps its depth to the far end.
#pragma once

#include <array>
#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/detail/view.hpp>
#include <fxr/detail/raster.hpp>
#include <fxr/vec.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {

// A triangle corner in view space (Q16.16, z forward) with the attributes the shading mode
// interpolates (raster.hpp's RasterVertex::attribute, before any perspective weighting).
struct ViewCorner {
    Vec3q16 position;
    std::array<std::int32_t, kMaxRasterAttributes> attribute;
};

// The part of a triangle in front of the plane: a convex polygon of 0, 3 or 4 corners in the
// triangle's order (so its winding is kept). Fewer than 3: nothing in front, or only a corner or
// an edge on the plane.
inline constexpr int kMaxClippedCorners = 4;
struct ClippedPolygon {
    ViewCorner corners[kMaxClippedCorners];
    int count;
};

// Sutherland-Hodgman against z = near_q16: corners with z >= near_q16 are kept; where an edge runs
// from z > near to z < near a corner is put at the intersection, z = near exactly, x, y and the
// first `attributes` attributes interpolated along the edge by (z_in - near) / (z_in - z_out) and
// rounded to nearest (attributes within +-2^30).
// The intersection is always computed from the corner in front, so the two faces sharing an edge
// get the same new corner. View coordinates within +-2^27 (1024-unit scene values) and near_q16 > 0.
ClippedPolygon clip_to_near(const ViewCorner& a, const ViewCorner& b, const ViewCorner& c, std::int32_t near_q16,
                            int attributes);

// The clipped corners are projected by camera.hpp's project_view_point.

}  // namespace detail
FXR_END_NAMESPACE
