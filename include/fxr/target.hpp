// Targets: where the rasteriser's pixels go. A target holds a colour plane and a 16-bit depth
// buffer of width x rows, row-major, in the caller's storage: the whole frame, or a band of its rows
// (strip rendering, render_bands). Three are built in (RGB565, 8-bit grey, 4-bit grey nearest or
// dithered); for a pixel format of your own, PixelTarget<Format> below is a whole target once the
// format says how a shaded pixel is stored (the concept PixelFormat); custom_target.hpp says how to
// compile the pipeline for it, or for a target written out member by member.
//
// What render() needs of a target (the concept Target below says it to the compiler):
//   width, height                   the frame in pixels (1 .. kMaxFrameSide each)
//   band                            the frame rows held (optional; without it every row)
//   depth                           the depth buffer, one entry per pixel held
//   bool depth_closer(i, depth16)   the depth test (less) and, when it passes, the depth write
//   void put(i, level)              pixel i = (y - band.begin) * width + x gets intensity 0-255
//                                   (one-channel lighting: the surface's palette colours it)
//   void put_color(i, Rgb888)       ... gets per-channel levels (rgb lighting)
//   void put_rgb565(i, c)           ... gets an RGB565 colour (textured faces; optional: without
//                                   it, put_color of the colour's 8-bit levels, expand_rgb565)
//   void begin_face(face)           the index in the body of the triangle drawn next
//   std::size_t pixels_held()       pixels its colour plane and depth buffer both hold
// and, for strip rendering (render_bands), a `band` member and clear(). It may offer writer(): a
// small copy with the same depth_closer / put over raw pointers, which the inner loops keep in
// registers (through the spans they would be reloaded after every store), with pen(level): an
// object whose put(i) writes that level, its colour looked up once.
#pragma once

#include <fxr/config.hpp>  // first: below C++20 it stops with what fxr needs

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>

#include <fxr/color.hpp>

FXR_BEGIN_NAMESPACE

// Rows of the frame a target holds: its pixel at frame row y, column x is at index
// (y - begin) * width + x.
struct RowRange {
    int begin;  // first frame row held, >= 0
    int end;    // one past the last
};
inline constexpr RowRange kEveryRow{0, 0x7FFFFFFF};

// The contract above, for the compiler: render() and render_scene() take a Target, render_bands()
// and render_scene_bands() a BandTarget, so a type that lacks a member fails at the call, naming the
// requirement it does not meet, not inside the pipeline. A target of your own can check itself:
//   static_assert(fxr::BandTarget<MyTarget>);
template <typename T>
concept Target = requires(T& target, const T& held, std::size_t i, std::uint16_t depth16, std::uint8_t level,
                          Rgb888 levels, std::uint32_t face) {
    { held.width } -> std::convertible_to<int>;
    { held.height } -> std::convertible_to<int>;
    { held.pixels_held() } -> std::convertible_to<std::size_t>;
    {std::span<std::uint16_t>(target.depth)};
    { target.depth_closer(i, depth16) } -> std::same_as<bool>;
    target.put(i, level);
    target.put_color(i, levels);
    target.begin_face(face);
};
template <typename T>
concept BandTarget = Target<T> && requires(T& target) {
    target.band = RowRange{0, 1};
    target.clear();
};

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

// A target over a pixel format of your own: PixelTarget<Format> has every member the concepts
// Target and BandTarget name, written once; the format says only how a shaded pixel is stored.
// A format (the concept PixelFormat) is a small struct with
//   using Stored = ...;                          the colour plane's element (a pixel, a byte of
//                                                several, one of several channels)
//   static constexpr Stored kBackground          what clear() fills the plane with by default
//   static constexpr std::size_t pixels_in(n)    the pixels n elements of the plane hold
//   void put(Stored* plane, PlaneRows rows, std::size_t i, std::uint8_t level) const
//                                                pixel i gets intensity 0-255 (one-channel lighting)
//   void put_color(Stored* plane, PlaneRows rows, std::size_t i, Rgb888 levels) const
//                                                ... gets per-channel levels (rgb lighting, textures)
// and, if it keeps state per face, void begin_face(std::uint32_t face). Its data members are the
// format's parameters, set through the target's `format`. examples/custom_target/ is one.

// Where pixel i of a colour plane lies in the frame: row i / width of the plane, which is frame row
// first_row + i / width, column i % width. A format whose stored value depends on the position (a
// dither, a page layout) takes it from here.
struct PlaneRows {
    std::size_t width;      // pixels a row, >= 1
    std::size_t first_row;  // frame row of the plane's first row, >= 0
};

template <typename F>
concept PixelFormat = requires(const F& format, typename F::Stored* plane, PlaneRows rows, std::size_t i,
                               std::uint8_t level, Rgb888 levels) {
    { F::kBackground } -> std::convertible_to<typename F::Stored>;
    { F::pixels_in(i) } -> std::convertible_to<std::size_t>;
    format.put(plane, rows, i, level);
    format.put_color(plane, rows, i, levels);
};

// What the rasteriser's inner loops write through (target.hpp's writer()): the plane and the depth
// buffer as raw pointers, the format and the rows by value, so that they stay in registers.
template <PixelFormat Format>
struct PixelWriter {
    typename Format::Stored* pixels;
    std::uint16_t* depth;
    Format format = {};
    PlaneRows rows = {1, 0};

    bool depth_closer(std::size_t i, std::uint16_t depth16) { return depth_test_and_write(depth, i, depth16); }
    void put(std::size_t i, std::uint8_t level) { format.put(pixels, rows, i, level); }
    void put_color(std::size_t i, Rgb888 levels) { format.put_color(pixels, rows, i, levels); }
};

// A frame (or a band of its rows) in the format `Format`, in the caller's storage. For example
// (examples/custom_target/mono_pages_target.hpp)
//   fxr::PixelTarget<MonoPages> frame{.pixels = pages, .depth = depth, .width = 128, .height = 64};
template <PixelFormat Format>
struct PixelTarget {
    using Stored = typename Format::Stored;
    std::span<Stored> pixels;        // the colour plane: Format::pixels_in(size) >= width * rows held
    std::span<std::uint16_t> depth;  // width * rows held
    int width = 0;
    int height = 0;
    RowRange band = kEveryRow;                // rows held (render_bands sets it)
    Stored background = Format::kBackground;  // what clear() fills every element of the plane with
    Format format = {};                       // the format's parameters and state

    std::size_t pixels_held() const {
        const std::size_t held = Format::pixels_in(pixels.size());
        return held < depth.size() ? held : depth.size();
    }
    bool depth_closer(std::size_t i, std::uint16_t depth16) { return depth_test_and_write(depth.data(), i, depth16); }
    void begin_face(std::uint32_t face) {
        if constexpr (requires { format.begin_face(face); }) format.begin_face(face);
    }
    void put(std::size_t i, std::uint8_t level) { format.put(pixels.data(), plane_rows(), i, level); }
    void put_color(std::size_t i, Rgb888 levels) { format.put_color(pixels.data(), plane_rows(), i, levels); }
    void clear() {
        for (Stored& p : pixels) p = background;
        clear_depth(depth);
    }

    using Writer = PixelWriter<Format>;
    Writer writer() const { return {pixels.data(), depth.data(), format, plane_rows()}; }
    // Where the plane's pixels lie in the frame (PlaneRows), for the format.
    PlaneRows plane_rows() const {
        return {static_cast<std::size_t>(width > 0 ? width : 1),
                static_cast<std::size_t>(band.begin > 0 ? band.begin : 0)};
    }
};

// The RGB565 frame: each level is looked up in the surface colour's palette (color.hpp), RGB
// lighting packed directly. For example
//   fxr::Rgb565Target frame{.pixels = pixels, .depth = depth, .width = 240, .height = 240};
struct Rgb565Target {
    std::span<std::uint16_t> pixels;  // width * rows held
    std::span<std::uint16_t> depth;   // width * rows held
    int width = 0;
    int height = 0;
    const Palette* palette = &kDefaultPalette;                   // the surface colour
    RowRange band = kEveryRow;                                   // rows held (render_bands sets it)
    std::uint16_t background = pack_rgb565(kDefaultBackground);  // what clear() fills the pixels with

    std::size_t pixels_held() const { return pixels.size() < depth.size() ? pixels.size() : depth.size(); }
    bool depth_closer(std::size_t i, std::uint16_t depth16) { return depth_test_and_write(depth.data(), i, depth16); }
    void begin_face(std::uint32_t) {}
    void put(std::size_t i, std::uint8_t level) { pixels[i] = palette->entries[level]; }
    void put_color(std::size_t i, Rgb888 levels) { pixels[i] = pack_rgb565(levels); }
    void put_rgb565(std::size_t i, std::uint16_t c) { pixels[i] = c; }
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
        void put_rgb565(std::size_t i, std::uint16_t c) { pixels[i] = c; }
        Pen pen(std::uint8_t level) const { return {pixels, palette[level]}; }
    };
    Writer writer() const { return {pixels.data(), depth.data(), palette->entries.data()}; }
};

// An 8-bit grey frame (monochrome and grey-scale displays): the 0-255 level itself; RGB lighting
// as its luma (color.hpp).
struct Gray8Target {
    std::span<std::uint8_t> levels;  // width * rows held
    std::span<std::uint16_t> depth;  // width * rows held
    int width = 0;
    int height = 0;
    RowRange band = kEveryRow;
    std::uint8_t background = luma(kDefaultBackground);

    std::size_t pixels_held() const { return levels.size() < depth.size() ? levels.size() : depth.size(); }
    bool depth_closer(std::size_t i, std::uint16_t depth16) { return depth_test_and_write(depth.data(), i, depth16); }
    void begin_face(std::uint32_t) {}
    void put(std::size_t i, std::uint8_t level) { levels[i] = level; }
    void put_color(std::size_t i, Rgb888 c) { levels[i] = luma(c); }
    void put_rgb565(std::size_t i, std::uint16_t c) { levels[i] = luma(expand_rgb565(c)); }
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
        void put_rgb565(std::size_t i, std::uint16_t c) { levels[i] = luma(expand_rgb565(c)); }
    };
    Writer writer() const { return {levels.data(), depth.data()}; }
};

// A 4-bit grey frame, two pixels a byte with the left pixel in the high nibble: the memory format
// of grey-scale OLED controllers (SSD0323, SSD1322), so that a band goes to the display as it is.
// Pixel i is nibble i of `bytes` (byte i / 2, high nibble when i is even): with an even width each
// row is width / 2 bytes (64 for a 128-pixel row). A level 0-255 (RGB lighting: Gray8Target's luma)
// becomes the nibble
//   nearest   (15 level + 127) / 255: the nearest of the 16 levels 17 n (no level is half-way);
//             v >> 4 would be a level off for 56 of the 256 levels, darker at the dark end (10:
//             0.59, v >> 4 gives 0) and brighter at the bright end (245: 14.41, v >> 4 gives 15)
//   dithered  with `dither`: (480 level + 510 b + 255) / 8160 = floor(15 level / 255 + (b + 1/2) / 16)
//             with b = kBayer4[y % 4][x % 4] (0-15), an ordered dither: over a 4x4 block of one
//             level the 16 nibbles sum to 16 * 15 level / 255 within 1/2, so a smooth shade keeps
//             its mean; 0 stays 0 and 255 stays 15. It costs a division by the width per pixel.
// The display shows nibble n as grey 17 n.
inline constexpr std::uint8_t kBayer4[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

constexpr std::uint8_t gray4_nearest(std::uint8_t level) {
    return static_cast<std::uint8_t>((15u * level + 127u) / 255u);
}
constexpr std::uint8_t gray4_dithered(std::uint8_t level, std::uint8_t bayer) {
    return static_cast<std::uint8_t>((480u * level + 510u * bayer + 255u) / 8160u);
}
// Pixel i of packed 4-bit grey set to `nibble` (0-15).
inline void put_nibble(std::uint8_t* bytes, std::size_t i, std::uint8_t nibble) {
    std::uint8_t& pair = bytes[i / 2];
    const unsigned n = nibble;
    pair = static_cast<std::uint8_t>(i % 2 == 0 ? (pair & 0x0Fu) | n << 4 : (pair & 0xF0u) | n);
}

// One type for both roundings (`dither` a run-time choice, a branch per pixel): the library
// compiles the pipeline once for it, not twice.
struct Gray4Target {
    std::span<std::uint8_t> bytes;   // (width * rows held + 1) / 2
    std::span<std::uint16_t> depth;  // width * rows held
    int width = 0;
    int height = 0;
    RowRange band = kEveryRow;
    std::uint8_t background = gray4_nearest(luma(kDefaultBackground));  // the nibble clear() fills with, 0-15
    bool dither = false;  // the ordered 4x4 dither instead of the nearest nibble

    std::size_t pixels_held() const { return 2 * bytes.size() < depth.size() ? 2 * bytes.size() : depth.size(); }
    bool depth_closer(std::size_t i, std::uint16_t depth16) { return depth_test_and_write(depth.data(), i, depth16); }
    void begin_face(std::uint32_t) {}
    void put(std::size_t i, std::uint8_t level) { writer().put(i, level); }
    void put_color(std::size_t i, Rgb888 c) { writer().put(i, luma(c)); }
    void clear() {
        const std::uint8_t pair = static_cast<std::uint8_t>((background & 0x0Fu) * 0x11u);
        for (std::uint8_t& b : bytes) b = pair;
        clear_depth(depth);
    }

    struct Writer {
        std::uint8_t* bytes;
        std::uint16_t* depth;
        std::size_t width;      // >= 1
        std::size_t first_row;  // the band's first frame row
        bool dither;
        bool depth_closer(std::size_t i, std::uint16_t depth16) { return depth_test_and_write(depth, i, depth16); }
        void put(std::size_t i, std::uint8_t level) {
            if (!dither) return put_nibble(bytes, i, gray4_nearest(level));
            const std::size_t row = i / width, x = i - row * width, y = first_row + row;
            put_nibble(bytes, i, gray4_dithered(level, kBayer4[y % 4][x % 4]));
        }
        void put_color(std::size_t i, Rgb888 c) { put(i, luma(c)); }
    };
    Writer writer() const {
        return {bytes.data(), depth.data(), static_cast<std::size_t>(width > 0 ? width : 1),
                static_cast<std::size_t>(band.begin > 0 ? band.begin : 0), dither};
    }
};

FXR_END_NAMESPACE
