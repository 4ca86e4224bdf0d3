// The memory a frame needs, in bytes, from the sizes of the buffers each renderer is handed.
#pragma once

#include <cstddef>
#include <cstdint>

#include <fxr/detail/view.hpp>
#include "float_renderer.hpp"
#include "mesh/raw_mesh.hpp"
#include <fxr/render.hpp>
#include <fxr/vec.hpp>

namespace fxr::bench {

struct FrameRam {
    std::size_t colour;   // the RGB565 frame: 2 bytes a pixel
    std::size_t depth;    // the 16-bit depth buffer: 2 bytes a pixel
    std::size_t scratch;  // per vertex: the screen vertex and the Gouraud intensity; the core's bit per face
    std::size_t body;     // positions and vertex normals per vertex; triangle and face normal per face, and
                          // the core's neighbours and two-sided flag per face
    std::size_t total() const { return colour + depth + scratch + body; }
};

// The core: ScreenVertex + Q8.8 intensity per vertex and the wireframe's bit per face (drawn whole);
// Q16.16 positions, Q1.14 normals, three neighbours and a two-sided flag per face.
constexpr FrameRam core_frame_ram(std::size_t vertices, std::size_t triangles, int width, int height) {
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    return {
        pixels * sizeof(std::uint16_t), pixels * sizeof(std::uint16_t),
        vertices * (sizeof(ScreenVertex) + sizeof(std::uint16_t)) + drawn_face_words(triangles) * sizeof(std::uint32_t),
        vertices * (sizeof(Vec3q16) + sizeof(Vec3q14)) +
            triangles * (sizeof(Triangle) + sizeof(Vec3q14) + 3 * sizeof(std::uint32_t) + sizeof(std::uint8_t))};
}

// The float twin: FloatScreenVertex + float intensity per vertex; float positions and normals.
constexpr FrameRam twin_frame_ram(std::size_t vertices, std::size_t triangles, int width, int height) {
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    return {pixels * sizeof(std::uint16_t), pixels * sizeof(std::uint16_t),
            vertices * (sizeof(FloatScreenVertex) + sizeof(float)),
            vertices * 2 * sizeof(Float3) + triangles * (sizeof(Triangle) + sizeof(Float3))};
}

}  // namespace fxr::bench
