// Line drawing for the wireframe mode, clipped to the frame without changing a single pixel.
#pragma once

#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/target.hpp>
#include <fxr/detail/writer.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {

// The pixels of the line from pixel (x0, y0) to pixel (x1, y1): along the major axis every pixel
// from one end to the other; along the minor axis the pixel nearest to the exact line, ties to the
// larger coordinate. With t the distance along the major axis from (x0, y0),
//     minor(t) = minor0 + floor((2 t d_minor + d_major) / (2 d_major))         (midpoint rule)
// which is what Bresenham's algorithm draws, written so that a clipped line can start at any t:
// the pixels inside the frame are exactly those of the unclipped line. Ends are ordered by (y, x)
// first, so an edge shared by two faces is drawn with the same pixels both times. Coordinates are
// within the guard band (|c| < 2^14 px), so every product stays below 2^31.
template <typename Target>
void draw_line_px(Target& target, std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1,
                  std::uint8_t level) {
    if (y1 < y0 || (y1 == y0 && x1 < x0)) {
        const std::int64_t tx = x0, ty = y0;
        x0 = x1, y0 = y1, x1 = tx, y1 = ty;
    }
    // The rows the target holds (target.hpp's rows_held): the pixel set is the same after translating both ends
    // by a whole number of rows, so a band draws exactly its rows of the whole frame's line.
    const RowRange rows = rows_held(target);
    y0 -= rows.begin;
    y1 -= rows.begin;
    const std::int64_t width = target.width, height = rows.end - rows.begin;
    if (height <= 0) return;
    const bool x_major = (x1 > x0 ? x1 - x0 : x0 - x1) >= y1 - y0;
    // Major and minor axes as (position, direction, length, frame size); y runs down, x either way.
    const std::int64_t major0 = x_major ? x0 : y0, minor0 = x_major ? y0 : x0;
    const std::int64_t major_step = x_major ? (x1 >= x0 ? 1 : -1) : 1;
    const std::int64_t minor_step = x_major ? 1 : (x1 >= x0 ? 1 : -1);
    const std::int64_t d_major = x_major ? (x1 > x0 ? x1 - x0 : x0 - x1) : y1 - y0;
    const std::int64_t d_minor = x_major ? y1 - y0 : (x1 > x0 ? x1 - x0 : x0 - x1);
    const std::int64_t major_size = x_major ? width : height, minor_size = x_major ? height : width;
    if (d_major == 0) {  // a single pixel
        if (x0 >= 0 && x0 < width && y0 >= 0 && y0 < height)
            target.put(static_cast<std::size_t>(y0 * width + x0), level);
        return;
    }
    // The range of t whose pixels are inside the frame: all of it when both ends are.
    std::int64_t t_begin = 0, t_end = d_major;
    const bool ends_inside = x0 >= 0 && x0 < width && x1 >= 0 && x1 < width && y0 >= 0 && y1 < height;  // y0 <= y1
    if (!ends_inside) {
        // The major coordinate inside the frame...
        const auto t_of_major = [&](std::int64_t major) { return (major - major0) * major_step; };
        t_begin = major_step > 0 ? t_of_major(0) : t_of_major(major_size - 1);
        t_end = major_step > 0 ? t_of_major(major_size - 1) : t_of_major(0);
        if (t_begin < 0) t_begin = 0;
        if (t_end > d_major) t_end = d_major;
        // ... and the minor one: minor(t) moves by minor_step, monotonically. The first t with minor
        // offset >= k is ceil((2 k d_major - d_major) / (2 d_minor)).
        // Below 2^31 (coordinates within 2^14 px): a 32-bit CPU divides it itself.
        const auto first_t_reaching = [&](std::int64_t k) {
            if (k <= 0) return std::int64_t{0};
            if (d_minor == 0) return d_major + 1;
            const auto num = static_cast<std::int32_t>(2 * k * d_major - d_major);
            const auto den = static_cast<std::int32_t>(2 * d_minor);
            return std::int64_t{(num + den - 1) / den};
        };
        const std::int64_t low = minor_step > 0 ? -minor0 : minor0 - (minor_size - 1);  // offset to enter
        const std::int64_t high = minor_step > 0 ? minor_size - minor0 : minor0 + 1;    // offset to leave
        if (first_t_reaching(low) > t_begin) t_begin = first_t_reaching(low);
        if (first_t_reaching(high) - 1 < t_end) t_end = first_t_reaching(high) - 1;
        if (t_begin > t_end) return;
    }

    // Walk t_begin..t_end with the remainder of the midpoint rule, stepping the pixel index.
    const std::int64_t twice_major = 2 * d_major;
    std::int64_t minor = minor0, remainder = d_major;  // at t = 0
    if (t_begin > 0) {
        const auto numerator = static_cast<std::int32_t>(2 * t_begin * d_minor + d_major);  // < 2^31
        minor += minor_step * (numerator / static_cast<std::int32_t>(twice_major));
        remainder = numerator % static_cast<std::int32_t>(twice_major);
    }
    const std::int64_t major = major0 + major_step * t_begin;
    std::int64_t index = (x_major ? minor : major) * width + (x_major ? major : minor);
    const std::int64_t major_index_step = x_major ? major_step : width;
    const std::int64_t minor_index_step = x_major ? width : minor_step;
    auto&& out = writer_of(target);
    const auto pen = pen_of(out, level);
    for (std::int64_t count = t_end - t_begin + 1; count > 0; --count) {  // t = t_begin .. t_end
        pen.put(static_cast<std::size_t>(index));
        index += major_index_step;
        remainder += 2 * d_minor;
        if (remainder >= twice_major) {
            remainder -= twice_major;
            index += minor_index_step;
        }
    }
}

// A line between two screen points (kSubpixelBits fractional bits): the pixels that hold them,
// joined by draw_line_px.
template <typename Target>
void draw_line(Target& target, std::int32_t x0, std::int32_t y0, std::int32_t x1, std::int32_t y1, std::uint8_t level) {
    draw_line_px(target, x0 >> kSubpixelBits, y0 >> kSubpixelBits, x1 >> kSubpixelBits, y1 >> kSubpixelBits, level);
}

}  // namespace detail
FXR_END_NAMESPACE
