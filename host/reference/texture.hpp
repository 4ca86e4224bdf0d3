// The float reference's texturing (include/fxr/detail/texture_sampling.hpp, raster_textured.hpp):
// texture coordinates as texel coordinates, the texel a point falls in, nearest and bilinear
// samples with repeat or clamp, and the sample times a lighting level, in double.
//
// The reference samples the RGB565 fields of the texels as numbers (red and blue 0-31, green 0-63)
// rather than their 8-bit expansions: the core's texels are RGB565, its bilinear weights and its
// modulation work on those fields, and its result is an RGB565 colour again. In fields the
// reference's unrounded value differs from the core's by the core's own roundings alone (the last
// one half a step), so `fxr compare` can measure them in steps of the format the core writes. The
// 8-bit levels of a sample (expanded_levels) are expand_rgb565's map of the fields, extended
// linearly between whole fields: an unmodulated texel shows the very levels the core's targets show.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include <fxr/surface.hpp>

namespace fxr::host {

// A texture as the core holds it (Texture): RGB565 texels, row 0 the image's top.
struct ReferenceTexture {
    std::vector<std::uint16_t> texels;  // width * height, row-major
    int width = 0;
    int height = 0;
    Sampling sampling = Sampling::nearest;
    Wrap wrap = Wrap::repeat;
};

// A copy of the core's texture.
ReferenceTexture reference_texture(const Texture& texture);

// Texel coordinates (s, t) of texture coordinates (u, v): s = u W, t = (1 - v) H, so that texel
// (x, y) covers [x, x+1) x [y, y+1) and (0, 0) is the image's bottom-left corner (surface.hpp).
glm::dvec2 texel_point(const ReferenceTexture& texture, const glm::dvec2& uv);

// A texel index along an axis of `size` texels: repeat takes the euclidean remainder, clamp the
// edge texel.
int wrapped(long index, int size, Wrap wrap);

// The texel whose square holds (s, t): (floor(s), floor(t)), wrapped.
glm::ivec2 nearest_texel(const ReferenceTexture& texture, const glm::dvec2& st);

// An RGB565 colour's fields as numbers: red 0-31, green 0-63, blue 0-31.
glm::dvec3 fields_of(std::uint16_t rgb565);

// The sample at (s, t), in fields: nearest, the texel holding the point; bilinear, the four texels
// around (s - 1/2, t - 1/2) (their centres at (x + 1/2, y + 1/2)), weighted by the point's
// continuous offsets from them, each wrapped.
glm::dvec3 sample_fields(const ReferenceTexture& texture, const glm::dvec2& st);

// Fields times a lighting level per channel (0-255, after the range policy): level / 255, so that
// 255 gives the texel unchanged.
glm::dvec3 modulated(const glm::dvec3& fields, const glm::dvec3& level);

// The largest value of each field: 31, 63, 31.
inline const glm::dvec3 kFieldMax(31, 63, 31);

// 8-bit levels of (unrounded) fields: expand_rgb565 (bit replication) at whole fields, linear
// between them.
glm::dvec3 expanded_levels(const glm::dvec3& fields);

// Fields rounded to the nearest whole field (clamped to their range) and packed as RGB565.
std::uint16_t packed_fields(const glm::dvec3& fields);

}  // namespace fxr::host
