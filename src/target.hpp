// Targets: where the rasteriser's pixels go. A target holds a colour plane and a 16-bit depth
// buffer of width x rows, row-major, in the caller's storage: the whole frame, or the band of its
// rows given by `band` (strip rendering, band.hpp). The rasteriser needs only:
//   width, height                   the frame in pixels
//   band                            the frame rows held (optional: every row)
//   bool depth_closer(i, depth16)   depth test (less) and, when it passes, the depth write
//   void put(i, level)              the pixel at index i = (y - band.begin) * width + x gets
//                                   intensity 0-255 (one channel: the surface's palette)
//   void put_color(i, Rgb888)       ... gets per-channel levels (rgb lighting)
// and render() tells it which face the next pixels belong to:
//   void begin_face(face)           index of the triangle in the body
// A target may also offer writer(): a small copy with the same depth_closer and put over raw
// pointers, which the rasteriser's inner loops use. As a local it keeps the pointers in registers;
// through the target's spans they would be loaded again after every 16-bit store. A writer may
// offer pen(level) too: an object whose put(i) writes that level, its colour looked up once.
#pragma once

#include <cstdint>
#include <span>

#include "band.hpp"
#include "color.hpp"

namespace fxr {

// Depth buffer, Q0.16: 0 at the near plane, 0xFFFF at the far plane, linear in 1/z. Sixteen bits
// halve the memory of 32 (115 KB at 240x240, the budget of a small board) and resolve, for the
// default scene (near 1.59, far 5.05 units), 1.7e-5 units at the near end and 1.7e-4 at the far
// end: 1/6000 of the body, well below any feature of the shipped bodies at 240 pixels.
inline constexpr std::uint16_t kDepthFar = 0xFFFF;

// The depth test on a raw pointer: less passes, and writes.
inline bool depth_test_and_write(std::uint16_t* depth, std::size_t i, std::uint16_t depth16) {
    if (depth16 >= depth[i]) return false;
    depth[i] = depth16;
    return true;
}

struct DepthBuffer {
    std::span<std::uint16_t> depth;

    bool closer(std::size_t i, std::uint16_t depth16) { return depth_test_and_write(depth.data(), i, depth16); }
    void clear() {
        for (std::uint16_t& d : depth) d = kDepthFar;
    }
};

// The RGB565 frame: each level is looked up in the surface colour's palette.
struct Rgb565Target {
    std::span<std::uint16_t> pixels;
    DepthBuffer depth_buffer;
    int width;
    int height;
    const Palette* palette;
    RowRange band = kEveryRow;

    bool depth_closer(std::size_t i, std::uint16_t depth16) { return depth_buffer.closer(i, depth16); }
    void begin_face(std::uint32_t) {}
    void put(std::size_t i, std::uint8_t level) { pixels[i] = palette->entries[level]; }
    void put_color(std::size_t i, Rgb888 levels) { pixels[i] = pack_rgb565(levels); }

    struct Pen {
        std::uint16_t* pixels;
        std::uint16_t colour;
        void put(std::size_t i) const { pixels[i] = colour; }
    };
    struct Writer {
        std::uint16_t* pixels;
        std::uint16_t* depth;
        const std::uint16_t* palette;
        bool depth_closer(std::size_t i, std::uint16_t depth16) { return depth_test_and_write(depth, i, depth16); }
        void put(std::size_t i, std::uint8_t level) { pixels[i] = palette[level]; }
        void put_color(std::size_t i, Rgb888 levels) { pixels[i] = pack_rgb565(levels); }
        Pen pen(std::uint8_t level) const { return {pixels, palette[level]}; }
    };
    Writer writer() const { return {pixels.data(), depth_buffer.depth.data(), palette->entries.data()}; }
    void clear(std::uint16_t background) {
        for (std::uint16_t& p : pixels) p = background;
        depth_buffer.clear();
    }
};

// The 8-bit intensity frame: the levels themselves, before colour and RGB565 rounding (used to
// measure the core's accuracy). Coverage is where the depth buffer is nearer than kDepthFar.
struct Intensity8Target {
    std::span<std::uint8_t> levels;
    DepthBuffer depth_buffer;
    int width;
    int height;
    RowRange band = kEveryRow;

    bool depth_closer(std::size_t i, std::uint16_t depth16) { return depth_buffer.closer(i, depth16); }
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
    Writer writer() const { return {levels.data(), depth_buffer.depth.data()}; }
    void clear() {
        for (std::uint8_t& l : levels) l = 0;
        depth_buffer.clear();
    }
};

// The three channels' levels before RGB565 rounding (rgb lighting), for measuring accuracy: pixel i
// at levels[3i .. 3i+2] = R, G, B. A one-channel level is stored in all three.
struct Levels888Target {
    std::span<std::uint8_t> levels;  // 3 * width * rows
    DepthBuffer depth_buffer;
    int width;
    int height;
    RowRange band = kEveryRow;

    bool depth_closer(std::size_t i, std::uint16_t depth16) { return depth_buffer.closer(i, depth16); }
    void begin_face(std::uint32_t) {}
    void put(std::size_t i, std::uint8_t level) { put_color(i, {level, level, level}); }
    void put_color(std::size_t i, Rgb888 c) {
        levels[3 * i] = c.r;
        levels[3 * i + 1] = c.g;
        levels[3 * i + 2] = c.b;
    }
    void clear() {
        for (std::uint8_t& l : levels) l = 0;
        depth_buffer.clear();
    }
};

// Which face covers each pixel (kNoFace where none): for picking, and for telling apart, when
// comparing with a float renderer, pixels that show another face from pixels shaded differently.
inline constexpr std::uint32_t kNoFace = 0xFFFFFFFF;

struct FaceIdTarget {
    std::span<std::uint32_t> faces;
    DepthBuffer depth_buffer;
    int width;
    int height;
    RowRange band = kEveryRow;
    std::uint32_t current_face = kNoFace;

    bool depth_closer(std::size_t i, std::uint16_t depth16) { return depth_buffer.closer(i, depth16); }
    void begin_face(std::uint32_t face) { current_face = face; }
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
    Writer writer() const { return {faces.data(), depth_buffer.depth.data(), current_face}; }
    void clear() {
        for (std::uint32_t& f : faces) f = kNoFace;
        depth_buffer.clear();
    }
};

// The target's writer() where it has one, else the target itself.
template <typename Target>
constexpr decltype(auto) writer_of(Target& target) {
    if constexpr (requires { target.writer(); }) {
        return target.writer();
    } else {
        return (target);
    }
}

// A pen for `level` from `out` (a writer or a target): its own where it has one, else one that
// calls out.put(i, level).
template <typename Out>
struct LevelPen {
    Out* out;
    std::uint8_t level;
    void put(std::size_t i) const { out->put(i, level); }
};
template <typename Out>
constexpr auto pen_of(Out& out, std::uint8_t level) {
    if constexpr (requires { out.pen(level); }) {
        return out.pen(level);
    } else {
        return LevelPen<Out>{&out, level};
    }
}

} // namespace fxr
