// Targets of the float twin (float_renderer.hpp): an RGB565 frame and an 8-bit level frame, each
// with a 16-bit depth buffer, row-major, in the caller's storage. They have the members the twin's
// rasteriser and fxr::draw_line_px need (width, height, depth_closer, begin_face, put), and are the
// twin's own so that its timing does not move with the core's target.hpp.
#pragma once

#include <cstdint>
#include <span>

#include <fxr/color.hpp>

namespace fxr::bench {

// Depth, 16 bits as in the core: 0 at the near end of the work space, 0xFFFF (far, cleared) beyond.
inline constexpr std::uint16_t kFloatDepthFar = 0xFFFF;

struct FloatRgb565Target {
    std::span<std::uint16_t> pixels;
    std::span<std::uint16_t> depth;
    int width;
    int height;
    const Palette* palette;

    bool depth_closer(std::size_t i, std::uint16_t depth16) {
        if (depth16 >= depth[i]) return false;
        depth[i] = depth16;
        return true;
    }
    void begin_face(std::uint32_t) {}
    void put(std::size_t i, std::uint8_t level) { pixels[i] = palette->entries[level]; }
    void put_rgb565(std::size_t i, std::uint16_t c) { pixels[i] = c; }
    void clear(std::uint16_t background) {
        for (std::uint16_t& p : pixels) p = background;
        for (std::uint16_t& d : depth) d = kFloatDepthFar;
    }
};

// The levels themselves and the face shown at each pixel (0xFFFFFFFF where none), for comparing
// the twin's frame with the core's (host/compare_command.hpp's LevelView).
struct FloatLevelTarget {
    std::span<std::uint8_t> levels;
    std::span<std::uint32_t> faces;
    std::span<std::uint16_t> depth;
    int width;
    int height;
    std::uint32_t current_face = 0xFFFFFFFF;

    bool depth_closer(std::size_t i, std::uint16_t depth16) {
        if (depth16 >= depth[i]) return false;
        depth[i] = depth16;
        return true;
    }
    void begin_face(std::uint32_t face) { current_face = face; }
    void put(std::size_t i, std::uint8_t level) {
        levels[i] = level;
        faces[i] = current_face;
    }
    // A textured pixel as its luma (Gray8Target's).
    void put_rgb565(std::size_t i, std::uint16_t c) { put(i, luma(expand_rgb565(c))); }
    void clear() {
        for (std::uint8_t& l : levels) l = 0;
        for (std::uint32_t& f : faces) f = 0xFFFFFFFF;
        for (std::uint16_t& d : depth) d = kFloatDepthFar;
    }
};

}  // namespace fxr::bench
