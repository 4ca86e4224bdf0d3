// The accuracy bounds of the integer core against the float reference, named once: every test that
// compares a frame with the reference (fxr compare's CompareSummary) holds it to these. Their
// figures across the shipped bodies are docs/accuracy.md's.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include <fxr/scene.hpp>

namespace fxr::test {

inline constexpr double kMaxCoverageMismatch = 0.001;  // of the covered pixels: covered by one renderer only
inline constexpr double kMinShadingWithinOne = 0.999;  // of the pixels of the same face: within one level
inline constexpr double kMaxFaceMismatch = 0.015;      // of the covered pixels: another face shows
inline constexpr double kMinWithinRgb565 = 0.998;      // of all pixels: each RGB565 field equal or one step off

// A comparison's per-pixel figures (a CompareSummary, or the LevelMetrics of one frame: the same
// names) within the bounds, of `covered` pixels: coverage, the shading of the pixels that show the
// same face, and the pixels that show another face; in wire the coverage alone, a pixel off allowed.
template <typename Figures>
void expect_within_pixel_bounds(const Figures& f, ShadeMode mode, double covered, const std::string& what) {
    if (mode == ShadeMode::wire) {
        // A line one pixel over (an end point on the other side of a pixel border) is no error of
        // the line. Further off are only the lines of faces seen edge-on, which the two cull
        // decisions may take either way (snowden: 1 pixel).
        EXPECT_LE(static_cast<double>(f.coverage_mismatch_1px), 0.001 * covered) << what;
        return;
    }
    EXPECT_LE(static_cast<double>(f.coverage_mismatch), kMaxCoverageMismatch * covered) << what;
    EXPECT_LE(f.max_abs_err_shading, 3) << what;
    EXPECT_GE(f.within_1_shading, kMinShadingWithinOne) << what;
    EXPECT_LE(static_cast<double>(f.face_mismatch), kMaxFaceMismatch * covered) << what;
}

}  // namespace fxr::test
