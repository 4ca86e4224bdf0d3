// Small triangles: every pixel centre of the box tested by the three edge functions, the
// attributes evaluated exactly where one passes.
#pragma once

#include <array>
#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/detail/raster_grid.hpp>
#include <fxr/detail/raster_planes.hpp>
#include <fxr/detail/raster_shaders.hpp>
#include <fxr/detail/writer.hpp>

FXR_BEGIN_NAMESPACE

namespace detail {

// Boxes of at most this many pixel centres are filled by testing each (see fill_triangle).
inline constexpr std::int64_t kSmallBoxPixels = 16;

// An edge function over a small triangle's box, in 32 bits: its value at the centre of the box's
// first pixel and its steps. A small box is at most kSmallBoxPixels pixels wide or high, so the
// triangle's corners lie within 17 * 256 < 2^13 of each centre of the box in 24.8 and the edge's
// extent is below that too: |E| < 2 * 2^13 * 2^13 = 2^27 over the box (the same value as Edge's,
// exactly), and the area below 2^27.
struct SmallEdge {
    std::int32_t at_box, step_x, step_y;
};
constexpr SmallEdge small_edge(const RasterVertex& a, const RasterVertex& b, std::int32_t x_q8, std::int32_t y_q8) {
    const std::int32_t dx = b.x_q8 - a.x_q8, dy = b.y_q8 - a.y_q8;
    const std::int32_t e = (x_q8 - a.x_q8) * dy - (y_q8 - a.y_q8) * dx;
    return {is_top_left(dx, dy) ? e : e - 1, dy * (1 << kSubpixelBits), -dx * (1 << kSubpixelBits)};
}

// Small triangles (a box of at most kSmallBoxPixels pixel centres, the common case in dense
// meshes) test every centre of the box and evaluate the attributes exactly where one is inside:
// cheaper than setting up the rows' DDAs and gradients.
template <typename Shader, typename Target>
void fill_small_triangle(Target& target, const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2,
                         const Shader& shader, std::int64_t area2, const PixelBox& box, int first_row) {
    constexpr std::size_t kCount = Shader::kAttributes;
    using Format = ValueFormat<wants_wide_values<Shader>()>;
    const std::int32_t x_q8 = static_cast<std::int32_t>(box.x_begin) * (1 << kSubpixelBits) +
                              (1 << (kSubpixelBits - 1));
    const std::int32_t y_q8 = static_cast<std::int32_t>(box.y_begin) * (1 << kSubpixelBits) +
                              (1 << (kSubpixelBits - 1));
    const SmallEdge e0 = small_edge(v1, v2, x_q8, y_q8);  // w0: weight of v0
    const SmallEdge e1 = small_edge(v2, v0, x_q8, y_q8);  // w1: weight of v1
    const SmallEdge e2 = small_edge(v0, v1, x_q8, y_q8);  // w2: weight of v2
    const ExactAttributes exact = ExactAttributes::below_2_31(area2);
    auto&& out = writer_of(target);
    const auto paint = bind_shader(shader, out);
    const auto exact_attribute = [&](std::int32_t a0, std::int32_t a1, std::int32_t a2) {
        return ExactPlane{a0, a1 - a0, a2 - a0};
    };
    const ExactPlane depth = exact_attribute(v0.depth_q30, v1.depth_q30, v2.depth_q30);
    std::array<ExactPlane, kCount> attributes;
    for (std::size_t k = 0; k < kCount; ++k) {
        attributes[k] = exact_attribute(v0.attribute[k], v1.attribute[k], v2.attribute[k]);
    }
    std::int32_t w0_row = e0.at_box, w1_row = e1.at_box, w2_row = e2.at_box;
    std::size_t row_index = static_cast<std::size_t>((box.y_begin - first_row) * target.width);
    for (std::int32_t y = box.y_begin; y < box.y_end; ++y, row_index += static_cast<std::size_t>(target.width),
                      w0_row += e0.step_y, w1_row += e1.step_y, w2_row += e2.step_y) {
        std::int32_t w0 = w0_row, w1 = w1_row, w2 = w2_row;
        // A row's covered centres are one run (each edge function is linear along it): the centres
        // before it are skipped by the three edge functions alone, the loop over the run evaluates
        // the attributes (stepped there by the compiler, not through the misses), the rest of the
        // row is outside.
        std::int32_t x = box.x_begin;
        for (; x < box.x_end && (w0 | w1 | w2) < 0; ++x) w0 += e0.step_x, w1 += e1.step_x, w2 += e2.step_x;
        for (; x < box.x_end && (w0 | w1 | w2) >= 0; ++x, w0 += e0.step_x, w1 += e1.step_x, w2 += e2.step_x) {
            const std::size_t index = row_index + static_cast<std::size_t>(x);
            if (!out.depth_closer(index, depth16_of(exact.value<kAttributeExtraBits>(depth, w1, w2)))) continue;
            std::array<typename Format::Value, kCount> values;
            for (std::size_t k = 0; k < kCount; ++k) {
                values[k] = static_cast<typename Format::Value>(exact.value<Format::kExtraBits>(attributes[k], w1, w2));
            }
            paint.shade(index, values);
        }
    }
}

}  // namespace detail

FXR_END_NAMESPACE
