// bench's fxr_bake_twin: the header it writes (compiled in, baked_twin/teddy.h) holds exactly the
// floats of the twin body the host's bench loads, so the twin on a Cortex-M renders the body the
// twin on the host renders; and the frames of both are the same bits.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "baked_twin/teddy.h"
#include "bench_body.hpp"
#include "float_target.hpp"

namespace fxr::bench {
namespace {

bool same_bits(const Float3& a, const Float3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(BakedTwin, HoldsTheFloatsOfTheLoadedTwinBody) {
    BenchBody loaded;
    const auto r = load_bench_body("fer/teddy", FXR_MODELS, loaded);
    ASSERT_TRUE(r) << r.error();
    const FloatBody baked = baked_twin::teddy::body;
    const FloatBody host = loaded.twin.view();
    ASSERT_EQ(baked.positions.size(), host.positions.size());
    ASSERT_EQ(baked.triangles.size(), host.triangles.size());
    ASSERT_EQ(baked.face_normals.size(), host.face_normals.size());
    ASSERT_EQ(baked.vertex_normals.size(), host.vertex_normals.size());
    for (std::size_t i = 0; i < host.positions.size(); ++i) {
        EXPECT_TRUE(same_bits(baked.positions[i], host.positions[i])) << "position " << i;
        EXPECT_TRUE(same_bits(baked.vertex_normals[i], host.vertex_normals[i])) << "vertex normal " << i;
    }
    for (std::size_t i = 0; i < host.triangles.size(); ++i) {
        EXPECT_EQ(baked.triangles[i], host.triangles[i]) << "triangle " << i;
        EXPECT_TRUE(same_bits(baked.face_normals[i], host.face_normals[i])) << "face normal " << i;
    }
    EXPECT_TRUE(same_bits(baked.bounds_centre, host.bounds_centre));
    EXPECT_EQ(std::memcmp(&baked.bounds_radius, &host.bounds_radius, sizeof(float)), 0);
}

TEST(BakedTwin, RendersTheFrameOfTheLoadedTwinBody) {
    BenchBody loaded;
    const auto r = load_bench_body("fer/teddy", FXR_MODELS, loaded);
    ASSERT_TRUE(r) << r.error();
    constexpr int kSide = 240;
    const Palette palette = make_palette(kBenchSurface);
    const auto render_frame = [&](const FloatBody& body, ShadeMode mode) {
        std::vector<std::uint16_t> pixels(kSide * kSide), depth(kSide * kSide);
        FloatRgb565Target target{pixels, depth, kSide, kSide, &palette};
        target.clear(pack_rgb565(kBenchBackground));
        std::vector<FloatScreenVertex> screen(body.positions.size());
        std::vector<float> intensity(body.positions.size());
        RenderStats stats{};
        EXPECT_EQ(render_float(body, bench_scene(mode), {screen, intensity}, target, stats), Status::ok);
        EXPECT_GT(stats.drawn, 0u);
        return pixels;
    };
    for (const ShadeMode mode : {ShadeMode::wire, ShadeMode::flat, ShadeMode::gouraud}) {
        EXPECT_EQ(render_frame(baked_twin::teddy::body, mode), render_frame(loaded.twin.view(), mode))
            << "mode " << static_cast<int>(mode);
    }
}

}  // namespace
}  // namespace fxr::bench
