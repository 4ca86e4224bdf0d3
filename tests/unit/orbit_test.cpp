// orbited(): the eye's orbit about the vertical axis through the view point.
#include <gtest/gtest.h>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include <fxr/scene.hpp>

namespace fxr {
namespace {

TEST(Orbit, QuarterTurnsAboutTheTarget) {
    const Camera camera{{kOneQ16, 2 * kOneQ16, 4 * kOneQ16}, {kOneQ16, 0, kOneQ16}, {0, kOneQ16, 0}};
    // Offset from the target (0, 2, 3): a quarter turn takes +z to +x.
    EXPECT_EQ(orbited(camera, Q16{90 << 16}).eye, (Vec3q16{4 * kOneQ16, 2 * kOneQ16, kOneQ16}));
    EXPECT_EQ(orbited(camera, Q16{180 << 16}).eye, (Vec3q16{kOneQ16, 2 * kOneQ16, -2 * kOneQ16}));
    EXPECT_EQ(orbited(camera, Q16{0}).eye, camera.eye);
    EXPECT_EQ(orbited(camera, Q16{360 << 16}).eye, camera.eye);
}

TEST(Orbit, KeepsTheDistanceWithinRounding) {
    const Camera camera{{kOneQ16, kOneQ16, 3 * kOneQ16}, {0, 0, 0}, {0, kOneQ16, 0}};
    const std::int64_t r2 = std::int64_t{10} * kOneQ16 * kOneQ16;  // 1 + 9 in the xz plane
    for (int deg = 0; deg < 360; deg += 7) {
        const Vec3q16 e = orbited(camera, Q16{deg << 16}).eye;
        const std::int64_t d2 = std::int64_t{e.x} * e.x + std::int64_t{e.z} * e.z;
        EXPECT_LE(d2 > r2 ? d2 - r2 : r2 - d2, 8 * 3 * kOneQ16) << deg;  // |r| within a few raw units
        EXPECT_EQ(e.y, kOneQ16);
    }
}

}  // namespace
}  // namespace fxr
