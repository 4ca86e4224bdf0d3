#include "mesh/edges.hpp"

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "test_bodies.hpp"

namespace fxr {
namespace {

std::vector<std::uint32_t> neighbours_of(const std::vector<Triangle>& triangles) {
    std::vector<EdgeKey> scratch(3 * triangles.size());
    std::vector<std::uint32_t> neighbours(3 * triangles.size());
    EXPECT_EQ(find_neighbours(triangles, scratch, neighbours), Status::ok);
    return neighbours;
}

constexpr std::uint32_t kNone = kNoNeighbour;

TEST(Edges, TwoFacesOfAQuadShareTheirDiagonal) {
    // 0 1 2 and 0 2 3: face 0's edge c a (2 0) is face 1's edge a b (0 2).
    EXPECT_EQ(neighbours_of({{0, 1, 2}, {0, 2, 3}}), (std::vector<std::uint32_t>{kNone, kNone, 1, 0, kNone, kNone}));
}

TEST(Edges, EitherDirectionPairs) {
    // Inconsistent winding still shares the edge 1 2.
    EXPECT_EQ(neighbours_of({{0, 1, 2}, {3, 1, 2}}), (std::vector<std::uint32_t>{kNone, 1, kNone, kNone, 0, kNone}));
}

TEST(Edges, NonManifoldAndDegenerateEdgesHaveNone) {
    // Three faces on the edge 0 1; face 3 repeats an index (its "edge" 4 4 is no edge, 4 5 is shared
    // with nobody).
    const std::vector<std::uint32_t> n = neighbours_of({{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {4, 4, 5}});
    for (const std::uint32_t v : n) EXPECT_EQ(v, kNone);
}

TEST(Edges, AClosedMeshPairsEveryEdgeSymmetrically) {
    for (const char* name : {"fer/kocka.obj", "real/bunny.obj", "fer/teapot.obj"}) {
        host::LoadedBody loaded;
        test::load_body(name, loaded);
        const Body& body = loaded.body();
        const std::vector<Triangle> triangles(body.triangles.begin(), body.triangles.end());
        const std::vector<std::uint32_t> n = neighbours_of(triangles);
        EXPECT_TRUE(std::equal(n.begin(), n.end(), body.neighbours.begin(), body.neighbours.end())) << name;
        std::size_t paired = 0;
        for (std::size_t i = 0; i < triangles.size(); ++i) {
            const std::array<std::uint32_t, 3> c = {triangles[i].a, triangles[i].b, triangles[i].c};
            for (std::size_t k = 0; k < 3; ++k) {
                const std::uint32_t j = n[3 * i + k];
                if (j == kNone) continue;
                ++paired;
                ASSERT_LT(j, triangles.size()) << name;
                ASSERT_NE(j, i) << name;
                // j has the same undirected edge, pointing back at i.
                const std::array<std::uint32_t, 3> d = {triangles[j].a, triangles[j].b, triangles[j].c};
                bool back = false;
                for (std::size_t m = 0; m < 3; ++m) {
                    const bool same = (d[m] == c[k] && d[(m + 1) % 3] == c[(k + 1) % 3]) ||
                                      (d[m] == c[(k + 1) % 3] && d[(m + 1) % 3] == c[k]);
                    back = back || (same && n[3 * j + m] == i);
                }
                EXPECT_TRUE(back) << name << " face " << i << " edge " << k;
            }
        }
        if (std::string(name) == "fer/kocka.obj") {
            EXPECT_EQ(paired, 36u);  // closed: every edge
        }
        EXPECT_GT(paired, 2 * triangles.size()) << name;
    }
}

TEST(Edges, ShortStorageIsRefused) {
    const std::vector<Triangle> triangles = {{0, 1, 2}, {0, 2, 3}};
    std::vector<EdgeKey> scratch(5);
    std::vector<std::uint32_t> neighbours(6);
    EXPECT_EQ(find_neighbours(triangles, scratch, neighbours), Status::storage_too_small);
    scratch.resize(6);
    neighbours.resize(5);
    EXPECT_EQ(find_neighbours(triangles, scratch, neighbours), Status::storage_too_small);
}

}  // namespace
}  // namespace fxr
