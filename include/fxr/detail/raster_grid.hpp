// The triangle on the pixel grid: the rasteriser's corners (RasterVertex, 24.8), the signed area,
// the edge functions and the top-left rule, and the boxes and pixels the three paths of
// raster.hpp share.
#pragma once

#include <array>
#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/wide_multiply.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {

// Margins that keep interpolated values inside their formats without a clamp per pixel: values at
// pixels inside a triangle are convex combinations of its corners' values, off by far less than
// the margins (at most a few 2^-30 of the range after rounding and stepping).
// Intensities at the corners are at most level 255 (light.hpp's ranged_q8), half a level below
// where rounding would give 256.
inline constexpr std::int32_t kDepthMarginQ30 = 1 << 15;  // 2 steps of the Q0.16 buffer

// Attributes interpolated over a triangle besides depth: what the shader needs (Gouraud: one or
// three intensities, Q8.22 in 0 .. 255 << 22, which round to 255 at most; Phong: the
// normal and the position; perspective-correct shading adds a weight, see shading.hpp; a textured
// face adds s q, t q and q, see texture_sampling.hpp). Each within [-2^29, 2^29] or [0, 2^30):
// differences below 2^30. The most: textured Phong with the position, 6 + 3.
inline constexpr int kMaxRasterAttributes = 9;

struct RasterVertex {
    std::int32_t x_q8, y_q8;  // 24.8
    std::int32_t depth_q30;   // kDepthMarginQ30 (near) .. 2^30 - kDepthMarginQ30 (far), linear on the screen
    std::array<std::int32_t, kMaxRasterAttributes> attribute;
};

// signed_area2 in 32-bit words, for CPUs without a wide multiply (M0+): a triangle whose corner
// offsets lie in [-2^15, 2^15) (128 pixels: most faces) takes two 32-bit products, whose
// difference is below 2^31 in magnitude; the others mul_wide_words'. The same value as the 64-bit
// form.
template <typename Point>
constexpr std::int64_t signed_area2_words(const Point& a, const Point& b, const Point& c) {
    const std::int32_t x1 = b.x_q8 - a.x_q8, y1 = b.y_q8 - a.y_q8, x2 = c.x_q8 - a.x_q8, y2 = c.y_q8 - a.y_q8;
    const auto biased = [](std::int32_t v) { return static_cast<std::uint32_t>(v) + 0x8000u; };
    if (((biased(x1) | biased(y1) | biased(x2) | biased(y2)) >> 16) == 0) return x2 * y1 - y2 * x1;
    return mul_wide_words(x2, y1) - mul_wide_words(y2, x1);
}

// Twice the signed area, in 2^-16 pixel^2: positive when the corners run counter-clockwise as
// the viewer sees them (y down on the screen), which is the orientation of a front face (6.3).
// For any points with 24.8 members x_q8, y_q8 (RasterVertex, ScreenVertex).
template <typename Point>
constexpr std::int64_t signed_area2(const Point& a, const Point& b, const Point& c) {
    if (!kNativeWideMultiply) return signed_area2_words(a, b, c);
    return mul_wide(c.x_q8 - a.x_q8, b.y_q8 - a.y_q8) - mul_wide(c.y_q8 - a.y_q8, b.x_q8 - a.x_q8);
}

// E(p) = (p.x - a.x)(b.y - a.y) - (p.y - a.y)(b.x - a.x) for the edge a -> b: positive inside a
// triangle of positive signed_area2, zero on the edge.
// Top-left rule: a pixel centre exactly on an edge belongs to the triangle only if the edge is a
// left edge (going down, dy > 0, for this orientation) or a top edge (horizontal, going left).
// Triangles that share an edge see it with opposite directions, so exactly one of them owns it.
constexpr bool is_top_left(std::int32_t dx, std::int32_t dy) { return dy > 0 || (dy == 0 && dx < 0); }

// E at the centre of pixel (x, y), minus 1 unless the edge is top or left, so that a centre belongs
// to the triangle where every edge's value is >= 0. Pixels within the guard band: the factors are
// below 2^23, the value below 2^47; two 32 x 32 -> 64-bit products.
constexpr std::int64_t edge_at(const RasterVertex& a, const RasterVertex& b, std::int32_t x, std::int32_t y) {
    const std::int32_t dx = b.x_q8 - a.x_q8, dy = b.y_q8 - a.y_q8;
    constexpr std::int32_t kCentre = 1 << (kSubpixelBits - 1);
    const std::int64_t e = mul_wide(x * (1 << kSubpixelBits) + kCentre - a.x_q8, dy) -
                           mul_wide(y * (1 << kSubpixelBits) + kCentre - a.y_q8, dx);
    return is_top_left(dx, dy) ? e : e - 1;
}

// How E changes from one pixel to the next: 256 dy in x, -256 dx in y (below 2^31).
struct EdgeSteps {
    std::int32_t step_x, step_y;
};
constexpr EdgeSteps edge_steps(const RasterVertex& a, const RasterVertex& b) {
    return {(b.y_q8 - a.y_q8) * (1 << kSubpixelBits), (a.x_q8 - b.x_q8) * (1 << kSubpixelBits)};
}

// First pixel whose centre is at or right of / below `q8`: ceil((q8 - 128) / 256).
constexpr std::int32_t first_pixel(std::int32_t q8) {
    const std::int32_t v = q8 - (1 << (kSubpixelBits - 1)) + (1 << kSubpixelBits) - 1;
    return v >> kSubpixelBits;  // arithmetic shift: floor division
}

// A frame pixel that anchors a triangle's stepped planes: its bounding box's first pixel clamped to
// the frame, the same in every band.
struct Pixel {
    std::int32_t x, y;
};

// The pixels a triangle may cover: [x_begin, x_end) x [y_begin, y_end), within the target.
struct PixelBox {
    std::int32_t x_begin, x_end, y_begin, y_end;
};

// A triangle's corners from its top one: p the topmost (of two level at the top, the one whose
// edge to the other runs left, a top edge), q and r following it in the triangle's order.
struct CornersFromTop {
    const RasterVertex& p;
    const RasterVertex& q;
    const RasterVertex& r;
};
FXR_FORCE_INLINE constexpr CornersFromTop corners_from_top(const RasterVertex& v0, const RasterVertex& v1,
                                                           const RasterVertex& v2) {
    const bool top_is_1 = v1.y_q8 < v0.y_q8 && v1.y_q8 <= v2.y_q8;
    const bool top_is_2 = !top_is_1 && v2.y_q8 < v0.y_q8 && v2.y_q8 < v1.y_q8;
    return {top_is_1 ? v1 : (top_is_2 ? v2 : v0), top_is_1 ? v2 : (top_is_2 ? v0 : v1),
            top_is_1 ? v0 : (top_is_2 ? v1 : v2)};
}

}  // namespace detail
FXR_END_NAMESPACE
