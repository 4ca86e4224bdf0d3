#include <fxr/config.hpp>
#include "mesh/edges.hpp"

#include <algorithm>

FXR_BEGIN_NAMESPACE

Status find_neighbours(std::span<const Triangle> triangles, std::span<EdgeKey> scratch,
                       std::span<std::uint32_t> neighbours) {
    if (triangles.size() > kMaxEdgeTriangles) return Status::out_of_range;
    const std::size_t edges = 3 * triangles.size();
    if (scratch.size() < edges || neighbours.size() < edges) return Status::storage_too_small;
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const std::uint32_t corner[3] = {triangles[i].a, triangles[i].b, triangles[i].c};
        for (std::size_t k = 0; k < 3; ++k) {
            const std::uint32_t from = corner[k], to = corner[k == 2 ? 0 : k + 1];
            scratch[3 * i + k] = {from < to ? from : to, from < to ? to : from, static_cast<std::uint32_t>(3 * i + k)};
        }
    }
    const std::span<EdgeKey> sorted = scratch.first(edges);
    std::sort(sorted.begin(), sorted.end(),
              [](const EdgeKey& a, const EdgeKey& b) { return a.lo != b.lo ? a.lo < b.lo : a.hi < b.hi; });
    for (std::uint32_t& n : neighbours.first(edges)) n = kNoNeighbour;
    for (std::size_t run = 0; run < edges;) {
        std::size_t end = run + 1;
        while (end < edges && sorted[end].lo == sorted[run].lo && sorted[end].hi == sorted[run].hi) ++end;
        if (end - run == 2 && sorted[run].lo != sorted[run].hi) {
            const std::uint32_t face = sorted[run].slot / 3, other = sorted[run + 1].slot / 3;
            if (face != other) {  // not a degenerate face's edge used twice by itself
                neighbours[sorted[run].slot] = other;
                neighbours[sorted[run + 1].slot] = face;
            }
        }
        run = end;
    }
    return Status::ok;
}

FXR_END_NAMESPACE
