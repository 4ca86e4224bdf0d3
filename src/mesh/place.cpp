#include "mesh/place.hpp"

#include <fxr/config.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

FXR_BEGIN_NAMESPACE
using namespace detail;  // the core's own helpers (fxr/detail/, src/*.hpp)

Status place_in_work_space(std::span<const Vec3q32> raw, std::span<Vec3q16> placed) {
    if (raw.empty()) return Status::no_vertices;
    if (placed.size() < raw.size()) return Status::storage_too_small;
    const Box<std::int64_t, kQ32> box = bounding_box_of(raw);
    // |raw| < 2^62 (kMaxRawQ32), so sizes and offsets from the centre stay below 2^63.
    const Vec3q32 size = box.max - box.min;
    std::int64_t extent = size.x;
    if (size.y > extent) extent = size.y;
    if (size.z > extent) extent = size.z;
    if (extent == 0) return Status::zero_extent;
    // placed = (v - centre) * 2 / extent = (2v - min - max) / extent, in Q16.16, with the doubled
    // offset (v - min) + (v - max) in [-extent, extent] exact: no rounding of the centre. Both
    // operands are first shifted so that extent < 2^31; the numerator then stays below 2^47.
    // Relative precision: 2^-30 of the extent.
    const int shift =
        bit_length(static_cast<std::uint64_t>(extent)) > 31 ? bit_length(static_cast<std::uint64_t>(extent)) - 31 : 0;
    const std::int64_t extent_s = shift_round(extent, shift);
    const auto to_unit = [&](std::int64_t v, std::int64_t lo, std::int64_t hi) {
        const std::int64_t offset2 = (v - lo) + (v - hi);
        return static_cast<std::int32_t>(div_round(shift_round(offset2, shift) * kOneQ16, extent_s));
    };
    for (std::size_t i = 0; i < raw.size(); ++i) {
        const Vec3q32& v = raw[i];
        placed[i] = {to_unit(v.x, box.min.x, box.max.x), to_unit(v.y, box.min.y, box.max.y),
                     to_unit(v.z, box.min.z, box.max.z)};
    }
    return Status::ok;
}

namespace {

// One vector turned: the rotation that takes `up` to +y (body.hpp lists each).
template <typename T, int F>
Vec3<T, F> turned(UpAxis up, const Vec3<T, F>& v) {
    const auto neg = [](T c) { return static_cast<T>(-c); };
    switch (up) {
    case UpAxis::z: return {v.x, v.z, neg(v.y)};
    case UpAxis::x: return {neg(v.y), v.x, v.z};
    case UpAxis::minus_y: return {v.x, neg(v.y), neg(v.z)};
    case UpAxis::minus_z: return {v.x, neg(v.z), v.y};
    case UpAxis::minus_x: return {v.y, neg(v.x), v.z};
    case UpAxis::y: break;
    }
    return v;
}

}  // namespace

void turn_up_to_y(UpAxis up, std::span<Vec3q32> raw, std::span<Vec3q14> normals) {
    if (up == UpAxis::y) return;
    for (Vec3q32& p : raw) p = turned(up, p);
    for (Vec3q14& n : normals) n = turned(up, n);
}

FXR_END_NAMESPACE
