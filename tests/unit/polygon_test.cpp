// polygon.hpp: polygons split into triangles that cover them and nothing else. A split is checked
// in the polygon's own 2D coordinates: n - 2 triangles of its corners, each turning the polygon's
// way, their areas summing to the polygon's, each centroid inside the polygon (crossing count).
#include "mesh/polygon.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <cstdint>
#include <random>
#include <vector>

namespace fxr {
namespace {

struct Point {
    std::int64_t u, v;
};

// The plane the 2D points are put in: P = origin + u * along_u + v * along_v (raw Q32.32 units).
struct Plane {
    Vec3q32 origin, along_u, along_v;
    Vec3q32 at(const Point& p) const {
        return {origin.x + p.u * along_u.x + p.v * along_v.x, origin.y + p.u * along_u.y + p.v * along_v.y,
                origin.z + p.u * along_u.z + p.v * along_v.z};
    }
};
constexpr std::int64_t kUnit = std::int64_t{1} << 20;
const Plane kFloor{{0, 0, 0}, {kUnit, 0, 0}, {0, kUnit, 0}};         // z = 0, seen from +z
const Plane kWall{{3 * kUnit, 0, 0}, {0, 0, kUnit}, {0, kUnit, 0}};  // x = 3, seen from -x
const Plane kTilted{{-kUnit, 5 * kUnit, 2 * kUnit}, {kUnit, 0, kUnit}, {0, kUnit, 2 * kUnit}};

std::int64_t cross(const Point& a, const Point& b, const Point& c) {
    return (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
}

std::int64_t twice_area(const std::vector<Point>& polygon) {
    std::int64_t sum = 0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Point& a = polygon[i];
        const Point& b = polygon[(i + 1) % polygon.size()];
        sum += a.u * b.v - b.u * a.v;
    }
    return sum;
}

// Whether (u, v) / 3 lies inside the polygon (even-odd rule; the points tested are never on an edge).
bool inside_thirds(const std::vector<Point>& polygon, std::int64_t u3, std::int64_t v3) {
    bool in = false;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Point a{3 * polygon[i].u, 3 * polygon[i].v};
        const Point b{3 * polygon[(i + 1) % polygon.size()].u, 3 * polygon[(i + 1) % polygon.size()].v};
        if ((a.v > v3) == (b.v > v3)) continue;
        // u of the edge at v3, compared without division: sign-adjusted.
        const std::int64_t lhs = (u3 - a.u) * (b.v - a.v), rhs = (b.u - a.u) * (v3 - a.v);
        if (b.v > a.v ? lhs < rhs : lhs > rhs) in = !in;
    }
    return in;
}

struct Split {
    PolygonShape shape;
    std::vector<Triangle> triangles;
};

Split split(const std::vector<Point>& polygon, const Plane& plane) {
    std::vector<Vec3q32> positions;
    std::vector<std::uint32_t> corners;
    for (const Point& p : polygon) {
        corners.push_back(static_cast<std::uint32_t>(positions.size()));
        positions.push_back(plane.at(p));
    }
    Split s{PolygonShape::flat, std::vector<Triangle>(polygon.size() - 2, Triangle{99, 99, 99})};
    s.shape = triangulate_polygon(corners, positions, s.triangles);
    return s;
}

// The checks of the file's comment; the polygon's orientation may be either.
void expect_covers(const std::vector<Point>& polygon, const std::vector<Triangle>& triangles) {
    const std::int64_t area = twice_area(polygon);
    ASSERT_NE(area, 0);
    std::int64_t sum = 0;
    for (const Triangle& t : triangles) {
        ASSERT_LT(t.a, polygon.size());
        ASSERT_LT(t.b, polygon.size());
        ASSERT_LT(t.c, polygon.size());
        const Point &a = polygon[t.a], &b = polygon[t.b], &c = polygon[t.c];
        const std::int64_t turn = cross(a, b, c);
        EXPECT_GT(area > 0 ? turn : -turn, 0)
            << "triangle " << t.a << " " << t.b << " " << t.c << " turns against the polygon";
        sum += turn;
        EXPECT_TRUE(inside_thirds(polygon, a.u + b.u + c.u, a.v + b.v + c.v))
            << "triangle " << t.a << " " << t.b << " " << t.c << " lies outside the polygon";
    }
    EXPECT_EQ(sum, area);
}

const std::vector<Point> kCShape = {{0, 0}, {6, 0}, {6, 2}, {2, 2}, {2, 4}, {6, 4}, {6, 6}, {0, 6}};
const std::vector<Point> kDart = {{0, 0}, {2, 1}, {4, 0}, {2, 4}};  // reflex at corner 1

TEST(Polygon, ConcaveShapesAreEarClippedInEveryPlane) {
    for (const Plane& plane : {kFloor, kWall, kTilted}) {
        for (const auto& polygon : {kCShape, kDart}) {
            const Split s = split(polygon, plane);
            EXPECT_EQ(s.shape, PolygonShape::concave);
            expect_covers(polygon, s.triangles);
        }
    }
}

TEST(Polygon, StraightCornersOnTheEdgesAreKept) {  // T-junction corners, as meshes with n-gons have
    const std::vector<Point> l_shape = {{0, 0}, {2, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {2, 6}, {0, 6}, {0, 4}, {0, 2}};
    for (const Plane& plane : {kFloor, kTilted}) {
        const Split s = split(l_shape, plane);
        EXPECT_EQ(s.shape, PolygonShape::concave);
        expect_covers(l_shape, s.triangles);
    }
}

TEST(Polygon, ClockwiseCornersAreSplitTheirWay) {
    const std::vector<Point> reversed(kCShape.rbegin(), kCShape.rend());
    const Split s = split(reversed, kTilted);
    EXPECT_EQ(s.shape, PolygonShape::concave);
    expect_covers(reversed, s.triangles);
}

TEST(Polygon, TheFanWouldFillTheNotch) {  // why the fan is not enough: the test above can fail
    std::vector<Triangle> fan;
    for (std::uint32_t k = 1; k + 1 < kDart.size(); ++k) fan.push_back({0, k, k + 1});
    EXPECT_LT(cross(kDart[fan[0].a], kDart[fan[0].b], kDart[fan[0].c]), 0);
}

TEST(Polygon, ConvexPolygonsKeepTheFan) {
    const std::vector<Point> hexagon = {{2, 0}, {4, 0}, {6, 2}, {4, 4}, {2, 4}, {0, 2}};
    const Split s = split(hexagon, kWall);
    EXPECT_EQ(s.shape, PolygonShape::convex);
    for (std::uint32_t k = 1; k + 1 < hexagon.size(); ++k) EXPECT_EQ(s.triangles[k - 1], (Triangle{0, k, k + 1}));
    const std::vector<Point> with_straight_corner = {{0, 0}, {2, 0}, {4, 0}, {4, 4}, {0, 4}};
    EXPECT_EQ(split(with_straight_corner, kFloor).shape, PolygonShape::convex);
}

TEST(Polygon, CrossingEdgesAreNonSimpleAndFanSplit) {
    const std::vector<Point> bowtie = {{0, 0}, {4, 4}, {4, 0}, {0, 4}};
    const std::vector<Point> pentagram = {{0, 10}, {6, -8}, {-10, 3}, {10, 3}, {-6, -8}};
    for (const auto& polygon : {bowtie, pentagram}) {
        const Split s = split(polygon, kTilted);
        EXPECT_EQ(s.shape, PolygonShape::non_simple);
        for (std::uint32_t k = 1; k + 1 < polygon.size(); ++k) EXPECT_EQ(s.triangles[k - 1], (Triangle{0, k, k + 1}));
    }
}

TEST(Polygon, CollinearCornersAreFlat) {
    EXPECT_EQ(split({{0, 0}, {1, 1}, {3, 3}, {2, 2}}, kFloor).shape, PolygonShape::flat);
}

TEST(Polygon, FarApartCornersStayExact) {  // coordinates near the raw format's limit of 2^62
    const Plane huge{{-(std::int64_t{1} << 61), 0, 0}, {std::int64_t{1} << 58, 0, 0}, {0, std::int64_t{1} << 58, 0}};
    const Split s = split(kCShape, huge);
    EXPECT_EQ(s.shape, PolygonShape::concave);
    expect_covers(kCShape, s.triangles);
}

// Star-shaped polygons about the origin (a corner every step of angle, radius drawn at random):
// simple, and concave wherever a radius dips.
TEST(Polygon, RandomStarShapedPolygons) {
    std::mt19937 random(15);
    int concave = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const int n = 4 + static_cast<int>(random() % (kMaxClippedCorners - 3));
        std::vector<Point> polygon;
        for (int k = 0; k < n; ++k) {
            const double angle = 2 * std::numbers::pi * k / n;
            const double radius = 1000 + static_cast<double>(random() % 9000);
            polygon.push_back({std::llround(radius * std::cos(angle)), std::llround(radius * std::sin(angle))});
        }
        const Split s = split(polygon, trial % 2 ? kTilted : kWall);
        ASSERT_NE(s.shape, PolygonShape::non_simple) << "trial " << trial;
        ASSERT_NE(s.shape, PolygonShape::flat);
        concave += s.shape == PolygonShape::concave;
        expect_covers(polygon, s.triangles);
    }
    EXPECT_GT(concave, 250);
}

}  // namespace
}  // namespace fxr
