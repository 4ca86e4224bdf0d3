#include "mesh/corners.hpp"

#include <algorithm>

#include <fxr/detail/arithmetic.hpp>
#include <fxr/detail/normalize.hpp>

#include "mesh/normals.hpp"
#include "view/trig.hpp"

FXR_BEGIN_NAMESPACE
using namespace detail;  // the core's own helpers (fxr/detail/, src/*.hpp)

Status compute_corner_normals(const RawMesh& mesh, const CornerNormalRules& rules, const CornerNormalScratch& scratch,
                              std::span<Vec3q14> corner_normals) {
    const std::size_t positions = mesh.vertices.size(), triangles = mesh.triangles.size();
    if (scratch.offsets.size() < positions + 1 || scratch.faces_around.size() < 3 * triangles ||
        scratch.face_normals.size() < triangles || corner_normals.size() < 3 * triangles ||
        (!rules.groups.empty() && rules.groups.size() < triangles)) {
        return Status::storage_too_small;
    }
    // The faces around each position, by a counting sort of the corners (faces in their order).
    const std::span<std::uint32_t> offsets = scratch.offsets.first(positions + 1);
    std::fill(offsets.begin(), offsets.end(), 0u);
    for (const Triangle& t : mesh.triangles) {
        for (const std::uint32_t p : {t.a, t.b, t.c}) ++offsets[p + 1];
    }
    for (std::size_t p = 0; p < positions; ++p) offsets[p + 1] += offsets[p];
    for (std::size_t f = 0; f < triangles; ++f) {
        const Triangle& t = mesh.triangles[f];
        for (const std::uint32_t p : {t.a, t.b, t.c})
            scratch.faces_around[offsets[p]++] = static_cast<std::uint32_t>(f);
        scratch.face_normals[f] = face_normal_q30(mesh.vertices, t);
    }
    // offsets[p] is now where p's faces end: they start at offsets[p - 1] (0 for p = 0).
    const bool crease = rules.crease.has_value();
    // n_f . n_g >= cos crease, with the dot in Q4.60 (unit Q2.30 vectors) and cos in Q2.30.
    const std::int64_t cos_crease_q60 = crease ? std::int64_t{sin_cos_deg(rules.crease->raw).cos_q30} << kQ30 : 0;
    const bool grouped = !rules.groups.empty();
    for (std::size_t f = 0; f < triangles; ++f) {
        const Triangle& t = mesh.triangles[f];
        const Vec3q30& own = scratch.face_normals[f];
        const bool degenerate = own.x == 0 && own.y == 0 && own.z == 0;
        const std::uint32_t group = grouped ? rules.groups[f] : 0;
        const std::uint32_t corner[3] = {t.a, t.b, t.c};
        for (std::size_t k = 0; k < 3; ++k) {
            const std::uint32_t p = corner[k];
            Vec3<std::int64_t, kQ30> sum{0, 0, 0};
            if (grouped && group == 0) {
                sum = widen(own);  // `s off`: the face's own normal
            } else {
                for (std::uint32_t e = p == 0 ? 0 : offsets[p - 1]; e < offsets[p]; ++e) {
                    const std::uint32_t g = scratch.faces_around[e];
                    if (grouped && rules.groups[g] != group) continue;
                    const Vec3q30& n = scratch.face_normals[g];
                    // A degenerate face takes its neighbours' normals whatever the crease.
                    if (crease && !degenerate && g != f && dot64(own, n) < cos_crease_q60) continue;
                    sum = sum + widen(n);
                }
            }
            const bool cancels = abs_u64(sum.x) < kMinNormalSumQ30 && abs_u64(sum.y) < kMinNormalSumQ30 &&
                                 abs_u64(sum.z) < kMinNormalSumQ30;
            corner_normals[3 * f + k] = cancels ? Vec3q14{0, 0, 0} : normalize_q14(sum);
        }
    }
    return Status::ok;
}

std::uint32_t split_vertices(std::span<const Vec3q16> placed, std::span<const Rgb888> colors,
                             std::span<Triangle> triangles, const CornerData& corners, std::span<std::uint32_t> order,
                             std::span<std::uint32_t> vertex_of, const SplitOutput& out) {
    const std::size_t slots = 3 * triangles.size();
    const auto position = [&](std::uint32_t slot) {
        const Triangle& t = triangles[slot / 3];
        const std::uint32_t k = slot % 3;
        return k == 0 ? t.a : (k == 1 ? t.b : t.c);
    };
    const bool uvs = !corners.texcoords.empty();
    const auto uv = [&](std::uint32_t slot) {
        const std::uint32_t ref = corners.corner_uvs[slot];
        return ref < corners.texcoords.size() ? corners.texcoords[ref] : TexCoord{};
    };
    const auto material = [&](std::uint32_t slot) {
        return corners.materials.empty() ? 0u : unsigned{corners.materials[slot / 3]};
    };
    // Slots equal in everything a vertex holds are one vertex.
    const auto same_vertex = [&](std::uint32_t a, std::uint32_t b) {
        return position(a) == position(b) && corners.normals[a] == corners.normals[b] && (!uvs || uv(a) == uv(b)) &&
               material(a) == material(b);
    };
    for (std::uint32_t s = 0; s < slots; ++s) order[s] = s;
    // A total order (the slot last), so that the result does not depend on the sort.
    std::sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(slots), [&](std::uint32_t a, std::uint32_t b) {
        if (position(a) != position(b)) return position(a) < position(b);
        if (uvs) {
            const TexCoord ua = uv(a), ub = uv(b);
            if (ua.u != ub.u) return ua.u < ub.u;
            if (ua.v != ub.v) return ua.v < ub.v;
        }
        const Vec3q14& na = corners.normals[a];
        const Vec3q14& nb = corners.normals[b];
        if (na.x != nb.x) return na.x < nb.x;
        if (na.y != nb.y) return na.y < nb.y;
        if (na.z != nb.z) return na.z < nb.z;
        if (material(a) != material(b)) return material(a) < material(b);
        return a < b;
    });
    std::uint32_t vertices = 0;
    for (std::size_t k = 0; k < slots; ++k) {
        const std::uint32_t s = order[k];
        if (k == 0 || !same_vertex(order[k - 1], s)) {
            const std::uint32_t v = vertices++;
            const std::uint32_t p = position(s);
            out.positions[v] = placed[p];
            out.normals[v] = corners.normals[s];
            if (!out.uvs.empty()) out.uvs[v] = uvs ? uv(s) : TexCoord{};
            if (!out.colors.empty()) out.colors[v] = colors[p];
        }
        vertex_of[s] = vertices - 1;
    }
    for (std::size_t f = 0; f < triangles.size(); ++f) {
        triangles[f] = {vertex_of[3 * f], vertex_of[3 * f + 1], vertex_of[3 * f + 2]};
    }
    return vertices;
}

FXR_END_NAMESPACE
