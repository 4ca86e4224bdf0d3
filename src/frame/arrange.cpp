#include "frame/arrange.hpp"

#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

#include "view/trig.hpp"

FXR_BEGIN_NAMESPACE
using namespace detail;  // the core's own helpers (fxr/detail/, src/*.hpp)
namespace {

bool in_scene(std::int64_t v) { return v >= -kMaxSceneQ16 && v <= kMaxSceneQ16; }

// The turn's rotation about +y (turned_xz: counter-clockwise seen from above for a > 0, as
// turned_body turns a body).
struct TurnY {
    SinCos sc;
    bool none;  // a whole number of turns: the identity, no rounding at all
};

TurnY turn_of(Q16 degrees) {
    constexpr std::int32_t kFullTurnQ16 = 360 << 16;
    const SinCos sc = sin_cos_deg(degrees.raw);
    return {sc, degrees.raw % kFullTurnQ16 == 0};
}

// A Q16.16 position (any: |p| < 2^31 raw) times Q2.30: each product below 2^61, their sum below
// 2^62, rounded once to Q16.16 and kept in 64 bits (a turned corner can leave int32's range; the
// scene's range check after the scale refuses it).
struct Turned64 {
    std::int64_t x, y, z;
};
Turned64 turned(const TurnY& t, const Vec3q16& p) {
    if (t.none) return {p.x, p.y, p.z};
    const TurnedXZ xz = turned_xz(p.x, p.z, t.sc);
    return {xz.x, p.y, xz.z};
}

// A Q1.14 unit normal turned, back to Q1.14: |n| <= 2^14 times Q2.30, below 2^45; a rotation keeps
// the length, so the result stays within +-2^14 (the rounding adds at most half a unit).
Vec3q14 turned(const TurnY& t, const Vec3q14& n) {
    const TurnedXZ xz = turned_xz(n.x, n.z, t.sc);
    return {static_cast<std::int16_t>(clamp_i32(xz.x, -kOneQ14, kOneQ14)), n.y,
            static_cast<std::int16_t>(clamp_i32(xz.z, -kOneQ14, kOneQ14))};
}

}  // namespace

Status arrange_positions(std::span<const Vec3q16> placed, const Placement& placement, std::span<Vec3q16> arranged) {
    const std::int32_t s = placement.scale.raw;
    const Vec3q16& t = placement.offset;
    if (s <= 0 || s > kMaxSceneQ16 || !in_scene(t.x) || !in_scene(t.y) || !in_scene(t.z)) return Status::out_of_range;
    if (arranged.size() < placed.size()) return Status::storage_too_small;
    const TurnY turn = turn_of(placement.turn);
    // p' = s R p + t (end of 6.2): Q16.16 x Q16.16 = Q32.32 (s <= 2^26, |R p| < 2^32: below 2^58),
    // back to Q16.16 by a rounded shift.
    const auto coordinate = [s](std::int64_t p, std::int32_t offset) {
        return shift_round(std::int64_t{s} * p, kQ16) + offset;
    };
    for (std::size_t i = 0; i < placed.size(); ++i) {
        const Turned64 p = turned(turn, placed[i]);
        const std::int64_t x = coordinate(p.x, t.x), y = coordinate(p.y, t.y), z = coordinate(p.z, t.z);
        if (!in_scene(x) || !in_scene(y) || !in_scene(z)) return Status::out_of_range;
        arranged[i] = {static_cast<std::int32_t>(x), static_cast<std::int32_t>(y), static_cast<std::int32_t>(z)};
    }
    return Status::ok;
}

Status arrange_body(const Body& placed, const Placement& placement, const ArrangedStorage& storage, Body& arranged) {
    const TurnY turn = turn_of(placement.turn);
    if (!turn.none && (storage.face_normals.size() < placed.face_normals.size() ||
                       storage.vertex_normals.size() < placed.vertex_normals.size())) {
        return Status::storage_too_small;
    }
    const Status status = arrange_positions(placed.positions, placement, storage.positions);
    if (status != Status::ok) return status;
    // The sphere moves as a position does; its radius is scaled, rounded up, two steps wider for
    // the positions' roundings (Frame::holes_hide_backs trusts it to hold them).
    Vec3q16 centre;
    if (arrange_positions({&placed.bounds.centre, 1}, placement, {&centre, 1}) != Status::ok)
        return Status::out_of_range;
    const std::int64_t radius = ((std::int64_t{placement.scale.raw} * placed.bounds.radius_q16 + kOneQ16 - 1) >> kQ16) +
                                2;
    arranged = placed;
    arranged.positions = storage.positions.first(placed.positions.size());
    arranged.bounds = {centre, static_cast<std::int32_t>(radius < INT32_MAX ? radius : INT32_MAX)};
    if (!turn.none) {
        for (std::size_t f = 0; f < placed.face_normals.size(); ++f)
            storage.face_normals[f] = turned(turn, placed.face_normals[f]);
        for (std::size_t v = 0; v < placed.vertex_normals.size(); ++v)
            storage.vertex_normals[v] = turned(turn, placed.vertex_normals[v]);
        arranged.face_normals = storage.face_normals.first(placed.face_normals.size());
        arranged.vertex_normals = storage.vertex_normals.first(placed.vertex_normals.size());
    }
    return Status::ok;
}

Status arrange_body(const Body& placed, const Placement& placement, std::span<Vec3q16> positions, Body& arranged) {
    return arrange_body(placed, placement, ArrangedStorage{positions}, arranged);
}

FXR_END_NAMESPACE
