#include "light.hpp"

#include "fixed.hpp"
#include "normalize.hpp"

namespace fxr {

LightTerms light_terms(const Lighting& lighting) {
    // level (<= 255) * k (<= 2^15) >> 7: Q8.8, at most 255 * 256.
    const auto term = [](std::int32_t level, std::int32_t k_q15) {
        return static_cast<std::int32_t>(shift_round(std::int64_t{level} * k_q15, kQ15 - 8));
    };
    return {lighting.light_position, lighting.directional, normalize_q14(widen(lighting.light_position)),
            term(lighting.ambient_level, lighting.ambient_k_q15), term(lighting.diffuse_level, lighting.diffuse_k_q15)};
}

std::uint16_t intensity_q8(const LightTerms& terms, const Vec3q14& normal, const Vec3q16& point) {
    const Vec3q14 to_light = terms.directional ? terms.direction : normalize_q14(widen(terms.light_position - point));
    const std::int64_t cos_q28 = dot64(to_light, normal);  // L.N, Q2.28, |L.N| <= 1
    const std::int64_t diffuse_q8 = cos_q28 > 0 ? shift_round(terms.diffuse_q8 * cos_q28, 2 * kQ14) : 0;
    const std::int64_t total_q8 = terms.ambient_q8 + diffuse_q8;
    return static_cast<std::uint16_t>(total_q8 > kMaxIntensityQ8 ? kMaxIntensityQ8 : total_q8);
}

} // namespace fxr
