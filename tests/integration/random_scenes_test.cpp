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
#include "test_bodies.hpp"

namespace fxr::host {
namespace {

struct Bodies {
    std::vector<LoadedBody> core;
    std::vector<ReferenceBody> reference;
    std::vector<std::string> texts;
};

void add_body(Bodies& bodies, const std::string& text, const std::string& name) {
    std::string error;
    LoadedBody core;
    ReferenceBody reference;
    ASSERT_TRUE(core.load(text, name, error)) << error;
    ASSERT_TRUE(load_reference_body(text, name, reference, error)) << error;
    bodies.core.push_back(std::move(core));
    bodies.reference.push_back(std::move(reference));
    bodies.texts.push_back(text);
}

// A random body: a soup of triangles over a few random points (slivers, repeated corners and
// mixed winding included); all points at one place makes a body the loader refuses, so it is
// retried.
std::string generated_body(std::mt19937_64& random) {
    std::string text = "# generated\n";
    const auto decimal = [&random](int range) {  // a value in [-range, range] thousandths, as text
        const long v = static_cast<long>(random() % static_cast<std::uint64_t>(2 * range + 1)) - range;
        const long magnitude = std::labs(v);
        return std::string(v < 0 ? "-" : "") + std::to_string(magnitude / 1000) + "." +
               std::to_string(magnitude % 1000 + 1000).substr(1);
    };
    const int points = 3 + static_cast<int>(random() % 30);
    const int range = random() % 2 == 0 ? 1500 : 900000;  // units of 1/1000
    for (int i = 0; i < points; ++i) {
        text += "v " + decimal(range) + " " + decimal(range) + " " + decimal(range) + "\n";
    }
    const int faces = 1 + static_cast<int>(random() % 40);
    for (int f = 0; f < faces; ++f) {
        text += "f";
        for (int k = 0; k < 3; ++k) text += " " + std::to_string(1 + random() % static_cast<std::uint64_t>(points));
        text += "\n";
    }
    return text;
}

// A random Q16.16 scene point within `units` of the origin.
Vec3q16 random_point(std::mt19937_64& random, double units) {
    const auto c = [&] {
        const double u = static_cast<double>(random() % 2000001) / 1000000.0 - 1.0;  // [-1, 1]
        return static_cast<std::int32_t>(std::lround(u * units * kOneQ16));
    };
    return {c(), c(), c()};
}

// A random lighting model: 1 to kMaxLights lights, point or directional, white at a random level
// or (RGB) coloured; random ambient, diffuse and specular coefficients; n from 1 to 1024; now and
// then the distance term and the frame-max range policy.
Lighting random_lighting(std::mt19937_64& random) {
    Lighting l;
    const auto k = [&random](int most_thousandths) { return Q15{static_cast<std::int32_t>(random() % static_cast<std::uint64_t>(most_thousandths + 1) * kOneQ15 / 1000)}; };
    const auto level = [&random] { return static_cast<std::int32_t>(random() % 256); };
    l.rgb = random() % 3 == 0;
    l.light_count = 1 + static_cast<std::int32_t>(random() % (random() % 4 == 0 ? kMaxLights : 2));
    for (int i = 0; i < l.light_count; ++i) {
        const ChannelLevels levels = l.rgb ? ChannelLevels{level(), level(), level()} : same_level(level());
        Vec3q16 position = random_point(random, 8.0);
        if (position == Vec3q16{}) position.z = kOneQ16;
        l.lights[static_cast<std::size_t>(i)] = random() % 3 == 0 ? directional_light(position, levels) : point_light(position, levels);
    }
    l.ambient_level = l.rgb ? ChannelLevels{level(), level(), level()} : same_level(level());
    l.ambient_k = l.rgb ? ChannelK{k(400), k(400), k(400)} : same_k(k(400));
    l.diffuse_k = l.rgb ? ChannelK{k(1000), k(1000), k(1000)} : same_k(k(1000));
    if (random() % 2 == 0) l.specular_k = same_k(k(800));
    constexpr std::int32_t kShininess[] = {1, 8, 32, 128, 1024};
    l.shininess = kShininess[random() % 5];
    if (random() % 4 == 0) l.distance_k = Q16{static_cast<std::int32_t>(random() % (4 * 65536))};
    if (random() % 5 == 0) l.range = RangePolicy::frame_max;
    return l;
}

bool has_specular(const Lighting& l) { return l.specular_k[0].raw > 0 || l.specular_k[1].raw > 0 || l.specular_k[2].raw > 0; }

double length(const Vec3q16& v) {
    const double x = v.x / 65536.0, y = v.y / 65536.0, z = v.z / 65536.0;
    return std::sqrt(x * x + y * y + z * z);
}

class RandomScenes : public testing::TestWithParam<int> {};

TEST_P(RandomScenes, KeepInvariantsAndStayCloseToFloat) {
    Bodies bodies;
    for (const char* name : {"fer/kocka.obj", "fer/tetrahedron.obj", "real/icosahedron.obj", "fer/teddy.obj",
                             "real/bunny.obj", "real/spider.obj"}) {
        std::string text, error;
        ASSERT_TRUE(read_file(test::model_path(name), text, error)) << error;
        ASSERT_NO_FATAL_FAILURE(add_body(bodies, text, name));
    }
    const int chunk = GetParam();
    std::mt19937_64 random(0x5eed0000u + static_cast<std::uint64_t>(chunk));
    for (int g = 0; g < 40; ++g) ASSERT_NO_FATAL_FAILURE(add_body(bodies, generated_body(random), "generated"));

    int in_range = 0;
    for (int scene_index = 0; scene_index < 1000; ++scene_index) {
        SCOPED_TRACE("chunk " + std::to_string(chunk) + " scene " + std::to_string(scene_index));
        const std::size_t b = static_cast<std::size_t>(random() % bodies.core.size());
        RenderOptions options;
        options.width = 1 + static_cast<int>(random() % 96);
        options.height = 1 + static_cast<int>(random() % 96);
        Scene& scene = options.scene;
        scene.mode = static_cast<ShadeMode>(random() % 4);
        scene.cull = static_cast<CullMode>(random() % 3);
        scene.perspective_correct = random() % 4 == 0;
        scene.camera.eye = random_point(random, random() % 4 == 0 ? 1.5 : 6.0);
        scene.camera.target = random_point(random, 0.5);
        scene.camera.up = random_point(random, 1.0);
        if (random() % 2 == 1) scene.camera.projection = Projection::field_of_view(Q16{static_cast<std::int32_t>((10 + random() % 150) << 16)});
        scene.lighting = random_lighting(random);

        const auto text = [](const Vec3q16& v) {
            return q16_decimal(v.x) + "," + q16_decimal(v.y) + "," + q16_decimal(v.z);
        };
        const Lighting& lighting = scene.lighting;
        SCOPED_TRACE("body " + std::to_string(b) + ", " + std::to_string(options.width) + "x" +
                     std::to_string(options.height) + ", mode " + std::to_string(static_cast<int>(scene.mode)) +
                     ", cull " + std::to_string(static_cast<int>(scene.cull)) + ", --eye " + text(scene.camera.eye) +
                     " --target " + text(scene.camera.target) + " --up " + text(scene.camera.up) + " --fov " +
                     q16_decimal(scene.camera.projection.vertical_degrees.raw) + (scene.perspective_correct ? " --perspective" : "") +
                     ", " + std::to_string(lighting.light_count) + " lights (first " + text(lighting.lights[0].position) +
                     "), rgb " + std::to_string(lighting.rgb) + ", n " + std::to_string(lighting.shininess) + ", distance " +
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
        const auto problem = render_into(bodies.core[b], scene, target, stats);
        if (problem) {
            // Only a camera the core refuses (view-up parallel to the view, eye at the view point).
            ASSERT_NE(problem->find("view"), std::string::npos) << *problem;
            continue;
        }
        ASSERT_EQ(stats.culled + stats.rejected + stats.drawn, stats.triangles);
        if (stats.drawn == 0) {
            for (std::size_t i = 0; i < pixels; ++i) ASSERT_EQ(depth[kCanary + i], kDepthFar);
        }
        // The same bits again, and in bands of any height.
        Frame whole, again, banded;
        ASSERT_FALSE(render_frame(bodies.core[b], options, whole));
        ASSERT_FALSE(render_frame(bodies.core[b], options, again));
        ASSERT_EQ(whole.pixels, again.pixels);
        RenderOptions in_bands = options;
        in_bands.band_rows = 1 + static_cast<int>(random() % static_cast<std::uint64_t>(options.height));
        ASSERT_FALSE(render_frame(bodies.core[b], in_bands, banded));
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
        ASSERT_FALSE(compare_scene(bodies.core[b], bodies.reference[b], options, result));
        const LevelMetrics& m = result.levels;
        // A face seen edge-on may be kept by one cull decision and not the other (a few pixels).
        const double slack = 4 + 0.002 * static_cast<double>(m.covered_int);
        EXPECT_EQ(result.vertex_drawable_mismatch, 0u);
        EXPECT_LE(result.vertex_err_px, 1.0 / 64);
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
            std::string error;
            write_file_atomic(path, {reinterpret_cast<const unsigned char*>(bodies.texts[b].data()), bodies.texts[b].size()},
                              error);
            ADD_FAILURE() << "body written to " << path;
            return;
        }
    }
    RecordProperty("scenes_in_range", in_range);
    EXPECT_GT(in_range, 300);
}

INSTANTIATE_TEST_SUITE_P(Chunks, RandomScenes, testing::Range(0, 10));

} // namespace
} // namespace fxr::host
