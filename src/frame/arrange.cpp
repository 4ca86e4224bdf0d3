#include "frame/arrange.hpp"

#include <fxr/config.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

FXR_BEGIN_NAMESPACE
namespace {

bool in_scene(std::int64_t v) { return v >= -kMaxSceneQ16 && v <= kMaxSceneQ16; }

} // namespace

Status arrange_positions(std::span<const Vec3q16> placed, const Placement& placement, std::span<Vec3q16> arranged) {
    const std::int32_t s = placement.scale.raw;
    const Vec3q16& t = placement.offset;
    if (s <= 0 || s > kMaxSceneQ16 || !in_scene(t.x) || !in_scene(t.y) || !in_scene(t.z)) return Status::out_of_range;
    if (arranged.size() < placed.size()) return Status::storage_too_small;
    // p' = s p + t (end of 6.2): Q16.16 x Q16.16 = Q32.32, back to Q16.16 by a rounded shift.
    const auto coordinate = [s](std::int32_t p, std::int32_t offset) {
        return shift_round(std::int64_t{s} * p, kQ16) + offset;
    };
    for (std::size_t i = 0; i < placed.size(); ++i) {
        const Vec3q16& p = placed[i];
        const std::int64_t x = coordinate(p.x, t.x), y = coordinate(p.y, t.y), z = coordinate(p.z, t.z);
        if (!in_scene(x) || !in_scene(y) || !in_scene(z)) return Status::out_of_range;
        arranged[i] = {static_cast<std::int32_t>(x), static_cast<std::int32_t>(y), static_cast<std::int32_t>(z)};
    }
    return Status::ok;
}

Status arrange_body(const Body& placed, const Placement& placement, std::span<Vec3q16> positions, Body& arranged) {
    const Status status = arrange_positions(placed.positions, placement, positions);
    if (status != Status::ok) return status;
    arranged = placed;
    arranged.positions = positions.first(placed.positions.size());
    return Status::ok;
}

FXR_END_NAMESPACE
