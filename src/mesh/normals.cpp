#include "mesh/normals.hpp"

#include <fxr/config.hpp>
#include <fxr/detail/normalize.hpp>

FXR_BEGIN_NAMESPACE
using namespace detail;  // the core's own helpers (fxr/detail/, src/*.hpp)

Vec3q30 face_normal_q30(std::span<const Vec3q32> raw, const Triangle& t) {
    // Both edges rescaled by one common shift keep their ratio; |edge| < 2^63 because |raw| < 2^62.
    const Vec3q32 e1 = raw[t.b] - raw[t.a];
    const Vec3q32 e2 = raw[t.c] - raw[t.a];
    std::uint64_t largest = 0;
    for (std::int64_t c : {e1.x, e1.y, e1.z, e2.x, e2.y, e2.z}) {
        if (abs_u64(c) > largest) largest = abs_u64(c);
    }
    const int shift = bit_length(largest) > 30 ? bit_length(largest) - 30 : 0;
    const auto down = [shift](const Vec3q32& e) {
        return Vec3q32{shift_round(e.x, shift), shift_round(e.y, shift), shift_round(e.z, shift)};
    };
    // Components below 2^30 after the shift, so each cross product term is below 2^60.
    const auto n = cross64(down(e1), down(e2));  // Q4.60 of the rescaled edges
    // Rounding each shifted component by up to 1/2 moves the cross product by at most 2^32 per
    // component: below that (sin of the corner angle < 2^-27) the face counts as degenerate.
    const std::int64_t rounding = std::int64_t{1} << 33;
    if (shift > 0 && abs_u64(n.x) < rounding && abs_u64(n.y) < rounding && abs_u64(n.z) < rounding) return {0, 0, 0};
    return normalize_q30(n);
}

Status compute_face_normals(std::span<const Vec3q32> raw, std::span<const Triangle> triangles,
                            std::span<Vec3q14> face_normals) {
    if (face_normals.size() < triangles.size()) return Status::storage_too_small;
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        face_normals[i] = normalize_q14(widen(face_normal_q30(raw, triangles[i])));
    }
    return Status::ok;
}

Status compute_vertex_normals(std::span<const Vec3q32> raw, std::span<const Triangle> triangles,
                              std::span<Vec3<std::int64_t, kQ30>> sums, std::span<Vec3q14> vertex_normals) {
    if (sums.size() < raw.size() || vertex_normals.size() < raw.size()) return Status::storage_too_small;
    for (std::size_t v = 0; v < raw.size(); ++v) sums[v] = {0, 0, 0};
    // Each sum holds at most 2^32 unit Q2.30 vectors: below 2^62.
    for (const Triangle& t : triangles) {
        const Vec3<std::int64_t, kQ30> n = widen(face_normal_q30(raw, t));
        for (std::uint32_t corner : {t.a, t.b, t.c}) sums[corner] = sums[corner] + n;
    }
    for (std::size_t v = 0; v < raw.size(); ++v) {
        const Vec3<std::int64_t, kQ30>& s = sums[v];
        const bool cancels = abs_u64(s.x) < kMinNormalSumQ30 && abs_u64(s.y) < kMinNormalSumQ30 &&
                             abs_u64(s.z) < kMinNormalSumQ30;
        vertex_normals[v] = cancels ? Vec3q14{0, 0, 0} : normalize_q14(s);
    }
    return Status::ok;
}

FXR_END_NAMESPACE
