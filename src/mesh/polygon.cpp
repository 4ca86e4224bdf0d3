// Triangulation of one polygon, in integers.
//
// The polygon's own grid: its corners are taken relative to their bounding box and shifted right
// until the box's longest side is below 2^24 (kGridBits). On that grid every product below fits
// int64 with room to spare:
//   Newell's normal (the polygon's area vector, twice over), e.g. n_z = sum (x_i - x_j)(y_i + y_j)
//   over the edges i -> j: each term below 2^24 * 2^25 = 2^49, at most 64 terms: below 2^55;
//   the 2D turn cross(a, b, c) = (b - a) x (c - a): each product below 2^48.
// The polygon is projected along the axis where its normal is largest (the projection keeps at
// least 1/sqrt(3) of its area, and the turn of the corners' order: the drop of z keeps (x, y), of
// x keeps (y, z), of y keeps (z, x)), and the sign of that normal component is its orientation
// there. The grid's rounding moves a corner by less than 2^-24 of the polygon's size: it can decide
// a nearly straight corner either way, never the shape of the polygon at large.
//
// The shape, from the turns at the corners and the edges:
//   a quad whose every turn is with the orientation (or straight)   convex
//   two edges that are not neighbours cross                         non-simple
//   no area (the normal is zero)                                    flat
//   a turn against the orientation                                  concave
//   otherwise                                                       convex
// Ear clipping (concave): an ear is a corner that turns with the polygon and whose triangle with
// its two neighbours holds no other remaining corner (on its edges included); cutting it off
// leaves a simple polygon of one corner fewer, and a simple polygon of four or more corners has
// two ears (Meisters' two-ears theorem), so the clipping ends with n - 2 triangles. Should the
// grid's rounding leave none, the polygon is fan-split and counted non-simple.
#include "mesh/polygon.hpp"

#include <array>
#include <cstdint>

FXR_BEGIN_NAMESPACE
namespace {

constexpr int kGridBits = 24;

struct Point2 {
    std::int64_t u, v;  // on the polygon's grid: [0, 2^24)
};

// The turn of a -> b -> c: positive counter-clockwise in (u, v).
std::int64_t cross(const Point2& a, const Point2& b, const Point2& c) {
    return (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
}

int sign(std::int64_t x) { return (x > 0) - (x < 0); }

// Whether segments p-q and r-s cross at a point inside both.
bool cross_properly(const Point2& p, const Point2& q, const Point2& r, const Point2& s) {
    const int d1 = sign(cross(p, q, r)), d2 = sign(cross(p, q, s));
    const int d3 = sign(cross(r, s, p)), d4 = sign(cross(r, s, q));
    return d1 * d2 < 0 && d3 * d4 < 0;
}

std::uint64_t offset(std::int64_t value, std::int64_t min) {
    return static_cast<std::uint64_t>(value) - static_cast<std::uint64_t>(min);  // exact: value >= min
}

void fan(std::span<const std::uint32_t> corners, std::span<Triangle> out) {
    for (std::size_t k = 1; k + 1 < corners.size(); ++k) out[k - 1] = {corners[0], corners[k], corners[k + 1]};
}

class Polygon {
public:
    Polygon(std::span<const std::uint32_t> corners, std::span<const Vec3q32> positions) : n_(corners.size()) {
        Vec3q32 min = positions[corners[0]], max = min;
        for (const std::uint32_t c : corners) {
            const Vec3q32& p = positions[c];
            min = {p.x < min.x ? p.x : min.x, p.y < min.y ? p.y : min.y, p.z < min.z ? p.z : min.z};
            max = {p.x > max.x ? p.x : max.x, p.y > max.y ? p.y : max.y, p.z > max.z ? p.z : max.z};
        }
        std::uint64_t extent = offset(max.x, min.x);
        if (offset(max.y, min.y) > extent) extent = offset(max.y, min.y);
        if (offset(max.z, min.z) > extent) extent = offset(max.z, min.z);
        int shift = 0;
        while ((extent >> shift) >= (std::uint64_t{1} << kGridBits)) ++shift;
        const auto grid = [&](std::size_t i) {
            const Vec3q32& p = positions[corners[i]];
            return Vec3<std::int64_t>{static_cast<std::int64_t>(offset(p.x, min.x) >> shift),
                                      static_cast<std::int64_t>(offset(p.y, min.y) >> shift),
                                      static_cast<std::int64_t>(offset(p.z, min.z) >> shift)};
        };
        Vec3<std::int64_t> normal{};  // Newell's, twice the area vector
        for (std::size_t i = 0; i < n_; ++i) {
            const Vec3<std::int64_t> a = grid(i), b = grid(next(i));
            normal.x += (a.y - b.y) * (a.z + b.z);
            normal.y += (a.z - b.z) * (a.x + b.x);
            normal.z += (a.x - b.x) * (a.y + b.y);
        }
        const auto magnitude = [](std::int64_t c) { return c < 0 ? -c : c; };
        const std::int64_t mx = magnitude(normal.x), my = magnitude(normal.y), mz = magnitude(normal.z);
        for (std::size_t i = 0; i < n_; ++i) {
            const Vec3<std::int64_t> g = grid(i);
            points_[i] = mz >= mx && mz >= my ? Point2{g.x, g.y} : mx >= my ? Point2{g.y, g.z} : Point2{g.z, g.x};
        }
        orientation_ = sign(mz >= mx && mz >= my ? normal.z : mx >= my ? normal.x : normal.y);
    }

    PolygonShape shape() const {
        bool reflex = orientation_ == 0;  // no orientation: the edges are looked at in any case
        for (std::size_t i = 0; i < n_; ++i) reflex = reflex || turn(previous(i), i, next(i)) < 0;
        if (!reflex && n_ == 4) return PolygonShape::convex;
        for (std::size_t i = 0; i < n_; ++i) {
            for (std::size_t j = i + 2; j < n_; ++j) {
                if (i == 0 && j == n_ - 1) continue;  // neighbours across the closing edge
                if (cross_properly(points_[i], points_[next(i)], points_[j], points_[next(j)])) {
                    return PolygonShape::non_simple;
                }
            }
        }
        if (orientation_ == 0) return PolygonShape::flat;
        return reflex ? PolygonShape::concave : PolygonShape::convex;
    }

    // Ear clipping; false where no ear is left (the caller fan-splits the polygon instead).
    bool clip(std::span<const std::uint32_t> corners, std::span<Triangle> out) const {
        std::array<std::uint8_t, kMaxClippedCorners> before{}, after{};
        for (std::size_t i = 0; i < n_; ++i) {
            before[i] = static_cast<std::uint8_t>(previous(i));
            after[i] = static_cast<std::uint8_t>(next(i));
        }
        std::size_t written = 0;
        std::size_t v = 0;
        for (std::size_t remaining = n_; remaining > 3; --remaining) {
            std::size_t tries = 0;
            while (tries < remaining && !is_ear(before[v], v, after[v], after)) {
                v = after[v];
                ++tries;
            }
            if (tries == remaining) return false;
            out[written++] = {corners[before[v]], corners[v], corners[after[v]]};
            after[before[v]] = after[v];
            before[after[v]] = before[v];
            v = after[v];
        }
        out[written] = {corners[before[v]], corners[v], corners[after[v]]};
        return true;
    }

private:
    std::size_t next(std::size_t i) const { return i + 1 == n_ ? 0 : i + 1; }
    std::size_t previous(std::size_t i) const { return i == 0 ? n_ - 1 : i - 1; }
    // The turn at b, positive with the polygon's orientation.
    std::int64_t turn(std::size_t a, std::size_t b, std::size_t c) const {
        const std::int64_t t = cross(points_[a], points_[b], points_[c]);
        return orientation_ > 0 ? t : -t;
    }
    bool same_point(std::size_t a, std::size_t b) const {
        return points_[a].u == points_[b].u && points_[a].v == points_[b].v;
    }

    bool is_ear(std::size_t a, std::size_t b, std::size_t c,
                const std::array<std::uint8_t, kMaxClippedCorners>& after) const {
        if (turn(a, b, c) <= 0) return false;
        for (std::size_t p = after[c]; p != a; p = after[p]) {
            if (same_point(p, a) || same_point(p, b) || same_point(p, c)) continue;
            if (turn(a, b, p) >= 0 && turn(b, c, p) >= 0 && turn(c, a, p) >= 0) return false;
        }
        return true;
    }

    std::size_t n_;
    std::array<Point2, kMaxClippedCorners> points_{};
    int orientation_ = 0;
};

}  // namespace

PolygonShape triangulate_polygon(std::span<const std::uint32_t> corners, std::span<const Vec3q32> positions,
                                 std::span<Triangle> out) {
    const Polygon polygon(corners, positions);
    PolygonShape shape = polygon.shape();
    if (shape == PolygonShape::concave && !polygon.clip(corners, out)) shape = PolygonShape::non_simple;
    if (shape != PolygonShape::concave) fan(corners, out);
    return shape;
}

FXR_END_NAMESPACE
