#include <fxr/config.hpp>
#include <fxr/detail/shade.hpp>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include <fxr/detail/normalize.hpp>
#include "light/power.hpp"

FXR_BEGIN_NAMESPACE
namespace detail {
namespace {

// level (<= 255) * k (<= 2^15) >> 7: Q8.8, at most 255 * 256.
std::int32_t term_q8(std::int32_t level, std::int32_t k_q15) {
    return static_cast<std::int32_t>(shift_round(std::int64_t{level} * k_q15, kQ15 - 8));
}

// |v| of a Q16.16 difference (components within 2^28), Q16.16.
std::int32_t length_q16(const Vec3q16& v) {
    return static_cast<std::int32_t>(isqrt64(static_cast<std::uint64_t>(dot64(v, v))));
}

// (6.10)'s f(r) = (r0 + k) / (r + k), Q16.16, at most kMaxDistanceFactor.
std::int64_t distance_factor_q16(const LightTerms& terms, const Vec3q16& point) {
    constexpr std::int64_t kMaxFactorQ16 = std::int64_t{kMaxDistanceFactor} << kQ16;
    const std::int64_t denominator = std::int64_t{length_q16(terms.eye - point)} + terms.distance_k_q16;
    const std::int64_t numerator = std::int64_t{terms.reference_q16} << kQ16;  // below 2^45
    if (numerator >= kMaxFactorQ16 * denominator) return kMaxFactorQ16;
    return floor_div(numerator, denominator);
}

// One channel, diffuse terms only, as far as this build evaluates the model (render() refuses a
// scene that asks for what the build left out).
bool one_channel_diffuse(const LightTerms& terms) {
    return (!kWithRgb || terms.channels == 1) && (!kWithSpecular || !terms.specular) &&
           (!kWithDistance || !terms.distance);
}

}  // namespace

bool material_in_range(const Material& m) {
    const auto k = [](const ChannelK& channels) {
        for (const Q15 v : channels) {
            if (v.raw < 0 || v.raw > kOneQ15) return false;
        }
        return true;
    };
    return k(m.ambient_k) && k(m.diffuse_k) && k(m.specular_k) && m.shininess >= 0 && m.shininess <= kMaxShininess;
}

bool lighting_in_range(const Lighting& l) {
    const auto level = [](std::int32_t v) { return v >= 0 && v <= 255; };
    const auto k = [](Q15 v) { return v.raw >= 0 && v.raw <= kOneQ15; };
    const auto coordinate = [](std::int32_t c) { return c >= -kMaxSceneQ16 && c <= kMaxSceneQ16; };
    for (std::size_t c = 0; c < kChannels; ++c) {
        if (!level(l.ambient_level[c]) || !k(l.ambient_k[c]) || !k(l.diffuse_k[c]) || !k(l.specular_k[c])) {
            return false;
        }
    }
    if (l.shininess < 0 || l.shininess > kMaxShininess || l.light_count < 0 || l.light_count > kMaxLights) return false;
    if (l.distance_k && (l.distance_k->raw < 0 || l.distance_k->raw > kMaxSceneQ16)) return false;
    for (int i = 0; i < l.light_count; ++i) {
        const LightSource& s = l.lights[static_cast<std::size_t>(i)];
        if (!coordinate(s.position.x) || !coordinate(s.position.y) || !coordinate(s.position.z)) return false;
        for (const std::int32_t v : s.level) {
            if (!level(v)) return false;
        }
    }
    return true;
}

namespace {

// Whether shade_q8 may take its inline form (LightTerms::directional_diffuse).
bool directional_diffuse_of(const LightTerms& terms) {
    bool inline_form = one_channel_diffuse(terms);
    for (int i = 0; i < terms.light_count; ++i) {
        const LightTerm& term = terms.lights[static_cast<std::size_t>(i)];
        inline_form = inline_form && term.directional && term.diffuse_q8[0] >= 0 && term.diffuse_q8[0] < (1 << 16);
    }
    return inline_form;
}

// k1 k2 of two Q1.15 coefficients, rounded.
std::int32_t product_q15(Q15 a, Q15 b) { return (a.raw * b.raw + (1 << (kQ15 - 1))) >> kQ15; }

// A Q8.8 term times a 0-255 tint, rounded: (t c + 127) / 255.
std::int32_t tinted_q8(std::int32_t term_q8, std::uint8_t tint) {
    return tint == 255 ? term_q8
                       : static_cast<std::int32_t>((static_cast<std::uint32_t>(term_q8) * tint + 127u) / 255u);
}

}  // namespace

LightTerms light_terms(const Lighting& lighting, const Vec3q16& eye, const Vec3q16& view_point) {
    LightTerms terms{};
    terms.light_count = lighting.light_count;
    terms.channels = lighting.rgb ? kChannels : 1u;
    terms.shininess = lighting.shininess;
    terms.eye = eye;
    terms.specular = false;
    for (std::size_t c = 0; c < terms.channels; ++c) {
        terms.ambient_q8[c] = term_q8(lighting.ambient_level[c], lighting.ambient_k[c].raw);
        terms.specular = terms.specular || lighting.specular_k[c].raw > 0;
    }
    for (int i = 0; i < lighting.light_count; ++i) {
        const LightSource& source = lighting.lights[static_cast<std::size_t>(i)];
        LightTerm& term = terms.lights[static_cast<std::size_t>(i)];
        term.position = source.position;
        term.directional = source.kind == LightSource::Kind::directional;
        term.direction = normalize_q14(widen(source.position));
        for (std::size_t c = 0; c < terms.channels; ++c) {
            term.diffuse_q8[c] = term_q8(source.level[c], lighting.diffuse_k[c].raw);
            term.specular_q8[c] = term_q8(source.level[c], lighting.specular_k[c].raw);
        }
    }
    terms.distance = lighting.distance_k.has_value();
    terms.distance_k_q16 = terms.distance ? lighting.distance_k->raw : 0;
    // r0 + k: |O - G| is at most 2048 sqrt 3 units (< 2^28 raw), plus k <= 1024 units.
    terms.reference_q16 = terms.distance ? length_q16(eye - view_point) + terms.distance_k_q16 : 0;
    terms.directional_diffuse = directional_diffuse_of(terms);
    return terms;
}

LightTerms material_light_terms(const LightTerms& scene, const Lighting& lighting, const Material& given, int channels,
                                Rgb888 tint, bool unlit) {
    // On one channel (a grey material, or a build without RGB) each colour is its luma: exact for grey.
    Material material = given;
    if (channels == 1) {
        const auto to_luma = [](ChannelK& k) {  // Q1.15 in [0, 1]: the sum below 2^24
            const auto r = static_cast<std::uint32_t>(k[0].raw), g = static_cast<std::uint32_t>(k[1].raw),
                       b = static_cast<std::uint32_t>(k[2].raw);
            k[0] = Q15{static_cast<std::int32_t>(luma_of(r, g, b))};
        };
        to_luma(material.ambient_k), to_luma(material.diffuse_k), to_luma(material.specular_k);
        tint = {luma(tint), 0, 0};
    }
    LightTerms terms = scene;
    terms.channels = static_cast<std::size_t>(channels);
    const std::uint8_t tints[kChannels] = {tint.r, tint.g, tint.b};
    const auto scene_channel = [&](std::size_t c) { return lighting.rgb ? c : 0; };
    terms.ambient_q8 = {};
    if (unlit) {
        for (std::size_t c = 0; c < terms.channels; ++c) {
            terms.ambient_q8[c] = tinted_q8(term_q8(255, material.diffuse_k[c].raw), tints[c]);
        }
        terms.light_count = 0;
        terms.specular = false;
        terms.distance = false;
        terms.directional_diffuse = directional_diffuse_of(terms);
        return terms;
    }
    terms.specular = false;
    terms.shininess = material.own_specular ? material.shininess : lighting.shininess;
    for (std::size_t c = 0; c < terms.channels; ++c) {
        const std::size_t sc = scene_channel(c);
        const Q15 ka{product_q15(lighting.ambient_k[sc], material.ambient_k[c])};
        terms.ambient_q8[c] = tinted_q8(term_q8(lighting.ambient_level[sc], ka.raw), tints[c]);
        const Q15 ks = material.own_specular ? material.specular_k[c] : lighting.specular_k[sc];
        terms.specular = terms.specular || ks.raw > 0;
    }
    for (int i = 0; i < terms.light_count; ++i) {
        const LightSource& source = lighting.lights[static_cast<std::size_t>(i)];
        LightTerm& term = terms.lights[static_cast<std::size_t>(i)];
        term.diffuse_q8 = {};
        term.specular_q8 = {};
        for (std::size_t c = 0; c < terms.channels; ++c) {
            const std::size_t sc = scene_channel(c);
            const Q15 kd{product_q15(lighting.diffuse_k[sc], material.diffuse_k[c])};
            const Q15 ks = material.own_specular ? material.specular_k[c] : lighting.specular_k[sc];
            term.diffuse_q8[c] = tinted_q8(term_q8(source.level[sc], kd.raw), tints[c]);
            term.specular_q8[c] = tinted_q8(term_q8(source.level[sc], ks.raw), tints[c]);
        }
    }
    terms.directional_diffuse = directional_diffuse_of(terms);
    return terms;
}

namespace {

// The lab's model (6.7) alone, the common case on a small board: one channel, diffuse terms only.
Shade diffuse_only(const LightTerms& terms, const Vec3q14& normal, const Vec3q16& point) {
    std::int64_t sum_q8 = terms.ambient_q8[0];
    for (int i = 0; i < terms.light_count; ++i) {
        const LightTerm& light = terms.lights[static_cast<std::size_t>(i)];
        const Vec3q14 to_light = light.directional ? light.direction : normalize_q14(widen(light.position - point));
        const std::int64_t cos_q28 = dot64(to_light, normal);
        if (cos_q28 > 0) sum_q8 += (light.diffuse_q8[0] * cos_q28 + (std::int64_t{1} << 27)) >> 28;  // rounded as below
    }
    return {{static_cast<std::int32_t>(sum_q8), 0, 0}};
}

}  // namespace

Shade shade_q8_general(const LightTerms& terms, const Vec3q14& normal, const Vec3q16& point) {
    if (one_channel_diffuse(terms)) {
        return diffuse_only(terms, normal, point);
    }
    Shade shade{terms.ambient_q8};
    if (normal.x == 0 && normal.y == 0 && normal.z == 0) return shade;
    const bool specular = kWithSpecular && terms.specular, distance = kWithDistance && terms.distance;
    const Vec3q14 to_eye = specular ? normalize_q14(widen(terms.eye - point)) : Vec3q14{0, 0, 0};
    const std::int64_t factor_q16 = distance ? distance_factor_q16(terms, point) : kOneQ16;
    for (int i = 0; i < terms.light_count; ++i) {
        const LightTerm& light = terms.lights[static_cast<std::size_t>(i)];
        const Vec3q14 to_light = light.directional ? light.direction : normalize_q14(widen(light.position - point));
        const std::int64_t cos_q28 = dot64(to_light, normal);  // L.N, Q2.28, |L.N| <= 1
        if (cos_q28 <= 0) continue;  // the light is behind the surface: no diffuse, no specular term
        // R.V with R = 2 (L.N) N - L (6.9), R in Q2.30: 2 L.N N is Q2.28 * Q1.14 = Q3.42 -> >> 12.
        std::int64_t highlight_q30 = 0;  // (R.V)^n
        if (specular) {
            const auto reflected = [&](std::int16_t n, std::int16_t l) {
                return ((2 * cos_q28 * n) >> 12) - (std::int64_t{l} << (kQ30 - kQ14));
            };
            const Vec3<std::int64_t, kQ30> r_q30{reflected(normal.x, to_light.x), reflected(normal.y, to_light.y),
                                                 reflected(normal.z, to_light.z)};
            const std::int64_t cos_rv_q30 = dot64(r_q30, to_eye) >>
                                            kQ14;  // |R| <= 2^31, so below 2^47 before the shift
            highlight_q30 = power_q30(cos_rv_q30 > 0 ? cos_rv_q30 : 0, terms.shininess);  // 0^0 = 1
        }
        for (std::size_t c = 0; c < terms.channels; ++c) {
            // Ii kd L.N + Ii ks (R.V)^n in Q8.8, each term rounded once, then f(r).
            std::int64_t sum_q8 = shift_round(light.diffuse_q8[c] * cos_q28, 2 * kQ14);
            if (specular) sum_q8 += shift_round(light.specular_q8[c] * highlight_q30, kQ30);
            if (distance) sum_q8 = shift_round(sum_q8 * factor_q16, kQ16);
            shade.q8[c] += static_cast<std::int32_t>(sum_q8);
        }
    }
    return shade;
}

std::int32_t range_scale_q16(RangePolicy range, std::int32_t peak_q8) {
    constexpr std::int32_t kFullLevelQ8 = 255 << 8;  // the peak becomes level 255 exactly
    if (range == RangePolicy::clamp || peak_q8 <= kFullLevelQ8) return kOneQ16;
    return static_cast<std::int32_t>(floor_div(std::int64_t{kFullLevelQ8} << kQ16, peak_q8));  // once a frame
}

std::uint16_t intensity_q8(const LightTerms& terms, const Vec3q14& normal, const Vec3q16& point) {
    return ranged_q8(shade_q8(terms, normal, point).q8[0], kOneQ16);
}

}  // namespace detail
FXR_END_NAMESPACE
