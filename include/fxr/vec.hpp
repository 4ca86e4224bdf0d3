// Small integer vectors whose fixed-point format is part of their type: a Vec3q16 (Q16.16) and a
// Vec3q30 (Q2.30) are different types, so one is never passed where the other is meant. The
// operations here only widen to int64 where a product is formed.
#pragma once

#include <fxr/config.hpp>  // first: below C++20 it stops with what fxr needs

#include <concepts>
#include <cstdint>
#include <span>

#include <fxr/fixed.hpp>
#include <fxr/detail/wide_multiply.hpp>

FXR_BEGIN_NAMESPACE

// Components of type T with kFrac fractional bits (fixed.hpp's table); kFrac 0: plain integers.
template <typename T, int kFrac = 0>
struct Vec3 {
    static constexpr int kFractionBits = kFrac;
    T x{}, y{}, z{};

    constexpr Vec3() = default;
    // Raw components, already in the format.
    constexpr Vec3(T x_raw, T y_raw, T z_raw) : x(x_raw), y(y_raw), z(z_raw) {}
    // Components as numbers of the format: Vec3q16{1.5_q16, 0_q16, -2_q16}.
    template <typename F>
    requires std::same_as<F, Fixed<kFrac, T>>
    constexpr Vec3(F x_value, F y_value, F z_value) : x(x_value.raw), y(y_value.raw), z(z_value.raw) {}

    friend constexpr bool operator==(const Vec3&, const Vec3&) = default;
};

using Vec3q32 = Vec3<std::int64_t, kQ32>;  // Q32.32, raw OBJ coordinates
using Vec3q16 = Vec3<std::int32_t, kQ16>;  // Q16.16, placed positions and scene points
using Vec3q30 = Vec3<std::int32_t, kQ30>;  // Q2.30, unit vectors of the camera basis
using Vec3q14 = Vec3<std::int16_t, kQ14>;  // Q1.14, unit normals and light vectors

template <typename T, int F>
constexpr Vec3<T, F> operator-(const Vec3<T, F>& a, const Vec3<T, F>& b) {
    return {static_cast<T>(a.x - b.x), static_cast<T>(a.y - b.y), static_cast<T>(a.z - b.z)};
}

template <typename T, int F>
constexpr Vec3<T, F> operator+(const Vec3<T, F>& a, const Vec3<T, F>& b) {
    return {static_cast<T>(a.x + b.x), static_cast<T>(a.y + b.y), static_cast<T>(a.z + b.z)};
}

// The same vector in int64 components, the format kept.
template <typename T, int F>
constexpr Vec3<std::int64_t, F> widen(const Vec3<T, F>& v) {
    return {v.x, v.y, v.z};
}

// An axis-aligned box, in the components' format.
template <typename T, int F>
struct Box {
    Vec3<T, F> min, max;
};

using Box3 = Box<std::int32_t, kQ16>;  // Q16.16, in the scene

// A sphere that holds everything drawn; it sets the depth buffer's range and the fitted lab
// projection's square (scene.hpp). Any placed body fits in the sphere of radius sqrt(3) about the
// origin; prepare_body gives each body its own (Body::bounds), render_scene a scene's (scenes.hpp).
struct Bounds {
    Vec3q16 centre;
    std::int32_t radius_q16;  // Q16.16, within 1024 units
};
inline constexpr Bounds kWorkSpaceBounds{{0, 0, 0}, 113512};  // sqrt(3) in Q16.16, rounded up

// The smallest box holding `points`; all zero for none.
template <typename T, int F>
constexpr Box<T, F> bounding_box_of(std::span<const Vec3<T, F>> points) {
    if (points.empty()) return {};
    Box<T, F> box{points[0], points[0]};
    for (const Vec3<T, F>& p : points) {
        if (p.x < box.min.x) box.min.x = p.x;
        if (p.y < box.min.y) box.min.y = p.y;
        if (p.z < box.min.z) box.min.z = p.z;
        if (p.x > box.max.x) box.max.x = p.x;
        if (p.y > box.max.y) box.max.y = p.y;
        if (p.z > box.max.z) box.max.z = p.z;
    }
    return box;
}

// Dot product of any two integer vectors, summed in int64 (fractional bits: the sum of both
// formats'). The caller proves |a|*|b|*3 < 2^63.
template <typename A, int FA, typename B, int FB>
constexpr std::int64_t dot64(const Vec3<A, FA>& a, const Vec3<B, FB>& b) {
    if constexpr (sizeof(A) <= 2 && sizeof(B) <= 2) {  // each product within int32
        return std::int64_t{a.x * b.x} + std::int64_t{a.y * b.y} + std::int64_t{a.z * b.z};
    } else if constexpr (sizeof(A) <= 4 && sizeof(B) <= 4) {
        return detail::mul_wide(a.x, b.x) + detail::mul_wide(a.y, b.y) + detail::mul_wide(a.z, b.z);
    } else {
        return std::int64_t{a.x} * b.x + std::int64_t{a.y} * b.y + std::int64_t{a.z} * b.z;
    }
}

// Cross product in int64, with twice the components' fractional bits (Q2.30 x Q2.30: Q4.60). The
// caller proves each component of a and b below 2^31.
template <typename T, int F>
constexpr Vec3<std::int64_t, 2 * F> cross64(const Vec3<T, F>& a, const Vec3<T, F>& b) {
    return {std::int64_t{a.y} * b.z - std::int64_t{a.z} * b.y, std::int64_t{a.z} * b.x - std::int64_t{a.x} * b.z,
            std::int64_t{a.x} * b.y - std::int64_t{a.y} * b.x};
}

FXR_END_NAMESPACE
