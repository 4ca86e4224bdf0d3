// Polygons into triangles: a face of more than three corners split so that the triangles cover
// the polygon and nothing else. A fan (c0, ck, ck+1) does that only for a convex polygon; a
// concave one (a C-shaped face, an L-shaped quad) is split by ear clipping in its own plane.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include <fxr/body.hpp>
#include <fxr/config.hpp>
#include <fxr/vec.hpp>

FXR_BEGIN_NAMESPACE

// Polygons up to this many corners are looked at; larger ones are fan-split unchecked. It bounds
// triangulate_polygon's stack use (18 bytes a corner: about 1.2 KB).
inline constexpr std::size_t kMaxClippedCorners = 64;

enum class PolygonShape : std::uint8_t {
    convex,      // fan-split
    concave,     // ear-clipped
    non_simple,  // two edges cross: fan-split (no split covers it as the file means)
    flat,        // zero area, no edges crossing (the corners on one line): fan-split
};

// Writes corners.size() - 2 triangles to `out`, wound as the polygon is (its corners' order), and
// says which shape it found. `corners`: 4 to kMaxClippedCorners indices into `positions` (raw
// Q32.32, |coordinate| < 2^62); `out`: at least corners.size() - 2 triangles.
PolygonShape triangulate_polygon(std::span<const std::uint32_t> corners, std::span<const Vec3q32> positions,
                                 std::span<Triangle> out);

FXR_END_NAMESPACE
