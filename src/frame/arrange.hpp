// Arranging bodies into a scene (end of lab 6.2; scenes.hpp's arrange_body): a body already placed
// in the work space [-1,1] is scaled uniformly and moved, p' = s p + t.
#pragma once

#include <span>

#include <fxr/config.hpp>
#include <fxr/scenes.hpp>
#include <fxr/status.hpp>
#include <fxr/vec.hpp>

FXR_BEGIN_NAMESPACE

// arranged[i] = s * placed[i] + t, the product rounded to Q16.16 (half away from zero) before t is
// added. |s p| < 2^57 in int64 for any Q16.16 p. Errors: out_of_range (s <= 0 or s or t beyond
// kMaxSceneQ16, or a coordinate of the result beyond kMaxSceneQ16: the scene's format range),
// storage_too_small (arranged shorter than placed).
Status arrange_positions(std::span<const Vec3q16> placed, const Placement& placement, std::span<Vec3q16> arranged);

FXR_END_NAMESPACE
