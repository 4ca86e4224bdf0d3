// Arranging bodies into a scene (end of lab 6.2): a body already placed in the work space [-1,1] is
// scaled uniformly and moved, p' = s p + t, so that several bodies share one scene.
#pragma once

#include <cstdint>
#include <span>

#include "body.hpp"
#include "fixed.hpp"
#include "status.hpp"
#include "vec.hpp"

namespace fxr {

// Scale s (Q16.16, 0 < s <= 1024) and offset t (Q16.16, each component within +-1024 units).
struct Placement {
    std::int32_t scale_q16;
    Vec3q16 offset;
};
inline constexpr Placement kUnitPlacement{kOneQ16, {0, 0, 0}};

// arranged[i] = s * placed[i] + t, the product rounded to Q16.16 (half away from zero) before t is
// added. |s p| < 2^57 in int64 for any Q16.16 p. Errors: out_of_range (s <= 0 or s or t beyond
// kMaxSceneQ16, or a coordinate of the result beyond kMaxSceneQ16: the scene's format range),
// storage_too_small (arranged shorter than placed).
Status arrange_positions(std::span<const Vec3q16> placed, const Placement& placement, std::span<Vec3q16> arranged);

// The body moved into the scene: `positions` (the caller's storage, one per vertex) gets the arranged
// positions; triangles, face and vertex normals are the placed body's own, since a uniform scale by
// s > 0 and a translation leave every unit normal (4.9, 6.4) as it is.
Status arrange_body(const Body& placed, const Placement& placement, std::span<Vec3q16> positions, Body& arranged);

} // namespace fxr
