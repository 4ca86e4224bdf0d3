// Near-plane clipping of one triangle (clip.hpp): which corners are kept, where the new ones are,
// their interpolated intensities, the winding, and the projection of view-space points.
#include <gtest/gtest.h>

#include <fxr/detail/clip.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include <fxr/detail/raster.hpp>

namespace fxr {
namespace {
using namespace fxr::detail;  // the core's internals under test

constexpr std::int32_t kNear = kNearMinQ16;  // 1024 = 1/64 unit

ViewCorner corner(std::int32_t x, std::int32_t y, std::int32_t z, std::uint16_t intensity = 0) {
    return {{x, y, z}, {intensity}};
}

TEST(ClipToNear, AllCornersInFrontAreKeptAsTheyAre) {
    const ViewCorner a = corner(0, 0, 5000, 10), b = corner(100, 0, 6000, 20), c = corner(0, 100, kNear, 30);
    const ClippedPolygon p = clip_to_near(a, b, c, kNear, 1);
    ASSERT_EQ(p.count, 3);
    EXPECT_EQ(p.corners[0].position, a.position);
    EXPECT_EQ(p.corners[1].position, b.position);
    EXPECT_EQ(p.corners[2].position, c.position);  // on the plane: in front
    EXPECT_EQ(p.corners[2].attribute[0], 30);
}

TEST(ClipToNear, AllCornersBehindLeaveNothing) {
    EXPECT_EQ(clip_to_near(corner(0, 0, -5), corner(9, 0, kNear - 1), corner(0, 9, -kOneQ16), kNear, 1).count, 0);
}

TEST(ClipToNear, OneCornerInFrontGivesATriangleWithNewCornersOnThePlane) {
    // a at z = near + 3000; b and c at near - 1000: the plane is 3/4 of the way from a to each.
    const ViewCorner a = corner(0, 0, kNear + 3000, 0), b = corner(4000, 0, kNear - 1000, 256),
                     c = corner(0, -8000, kNear - 1000, 1000);
    const ClippedPolygon p = clip_to_near(a, b, c, kNear, 1);
    ASSERT_EQ(p.count, 3);
    EXPECT_EQ(p.corners[0].position, a.position);
    EXPECT_EQ(p.corners[1].position, (Vec3q16{3000, 0, kNear}));   // on a -> b
    EXPECT_EQ(p.corners[1].attribute[0], 192);                     // 3/4 of 256
    EXPECT_EQ(p.corners[2].position, (Vec3q16{0, -6000, kNear}));  // on c -> a
    EXPECT_EQ(p.corners[2].attribute[0], 750);
}

TEST(ClipToNear, TwoCornersInFrontGiveAQuadrilateralInTheTrianglesOrder) {
    const ViewCorner a = corner(0, 0, kNear + 1000), b = corner(3000, 0, kNear - 2000),
                     c = corner(0, 3000, kNear + 1000);
    const ClippedPolygon p = clip_to_near(a, b, c, kNear, 1);
    ASSERT_EQ(p.count, 4);
    EXPECT_EQ(p.corners[0].position, a.position);
    EXPECT_EQ(p.corners[1].position, (Vec3q16{1000, 0, kNear}));     // a -> b, 1/3 of the way
    EXPECT_EQ(p.corners[2].position, (Vec3q16{1000, 2000, kNear}));  // b -> c, 2/3 of the way from c
    EXPECT_EQ(p.corners[3].position, c.position);
}

TEST(ClipToNear, NewCornersAreRoundedToNearest) {
    // The plane 1/3 of the way from a (z = near + 1) to b (z = near - 2): x = 1/3 of 2 -> 1, y = -2/3 -> -1.
    const ClippedPolygon p =
        clip_to_near(corner(0, 0, kNear + 1), corner(2, -2, kNear - 2), corner(0, 5, kNear + 1), kNear, 1);
    ASSERT_EQ(p.count, 4);
    EXPECT_EQ(p.corners[1].position, (Vec3q16{1, -1, kNear}));
}

TEST(ClipToNear, CornersOnThePlaneAreNotDoubled) {
    // a on the plane, b in front, c behind: a kept, one new corner on b -> c, none on c -> a.
    const ClippedPolygon one =
        clip_to_near(corner(0, 0, kNear), corner(100, 0, kNear + 100), corner(0, 100, kNear - 100), kNear, 1);
    ASSERT_EQ(one.count, 3);
    EXPECT_EQ(one.corners[0].position, (Vec3q16{0, 0, kNear}));
    EXPECT_EQ(one.corners[2].position, (Vec3q16{50, 50, kNear}));
    // Two corners on the plane, the third behind: only an edge, nothing to fill.
    EXPECT_EQ(clip_to_near(corner(0, 0, kNear), corner(100, 0, kNear), corner(0, 100, 0), kNear, 1).count, 2);
    // One corner on the plane, two behind: a point.
    EXPECT_EQ(clip_to_near(corner(0, 0, kNear), corner(100, 0, 0), corner(0, 100, 0), kNear, 1).count, 1);
}

TEST(ClipToNear, NeighboursGetTheSameCornerOnTheirSharedEdge) {
    // Triangles a b c and b a d share the edge a b, walked the other way: the same new corner.
    const ViewCorner a = corner(12345, -777, kNear + 54321), b = corner(-999, 31337, kNear - 4321);
    const ClippedPolygon first = clip_to_near(a, b, corner(0, 0, kNear + 7), kNear, 1);
    const ClippedPolygon second = clip_to_near(b, a, corner(5000, 5000, kNear + 9), kNear, 1);
    ASSERT_EQ(first.count, 4);
    ASSERT_EQ(second.count, 4);
    EXPECT_EQ(first.corners[1].position, second.corners[0].position);
}

TEST(ClipToNear, DegenerateTrianglesStayInBounds) {
    // A triangle squashed onto one point, and one onto a line, crossing the plane.
    const ViewCorner p = corner(5, 5, kNear - 10);
    EXPECT_EQ(clip_to_near(p, p, p, kNear, 1).count, 0);
    const ClippedPolygon line =
        clip_to_near(corner(0, 0, kNear + 10), corner(0, 0, kNear - 10), corner(0, 0, kNear + 20), kNear, 1);
    ASSERT_EQ(line.count, 4);
    for (int k = 0; k < line.count; ++k) EXPECT_GE(line.corners[k].position.z, kNear);
}

View test_view() {
    View view;
    const Camera camera{{0, 0, kOneQ16 / 10}, {0, 0, kOneQ16}, {0, kOneQ16, 0}};
    EXPECT_EQ(make_view(camera, {240, 240}, kWorkSpaceBounds, view), Status::ok);
    return view;
}

TEST(ProjectViewPoint, IsProjectAfterTheViewTransform) {
    const View view = test_view();
    int compared = 0;
    for (std::int32_t x = -3 * kOneQ16; x <= 3 * kOneQ16; x += 12347) {
        for (std::int32_t y = -2 * kOneQ16; y <= 2 * kOneQ16; y += 23459) {
            for (std::int32_t z = -kOneQ16; z <= 2 * kOneQ16; z += 7919) {
                const Vec3q16 p{x, y, z};
                const ScreenVertex expected = project(view, p),
                                   actual = project_view_point(view, to_view_space(view, p));
                ASSERT_EQ(actual.drawable, expected.drawable);
                if (!expected.drawable) continue;
                ++compared;
                ASSERT_EQ(actual.x_q8, expected.x_q8);
                ASSERT_EQ(actual.y_q8, expected.y_q8);
                ASSERT_EQ(actual.depth_q30, expected.depth_q30);
            }
        }
    }
    EXPECT_GT(compared, 1000);
}

TEST(ProjectViewPoint, ClippedFaceKeepsItsWindingOnTheScreen) {
    // A face counter-clockwise as seen from the eye (x right, y up in view space), a corner behind
    // the eye: its clipped part runs counter-clockwise on the screen too (positive signed area).
    const View view = test_view();
    const ClippedPolygon p = clip_to_near(corner(-kOneQ16, -kOneQ16 / 2, kOneQ16),
                                          corner(kOneQ16, -kOneQ16 / 2, kOneQ16), corner(0, kOneQ16, -kOneQ16),
                                          view.near_q16, 1);
    ASSERT_EQ(p.count, 4);
    RasterVertex v[4];
    for (int k = 0; k < 4; ++k) {
        const ScreenVertex s = project_view_point(view, p.corners[k].position);
        ASSERT_TRUE(s.drawable);
        v[k] = {s.x_q8, s.y_q8, s.depth_q30, 0};
    }
    EXPECT_GT(signed_area2(v[0], v[1], v[2]), 0);
    EXPECT_GT(signed_area2(v[0], v[2], v[3]), 0);
    EXPECT_EQ(project_view_point(view, p.corners[2].position).depth_q30, 0);  // on the near plane: depth 0
}

}  // namespace
}  // namespace fxr
