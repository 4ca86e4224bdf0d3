// Line drawing for the wireframe mode: Bresenham on whole pixels, clipped to the frame.
#pragma once

#include <cstdint>

#include "fixed.hpp"

namespace fxr {

namespace detail {

// A parameter t = num / den along a segment, den > 0.
struct Fraction {
    std::int64_t num, den;
};

constexpr bool less(Fraction a, Fraction b) { return a.num * b.den < b.num * a.den; }

// Liang-Barsky: the part of (x0,y0)+t(dx,dy), t in [0,1], that lies in [0,w-1] x [0,h-1] (pixel
// centres) is t in [enter, exit]. Each border contributes p t <= q. Coordinates are within the
// guard band (|c| < 2^14 px), so every product below stays under 2^31.
struct ClipRange {
    Fraction enter{0, 1}, exit{1, 1};

    // Returns false when the line misses the frame.
    constexpr bool border(std::int64_t p, std::int64_t q) {
        if (p == 0) return q >= 0;  // parallel to this border: inside or wholly outside
        const Fraction t = p < 0 ? Fraction{-q, -p} : Fraction{q, p};
        if (p < 0) {
            if (less(enter, t)) enter = t;
        } else if (less(t, exit)) {
            exit = t;
        }
        return !less(exit, enter);
    }
};

} // namespace detail

// A line from (x0, y0) to (x1, y1), 24.8, of one level, clipped to the target (no depth test).
// Bresenham between the pixels that hold the end points, always walked from the end point with the
// smaller (y, x), so that an edge shared by two faces is drawn with the same pixels both times. The
// part outside the frame is cut off first (Liang-Barsky, each new end rounded to the nearest pixel).
template <typename Target>
void draw_line(Target& target, std::int32_t x0_q4, std::int32_t y0_q4, std::int32_t x1_q4, std::int32_t y1_q4,
               std::uint8_t level) {
    std::int64_t x0 = x0_q4 >> kSubpixelBits, y0 = y0_q4 >> kSubpixelBits;
    std::int64_t x1 = x1_q4 >> kSubpixelBits, y1 = y1_q4 >> kSubpixelBits;
    if (y1 < y0 || (y1 == y0 && x1 < x0)) {
        const std::int64_t tx = x0, ty = y0;
        x0 = x1, y0 = y1, x1 = tx, y1 = ty;
    }
    const std::int64_t dx = x1 - x0, dy = y1 - y0;
    const std::int64_t last_x = target.width - 1, last_y = target.height - 1;
    detail::ClipRange clip;
    if (!clip.border(-dx, x0) || !clip.border(dx, last_x - x0) || !clip.border(-dy, y0) ||
        !clip.border(dy, last_y - y0)) {
        return;
    }
    const auto along = [](std::int64_t start, std::int64_t delta, detail::Fraction t, std::int64_t last) {
        const std::int64_t c = start + div_round(delta * t.num, t.den);
        return c < 0 ? 0 : (c > last ? last : c);
    };
    std::int64_t x = along(x0, dx, clip.enter, last_x), y = along(y0, dy, clip.enter, last_y);
    const std::int64_t x_end = along(x0, dx, clip.exit, last_x), y_end = along(y0, dy, clip.exit, last_y);

    const std::int64_t run = x_end > x ? x_end - x : x - x_end;
    const std::int64_t rise = y_end - y;  // >= 0: the walk goes down the screen
    const std::int64_t step_x = x_end >= x ? 1 : -1;
    std::int64_t error = run - rise;
    for (;;) {
        target.put(static_cast<std::size_t>(y * target.width + x), level);
        if (x == x_end && y == y_end) return;
        const std::int64_t twice = 2 * error;
        if (twice >= -rise) {
            error -= rise;
            x += step_x;
        }
        if (twice <= run) {
            error += run;
            ++y;
        }
    }
}

} // namespace fxr
