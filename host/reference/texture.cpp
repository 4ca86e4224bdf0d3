#include "reference/texture.hpp"

#include <algorithm>
#include <cmath>

#include <fxr/color.hpp>

namespace fxr::host {

ReferenceTexture reference_texture(const Texture& texture) {
    const std::size_t texels = static_cast<std::size_t>(std::max(texture.width, 0)) *
                               static_cast<std::size_t>(std::max(texture.height, 0));
    ReferenceTexture copy;
    copy.texels.assign(texture.texels.begin(),
                       texture.texels.begin() + static_cast<std::ptrdiff_t>(std::min(texels, texture.texels.size())));
    copy.width = texture.width;
    copy.height = texture.height;
    copy.sampling = texture.sampling;
    copy.wrap = texture.wrap;
    return copy;
}

glm::dvec2 texel_point(const ReferenceTexture& texture, const glm::dvec2& uv) {
    return {uv.x * texture.width, (1 - uv.y) * texture.height};
}

int wrapped(long index, int size, Wrap wrap) {
    if (wrap == Wrap::clamp) return static_cast<int>(std::clamp(index, 0L, static_cast<long>(size) - 1));
    const long rest = index % size;
    return static_cast<int>(rest < 0 ? rest + size : rest);
}

namespace {

// floor(c) as a texel index; coordinates far beyond any texture's (a face's mapping off) saturate.
long texel_floor(double c) { return static_cast<long>(std::floor(std::clamp(c, -1e15, 1e15))); }

glm::dvec3 texel_at(const ReferenceTexture& texture, long x, long y) {
    const int i = wrapped(x, texture.width, texture.wrap), j = wrapped(y, texture.height, texture.wrap);
    return fields_of(texture.texels[static_cast<std::size_t>(j) * static_cast<std::size_t>(texture.width) +
                                    static_cast<std::size_t>(i)]);
}

// bit replication of a field of `bits` bits to 8 (expand_rgb565's).
double expanded(int field, int bits) { return (field << (8 - bits)) | (field >> (2 * bits - 8)); }

// One field's 8-bit level: expanded at the whole fields around `f`, linear between them.
double expanded_level(double f, int bits) {
    const int top = (1 << bits) - 1;
    const double clamped = std::clamp(f, 0.0, static_cast<double>(top));
    const int below = std::min(static_cast<int>(std::floor(clamped)), top - 1);
    const double fraction = clamped - below;
    return expanded(below, bits) + fraction * (expanded(below + 1, bits) - expanded(below, bits));
}

}  // namespace

glm::ivec2 nearest_texel(const ReferenceTexture& texture, const glm::dvec2& st) {
    return {wrapped(texel_floor(st.x), texture.width, texture.wrap),
            wrapped(texel_floor(st.y), texture.height, texture.wrap)};
}

glm::dvec3 fields_of(std::uint16_t rgb565) {
    return {static_cast<double>(rgb565 >> 11), static_cast<double>((rgb565 >> 5) & 0x3F),
            static_cast<double>(rgb565 & 0x1F)};
}

glm::dvec3 sample_fields(const ReferenceTexture& texture, const glm::dvec2& st) {
    if (texture.sampling == Sampling::nearest) return texel_at(texture, texel_floor(st.x), texel_floor(st.y));
    // Bilinear: texel centres at whole numbers after the shift by a half.
    const glm::dvec2 centred = st - 0.5;
    const long x = texel_floor(centred.x), y = texel_floor(centred.y);
    const double fx = centred.x - static_cast<double>(x), fy = centred.y - static_cast<double>(y);
    return (1 - fx) * (1 - fy) * texel_at(texture, x, y) + fx * (1 - fy) * texel_at(texture, x + 1, y) +
           (1 - fx) * fy * texel_at(texture, x, y + 1) + fx * fy * texel_at(texture, x + 1, y + 1);
}

glm::dvec3 modulated(const glm::dvec3& fields, const glm::dvec3& level) {
    return fields * glm::clamp(level, 0.0, 255.0) / 255.0;
}

glm::dvec3 expanded_levels(const glm::dvec3& fields) {
    return {expanded_level(fields.x, 5), expanded_level(fields.y, 6), expanded_level(fields.z, 5)};
}

std::uint16_t packed_fields(const glm::dvec3& fields) {
    const glm::dvec3 whole = glm::clamp(glm::floor(fields + 0.5), glm::dvec3(0), kFieldMax);
    return static_cast<std::uint16_t>((static_cast<unsigned>(whole.x) << 11) | (static_cast<unsigned>(whole.y) << 5) |
                                      static_cast<unsigned>(whole.z));
}

}  // namespace fxr::host
