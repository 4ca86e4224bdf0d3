// A triangle mesh in storage the caller provides. The core never allocates: every array here is a
// span over the caller's memory, and every stage reports when that memory is too small.
#pragma once

#include <cstdint>
#include <span>

#include "vec.hpp"

namespace fxr {

// Three 0-based vertex indices, counter-clockwise seen from the outside (lab 4.4).
struct Triangle {
    std::uint32_t a, b, c;
    friend constexpr bool operator==(const Triangle&, const Triangle&) = default;
};

// A body as read from a file: raw Q32.32 coordinates and triangles.
struct RawMesh {
    std::span<const Vec3q32> vertices;
    std::span<const Triangle> triangles;
};

} // namespace fxr
