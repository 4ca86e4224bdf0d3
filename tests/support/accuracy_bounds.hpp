// The accuracy bounds of the integer core against the float reference, named once: every test that
// compares a frame with the reference (fxr compare's CompareSummary) holds it to these. Their
// figures across the shipped bodies are docs/accuracy.md's.
#pragma once

namespace fxr::test {

inline constexpr double kMaxCoverageMismatch = 0.001;  // of the covered pixels: covered by one renderer only
inline constexpr double kMinShadingWithinOne = 0.999;  // of the pixels of the same face: within one level
inline constexpr double kMaxFaceMismatch = 0.015;      // of the covered pixels: another face shows
inline constexpr double kMinWithinRgb565 = 0.998;      // of all pixels: each RGB565 field equal or one step off

}  // namespace fxr::test
