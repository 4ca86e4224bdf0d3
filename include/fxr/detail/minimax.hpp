// Minimax checks (lab 6.1.2): the extent of a body along each screen axis (and in depth) as a
// rectangle, so that work is skipped where rectangles do not overlap: a body whose rectangle misses
// the viewport (or the band of rows being drawn) is never projected, lit or classified.
//
// Two rectangles of a body: from the 8 corners of its bounding box before anything is projected
// (box_extent), and, once render() has projected its vertices, from those (vertex_rect), which is
// tighter. Both hold every pixel the body can write, in every mode: a filled face writes pixels whose
// centres lie in the hull of its corners, a line the pixels between those holding its end points.
#pragma once

#include <cstdint>
#include <span>

#include <fxr/config.hpp>
#include <fxr/target.hpp>
#include <fxr/detail/view.hpp>
#include <fxr/vec.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {

// An axis-aligned box in the scene, Q16.16.

// The smallest box holding `points`; all zero for none.
Box3 bounding_box(std::span<const Vec3q16> points);

// The smallest box holding both.
Box3 box_union(const Box3& a, const Box3& b);

// A sphere holding the box: centred on its middle (rounded down), the radius half its diagonal,
// rounded up. Coordinates within +-1024 units: the squared half-diagonal stays below 2^56.
Bounds bounding_sphere(const Box3& box);

// Pixels x0..x1, y0..y1, inclusive (frame columns and rows; may reach past the frame, or be empty
// with x1 < x0). kEverywhere: no bound is known.
struct PixelRect {
    std::int32_t x0, y0, x1, y1;
};
inline constexpr PixelRect kEverywhere{-0x7FFFFFFF, -0x7FFFFFFF, 0x7FFFFFFF, 0x7FFFFFFF};

struct BodyExtent {
    Vec3q16 corners[8];      // the box's corners in view space
    PixelRect rect;          // holds every pixel the body can write
    std::int32_t nearest_z;  // the smallest view depth of the corners, Q16.16 (< 0: behind the eye)
    bool behind;             // the whole box lies behind the near plane (kNearMinQ16): nothing is drawn
};

// The box's corners in view space and projected (exercise 5). The rectangle is theirs widened by a
// margin that covers the rounding of view space and of the projection: a vertex v inside the box
// projects, exactly, inside the hull of the exactly projected corners (x/z is linear-fractional, so
// its extremes over the box are at corners); the view coordinates of v and of the corners are each
// within 1/2 unit of Q16.16 of exact, which moves x/z by at most (1 + |x/z|) / (2 z), i.e.
// 128 (f + 8193) / z in 24.8 (f pixels per unit, |x/z| f within the guard band); twice that and the
// two roundings of the projection make the margin. kEverywhere when a corner is closer than the near
// plane (plus 2 units, so every vertex is in front of it: no face is clipped) or outside the guard
// band. One 64-bit division per body.
BodyExtent box_extent(const View& view, const Box3& box);

// Whether the box lies wholly beyond one of the four planes through the eye and the edges of `area`
// (frame pixels; a frustum test), so that the body draws no pixel in it: also where the box reaches
// behind the eye and its rectangle is kEverywhere. A plane, e.g. the right one, is
// x f - K z = 0 with K the edge's offset from the centre plus a pixel, in 24.8; the box is beyond it
// when every corner has x f - K z > S, where S covers the rounding of the corners' and the vertices'
// view coordinates (1/2 unit each: f + |K|), of the corners made by near-plane clipping (1/2 unit
// of x or y: f/2) and of f to whole 24.8 units (|x|): on the far side the projected corners of every
// drawn polygon lie a pixel beyond the edge, and so do its pixels. False (not known to be beyond)
// for a focal length of 2^23 px or more (a tiny lab window or sphere), where the products would
// overflow.
bool beyond_area(const View& view, const BodyExtent& extent, const PixelRect& area);

// The rectangle of projected vertices (render()'s FrameScratch::screen after it drew the body):
// their pixels' bounds, exact; kEverywhere if one is not drawable (its faces are clipped at the
// near plane into new corners). Vertices left kUnprojected (no face drawn uses them) do not count.
PixelRect vertex_rect(std::span<const ScreenVertex> screen);

constexpr bool rects_overlap(const PixelRect& a, const PixelRect& b) {
    return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

// The columns 0..width-1 and the rows `rows` (a band, or the whole frame).
constexpr PixelRect rows_rect(int width, RowRange rows) { return {0, rows.begin, width - 1, rows.end - 1}; }

// a and b, both inclusive; empty (x1 < x0 or y1 < y0) where they do not overlap.
constexpr PixelRect intersection(const PixelRect& a, const PixelRect& b) {
    return {a.x0 > b.x0 ? a.x0 : b.x0, a.y0 > b.y0 ? a.y0 : b.y0, a.x1 < b.x1 ? a.x1 : b.x1, a.y1 < b.y1 ? a.y1 : b.y1};
}

}  // namespace detail
FXR_END_NAMESPACE
