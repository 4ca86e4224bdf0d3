// The view transform and projection (exercise 5), against values worked out by hand and against
// gluLookAt + gluPerspective evaluated in double.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <fxr/detail/view.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

namespace fxr {
namespace {

constexpr Vec3q16 q16(double x, double y, double z) {
    return {static_cast<std::int32_t>(x * 65536), static_cast<std::int32_t>(y * 65536),
            static_cast<std::int32_t>(z * 65536)};
}

constexpr int kSub = 1 << kSubpixelBits;  // screen units per pixel

View make(const Camera& camera, Viewport viewport = {240, 240}) {
    View view{};
    EXPECT_EQ(make_view(camera, viewport, kWorkSpaceBounds, view), Status::ok);
    return view;
}

TEST(Camera, BasisLookingDownMinusZ) {
    // Eye on +z looking at the origin, up +y: right = f x up = (0,0,-1) x (0,1,0) = (1,0,0).
    const View view = make({q16(0, 0, 3), q16(0, 0, 0), q16(0, 1, 0)});
    EXPECT_EQ(view.forward, (Vec3q30{0, 0, -kOneQ30}));
    EXPECT_EQ(view.right, (Vec3q30{kOneQ30, 0, 0}));
    EXPECT_EQ(view.up, (Vec3q30{0, kOneQ30, 0}));
    EXPECT_EQ(to_view_space(view, q16(1, 0.5, 0)), q16(1, 0.5, 3));
}

TEST(Camera, UpNeedNotBePerpendicular) {
    // Up (0,1,1) is tilted towards the eye; only its part perpendicular to the view direction counts.
    const View view = make({q16(0, 0, 3), q16(0, 0, 0), q16(0, 1, 1)});
    EXPECT_EQ(view.up, (Vec3q30{0, kOneQ30, 0}));
}

TEST(Camera, LabProjectionMapsPlaneSquareOntoViewport) {
    // H = |O - G| = 3; the plane square [-1.5,1.5]^2 spans the 240 pixels, so 80 px per unit on the
    // plane; a point at view (x, y, z) lands at 120 + 80 * x * H / z.
    const View view = make({q16(0, 0, 3), q16(0, 0, 0), q16(0, 1, 0), Projection::lab()});
    const ScreenVertex on_plane = project(view, q16(1.5, 0, 0));  // x*H/z = 1.5 -> right edge
    EXPECT_TRUE(on_plane.drawable);
    EXPECT_EQ(on_plane.x_q8, 240 * kSub);
    EXPECT_EQ(on_plane.y_q8, 120 * kSub);
    const ScreenVertex nearer = project(view, q16(0, 1, 1));  // z = 2: y*H/z = 1.5 -> top edge
    EXPECT_EQ(nearer.x_q8, 120 * kSub);
    EXPECT_EQ(nearer.y_q8, 0);
}

TEST(Camera, FittedLabProjectionShowsTheSphereFromAnyDistance) {
    // The unit sphere about the origin seen from distance d within sin a = 1/d: its outline at
    // f tan a = f / sqrt(d^2 - 1) from the centre, 8/9 of the 120 px half side (f rounded to Q16.16
    // from the integer square root: within 2^-8 px of it).
    const Bounds unit{{0, 0, 0}, kOneQ16};
    for (const double d : {3.0, 30.0, 300.0}) {
        View view{};
        ASSERT_EQ(make_view({q16(0, 0, d), q16(0, 0, 0), q16(0, 1, 0)}, {320, 240}, unit, view), Status::ok);
        EXPECT_NEAR(static_cast<double>(view.focal_q16) / 65536 / std::sqrt(d * d - 1), 120 * 8 / 9.0, 1.0 / 256) << d;
    }
    // An eye inside the sphere: 120 degrees across the shorter side.
    View inside{};
    ASSERT_EQ(make_view({q16(0, 0, 0.5), q16(0, 0, 0), q16(0, 1, 0)}, {320, 240}, unit, inside), Status::ok);
    EXPECT_NEAR(static_cast<double>(inside.focal_q16) / 65536 * std::sqrt(3.0), 120, 0.01);
    // A fixed window of half 0 or below is refused; lab() is the fixed [-1.5, 1.5]^2.
    View refused{};
    EXPECT_EQ(make_view({q16(0, 0, 3), {}, q16(0, 1, 0), Projection::lab_window(Q16{-1})}, {240, 240}, unit, refused),
              Status::out_of_range);
    EXPECT_EQ(Projection::lab(), Projection::lab_window(1.5_q16));
}

TEST(Camera, LabProjectionUsesShorterSide) {
    // 320x240: 240 / 3 = 80 px per plane unit both ways, centre (160, 120).
    const View view = make({q16(0, 0, 3), q16(0, 0, 0), q16(0, 1, 0), Projection::lab()}, {320, 240});
    const ScreenVertex p = project(view, q16(1.5, -1.5, 0));
    EXPECT_EQ(p.x_q8, (160 + 120) * kSub);
    EXPECT_EQ(p.y_q8, 240 * kSub);
}

TEST(Camera, FieldOfViewNinetyDegrees) {
    // cot(45 deg) = 1: y/z = 1 reaches the top edge, 120 px above the centre.
    const View view = make({q16(0, 0, 3), q16(0, 0, 0), q16(0, 1, 0), Projection::field_of_view(Q16{90 << 16})});
    const ScreenVertex p = project(view, q16(1, 1, 1));  // view (1, 1, 2): x/z = y/z = 0.5
    EXPECT_EQ(p.x_q8, (120 + 60) * kSub);
    EXPECT_EQ(p.y_q8, (120 - 60) * kSub);
}

TEST(Camera, DepthIsLinearInInverseZBetweenNearAndFar) {
    const View view = make({q16(0, 0, 3), q16(0, 0, 0), q16(0, 1, 0)});
    // The depth range is the work-space sphere's extent along z: 3 -+ r, r = sqrt(3) as Q16.16.
    const double r = kWorkSpaceBounds.radius_q16 / 65536.0;
    EXPECT_NEAR(r, std::sqrt(3.0), 1.0 / 65536);
    const double n = 3 - r, f = 3 + r;
    for (double z_world : {1.5, 1.0, 0.0, -1.0, -1.5}) {
        const double z = 3 - z_world;
        const double expected = (1 / n - 1 / z) / (1 / n - 1 / f) * (1 << 30);
        EXPECT_NEAR(project(view, q16(0, 0, z_world)).depth_q30, expected, 1 << 12) << z_world;
    }
}

// gluLookAt(eye, target, up) followed by gluPerspective(fov, w/h) and the viewport transform, in
// double, with y flipped to rows going down.
struct GluReference {
    double eye[3], s[3], u[3], f[3], focal;
    double cx, cy;

    GluReference(const double e[3], const double t[3], const double up[3], double fov_deg, int w, int h) {
        double len = 0;
        for (int i = 0; i < 3; ++i) {
            eye[i] = e[i];
            f[i] = t[i] - e[i];
            len += f[i] * f[i];
        }
        for (double& c : f) c /= std::sqrt(len);
        s[0] = f[1] * up[2] - f[2] * up[1];
        s[1] = f[2] * up[0] - f[0] * up[2];
        s[2] = f[0] * up[1] - f[1] * up[0];
        len = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
        for (double& c : s) c /= len;
        u[0] = s[1] * f[2] - s[2] * f[1];
        u[1] = s[2] * f[0] - s[0] * f[2];
        u[2] = s[0] * f[1] - s[1] * f[0];
        focal = 1 / std::tan(fov_deg * M_PI / 360) * h / 2;
        cx = w / 2.0;
        cy = h / 2.0;
    }
    void project(const double p[3], double& x, double& y) const {
        double vx = 0, vy = 0, vz = 0;
        for (int i = 0; i < 3; ++i) {
            vx += s[i] * (p[i] - eye[i]);
            vy += u[i] * (p[i] - eye[i]);
            vz += f[i] * (p[i] - eye[i]);
        }
        x = cx + focal * vx / vz;
        y = cy - focal * vy / vz;
    }
};

TEST(Camera, MatchesGluWithinOneSixtyFourthPixel) {
    const double eye[3] = {1.25, -0.75, 2.5}, target[3] = {0.1, 0.2, -0.3}, up[3] = {0.2, 1, 0.1};
    const Camera camera{q16(eye[0], eye[1], eye[2]), q16(target[0], target[1], target[2]), q16(up[0], up[1], up[2]), Projection::field_of_view(Q16{60 << 16})};
    // The test's inputs are the exact Q16.16 values, so both sides see the same scene.
    const auto exact = [](std::int32_t c) { return c / 65536.0; };
    const double e[3] = {exact(camera.eye.x), exact(camera.eye.y), exact(camera.eye.z)};
    const double t[3] = {exact(camera.target.x), exact(camera.target.y), exact(camera.target.z)};
    const double u[3] = {exact(camera.up.x), exact(camera.up.y), exact(camera.up.z)};
    const GluReference glu(e, t, u, 60, 320, 240);
    const View view = make(camera, {320, 240});
    std::uint32_t seed = 12345;
    const auto next = [&seed] { return (seed = seed * 1664525u + 1013904223u) >> 8; };
    for (int i = 0; i < 2000; ++i) {
        const Vec3q16 p{static_cast<std::int32_t>(next() % 131072) - 65536, static_cast<std::int32_t>(next() % 131072) - 65536,
                        static_cast<std::int32_t>(next() % 131072) - 65536};
        const double pd[3] = {exact(p.x), exact(p.y), exact(p.z)};
        double x = 0, y = 0;
        glu.project(pd, x, y);
        const ScreenVertex s = project(view, p);
        ASSERT_TRUE(s.drawable);
        EXPECT_NEAR(s.x_q8 / double{kSub}, x, 1.0 / 64) << i;
        EXPECT_NEAR(s.y_q8 / double{kSub}, y, 1.0 / 64) << i;
    }
}

TEST(Camera, PointsBehindOrAtTheEyeAreNotDrawable) {
    const View view = make({q16(0, 0, 3), q16(0, 0, 0), q16(0, 1, 0)});
    EXPECT_FALSE(project(view, q16(0, 0, 3)).drawable);
    EXPECT_FALSE(project(view, q16(0.5, 0.5, 4)).drawable);
    EXPECT_FALSE(project(view, q16(0, 0, 3.0 - 1.0 / 128)).drawable);  // nearer than 1/64
    EXPECT_TRUE(project(view, q16(0, 0, 3.0 - 1.0 / 32)).drawable);
}

TEST(Camera, PointsFarOutsideTheGuardBandAreNotDrawable) {
    const View view = make({q16(0, 0, 3), q16(0, 0, 0), q16(0, 1, 0)});
    // x/z = 1000 / (1/16): 1.3 million pixels off the centre.
    EXPECT_FALSE(project(view, q16(1000, 0, 3 - 1.0 / 16)).drawable);
    EXPECT_FALSE(project(view, q16(0, -1000, 3 - 1.0 / 16)).drawable);
}

TEST(Camera, RejectsBadCameras) {
    View view{};
    EXPECT_EQ(make_view({q16(1, 1, 1), q16(1, 1, 1), q16(0, 1, 0)}, {240, 240}, kWorkSpaceBounds, view),
              Status::bad_camera);
    EXPECT_EQ(make_view({q16(0, 3, 0), q16(0, 0, 0), q16(0, 1, 0)}, {240, 240}, kWorkSpaceBounds, view),
              Status::bad_camera);
    EXPECT_EQ(make_view({q16(1, 2, 3), q16(0, 0, 0), q16(1, 2, 3)}, {240, 240}, kWorkSpaceBounds, view),
              Status::bad_camera);
    EXPECT_EQ(make_view({q16(0, 0, 3), q16(0, 0, 0), q16(0, 0, 0)}, {240, 240}, kWorkSpaceBounds, view),
              Status::bad_camera);
    EXPECT_EQ(make_view({q16(0, 0, 1025), q16(0, 0, 0), q16(0, 1, 0)}, {240, 240}, kWorkSpaceBounds, view),
              Status::out_of_range);
    EXPECT_EQ(make_view({q16(0, 0, 3), q16(0, 0, 0), q16(0, 1, 0), Projection::field_of_view(Q16{180 << 16})}, {240, 240}, kWorkSpaceBounds, view),
              Status::out_of_range);
    EXPECT_EQ(make_view({q16(0, 0, 3), q16(0, 0, 0), q16(0, 1, 0)}, {0, 240}, kWorkSpaceBounds, view),
              Status::bad_frame_size);
    EXPECT_EQ(make_view({q16(0, 0, 3), q16(0, 0, 0), q16(0, 1, 0)}, {4097, 240}, kWorkSpaceBounds, view),
              Status::bad_frame_size);
    EXPECT_EQ(make_view({q16(0, 0, 3), q16(0, 0, 0), q16(0, 1, 0)}, {4096, 4096}, kWorkSpaceBounds, view),
              Status::ok);
}

// A vertex's three quotients by its depth z, and the depth's (z - n) 2^30 / (f - n), through one
// SmallQuotientDivisor each: the exact floor for every bit length of d (1 to 30) and numerators up
// to the bound 2^31 d, at its ends and between, and a 2^30 for a at the ends of [0, d] and between
// (run on the Arm cross builds too, where the reciprocal replaces a library call).
TEST(SmallQuotientDivisor, IsTheExactFloorOfTheDivision) {
    std::mt19937_64 random(31);
    for (int bits = 1; bits <= 30; ++bits) {
        for (int trial = 0; trial < 200; ++trial) {
            const std::uint64_t low = std::uint64_t{1} << (bits - 1);
            const auto d = static_cast<std::uint32_t>(low + random() % low);
            const SmallQuotientDivisor s = make_small_quotient_divisor(d);
            const std::uint64_t bound = (std::uint64_t{1} << 31) * d;  // n < bound
            for (const std::uint64_t n : {std::uint64_t{0}, std::uint64_t{d} - 1, std::uint64_t{d}, bound - 1, random() % bound,
                                          (random() % (std::uint64_t{1} << 31)) * d}) {
                ASSERT_EQ(small_quotient(n, s), n / d) << n << " / " << d;
            }
            for (const std::uint64_t a : {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{d} - 1, std::uint64_t{d}, random() % (std::uint64_t{d} + 1)}) {
                ASSERT_EQ(small_quotient(a << 30, s), (a << 30) / d) << a << " 2^30 / " << d;
            }
        }
    }
}

} // namespace
} // namespace fxr
