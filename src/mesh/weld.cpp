#include "mesh/weld.hpp"

#include <algorithm>

FXR_BEGIN_NAMESPACE

bool shares_no_vertex(std::span<const Triangle> triangles, std::size_t vertices, std::span<std::uint32_t> scratch) {
    if (triangles.size() < 2) return false;
    const std::span<std::uint32_t> used = scratch.first(vertices);
    std::fill(used.begin(), used.end(), 0u);
    for (const Triangle& t : triangles) {
        for (const std::uint32_t v : {t.a, t.b, t.c}) {
            if (used[v] != 0) return false;
            used[v] = 1;
        }
    }
    return true;
}

std::uint32_t weld_vertices(std::span<Vec3q32> positions, std::span<Triangle> triangles,
                            std::span<std::uint32_t> scratch) {
    const auto count = static_cast<std::uint32_t>(positions.size());
    const std::span<std::uint32_t> order = scratch.first(count);
    const std::span<std::uint32_t> map = scratch.subspan(count, count);
    for (std::uint32_t v = 0; v < count; ++v) order[v] = v;
    // By position, then by index (a total order, so the result does not depend on the sort): equal
    // positions form runs whose first entry is their lowest index, the vertex the run keeps.
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        const Vec3q32& p = positions[a];
        const Vec3q32& q = positions[b];
        if (p.x != q.x) return p.x < q.x;
        if (p.y != q.y) return p.y < q.y;
        if (p.z != q.z) return p.z < q.z;
        return a < b;
    });
    std::uint32_t kept_vertex = 0;
    for (std::uint32_t k = 0; k < count; ++k) {
        if (k == 0 || positions[order[k]] != positions[kept_vertex]) kept_vertex = order[k];
        map[order[k]] = kept_vertex;
    }
    // In index order the kept vertices move down to their new index; a merged vertex's kept one is
    // lower, so its map entry already holds the new index.
    std::uint32_t kept = 0;
    for (std::uint32_t v = 0; v < count; ++v) {
        if (map[v] == v) {
            positions[kept] = positions[v];
            map[v] = kept++;
        } else {
            map[v] = map[map[v]];
        }
    }
    for (Triangle& t : triangles) t = {map[t.a], map[t.b], map[t.c]};
    return kept;
}

FXR_END_NAMESPACE
