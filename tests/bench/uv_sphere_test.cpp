// The generated spheres of the cost slope (bench/uv_sphere.hpp): the counts they promise, a closed
// surface with every face turned outwards, and the premise of the slope, that the three cover the
// same pixels of the reference scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <utility>

#include "bench_frame.hpp"
#include "uv_sphere.hpp"

namespace fxr::bench {
namespace {

TEST(UvSphere, CountsClosedAndOutward) {
    for (const SphereSpec& spec : kSlopeSpheres) {
        SCOPED_TRACE(std::string(spec.name));
        host::ReferenceBody body;
        const auto loaded = host::load_reference_body(uv_sphere_obj(spec.rings, spec.segments), "sphere", body);
        ASSERT_TRUE(loaded) << loaded.error();
        EXPECT_EQ(body.triangles.size(), static_cast<std::size_t>(spec.triangles()));
        EXPECT_EQ(body.positions.size(), static_cast<std::size_t>(2 + (spec.rings - 1) * spec.segments));
        // Closed and consistently wound: every directed edge once, and its reverse once.
        std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
        for (const Triangle& t : body.triangles) {
            ++edges[{t.a, t.b}];
            ++edges[{t.b, t.c}];
            ++edges[{t.c, t.a}];
        }
        for (const auto& [edge, count] : edges) {
            EXPECT_EQ(count, 1);
            EXPECT_EQ(edges.count({edge.second, edge.first}), 1u);
        }
        // Outward (4.4): the face normal points away from the centre.
        std::size_t inward = 0;
        for (std::size_t i = 0; i < body.triangles.size(); ++i) {
            const Triangle& t = body.triangles[i];
            const glm::dvec3 centre = (body.positions[t.a] + body.positions[t.b] + body.positions[t.c]) / 3.0;
            inward += glm::dot(body.face_normals[i], centre) > 0 ? 0u : 1u;
        }
        EXPECT_EQ(inward, 0u);
        for (const glm::dvec3& p : body.positions) EXPECT_NEAR(glm::length(p), 1.0, 1e-6);
    }
}

TEST(UvSphere, SpheresCoverTheSamePixels) {
    std::size_t fewest = SIZE_MAX, most = 0;
    for (const SphereSpec& spec : kSlopeSpheres) {
        BenchBody body;
        const auto loaded = load_bench_body(spec.name, FXR_MODELS, body);
        ASSERT_TRUE(loaded) << loaded.error();
        BenchFrame frame(body, bench_options(ShadeMode::flat, kBenchSizes[0]));
        frame.clear();
        RenderStats stats{};
        ASSERT_EQ(frame.render_core(stats), Status::ok);
        fewest = std::min(fewest, frame.covered_pixels());
        most = std::max(most, frame.covered_pixels());
    }
    EXPECT_GT(fewest, 10000u);
    EXPECT_LT(static_cast<double>(most - fewest), 0.02 * static_cast<double>(most)) << fewest << " .. " << most;
}

}  // namespace
}  // namespace fxr::bench
