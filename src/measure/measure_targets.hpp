// Targets that only measurement needs (fxr compare, the accuracy tests, the scene tests): the
// levels before colour and RGB565 rounding, and which face covers each pixel. In their own library,
// fxr_measure, so that a program rendering RGB565 neither compiles nor links them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include <fxr/color.hpp>
#include <fxr/config.hpp>
#include <fxr/render.hpp>
#include <fxr/scenes.hpp>
#include <fxr/target.hpp>

FXR_BEGIN_NAMESPACE

// The 8-bit intensity frame: the levels themselves, before colour and RGB565 rounding (used to
// measure the core's accuracy). Coverage is where the depth buffer is nearer than kDepthFar.
struct Intensity8Target {
    std::span<std::uint8_t> levels;
    std::span<std::uint16_t> depth;
    int width;
    int height;
    RowRange band = kEveryRow;

    std::size_t pixels_held() const { return levels.size() < depth.size() ? levels.size() : depth.size(); }
    bool depth_closer(std::size_t i, std::uint16_t depth16) { return depth_test_and_write(depth.data(), i, depth16); }
    void begin_face(std::uint32_t) {}
    void put(std::size_t i, std::uint8_t level) { levels[i] = level; }
    void put_color(std::size_t i, Rgb888 c) { levels[i] = c.r; }  // channel 0

    struct Writer {
        std::uint8_t* levels;
        std::uint16_t* depth;
        bool depth_closer(std::size_t i, std::uint16_t depth16) { return depth_test_and_write(depth, i, depth16); }
        void put(std::size_t i, std::uint8_t level) { levels[i] = level; }
        void put_color(std::size_t i, Rgb888 c) { levels[i] = c.r; }
    };
    Writer writer() const { return {levels.data(), depth.data()}; }
    void clear() {
        for (std::uint8_t& l : levels) l = 0;
        clear_depth(depth);
    }
};

// The three channels' levels before RGB565 rounding (rgb lighting), for measuring accuracy: pixel i
// at levels[3i .. 3i+2] = R, G, B. A one-channel level is stored in all three.
struct Levels888Target {
    std::span<std::uint8_t> levels;  // 3 * width * rows
    std::span<std::uint16_t> depth;
    int width;
    int height;
    RowRange band = kEveryRow;

    std::size_t pixels_held() const { return levels.size() / 3 < depth.size() ? levels.size() / 3 : depth.size(); }
    bool depth_closer(std::size_t i, std::uint16_t depth16) { return depth_test_and_write(depth.data(), i, depth16); }
    void begin_face(std::uint32_t) {}
    void put(std::size_t i, std::uint8_t level) { put_color(i, {level, level, level}); }
    void put_color(std::size_t i, Rgb888 c) {
        levels[3 * i] = c.r;
        levels[3 * i + 1] = c.g;
        levels[3 * i + 2] = c.b;
    }
    void clear() {
        for (std::uint8_t& l : levels) l = 0;
        clear_depth(depth);
    }
};

// Which face covers each pixel (kNoFace where none): for picking, and for telling apart, when
// comparing with a float renderer, pixels that show another face from pixels shaded differently.
inline constexpr std::uint32_t kNoFace = 0xFFFFFFFF;

struct FaceIdTarget {
    std::span<std::uint32_t> faces;
    std::span<std::uint16_t> depth;
    int width;
    int height;
    RowRange band = kEveryRow;
    std::uint32_t current_face = kNoFace;
    // Added to the body's face numbers: render_scene numbers the faces of the whole scene, body k's
    // following those of bodies 0 .. k-1.
    std::uint32_t face_offset = 0;

    std::size_t pixels_held() const { return faces.size() < depth.size() ? faces.size() : depth.size(); }
    bool depth_closer(std::size_t i, std::uint16_t depth16) { return depth_test_and_write(depth.data(), i, depth16); }
    void begin_face(std::uint32_t face) { current_face = face_offset + face; }
    void put(std::size_t i, std::uint8_t) { faces[i] = current_face; }
    void put_color(std::size_t i, Rgb888) { faces[i] = current_face; }

    struct Writer {
        std::uint32_t* faces;
        std::uint16_t* depth;
        std::uint32_t face;
        bool depth_closer(std::size_t i, std::uint16_t depth16) { return depth_test_and_write(depth, i, depth16); }
        void put(std::size_t i, std::uint8_t) { faces[i] = face; }
        void put_color(std::size_t i, Rgb888) { faces[i] = face; }
    };
    Writer writer() const { return {faces.data(), depth.data(), current_face}; }
    void clear() {
        for (std::uint32_t& f : faces) f = kNoFace;
        clear_depth(depth);
    }
};

FXR_END_NAMESPACE
