// Small integer vectors. The component format is the caller's (see fixed.hpp); the operations here
// only widen to int64 where a product is formed.
#pragma once

#include <cstdint>
#include <span>

namespace fxr {

template <typename T>
struct Vec3 {
    T x, y, z;
    friend constexpr bool operator==(const Vec3&, const Vec3&) = default;
};

using Vec3q32 = Vec3<std::int64_t>;  // Q32.32, raw OBJ coordinates
using Vec3q16 = Vec3<std::int32_t>;  // Q16.16, placed positions and scene points
using Vec3q30 = Vec3<std::int32_t>;  // Q2.30, unit vectors of the camera basis
using Vec3q14 = Vec3<std::int16_t>;  // Q1.14, unit normals and light vectors

template <typename T>
constexpr Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) {
    return {static_cast<T>(a.x - b.x), static_cast<T>(a.y - b.y), static_cast<T>(a.z - b.z)};
}

template <typename T>
constexpr Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) {
    return {static_cast<T>(a.x + b.x), static_cast<T>(a.y + b.y), static_cast<T>(a.z + b.z)};
}

// An axis-aligned box, in the components' format.
template <typename T>
struct Box {
    Vec3<T> min, max;
};

// The smallest box holding `points`; all zero for none.
template <typename T>
constexpr Box<T> bounding_box_of(std::span<const Vec3<T>> points) {
    if (points.empty()) return {};
    Box<T> box{points[0], points[0]};
    for (const Vec3<T>& p : points) {
        if (p.x < box.min.x) box.min.x = p.x;
        if (p.y < box.min.y) box.min.y = p.y;
        if (p.z < box.min.z) box.min.z = p.z;
        if (p.x > box.max.x) box.max.x = p.x;
        if (p.y > box.max.y) box.max.y = p.y;
        if (p.z > box.max.z) box.max.z = p.z;
    }
    return box;
}

// Dot product of any two integer vectors, summed in int64. The caller proves |a|*|b|*3 < 2^63.
template <typename A, typename B>
constexpr std::int64_t dot64(const Vec3<A>& a, const Vec3<B>& b) {
    return std::int64_t{a.x} * b.x + std::int64_t{a.y} * b.y + std::int64_t{a.z} * b.z;
}

// Cross product in int64. The caller proves each component of a and b below 2^31.
template <typename T>
constexpr Vec3<std::int64_t> cross64(const Vec3<T>& a, const Vec3<T>& b) {
    return {std::int64_t{a.y} * b.z - std::int64_t{a.z} * b.y,
            std::int64_t{a.z} * b.x - std::int64_t{a.x} * b.z,
            std::int64_t{a.x} * b.y - std::int64_t{a.y} * b.x};
}

} // namespace fxr
