// The signed volume of a part, exactly in integers (winding.hpp says why and where it is used):
// the part's raw Q32.32 corners taken relative to the centre of its bounding box and rounded to at
// most kVolumeBits significant bits, so that det(a, b, c) = a . (b x c) stays below 2^60, summed in
// 128 bits of two 64-bit words (no __int128: the 32-bit cores have none).
#pragma once

#include <algorithm>
#include <cstdint>

#include <fxr/body.hpp>
#include <fxr/config.hpp>
#include <fxr/fixed.hpp>
#include <fxr/vec.hpp>
#include <fxr/detail/arithmetic.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {

// Significant bits kept of a part's corners: |q| <= 2^19 after centring, so a cross product
// component stays below 2^39 and det(a, b, c) below 3 * 2^58 < 2^60.
inline constexpr int kVolumeBits = 20;

// A 128-bit two's-complement sum of 64-bit terms: hi * 2^64 + lo. Below 2^64 terms of 2^60 never
// overflow it.
struct Volume128 {
    std::int64_t hi = 0;
    std::uint64_t lo = 0;

    void add(std::int64_t term) {
        const std::uint64_t before = lo;
        lo = before + static_cast<std::uint64_t>(term);
        hi += (lo < before ? 1 : 0) + (term < 0 ? -1 : 0);
    }
    void add(const Volume128& other) {
        const std::uint64_t before = lo;
        lo = before + other.lo;
        hi += other.hi + (lo < before ? 1 : 0);
    }
    Volume128 negated() const {
        Volume128 n{~hi, ~lo};
        n.add(std::int64_t{1});
        return n;
    }
    VolumeSign sign() const {
        if (hi < 0) return VolumeSign::negative;
        return hi == 0 && lo == 0 ? VolumeSign::zero : VolumeSign::positive;
    }
};

// Where a part's corners are quantised: (raw - centre) >> shift, rounded.
struct PartFrame {
    Vec3q32 centre;
    int shift;
};

// The frame of the box [lo, hi] (each extent below 2^63).
inline PartFrame part_frame(const Vec3q32& lo, const Vec3q32& hi) {
    const Vec3q32 size = hi - lo;
    const std::uint64_t extent = std::max(
        {static_cast<std::uint64_t>(size.x), static_cast<std::uint64_t>(size.y), static_cast<std::uint64_t>(size.z)});
    return {{lo.x + size.x / 2, lo.y + size.y / 2, lo.z + size.z / 2}, std::max(0, bit_length(extent) - kVolumeBits)};
}

// |result| <= 2^19: extent < 2^(20 + shift) puts every corner within 2^(19 + shift) of the centre.
inline Vec3<std::int32_t> quantise(const Vec3q32& v, const PartFrame& frame) {
    const Vec3q32 d = v - frame.centre;
    return {static_cast<std::int32_t>(shift_round(d.x, frame.shift)),
            static_cast<std::int32_t>(shift_round(d.y, frame.shift)),
            static_cast<std::int32_t>(shift_round(d.z, frame.shift))};
}

// det(a, b, c) = a . (b x c): six times the signed volume of the tetrahedron (0, a, b, c).
inline std::int64_t det3(const Vec3<std::int32_t>& a, const Vec3<std::int32_t>& b, const Vec3<std::int32_t>& c) {
    return dot64(a, cross64(b, c));
}

}  // namespace detail
FXR_END_NAMESPACE
