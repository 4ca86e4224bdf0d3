// The view transform and projection (exercise 5), against values worked out by hand and against
// gluLookAt + gluPerspective evaluated in double.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <random>
#include <vector>

#include <fxr/detail/view.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

namespace fxr {
namespace {
using namespace fxr::detail;  // the core's internals under test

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
    const Camera camera{q16(eye[0], eye[1], eye[2]), q16(target[0], target[1], target[2]), q16(up[0], up[1], up[2]),
                        Projection::field_of_view(Q16{60 << 16})};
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
        const Vec3q16 p{static_cast<std::int32_t>(next() % 131072) - 65536,
                        static_cast<std::int32_t>(next() % 131072) - 65536,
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

TEST(Camera, OrthographicMapsViewSpaceLinearlyWhateverTheDepth) {
    // half 1.5 on 240 px: 80 px a unit; the eye on +z, the origin at the centre.
    const View view = make({q16(0, 0, 3), q16(0, 0, 0), q16(0, 1, 0), Projection::orthographic(1.5_q16)});
    EXPECT_TRUE(view.orthographic);
    for (const double z : {0.0, 0.9, -0.9}) {
        const ScreenVertex s = project(view, q16(0.5, -0.25, z));
        ASSERT_TRUE(s.drawable);
        EXPECT_EQ(s.x_q8, 120 * kSub + 40 * kSub) << z;  // x f, whatever the depth
        EXPECT_EQ(s.y_q8, 120 * kSub + 20 * kSub) << z;  // y down
    }
    // The depth is linear in z between near and far: equal steps of z, equal steps of depth.
    const std::int32_t d0 = project(view, q16(0, 0, 0.5)).depth_q30, d1 = project(view, q16(0, 0, 0)).depth_q30,
                       d2 = project(view, q16(0, 0, -0.5)).depth_q30;
    EXPECT_NEAR(d1 - d0, d2 - d1, 2);
    EXPECT_LT(d0, d1);
    // Fitted: the sphere's radius and an eighth on the shorter side's half.
    View fitted{};
    ASSERT_EQ(make_view({q16(0, 0, 3), {}, q16(0, 1, 0), Projection::orthographic()}, {320, 240},
                        {{0, 0, 0}, 2 * kOneQ16}, fitted),
              Status::ok);
    EXPECT_NEAR(static_cast<double>(fitted.focal_q16) / kOneQ16, 120.0 / 2.25, 1e-3);
    // Behind the eye's plane: not drawable; beyond the guard band neither.
    EXPECT_FALSE(project(view, q16(0, 0, 3.5)).drawable);
    EXPECT_FALSE(project(view, q16(200, 0, 0)).drawable);
    // Out of range halves.
    View bad{};
    EXPECT_EQ(make_view({q16(0, 0, 3), {}, q16(0, 1, 0), Projection::orthographic(Q16{-1})}, {240, 240},
                        kWorkSpaceBounds, bad),
              Status::out_of_range);
    EXPECT_EQ(make_view({q16(0, 0, 3), {}, q16(0, 1, 0), Projection::orthographic(Q16{kMaxSceneQ16 + 1})}, {240, 240},
                        kWorkSpaceBounds, bad),
              Status::out_of_range);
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
    EXPECT_EQ(make_view({q16(0, 0, 3), q16(0, 0, 0), q16(0, 1, 0), Projection::field_of_view(Q16{180 << 16})},
                        {240, 240}, kWorkSpaceBounds, view),
              Status::out_of_range);
    EXPECT_EQ(make_view({q16(0, 0, 3), q16(0, 0, 0), q16(0, 1, 0)}, {0, 240}, kWorkSpaceBounds, view),
              Status::bad_frame_size);
    EXPECT_EQ(make_view({q16(0, 0, 3), q16(0, 0, 0), q16(0, 1, 0)}, {4097, 240}, kWorkSpaceBounds, view),
              Status::bad_frame_size);
    EXPECT_EQ(make_view({q16(0, 0, 3), q16(0, 0, 0), q16(0, 1, 0)}, {4096, 4096}, kWorkSpaceBounds, view), Status::ok);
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
            for (const std::uint64_t n : {std::uint64_t{0}, std::uint64_t{d} - 1, std::uint64_t{d}, bound - 1,
                                          random() % bound, (random() % (std::uint64_t{1} << 31)) * d}) {
                ASSERT_EQ(small_quotient(n, s), n / d) << n << " / " << d;
            }
            for (const std::uint64_t a : {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{d} - 1, std::uint64_t{d},
                                          random() % (std::uint64_t{d} + 1)}) {
                ASSERT_EQ(small_quotient(a << 30, s), (a << 30) / d) << a << " 2^30 / " << d;
            }
        }
    }
}

// The reciprocal's seed without a division instruction (Armv6-M) is the quotient, for every m.
TEST(SmallQuotientDivisor, AllOnesQuotientInWordsIsExactForEveryDivisor) {
    for (std::uint32_t m = (1u << 15) + 1; m <= (1u << 16); ++m)
        ASSERT_EQ(all_ones_quotient_words(m), 0xFFFFFFFFu / m) << m;
}

// The estimated reciprocal is floor((2^63 - 1) / d) or at most 3 below, over the whole range of d
// (its ends, the ends of each step of d's top 16 bits, and random); with it small_quotient is still
// the exact floor, for every bit length of d up to 28 and numerators up to 2^31 d.
TEST(SmallQuotientDivisor, EstimatedReciprocalGivesTheExactFloorToo) {
    std::mt19937_64 random(32);
    std::uint64_t worst = 0;
    for (int trial = 0; trial < 100000; ++trial) {
        const std::uint64_t step = (std::uint64_t{1} << 15) + random() % (std::uint64_t{1} << 15);
        const std::uint64_t choices[] = {std::uint64_t{1} << 31, 0xFFFFFFFF, step << 16, (step << 16) + 0xFFFF,
                                         (std::uint64_t{1} << 31) + random() % (std::uint64_t{1} << 31)};
        const auto d = static_cast<std::uint32_t>(choices[trial % 5]);
        const std::uint64_t exact = ((std::uint64_t{1} << 63) - 1) / d;
        const std::uint32_t estimate = reciprocal_digits_estimate(d);
        ASSERT_LE(estimate, exact) << d;
        ASSERT_GE(std::uint64_t{estimate} + 3, exact) << d;
        worst = std::max(worst, exact - estimate);
    }
    EXPECT_GE(worst, 1u);  // the estimate is not the exact value throughout (else the test tests less)
    for (int bits = 2; bits <= 28; ++bits) {
        for (int trial = 0; trial < 200; ++trial) {
            const std::uint64_t low = std::uint64_t{1} << (bits - 1);
            const auto d = static_cast<std::uint32_t>(trial == 0   ? low
                                                      : trial == 1 ? 2 * low - 1
                                                                   : low + random() % low);
            const SmallQuotientDivisor s = make_small_quotient_divisor_estimate(d);
            const std::uint64_t bound = (std::uint64_t{1} << 31) * d;  // n < bound
            for (const std::uint64_t n :
                 {std::uint64_t{0}, std::uint64_t{d} - 1, std::uint64_t{d}, bound - 1, bound - d, random() % bound,
                  (random() % (std::uint64_t{1} << 31)) * d, (random() % (std::uint64_t{1} << 31)) * d - 1}) {
                ASSERT_EQ(small_quotient(n, s), n / d) << n << " / " << d;
            }
        }
    }
}

// project_view_point against its definition in exact integer arithmetic (64-bit divisions): a
// point nearer than kNearMinQ16, or with |x| f or |y| f above z kGuardPx 2^16, is not drawable;
// x' = floor((|x| f + 128 z) / (256 z)) with x's sign, y' alike, and the depth
// floor(floor((z' - n) 2^30 / (f - n)) f / z') with z' = z clamped to [n, f]. Views of every focal
// length the view allows (below and above 2^32, which take different paths), depth ranges from
// the narrowest to 2^28; view points random over the whole range and at the edges: the near
// plane, the guard band's bound, the depth range's ends.
ScreenVertex exact_projection(const View& view, const Vec3q16& v) {
    if (v.z < kNearMinQ16) return {0, 0, 0, false};
    const auto z = static_cast<std::uint64_t>(v.z), focal = static_cast<std::uint64_t>(view.focal_q16);
    const std::uint64_t bound = z << 29;                                                // z kGuardPx 2^16
    const auto within = [&](std::uint64_t m) { return m == 0 || focal <= bound / m; };  // m f <= bound
    const std::uint64_t x_magnitude = abs_u32(v.x), y_magnitude = abs_u32(v.y);
    if (!within(x_magnitude) || !within(y_magnitude)) return {0, 0, 0, false};
    const auto screen = [&](std::uint64_t m, std::int32_t c) {
        const auto q = static_cast<std::int32_t>((m * focal + 128 * z) / (256 * z));
        return c < 0 ? -q : q;
    };
    const std::int64_t clamped = v.z < view.near_q16 ? view.near_q16 : (v.z > view.far_q16 ? view.far_q16 : v.z);
    const auto along_q30 =
        static_cast<std::uint64_t>(((clamped - view.near_q16) << 30) / (view.far_q16 - view.near_q16));
    const auto depth = static_cast<std::int32_t>(along_q30 * static_cast<std::uint64_t>(view.far_q16) /
                                                 static_cast<std::uint64_t>(clamped));
    return {view.centre_x_q8 + screen(x_magnitude, v.x), view.centre_y_q8 - screen(y_magnitude, v.y), depth, true};
}

TEST(Camera, ProjectionIsTheExactFloorOfItsDefinition) {
    std::mt19937_64 random(57);
    const auto in = [&](std::int64_t lo, std::int64_t hi) {  // uniform in [lo, hi]
        return lo + static_cast<std::int64_t>(random() % static_cast<std::uint64_t>(hi - lo + 1));
    };
    const auto log_uniform = [&](std::int64_t lo, std::int64_t hi) {  // every bit length alike
        const int bits = static_cast<int>(
            in(bit_length(static_cast<std::uint64_t>(lo)), bit_length(static_cast<std::uint64_t>(hi))));
        const std::int64_t top = std::int64_t{1} << (bits - 1);
        return std::clamp(in(top, 2 * top - 1), lo, hi);
    };
    constexpr std::int64_t kMaxFocal = ((std::int64_t{1} << 31) - 1) << kQ16;  // make_view's narrowest
    std::vector<View> views;
    for (const Camera& camera :
         {Camera{q16(0, 0, 3), q16(0, 0, 0), q16(0, 1, 0)},
          Camera{q16(1.25, -0.75, 2.5), q16(0.1, 0.2, -0.3), q16(0.2, 1, 0.1),
                 Projection::field_of_view(Q16{kMinFovQ16})},
          Camera{q16(0, 0, 3), q16(0, 0, 0), q16(0, 1, 0), Projection::field_of_view(Q16{179 << 16})}}) {
        views.push_back(make(camera));
    }
    for (int i = 0; i < 40; ++i) {  // the same view with other focal lengths and depth ranges
        View view = views[0];
        view.focal_q16 = i < 4 ? std::array<std::int64_t, 4>{1, 0xFFFFFFFF, std::int64_t{1} << 32,
                                                             kMaxFocal}[static_cast<std::size_t>(i)]
                               : log_uniform(1, kMaxFocal);
        view.near_q16 = static_cast<std::int32_t>(log_uniform(kNearMinQ16, std::int64_t{1} << 27));
        view.far_q16 = static_cast<std::int32_t>(in(view.near_q16 + kNearMinQ16, std::int64_t{1} << 28));
        view.depth_span = make_small_quotient_divisor(static_cast<std::uint32_t>(view.far_q16 - view.near_q16));
        views.push_back(view);
    }
    int drawable = 0, checked = 0;
    for (const View& view : views) {
        const auto focal = static_cast<std::uint64_t>(view.focal_q16);
        for (int trial = 0; trial < 1500; ++trial) {
            std::int32_t z = 0;
            switch (trial % 6) {
            case 0: z = static_cast<std::int32_t>(in(kNearMinQ16 - 2, kNearMinQ16 + 2)); break;
            case 1: z = static_cast<std::int32_t>(in(view.near_q16 - 1, view.near_q16 + 1)); break;
            case 2: z = static_cast<std::int32_t>(in(view.far_q16 - 1, view.far_q16 + 1)); break;
            default: z = static_cast<std::int32_t>(log_uniform(1, (std::int64_t{1} << 28) - 1)); break;
            }
            z = std::max(z, 1);
            // The guard band's largest |c|, floor(z 2^29 / f) (beyond int32 for a short focal length).
            const std::int64_t edge = std::min<std::int64_t>(
                static_cast<std::int64_t>((static_cast<std::uint64_t>(z) << 29) / focal), INT32_MAX);
            const auto coordinate = [&] {
                std::int64_t c = 0;
                switch (random() % 4) {
                case 0: c = edge + in(-1, 1); break;
                case 1: c = log_uniform(1, std::max<std::int64_t>(edge, 1)); break;
                case 2: c = in(INT32_MIN, INT32_MAX); break;
                default: c = in(-2, 2); break;
                }
                c = std::clamp<std::int64_t>(c, INT32_MIN + 1, INT32_MAX);
                return static_cast<std::int32_t>(random() % 2 ? c : -c);
            };
            const Vec3q16 v{coordinate(), coordinate(), z};
            const ScreenVertex got = project_view_point(view, v), want = exact_projection(view, v);
            ASSERT_EQ(got.drawable, want.drawable) << v.x << " " << v.y << " " << v.z << " f " << view.focal_q16;
            ASSERT_EQ(got.x_q8, want.x_q8) << v.x << " " << v.y << " " << v.z << " f " << view.focal_q16;
            ASSERT_EQ(got.y_q8, want.y_q8) << v.x << " " << v.y << " " << v.z << " f " << view.focal_q16;
            ASSERT_EQ(got.depth_q30, want.depth_q30) << v.x << " " << v.y << " " << v.z << " f " << view.focal_q16;
            drawable += want.drawable ? 1 : 0;
            ++checked;
        }
    }
    // Both outcomes well represented.
    EXPECT_GT(drawable, checked / 4);
    EXPECT_LT(drawable, checked * 3 / 4);
}

// The view coordinate in 32-bit words (what the M0+ runs) is the 64-bit form's value, for axes of
// every direction and length up to 2^31 and offsets up to 2^27 (random, at the ends of both
// ranges, and on the rounding ties), positive and negative.
TEST(Camera, ViewCoordinateInWordsIsTheRoundedDotProduct) {
    std::mt19937_64 random(58);
    const auto pick = [&](std::int64_t limit, std::initializer_list<std::int64_t> edges) {
        const auto count = static_cast<std::uint64_t>(edges.size());
        const std::uint64_t choice = random() % (count + 2);
        if (choice < count) return static_cast<std::int32_t>(edges.begin()[choice]);
        const std::int64_t bound = choice == count ? limit : std::min(limit, std::int64_t{1} << (random() % 32));
        return static_cast<std::int32_t>(
            static_cast<std::int64_t>(random() % static_cast<std::uint64_t>(2 * bound + 1)) - bound);
    };
    constexpr std::int64_t kAxis = INT32_MAX, kOffset = std::int64_t{1} << 27;
    for (int trial = 0; trial < 200000; ++trial) {
        const auto axis_component = [&] {
            return pick(kAxis, {INT32_MIN, INT32_MAX, 1 << 30, -(1 << 30), 0, 0xFFFF, -0x10000});
        };
        const auto offset_component = [&] { return pick(kOffset, {1 << 27, -(1 << 27), 0, 0x3FFF, -0x4000, 1}); };
        const Vec3q30 axis{axis_component(), axis_component(), axis_component()};
        Vec3q16 d{offset_component(), offset_component(), offset_component()};
        if (trial % 8 == 0) {  // a tie: axis = (2^k, 0, 0), d.x an odd multiple of 2^(29 - k)
            const int k = 2 + static_cast<int>(random() % 28);  // the odd factor below 2^(k-2): |d.x| <= 2^27
            const Vec3q30 tie_axis{std::int32_t{1} << k, 0, 0};
            d.x = static_cast<std::int32_t>((2 * (random() % (std::uint64_t{1} << (k < 3 ? 0 : k - 3))) + 1)
                                            << (29 - k)) *
                  (random() % 2 ? 1 : -1);
            ASSERT_EQ(view_coordinate_words(tie_axis, d), shift_round_bounded(dot64(tie_axis, d), kQ30))
                << k << " " << d.x;
        }
        ASSERT_EQ(view_coordinate_words(axis, d), shift_round_bounded(dot64(axis, d), kQ30))
            << axis.x << " " << axis.y << " " << axis.z << " . " << d.x << " " << d.y << " " << d.z;
    }
}

}  // namespace
}  // namespace fxr
