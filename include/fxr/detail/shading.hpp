// The shaders beyond one interpolated intensity (raster.hpp has flat and Gouraud): Phong shading,
// flat colour, and perspective-correct interpolation around any of them.
#pragma once

#include <array>
#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/color.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include <fxr/detail/directional_phong.hpp>
#include <fxr/detail/shade.hpp>
#include <fxr/detail/normalize.hpp>
#include <fxr/detail/raster.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {

// Phong's raster attributes: the normal (Q1.14 << 15 = Q1.29, within +-2^29) and, where the
// lighting depends on the point (a point light, a specular term, the distance term), the scene
// position (Q16.16, within 1024 units = 2^26).
inline constexpr std::size_t kPhongNormalAttributes = 3;
inline constexpr std::size_t kPhongAttributes = 6;
inline constexpr int kPhongNormalShift = 15;

// Whether the model at a point needs the point: else (directional lights, diffuse only) Phong
// interpolates the normal alone.
constexpr bool lighting_uses_point(const LightTerms& terms) {
    if (terms.specular || terms.distance) return true;
    for (int i = 0; i < terms.light_count; ++i) {
        if (!terms.lights[static_cast<std::size_t>(i)].directional) return true;
    }
    return false;
}

// Constant shading in colour: one RGB for the whole face.
struct FlatColorShader {
    static constexpr std::size_t kAttributes = 0;
    Rgb888 color;
    template <typename Writer>
    void shade(Writer& out, std::size_t index, const std::array<std::int32_t, 0>&) const {
        out.put_color(index, color);
    }
};

// Phong shading (6.5): the interpolated normal renormalised, the lighting model (light.hpp)
// evaluated at the interpolated position (kPoint; without it, lighting that does not depend on
// the point: lighting_uses_point false), the range policy's scale applied.
template <bool kRgb, bool kPoint = true>
struct PhongShader {
    static constexpr std::size_t kAttributes = kPoint ? kPhongAttributes : kPhongNormalAttributes;
    const LightTerms* terms;
    std::int32_t range_scale_q16;

    template <typename Writer>
    void shade(Writer& out, std::size_t index, const std::array<std::int32_t, kAttributes>& a) const {
        const std::array<std::uint8_t, kChannels> level = levels(a);
        if constexpr (kRgb) {
            out.put_color(index, {level[0], level[1], level[2]});
        } else {
            out.put(index, level[0]);
        }
    }

    // The levels at a pixel of these attributes (channel 0 alone without kRgb).
    std::array<std::uint8_t, kChannels> levels(const std::array<std::int32_t, kAttributes>& a) const {
        // Any length will do for the normal: it is rescaled first.
        const Vec3q14 normal = renormalize_q14(Vec3<std::int64_t, 29>{a[0], a[1], a[2]});
        Vec3q16 point{0, 0, 0};  // without kPoint unused by the model
        if constexpr (kPoint) point = {a[3], a[4], a[5]};
        const Shade s = shade_q8(*terms, normal, point);
        std::array<std::uint8_t, kChannels> level{};
        for (std::size_t c = 0; c < (kRgb ? kChannels : 1); ++c)
            level[c] = level_of(ranged_q8(s.q8[c], range_scale_q16));
        return level;
    }
};

// Phong shading under directional lights with diffuse terms only (lighting_uses_point false):
// directional_phong.hpp's levels from the frame's constants, and for the rare normal shorter than
// 1/2 (a face whose corner normals are over 110 degrees apart) or longer than sqrt 2, `general`.
// Its attributes are the normal, Q1.29, plus kDirectionalNormalBias.
template <bool kRgb>
struct DirectionalPhongShader {
    static constexpr std::size_t kAttributes = kPhongNormalAttributes;
    PhongShader<kRgb, false> general;
    const DirectionalTerms* terms;

    template <typename Writer>
    void shade(Writer& out, std::size_t index, const std::array<std::int32_t, kAttributes>& a) const {
        bind(out).shade(index, a);
    }

    // One triangle's painter: light 0 copied into words of its own, the pixel inline in the
    // rasteriser's loops (FXR_PIXEL_INLINE), the rare general pixel a call that writes nothing
    // (pure: the loop's values and pointers stay in registers across it).
    template <typename Writer>
    struct Painter {
        const DirectionalPhongShader* shader;
        Writer* out;
        DirectionalFirstLight first;
        FXR_PIXEL_INLINE void shade(std::size_t index, const std::array<std::int32_t, kAttributes>& a) const {
            std::array<std::uint8_t, kChannels> level;
            if (!detail::directional_levels < kRgb ? kChannels : 1 > (*shader->terms, first, a[0], a[1], a[2], level))
                [[unlikely]] {
                level = shader->general_levels(a[0], a[1], a[2]);
            }
            if constexpr (kRgb) {
                out->put_color(index, {level[0], level[1], level[2]});
            } else {
                out->put(index, level[0]);
            }
        }
    };
    template <typename Writer>
    Painter<Writer> bind(Writer& out) const {
        return {this, &out, first_light(*terms)};
    }

    // The levels of the general model (renormalize_q14, shade_q8, the range policy) at normal n
    // (biased).
    [[gnu::noinline, gnu::pure]] std::array<std::uint8_t, kChannels> general_levels(std::int32_t nx_q29,
                                                                                    std::int32_t ny_q29,
                                                                                    std::int32_t nz_q29) const {
        constexpr std::int32_t kBias = kDirectionalNormalBias;
        const Vec3<std::int64_t, 29> n{nx_q29 - kBias, ny_q29 - kBias, nz_q29 - kBias};
        const Shade s = shade_q8(*general.terms, renormalize_q14(n), Vec3q16{0, 0, 0});
        std::array<std::uint8_t, kChannels> level{};
        for (std::size_t c = 0; c < (kRgb ? kChannels : 1); ++c)
            level[c] = level_of(ranged_q8(s.q8[c], general.range_scale_q16));
        return level;
    }
};

// Perspective-correct interpolation: attributes a are linear in view space, not on the screen, but
// a w and w with w = near / z are linear on the screen (as the depth buffer's 1/z is). The
// corners carry a w (rounded, Q0.30 scale) and w itself as the last attribute; each pixel divides
// by w (one reciprocal, then a multiplication per attribute) and hands `inner` the attributes.

template <typename Inner>
struct PerspectiveShader {
    static constexpr std::size_t kAttributes = Inner::kAttributes + 1;
    static constexpr bool kWideValues = true;  // a w in the accumulator format: Q30 times 2^8
    Inner inner;

    template <typename Writer>
    void shade(Writer& out, std::size_t index, const std::array<std::int64_t, kAttributes>& a) const {
        // w >= near / far > 0 at every corner; at least 2^8 (w = 2^-30) keeps the shift below positive.
        const std::int64_t w = a[Inner::kAttributes] > (1 << 8) ? a[Inner::kAttributes] : (1 << 8);
        // a w / w in the inner attributes' formats, which fit 32 bits: within a few 2^-30 of the
        // exact quotient either way, so a value exactly on a rounding tie (an ambient term of 25.5
        // in Q8.8) may round to either neighbour.
        const Reciprocal inverse = reciprocal(static_cast<std::uint64_t>(w));
        std::array<std::int32_t, Inner::kAttributes> values;
        for (std::size_t k = 0; k < Inner::kAttributes; ++k) {
            values[k] = static_cast<std::int32_t>(mul_shift(a[k], inverse.mantissa, inverse.shift - kQ30));
        }
        inner.shade(out, index, values);
    }
};

}  // namespace detail
FXR_END_NAMESPACE
