// minimax.hpp (lab 6.1.2): boxes, their spheres, and the projected rectangles and frustum planes that
// let a scene skip bodies. Hand-made cases whose answers are plain, and random boxes and cameras
// against what project() does to points of the box (the vertices render() would project).
#include <fxr/detail/minimax.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include "vector_testing.hpp"

namespace fxr {
namespace {
using namespace fxr::detail;  // the core's internals under test

using testing_helpers::t;

constexpr std::int32_t q16(double v) { return static_cast<std::int32_t>(std::lround(v * kOneQ16)); }
constexpr Vec3q16 v16(double x, double y, double z) { return {q16(x), q16(y), q16(z)}; }

std::tuple<std::int32_t, std::int32_t, std::int32_t, std::int32_t> r(const PixelRect& p) {
    return {p.x0, p.y0, p.x1, p.y1};
}

View make(const Camera& camera, Viewport viewport, Bounds bounds = kWorkSpaceBounds) {
    View view{};
    EXPECT_EQ(make_view(camera, viewport, bounds, view), Status::ok);
    return view;
}

TEST(Minimax, BoundingBoxAndUnion) {
    const std::vector<Vec3q16> points{{3, -4, 5}, {-1, 7, 2}, {0, 0, 9}};
    const Box3 box = bounding_box(points);
    EXPECT_EQ(t(box.min), t(-1, -4, 2));
    EXPECT_EQ(t(box.max), t(3, 7, 9));
    const Box3 none = bounding_box({});
    EXPECT_EQ(t(none.min), t(0, 0, 0));
    const Box3 both = box_union(box, {{-5, 0, 3}, {1, 1, 20}});
    EXPECT_EQ(t(both.min), t(-5, -4, 2));
    EXPECT_EQ(t(both.max), t(3, 7, 20));
}

TEST(Minimax, BoundingSphere) {
    // (0,0,0)..(2,2,1): centre (1,1,0.5), half-diagonal sqrt(1 + 1 + 0.25) = 1.5 exactly.
    const Bounds exact = bounding_sphere({v16(0, 0, 0), v16(2, 2, 1)});
    EXPECT_EQ(t(exact.centre), t(v16(1, 1, 0.5)));
    EXPECT_EQ(exact.radius_q16, q16(1.5));
    // 0..3 units of Q16.16 along x: centre 1 (rounded down), the far face 2 away.
    const Bounds odd = bounding_sphere({{0, 0, 0}, {3, 0, 0}});
    EXPECT_EQ(t(odd.centre), t(1, 0, 0));
    EXPECT_EQ(odd.radius_q16, 2);
    // sqrt(1^2 + 1^2 + 1^2) = 1.73..: rounded up to 2.
    EXPECT_EQ(bounding_sphere({{-1, -1, -1}, {1, 1, 1}}).radius_q16, 2);
    // Random boxes: every corner inside, the radius at most one unit above the exact half-diagonal.
    std::mt19937 random(5);
    std::uniform_int_distribution<std::int32_t> coordinate(-kMaxSceneQ16 / 2, kMaxSceneQ16 / 2);
    for (int i = 0; i < 1000; ++i) {
        Vec3q16 a{coordinate(random), coordinate(random), coordinate(random)},
            b{coordinate(random), coordinate(random), coordinate(random)};
        const std::vector<Vec3q16> ends{a, b};
        const Box3 box = bounding_box(ends);
        const Bounds s = bounding_sphere(box);
        for (int k = 0; k < 8; ++k) {
            const Vec3<std::int64_t> d{std::int64_t{(k & 1) ? box.max.x : box.min.x} - s.centre.x,
                                       std::int64_t{(k & 2) ? box.max.y : box.min.y} - s.centre.y,
                                       std::int64_t{(k & 4) ? box.max.z : box.min.z} - s.centre.z};
            ASSERT_LE(dot64(d, d), std::int64_t{s.radius_q16} * s.radius_q16);
        }
        const double half = 0.5 * std::sqrt(std::pow(double(box.max.x) - box.min.x, 2) +
                                            std::pow(double(box.max.y) - box.min.y, 2) +
                                            std::pow(double(box.max.z) - box.min.z, 2));
        EXPECT_LE(s.radius_q16, half + 2);  // the centre's rounding (1/2 a unit per axis) and the root's
    }
}

TEST(Minimax, RectangleOperations) {
    const PixelRect a{0, 0, 9, 9}, b{9, 5, 20, 6}, c{10, 0, 12, 3};
    EXPECT_TRUE(rects_overlap(a, b));
    EXPECT_FALSE(rects_overlap(a, c));
    EXPECT_EQ(r(intersection(a, b)), r({9, 5, 9, 6}));
    const PixelRect none = intersection(a, c);
    EXPECT_LT(none.x1, none.x0);
    EXPECT_EQ(r(rows_rect(240, {16, 32})), r({0, 16, 239, 31}));
    EXPECT_TRUE(rects_overlap(kEverywhere, a));
}

TEST(Minimax, VertexRectangle) {
    // Pixels holding the corners: x 10.5 -> 10, 30.0 -> 30; y 20.25 -> 20, 5.9 -> 5.
    const std::vector<ScreenVertex> screen{{10 * 256 + 128, 20 * 256 + 64, 0, true},
                                           {30 * 256, 5 * 256 + 230, 0, true}};
    EXPECT_EQ(r(vertex_rect(screen)), r({10, 5, 30, 20}));
    const std::vector<ScreenVertex> off{{0, 0, 0, true}, {0, 0, 0, false}};
    EXPECT_EQ(r(vertex_rect(off)), r(kEverywhere));
    const PixelRect none = vertex_rect({});
    EXPECT_LT(none.x1, none.x0);
}

// Eye at the origin looking along +x, the lab's form at 1 unit: f = 1 * 240 / 3 = 80 px a unit.
const Camera kAlongX{{0, 0, 0}, v16(1, 0, 0), v16(0, 1, 0), Projection::lab()};  // 80 px per unit of x/z (H = 1)

TEST(Minimax, BoxAheadBehindAndBeside) {
    const View view = make(kAlongX, {240, 240}, {{0, 0, 0}, 10 * kOneQ16});
    // Ahead at 2 units, 0.5 across: x/z = +-0.25/1.75 .. +-0.25/2.25 times 80 px, about 11 px off the centre.
    const BodyExtent ahead = box_extent(view, {v16(1.75, -0.25, -0.25), v16(2.25, 0.25, 0.25)});
    EXPECT_FALSE(ahead.behind);
    EXPECT_EQ(ahead.nearest_z, q16(1.75));
    EXPECT_GE(ahead.rect.x0, 120 - 13);
    EXPECT_LE(ahead.rect.x1, 120 + 13);
    EXPECT_LE(ahead.rect.x0, 120 - 11);
    EXPECT_GE(ahead.rect.x1, 120 + 11);
    EXPECT_FALSE(beyond_area(view, ahead, rows_rect(240, {0, 240})));
    // Wholly behind the eye.
    const BodyExtent behind = box_extent(view, {v16(-3, -1, -1), v16(-1, 1, 1)});
    EXPECT_TRUE(behind.behind);
    EXPECT_LT(behind.nearest_z, 0);
    // Beside the eye, reaching behind it: no rectangle, but beyond the plane of the frame's edge
    // (screen x is the view's right, here -z: the box at z 5..6 lies to the left).
    const BodyExtent beside = box_extent(view, {v16(-1, -1, 5), v16(1, 1, 6)});
    EXPECT_FALSE(beside.behind);
    EXPECT_EQ(r(beside.rect), r(kEverywhere));
    EXPECT_TRUE(beyond_area(view, beside, rows_rect(240, {0, 240})));
    // Ahead but above the rows 200..239 of a band: beyond its top plane, not the frame's.
    EXPECT_TRUE(beyond_area(view, ahead, rows_rect(240, {200, 240})));
    EXPECT_FALSE(beyond_area(view, ahead, rows_rect(240, {100, 140})));
}

// Regression (fuzz_pipeline): the frustum test with the longest focal lengths make_view gives, a lab
// window of 2^-16 units seen from 1000 units (f about 2^37 px) and the fitted projection of a sphere
// of radius 0 (2^31 px), on boxes that hold the view point G, so they show at the frame's centre:
// not beyond the frame. The plane test's products overflowed int64 there and said these were.
TEST(Minimax, LongestFocalLengthsNeverSkipABodyInView) {
    struct Case {
        Projection projection;
        std::int32_t thin, wide;  // the box (-thin, -wide, -thin) .. (wide, thin, thin), raw Q16.16
    };
    for (const Case& c :
         {Case{Projection::lab_window(Q16{1}), 4, 294186}, Case{Projection::lab_fitted(), 74, 20413422}}) {
        const View view =
            make({v16(0, 0, -1000), {}, v16(0, 1, 0), c.projection}, {kMaxFrameSide, kMaxFrameSide}, {{0, 0, 0}, 0});
        EXPECT_GE(view.focal_q16, std::int64_t{1} << 46);
        const BodyExtent extent = box_extent(view, {{-c.thin, -c.wide, -c.thin}, {c.wide, c.thin, c.thin}});
        EXPECT_FALSE(extent.behind);
        EXPECT_FALSE(beyond_area(view, extent, rows_rect(kMaxFrameSide, {0, kMaxFrameSide}))) << c.wide;
    }
}

// Random cameras and boxes; points of each box (its corners, points on its edges and inside) as
// render() projects vertices. Every drawable point's pixel lies in the box's rectangle, and none
// within the area (one pixel around it) when the box is beyond a plane of the area.
TEST(Minimax, RectanglesAndPlanesHoldEveryProjectedPoint) {
    std::mt19937 random(61);
    std::uniform_real_distribution<double> unit(-1, 1);
    const auto point = [&](double scale) {
        return v16(scale * unit(random), scale * unit(random), scale * unit(random));
    };
    int bounded = 0, beyond = 0, checked = 0;
    for (int i = 0; i < 3000; ++i) {
        Camera camera{point(4), point(1), point(1)};
        if (i % 3 == 1) camera.projection = Projection::field_of_view(Q16{q16(10 + 150 * (unit(random) + 1) / 2)});
        if (i % 7 == 0) camera.projection = Projection::field_of_view(Q16{q16(0.5)});  // a long focal length
        const Viewport viewport{i % 2 == 0 ? 240 : 320, i % 5 == 0 ? 17 : 240};
        View view{};
        if (make_view(camera, viewport, {{0, 0, 0}, 8 * kOneQ16}, view) != Status::ok) continue;
        const Vec3q16 centre = point(3);
        const double half = 0.02 + std::abs(unit(random));
        const Box3 box{centre - v16(half, half * std::abs(unit(random)), half),
                       centre + v16(half * std::abs(unit(random)), half, half)};
        const BodyExtent extent = box_extent(view, box);
        const PixelRect area = i % 4 == 0 ? rows_rect(viewport.width, {viewport.height / 3, viewport.height / 2})
                                          : rows_rect(viewport.width, {0, viewport.height});
        const bool is_beyond = beyond_area(view, extent, area);
        bounded += extent.rect.x0 != kEverywhere.x0 ? 1 : 0;
        beyond += is_beyond ? 1 : 0;
        std::uniform_real_distribution<double> fraction(0, 1);
        for (int k = 0; k < 64; ++k) {
            const auto along = [&](std::int32_t lo, std::int32_t hi) {
                const double f = k < 8 ? ((k & 1) ? 1.0 : 0.0)
                                       : (fraction(random) < 0.3 ? std::round(fraction(random)) : fraction(random));
                return static_cast<std::int32_t>(std::lround(lo + f * (double(hi) - lo)));
            };
            const Vec3q16 p{along(box.min.x, box.max.x), along(box.min.y, box.max.y), along(box.min.z, box.max.z)};
            const ScreenVertex s = project(view, p);
            const Vec3q16 v = to_view_space(view, p);
            if (extent.behind) {
                EXPECT_LT(v.z, kNearMinQ16) << i;
            }
            if (!s.drawable) continue;
            ++checked;
            const std::int32_t x = s.x_q8 >> kSubpixelBits, y = s.y_q8 >> kSubpixelBits;
            EXPECT_TRUE(x >= extent.rect.x0 && x <= extent.rect.x1 && y >= extent.rect.y0 && y <= extent.rect.y1) << i;
            if (is_beyond) {
                EXPECT_FALSE(x >= area.x0 - 1 && x <= area.x1 + 1 && y >= area.y0 - 1 && y <= area.y1 + 1) << i;
            }
        }
    }
    // The cases took every branch.
    EXPECT_GT(bounded, 300);
    EXPECT_GT(beyond, 300);
    EXPECT_GT(checked, 50000);
}

}  // namespace
}  // namespace fxr
