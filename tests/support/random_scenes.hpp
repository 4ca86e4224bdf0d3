// Random scenes and bodies for the random-scene test (on the host) and tests/cross/frames.cpp (the
// same scenes on Arm): generated from a std::mt19937_64 by its raw outputs only (the standard fixes
// those, not its distributions), so a seed gives the same scenes on every CPU.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include <fxr/fxr.hpp>

#include "scene_options.hpp"

namespace fxr::host {

// A random body: a soup of triangles over a few random points (slivers, repeated corners and
// mixed winding included); all points at one place makes a body the loader refuses, so it is
// retried.
inline std::string generated_body(std::mt19937_64& random) {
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
        // One coordinate after another: the operands of + have no order of their own.
        const std::string x = decimal(range), y = decimal(range), z = decimal(range);
        text += "v " + x + " " + y + " " + z + "\n";
    }
    const int faces = 1 + static_cast<int>(random() % 40);
    for (int f = 0; f < faces; ++f) {
        text += "f";
        for (int k = 0; k < 3; ++k) text += " " + std::to_string(1 + random() % static_cast<std::uint64_t>(points));
        text += "\n";
    }
    return text;
}

// A random Q16.16 scene point within `milli_units` thousandths of a unit of the origin (integers
// only: the same points on every CPU).
inline Vec3q16 random_point(std::mt19937_64& random, std::int64_t milli_units) {
    const auto c = [&] {
        const std::int64_t u = static_cast<std::int64_t>(random() % 2000001) - 1000000;  // [-1, 1] in millionths
        return static_cast<std::int32_t>(u * milli_units * kOneQ16 / 1000000000);
    };
    return {c(), c(), c()};
}

// A random lighting model: 1 to kMaxLights lights, point or directional, white at a random level
// or (RGB) coloured; random ambient, diffuse and specular coefficients; n from 1 to 1024; now and
// then the distance term and the frame-max range policy.
inline Lighting random_lighting(std::mt19937_64& random) {
    Lighting l;
    const auto k = [&random](int most_thousandths) {
        return Q15{
            static_cast<std::int32_t>(random() % static_cast<std::uint64_t>(most_thousandths + 1) * kOneQ15 / 1000)};
    };
    const auto level = [&random] { return static_cast<std::int32_t>(random() % 256); };
    l.rgb = random() % 3 == 0;
    const std::uint64_t most = random() % 4 == 0 ? kMaxLights : 2;  // sequenced: the operands of % are not
    l.light_count = 1 + static_cast<std::int32_t>(random() % most);
    for (int i = 0; i < l.light_count; ++i) {
        const ChannelLevels levels = l.rgb ? ChannelLevels{level(), level(), level()} : same_level(level());
        Vec3q16 position = random_point(random, 8000);
        if (position == Vec3q16{}) position.z = kOneQ16;
        l.lights[static_cast<std::size_t>(i)] = random() % 3 == 0 ? directional_light(position, levels)
                                                                  : point_light(position, levels);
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

inline bool has_specular(const Lighting& l) {
    return l.specular_k[0].raw > 0 || l.specular_k[1].raw > 0 || l.specular_k[2].raw > 0;
}

// A random frame size (1-96 each way), mode, culling, interpolation, camera and lighting.
inline void random_scene(std::mt19937_64& random, SceneOptions& options) {
    options.width = 1 + static_cast<int>(random() % 96);
    options.height = 1 + static_cast<int>(random() % 96);
    Scene& scene = options.scene;
    scene.mode = static_cast<ShadeMode>(random() % 4);
    scene.cull = static_cast<CullMode>(random() % 3);
    scene.perspective_correct = random() % 4 == 0;
    scene.camera.eye = random_point(random, random() % 4 == 0 ? 1500 : 6000);
    scene.camera.target = random_point(random, 500);
    scene.camera.up = random_point(random, 1000);
    if (random() % 2 == 1) {
        scene.camera.projection =
            Projection::field_of_view(Q16{static_cast<std::int32_t>((10 + random() % 150) << 16)});
    }
    scene.lighting = random_lighting(random);
    // Textured bodies: lit, unlit or without their textures, perspective-correct or linear.
    scene.texturing.use = static_cast<TextureUse>(random() % 3);
    scene.texturing.perspective = random() % 4 != 0;
}

}  // namespace fxr::host
