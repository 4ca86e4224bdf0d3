// Small helpers for the unit tests: whole units as Q32.32, and vectors as tuples so that gtest
// prints them and compares them with any integer component type.
#pragma once

#include <cstdint>
#include <tuple>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include <fxr/vec.hpp>

namespace fxr::testing_helpers {

constexpr std::int64_t q(std::int64_t units) { return units * kOneQ32; }

template <typename T, int F>
std::tuple<std::int64_t, std::int64_t, std::int64_t> t(const Vec3<T, F>& v) {
    return {v.x, v.y, v.z};
}
inline std::tuple<std::int64_t, std::int64_t, std::int64_t> t(std::int64_t x, std::int64_t y, std::int64_t z) {
    return {x, y, z};
}

}  // namespace fxr::testing_helpers
