// The bench's figures that are not times: the covered pixels of a case (the px/s counter) are the
// core's coverage as `fxr compare` counts it, and the RAM a frame needs adds up its buffers.
#include <gtest/gtest.h>

#include <algorithm>

#include "bench_frame.hpp"
#include "compare_command.hpp"
#include "frame_ram.hpp"

namespace fxr::bench {
namespace {

TEST(BenchFrame, CoveredPixelsAreTheCoresCoverage) {
    BenchBody body;
    const auto loaded = load_bench_body("fer/teddy", FXR_MODELS, body);
    ASSERT_TRUE(loaded) << loaded.error();
    for (const ShadeMode mode : {ShadeMode::wire, ShadeMode::flat, ShadeMode::gouraud}) {
        const host::RenderOptions options = bench_options(mode, kBenchSizes[1]);
        EXPECT_EQ(options.width, 320);
        BenchFrame frame(body, options);
        frame.clear();
        RenderStats stats{};
        ASSERT_EQ(frame.render_core(stats), Status::ok);
        host::LevelFrame levels;
        ASSERT_TRUE(host::render_levels(body.core, options, levels));
        const auto expected = static_cast<std::size_t>(std::count(levels.covered.begin(), levels.covered.end(), 1));
        EXPECT_GT(expected, 1000u);
        EXPECT_EQ(frame.covered_pixels(), expected);
        // The twin draws into the same buffers from a cleared frame.
        frame.clear();
        ASSERT_EQ(frame.render_twin(stats), Status::ok);
        const auto twin = static_cast<double>(frame.covered_pixels());
        EXPECT_NEAR(twin, static_cast<double>(expected), 0.01 * static_cast<double>(expected));
    }
}

TEST(FrameRam, AddsUpTheBuffers) {
    // The course's cube (8 vertices, 12 triangles) at 240x240.
    const FrameRam core = core_frame_ram(8, 12, 240, 240);
    EXPECT_EQ(core.colour, 115200u);                              // 240 * 240 RGB565
    EXPECT_EQ(core.depth, 115200u);                               // 16 bits a pixel
    EXPECT_EQ(core.scratch, 8 * (sizeof(ScreenVertex) + 2) + 4);  // + one word of drawn-face bits
    // Q16.16 position + Q1.14 normal; indices + normal + neighbours + two-sided flag
    EXPECT_EQ(core.body, 8u * (12 + 6) + 12u * (12 + 6 + 12 + 1));
    EXPECT_EQ(core.total(), core.colour + core.depth + core.scratch + core.body);
    const FrameRam twin = twin_frame_ram(8, 12, 320, 240);
    EXPECT_EQ(twin.colour, 153600u);
    EXPECT_EQ(twin.body, 8u * (12 + 12) + 12u * (12 + 12));  // float position + normal; indices + normal
}

}  // namespace
}  // namespace fxr::bench
