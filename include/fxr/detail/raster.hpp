// Triangle filling with integer edge functions and the top-left rule.
//
// Screen coordinates are 24.8 (1/256 pixel), y down; pixel (x, y) covers [x, x+1) x [y, y+1) and is
// sampled at its centre (256x + 128, 256y + 128). Inputs come from project(), so every coordinate
// lies within the guard band (|c| < 2^22 in 24.8, differences < 2^23): edge-function values stay
// below 2^47 and their per-pixel steps below 2^31, in int64.
//
// Three paths by the triangle's bounding box, decided on the unclipped box (a band takes the same
// path as the whole frame):
// - small (at most kSmallBoxPixels pixel centres, for shaders of fewer than three attributes or
//   where the medium path does not apply): each centre of the box tested by the three edge
//   functions, the attributes evaluated exactly where one passes;
// - medium (at most kMediumBoxSide pixels each way, inside the frame's columns; most triangles of a
//   dense mesh): everything in 32-bit words. Per triangle one reciprocal of the area, each
//   attribute a plane of two 32-bit gradients anchored at a pixel of the frame; per row the span's
//   ends, one division each where the CPU divides in one instruction (else a DDA);
// - large: per triangle three edge functions, where each crosses the first row (one division each,
//   exact and library-free on 32-bit CPUs), the reciprocal of the area and the attributes'
//   gradients in 64 bits, each attribute then a 32-bit plane anchored at a pixel of the frame
//   (SteppedPlane); per row the span's ends carried down the rows by DDAs.
// Every path covers exactly the pixels whose centres pass all three edge functions. Per pixel: the
// depth test and the write, the attributes stepped by one 32-bit addition each.
#pragma once

#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/target.hpp>
#include <fxr/detail/arithmetic.hpp>
#include <fxr/detail/raster_grid.hpp>
#include <fxr/detail/raster_large.hpp>
#include <fxr/detail/raster_medium.hpp>
#include <fxr/detail/raster_planes.hpp>
#include <fxr/detail/raster_shaders.hpp>
#include <fxr/detail/raster_small.hpp>
#include <fxr/detail/writer.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {

// Fills the triangle v0 v1 v2 if its signed_area2 is positive (callers orient or cull first), in
// the rows the target holds (target.hpp's rows_held): a band gets exactly the pixels of the whole frame's.
// Each pixel passes the target's depth test first; then `shader` colours it from the attributes
// interpolated linearly on the screen (6.4's shading). `area2` must be signed_area2(v0, v1, v2)
// (the caller's orientation test has it already).
template <typename Shader, typename Target>
[[gnu::noinline]] void fill_triangle(Target& target, const RasterVertex& v0, const RasterVertex& v1,
                                     const RasterVertex& v2, const Shader& shader, std::int64_t area2) {
    static_assert(Shader::kAttributes <= kMaxRasterAttributes);
    if (area2 <= 0) return;

    const RowRange rows = rows_held(target);
    PixelBox box{first_pixel(min3_i32(v0.x_q8, v1.x_q8, v2.x_q8)), first_pixel(max3_i32(v0.x_q8, v1.x_q8, v2.x_q8) + 1),
                 first_pixel(min3_i32(v0.y_q8, v1.y_q8, v2.y_q8)),
                 first_pixel(max3_i32(v0.y_q8, v1.y_q8, v2.y_q8) + 1)};
    // Decided on the unclipped box, so that a band takes the same path as the whole frame.
    const std::int32_t box_width = box.x_end - box.x_begin, box_height = box.y_end - box.y_begin;
    const bool small = box_width * box_height <= kSmallBoxPixels;
    // Medium: the box within the frame's columns, so no row's span needs clipping; 32-bit values.
    const bool medium = !wants_wide_values<Shader>() && box_width <= kMediumBoxSide && box_height <= kMediumBoxSide &&
                        area2 >= kMediumMinArea2 && box.x_begin >= 0 && box.x_end <= target.width;
    if (box.x_begin < 0) box.x_begin = 0;
    // The frame pixel the planes are anchored to, before the band's rows clip the box.
    const Pixel reference{box.x_begin, box.y_begin < 0 ? 0 : box.y_begin};
    if (box.y_begin < rows.begin) box.y_begin = rows.begin;
    if (box.x_end > target.width) box.x_end = target.width;
    if (box.y_end > rows.end) box.y_end = rows.end;
    if (box.x_begin >= box.x_end || box.y_begin >= box.y_end) return;
    // Small boxes test every centre and evaluate each attribute exactly where one passes (64-bit
    // products); with three attributes or more (Phong) the medium path's planes cost less.
    if (small && (Shader::kAttributes < 3 || !medium)) {
        fill_small_triangle(target, v0, v1, v2, shader, area2, box, rows.begin);
        return;
    }
    if constexpr (!wants_wide_values<Shader>()) {
        if (medium && fill_medium_triangle(target, v0, v1, v2, shader, static_cast<std::uint32_t>(area2), box,
                                           reference, rows.begin))
            return;
    }
    fill_large_triangle(target, v0, v1, v2, shader, area2, box, reference, rows.begin);
}

template <typename Shader, typename Target>
void fill_triangle(Target& target, const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2,
                   const Shader& shader) {
    fill_triangle(target, v0, v1, v2, shader, signed_area2(v0, v1, v2));
}

}  // namespace detail
FXR_END_NAMESPACE
