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

// Their formats (target.hpp's PixelFormat); each target is a PixelTarget of one, its plane
// `pixels`, cleared to the format's kBackground.

// The 8-bit intensity frame: the levels themselves, before colour and RGB565 rounding (used to
// measure the core's accuracy). Coverage is where the depth buffer is nearer than kDepthFar.
struct Intensity8Format {
    using Stored = std::uint8_t;  // the level, 0-255
    static constexpr Stored kBackground = 0;
    static constexpr std::size_t pixels_in(std::size_t levels) { return levels; }
    void put(std::uint8_t* levels, PlaneRows, std::size_t i, std::uint8_t level) const { levels[i] = level; }
    void put_color(std::uint8_t* levels, PlaneRows, std::size_t i, Rgb888 c) const { levels[i] = c.r; }  // channel 0
};
using Intensity8Target = PixelTarget<Intensity8Format>;

// The three channels' levels before RGB565 rounding (rgb lighting), for measuring accuracy: pixel i
// at pixels[3i .. 3i+2] = R, G, B. A one-channel level is stored in all three.
struct Levels888Format {
    using Stored = std::uint8_t;  // one channel's level, 0-255
    static constexpr Stored kBackground = 0;
    static constexpr std::size_t pixels_in(std::size_t levels) { return levels / 3; }
    void put(std::uint8_t* levels, PlaneRows rows, std::size_t i, std::uint8_t level) const {
        put_color(levels, rows, i, {level, level, level});
    }
    void put_color(std::uint8_t* levels, PlaneRows, std::size_t i, Rgb888 c) const {
        levels[3 * i] = c.r;
        levels[3 * i + 1] = c.g;
        levels[3 * i + 2] = c.b;
    }
};
using Levels888Target = PixelTarget<Levels888Format>;

// Which face covers each pixel (kNoFace where none): for picking, and for telling apart, when
// comparing with a float renderer, pixels that show another face from pixels shaded differently.
inline constexpr std::uint32_t kNoFace = 0xFFFFFFFF;

struct FaceIdFormat {
    using Stored = std::uint32_t;  // the face's number
    static constexpr Stored kBackground = kNoFace;
    // Added to the body's face numbers: render_scene numbers the faces of the whole scene, body k's
    // following those of bodies 0 .. k-1 (detail/scene_frame.hpp sets it).
    std::uint32_t face_offset = 0;
    std::uint32_t current_face = kNoFace;  // the face being drawn, face_offset + its number in the body

    static constexpr std::size_t pixels_in(std::size_t faces) { return faces; }
    void begin_face(std::uint32_t face) { current_face = face_offset + face; }
    void put(std::uint32_t* faces, PlaneRows, std::size_t i, std::uint8_t) const { faces[i] = current_face; }
    void put_color(std::uint32_t* faces, PlaneRows, std::size_t i, Rgb888) const { faces[i] = current_face; }
};
using FaceIdTarget = PixelTarget<FaceIdFormat>;

FXR_END_NAMESPACE
