// Targets: where the rasteriser's pixels go. A target holds a colour plane and a 16-bit depth
// buffer of width x rows, row-major, in the caller's storage: the whole frame, or a band of its rows
// (strip rendering, render_bands). Two are built in; custom_target.hpp says how to write your own.
//
// What render() needs of a target:
//   width, height                   the frame in pixels (1 .. kMaxFrameSide each)
//   band                            the frame rows held (optional; without it every row)
//   depth                           the depth buffer, one entry per pixel held
//   bool depth_closer(i, depth16)   the depth test (less) and, when it passes, the depth write
//   void put(i, level)              pixel i = (y - band.begin) * width + x gets intensity 0-255
//                                   (one-channel lighting: the surface's palette colours it)
//   void put_color(i, Rgb888)       ... gets per-channel levels (rgb lighting)
//   void begin_face(face)           the index in the body of the triangle drawn next
//   std::size_t pixels_held()       pixels its colour plane and depth buffer both hold
// and, for strip rendering (render_bands), a `band` member and clear(). It may offer writer(): a
// small copy with the same depth_closer / put over raw pointers, which the inner loops keep in
// registers (through the spans they would be reloaded after every store), with pen(level): an
// object whose put(i) writes that level, its colour looked up once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include <fxr/color.hpp>
#include <fxr/config.hpp>

FXR_BEGIN_NAMESPACE

// Rows of the frame a target holds: its pixel at frame row y, column x is at index
// (y - begin) * width + x.
struct RowRange {
    int begin;  // first frame row held, >= 0
    int end;    // one past the last
};
inline constexpr RowRange kEveryRow{0, 0x7FFFFFFF};

// The frame rows `target` holds: its band, ending at the frame's last row at most.
template <typename Target>
constexpr RowRange rows_held(const Target& target) {
    if constexpr (requires { target.band; }) {
        return {target.band.begin, target.band.end > target.height ? target.height : target.band.end};
    } else {
        return {0, target.height};
    }
}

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

inline void clear_depth(std::span<std::uint16_t> depth) {
    for (std::uint16_t& d : depth) d = kDepthFar;
}

// The RGB565 frame: each level is looked up in the surface colour's palette (color.hpp), RGB
// lighting packed directly. For example
//   fxr::Rgb565Target frame{.pixels = pixels, .depth = depth, .width = 240, .height = 240};
struct Rgb565Target {
    std::span<std::uint16_t> pixels;  // width * rows held
    std::span<std::uint16_t> depth;   // width * rows held
    int width = 0;
    int height = 0;
    const Palette* palette = &kWhitePalette;  // the surface colour
    RowRange band = kEveryRow;                // rows held (render_bands sets it)
    std::uint16_t background = 0;             // what clear() fills the pixels with

    std::size_t pixels_held() const { return pixels.size() < depth.size() ? pixels.size() : depth.size(); }
    bool depth_closer(std::size_t i, std::uint16_t depth16) { return depth_test_and_write(depth.data(), i, depth16); }
    void begin_face(std::uint32_t) {}
    void put(std::size_t i, std::uint8_t level) { pixels[i] = palette->entries[level]; }
    void put_color(std::size_t i, Rgb888 levels) { pixels[i] = pack_rgb565(levels); }
    void clear() {
        for (std::uint16_t& p : pixels) p = background;
        clear_depth(depth);
    }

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
    Writer writer() const { return {pixels.data(), depth.data(), palette->entries.data()}; }
};

// An 8-bit grey frame (monochrome and grey-scale displays): the 0-255 level itself; RGB lighting
// as its luma, (77 R + 150 G + 29 B + 128) / 256 (BT.601's weights in 1/256).
struct Gray8Target {
    std::span<std::uint8_t> levels;   // width * rows held
    std::span<std::uint16_t> depth;   // width * rows held
    int width = 0;
    int height = 0;
    RowRange band = kEveryRow;
    std::uint8_t background = 0;

    static constexpr std::uint8_t luma(Rgb888 c) {
        return static_cast<std::uint8_t>((77u * c.r + 150u * c.g + 29u * c.b + 128u) >> 8);
    }
    std::size_t pixels_held() const { return levels.size() < depth.size() ? levels.size() : depth.size(); }
    bool depth_closer(std::size_t i, std::uint16_t depth16) { return depth_test_and_write(depth.data(), i, depth16); }
    void begin_face(std::uint32_t) {}
    void put(std::size_t i, std::uint8_t level) { levels[i] = level; }
    void put_color(std::size_t i, Rgb888 c) { levels[i] = luma(c); }
    void clear() {
        for (std::uint8_t& l : levels) l = background;
        clear_depth(depth);
    }

    struct Writer {
        std::uint8_t* levels;
        std::uint16_t* depth;
        bool depth_closer(std::size_t i, std::uint16_t depth16) { return depth_test_and_write(depth, i, depth16); }
        void put(std::size_t i, std::uint8_t level) { levels[i] = level; }
        void put_color(std::size_t i, Rgb888 c) { levels[i] = luma(c); }
    };
    Writer writer() const { return {levels.data(), depth.data()}; }
};

FXR_END_NAMESPACE
