// 10,000 random scenes (fixed seeds): random bodies, shipped and generated, seen from random eyes
// with random view points, view-up vectors, sizes, every shading mode and culling method, linear or
// perspective-correct interpolation, and random lighting (1 to 8 point and directional lights, one
// channel or RGB with coloured lights, the specular term up to n = 1024, the distance term, both
// range policies), under ASan + UBSan. Each must keep the core's invariants (a status instead of
// misbehaviour, every face accounted for, nothing written outside the frame, the same bits twice
// and in bands of any height) and, wherever the scene is in range (the eye outside the work space's
// bounding sphere, so that no corner comes near the near plane), stay within the accuracy bounds of
// the float reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "compare_command.hpp"
#include "render_command.hpp"
#include "file_io.hpp"
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include "random_scenes.hpp"
#include "test_bodies.hpp"

namespace fxr::host {
namespace {

struct Bodies {
    std::vector<LoadedBody> core;
    std::vector<ReferenceBody> reference;
    std::vector<std::string> texts;
};

void add_body(Bodies& bodies, const std::string& text, const std::string& name) {
    LoadedBody core;
    ReferenceBody reference;
    const auto loaded = core.load(text, name);
    ASSERT_TRUE(loaded) << loaded.error();
    const auto referenced = load_reference_body(text, name, reference);
    ASSERT_TRUE(referenced) << referenced.error();
    bodies.core.push_back(std::move(core));
    bodies.reference.push_back(std::move(reference));
    bodies.texts.push_back(text);
}

double length(const Vec3q16& v) {
    const double x = v.x / 65536.0, y = v.y / 65536.0, z = v.z / 65536.0;
    return std::sqrt(x * x + y * y + z * z);
}

class RandomScenes : public testing::TestWithParam<int> {};

TEST_P(RandomScenes, KeepInvariantsAndStayCloseToFloat) {
    Bodies bodies;
    for (const char* name : {"fer/kocka.obj", "fer/tetrahedron.obj", "real/icosahedron.obj", "fer/teddy.obj",
                             "real/bunny.obj", "real/spider.obj"}) {
        const auto text = read_file(test::model_path(name));
        ASSERT_TRUE(text) << text.error();
        ASSERT_NO_FATAL_FAILURE(add_body(bodies, *text, name));
    }
    const int chunk = GetParam();
    std::mt19937_64 random(0x5eed0000u + static_cast<std::uint64_t>(chunk));
    for (int g = 0; g < 40; ++g) ASSERT_NO_FATAL_FAILURE(add_body(bodies, generated_body(random), "generated"));

    int in_range = 0;
    for (int scene_index = 0; scene_index < 1000; ++scene_index) {
        SCOPED_TRACE("chunk " + std::to_string(chunk) + " scene " + std::to_string(scene_index));
        const std::size_t b = static_cast<std::size_t>(random() % bodies.core.size());
        RenderOptions options;
        random_scene(random, options);
        const Scene& scene = options.scene;

        const auto text = [](const Vec3q16& v) {
            return q16_decimal(v.x) + "," + q16_decimal(v.y) + "," + q16_decimal(v.z);
        };
        const Lighting& lighting = scene.lighting;
        SCOPED_TRACE("body " + std::to_string(b) + ", " + std::to_string(options.width) + "x" +
                     std::to_string(options.height) + ", mode " + std::to_string(static_cast<int>(scene.mode)) +
                     ", cull " + std::to_string(static_cast<int>(scene.cull)) + ", --eye " + text(scene.camera.eye) +
                     " --target " + text(scene.camera.target) + " --up " + text(scene.camera.up) + " --fov " +
                     q16_decimal(scene.camera.projection.vertical_degrees.raw) +
                     (scene.perspective_correct ? " --perspective" : "") + ", " + std::to_string(lighting.light_count) +
                     " lights (first " + text(lighting.lights[0].position) + "), rgb " + std::to_string(lighting.rgb) +
                     ", n " + std::to_string(lighting.shininess) + ", distance " +
                     std::to_string(lighting.distance_k.has_value()) + ", frame-max " +
                     std::to_string(lighting.range == RangePolicy::frame_max));
        // Invariants, on a frame with canaries around it.
        const std::size_t pixels = static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height);
        constexpr std::size_t kCanary = 64;
        std::vector<std::uint16_t> colour(pixels + 2 * kCanary, 0xA5A5), depth(pixels + 2 * kCanary, 0xA5A5);
        const Palette palette = make_palette(options.color);
        Rgb565Target target{std::span(colour).subspan(kCanary, pixels), std::span(depth).subspan(kCanary, pixels),
                            options.width, options.height, &palette};
        target.clear();
        RenderStats stats{};
        const auto rendered = render_into(bodies.core[b], scene, target, stats);
        if (!rendered) {
            // Only a camera the core refuses (view-up parallel to the view, eye at the view point).
            ASSERT_NE(rendered.error().find("view"), std::string::npos) << rendered.error();
            continue;
        }
        ASSERT_EQ(stats.culled + stats.rejected + stats.drawn, stats.triangles);
        if (stats.drawn == 0) {
            for (std::size_t i = 0; i < pixels; ++i) ASSERT_EQ(depth[kCanary + i], kDepthFar);
        }
        // The same bits again, and in bands of any height.
        Frame whole, again, banded;
        ASSERT_TRUE(render_frame(bodies.core[b], options, whole));
        ASSERT_TRUE(render_frame(bodies.core[b], options, again));
        ASSERT_EQ(whole.pixels, again.pixels);
        RenderOptions in_bands = options;
        in_bands.band_rows = 1 + static_cast<int>(random() % static_cast<std::uint64_t>(options.height));
        ASSERT_TRUE(render_frame(bodies.core[b], in_bands, banded));
        ASSERT_EQ(banded.pixels, whole.pixels) << in_bands.band_rows << "-row bands";
        ASSERT_EQ(banded.stats.drawn, whole.stats.drawn);
        for (std::size_t i = 0; i < kCanary; ++i) {
            ASSERT_EQ(colour[i], 0xA5A5);
            ASSERT_EQ(colour[kCanary + pixels + i], 0xA5A5);
            ASSERT_EQ(depth[i], 0xA5A5);
            ASSERT_EQ(depth[kCanary + pixels + i], 0xA5A5);
        }

        // Accuracy, where the scene is in range.
        const double eye_distance = length(scene.camera.eye);
        if (eye_distance < std::sqrt(3.0) + 0.25) continue;
        ++in_range;
        CompareResult result;
        ASSERT_TRUE(compare_scene(bodies.core[b], bodies.reference[b], options, result));
        const LevelMetrics& m = result.levels;
        // A face seen edge-on may be kept by one cull decision and not the other (a few pixels).
        const double slack = 4 + 0.002 * static_cast<double>(m.covered_int);
        EXPECT_EQ(result.vertex_drawable_mismatch, 0u);
        // 1/64 px at up to 240 px per unit of the projection plane (the default scenes, the GLU
        // comparison of camera_test); the error is of the positions (their Q16.16 rounding), so it
        // grows with the magnification: a 12 degree field of view on 90 rows is 428 px per unit.
        const double plane_px =
            scene.camera.projection.kind == Projection::Kind::lab
                ? std::min(options.width, options.height) / 3.0 * length(scene.camera.eye - scene.camera.target)
                : options.height / 2.0 /
                      std::tan(scene.camera.projection.vertical_degrees.raw / 65536.0 * 3.14159265358979 / 360);
        EXPECT_LE(result.vertex_err_px, std::max(1.0, plane_px / 240) / 64);
        if (scene.mode == ShadeMode::wire) {
            EXPECT_LE(static_cast<double>(m.coverage_mismatch_1px), slack);
        } else {
            EXPECT_LE(static_cast<double>(m.coverage_mismatch), slack);
            // lighting_accuracy_test's bounds: 3 levels, 12 for the sharpest highlights (n = 1024).
            EXPECT_LE(m.max_abs_err_shading, lighting.shininess > 128 && has_specular(lighting) ? 12 : 3);
        }
        if (HasFailure()) {
            // Keep the body, so that the scene can be rerun with fxr compare.
            const std::string path = testing::TempDir() + "random_scene_body.obj";
            const auto written = write_file_atomic(
                path, {reinterpret_cast<const unsigned char*>(bodies.texts[b].data()), bodies.texts[b].size()});
            ADD_FAILURE() << (written ? "body written to " + path : written.error());
            return;
        }
    }
    RecordProperty("scenes_in_range", in_range);
    EXPECT_GT(in_range, 300);
}

INSTANTIATE_TEST_SUITE_P(Chunks, RandomScenes, testing::Range(0, 10));

}  // namespace
}  // namespace fxr::host
