// Textured shaders: at each pixel the texel (texture_sampling.hpp) at the perspective-correct
// texture coordinates, times the lighting level of the mode. A shader is a lighting part (which
// levels, from which of the attributes) and a sampling (nearest or bilinear): its attributes are
// the lighting part's, then s q, t q and q (texture_sampling.hpp's formats).
#pragma once

#include <array>
#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/detail/raster_planes.hpp>
#include <fxr/detail/shading.hpp>
#include <fxr/detail/texture_sampling.hpp>
#include <fxr/detail/writer.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {

// Modulations of a pixel (0 .. 256 each): none (the texel as it is), one for every channel, or one
// per channel.
template <std::size_t kCount>
using Modulations = std::array<std::uint32_t, kCount>;

FXR_FORCE_INLINE constexpr std::uint16_t modulated(std::uint16_t texel, const Modulations<1>& m) {
    return modulate(texel, m[0]);
}
FXR_FORCE_INLINE constexpr std::uint16_t modulated(std::uint16_t texel, const Modulations<3>& m) {
    return modulate(texel, m[0], m[1], m[2]);
}

// The lighting parts. Each has kAttributes, the attributes it reads from the front of a pixel's,
// and bind(): an object whose at(attributes) gives the pixel's modulations.

// Flat: one level per face, on one channel or three.
template <std::size_t kCount>
struct ConstantLevels {
    static constexpr std::size_t kAttributes = 0;
    Modulations<kCount> m;
    constexpr ConstantLevels bind() const { return *this; }
    template <typename Values>
    FXR_FORCE_INLINE constexpr Modulations<kCount> at(const Values&) const {
        return m;
    }
};

// Gouraud: kCount interpolated modulations, scaled at the corners (gouraud_modulation_q22) so that
// the pixel's is its rounded top bits.
template <std::size_t kCount>
struct GouraudLevels {
    static constexpr std::size_t kAttributes = kCount;
    constexpr GouraudLevels bind() const { return *this; }
    template <typename Values>
    FXR_FORCE_INLINE constexpr Modulations<kCount> at(const Values& a) const {
        Modulations<kCount> m;
        for (std::size_t c = 0; c < kCount; ++c) m[c] = static_cast<std::uint32_t>(a[c] + (1 << 21)) >> 22;
        return m;
    }
};

// A corner's Q8.8 intensity (0 .. 255 << 8) as the modulation interpolated in 0 .. 256 << 22:
// I 2^22 / 255, to within 2^-12 of a level, from I (16448 + 1/4) (2^22 / 255 = 16448.2509...):
// below 2^30 at level 255 (2^30 - 64), which rounds to 256.
constexpr std::int32_t gouraud_modulation_q22(std::uint16_t intensity_q8) {
    return static_cast<std::int32_t>(std::uint32_t{intensity_q8} * 16448u + (std::uint32_t{intensity_q8} >> 2));
}

// Phong (6.5): the lighting model at the pixel's interpolated normal (and position), on three
// channels or one.
template <bool kRgb, bool kPoint>
struct PhongLevels {
    static constexpr std::size_t kAttributes = PhongShader<kRgb, kPoint>::kAttributes;
    PhongShader<kRgb, kPoint> phong;
    constexpr PhongLevels bind() const { return *this; }
    template <typename Values>
    FXR_FORCE_INLINE Modulations<kRgb ? 3 : 1> at(const Values& a) const {
        std::array<std::int32_t, kAttributes> normal_and_point;
        for (std::size_t k = 0; k < kAttributes; ++k) normal_and_point[k] = a[k];
        const std::array<std::uint8_t, kChannels> level = phong.levels(normal_and_point);
        if constexpr (kRgb) {
            return {modulation_of(level[0]), modulation_of(level[1]), modulation_of(level[2])};
        } else {
            return {modulation_of(level[0])};
        }
    }
};

// Phong under directional lights with diffuse terms only (DirectionalPhongShader's levels).
template <bool kRgb>
struct DirectionalPhongLevels {
    static constexpr std::size_t kAttributes = kPhongNormalAttributes;
    DirectionalPhongShader<kRgb> phong;
    struct Bound {
        const DirectionalPhongShader<kRgb>* shader;
        DirectionalFirstLight first;
        template <typename Values>
        FXR_FORCE_INLINE Modulations<kRgb ? 3 : 1> at(const Values& a) const {
            std::array<std::uint8_t, kChannels> level;
            if (!directional_levels < kRgb ? kChannels : 1 > (*shader->terms, first, a[0], a[1], a[2], level))
                [[unlikely]] {
                level = shader->general_levels(a[0], a[1], a[2]);
            }
            if constexpr (kRgb) {
                return {modulation_of(level[0]), modulation_of(level[1]), modulation_of(level[2])};
            } else {
                return {modulation_of(level[0])};
            }
        }
    };
    Bound bind() const { return {&phong, first_light(*phong.terms)}; }
};

// A textured shader: Light's modulations times the texel at (s q, t q) / q, nearest or bilinear as
// the texture asks (a branch a pixel the same way every time: one shader for every fetch keeps the
// code of a build with textures a third as large).
template <typename Light>
struct TexturedShader {
    static constexpr std::size_t kLight = Light::kAttributes;
    static constexpr std::size_t kAttributes = kLight + 3;
    Light light;
    TexelSource source;
    TexelPoint origin;  // what the pixel adds to the interpolated texel coordinates (face_texels)
    TexelFetch fetch;

    template <typename Writer>
    struct Painter {
        decltype(std::declval<const Light&>().bind()) levels;
        TexelSource source;
        TexelPoint origin;
        TexelFetch fetch;
        Writer* out;
        FXR_PIXEL_INLINE void shade(std::size_t index, const std::array<std::int32_t, kAttributes>& a) const {
            const TexelPoint p = divide_by_weight(a[kLight], a[kLight + 1], a[kLight + 2]);
            const std::int32_t s = origin.s + p.s, t = origin.t + p.t;
            const std::uint16_t texel = fetch == TexelFetch::masked ? source.masked_nearest(s, t)
                                                                    : source.sample(s, t, fetch);
            put_rgb565_of(*out, index, modulated(texel, levels.at(a)));
        }
    };
    template <typename Writer>
    Painter<Writer> bind(Writer& out) const {
        return {light.bind(), source, origin, fetch, &out};
    }
    template <typename Writer>
    void shade(Writer& out, std::size_t index, const std::array<std::int32_t, kAttributes>& a) const {
        bind(out).shade(index, a);
    }
};

}  // namespace detail
FXR_END_NAMESPACE
