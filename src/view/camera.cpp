#include <fxr/config.hpp>
#include <fxr/detail/view.hpp>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include <fxr/detail/normalize.hpp>
#include "view/trig.hpp"

FXR_BEGIN_NAMESPACE
namespace detail {
namespace {

bool in_scene_range(const Vec3q16& v) {
    const auto ok = [](std::int32_t c) { return c >= -kMaxSceneQ16 && c <= kMaxSceneQ16; };
    return ok(v.x) && ok(v.y) && ok(v.z);
}

// The fitted lab projection's margin: the sphere's outline spans 8/9 of the shorter side.
constexpr std::int64_t kFitMarginNumerator = 9, kFitMarginDenominator = 8;

// The widest view the fit gives (an eye in or near the sphere): 120 degrees across the shorter
// side, f >= (side / 2) / tan(60) = side * 0.288675; 0.288675 in Q16.16, rounded down.
constexpr std::int64_t kWidestFocalPerSideQ16 = 18918;

// The fitted lab projection's focal length (Q16.16 pixels per unit of x/z): the sphere of radius R
// at distance D from the eye is seen within the half-angle a, sin a = R / D, and its outline lands
// at f tan a = f R / sqrt(D^2 - R^2) from the centre; that is (side / 2) / margin when
//   f = side sqrt(D^2 - R^2) / (2 margin R).
// D^2 and R^2 in Q32.32: D within 2048 sqrt(3) units, below 2^56; sqrt in Q16.16 (below 2^28);
// the numerator side * sqrt * 2^16 * 8 below 2^12 * 2^28 * 2^19 = 2^59. Clamped to 120 degrees
// and to the narrowest field of view's bound, below 2^31 px (a sphere of a few 2^-16 units).
std::int64_t fitted_focal_q16(const Vec3q16& eye, const Bounds& bounds, std::int64_t shorter_side) {
    const Vec3q16 eye_to_centre = bounds.centre - eye;
    const std::int64_t d2_q32 = dot64(eye_to_centre, eye_to_centre);
    const std::int64_t r2_q32 = std::int64_t{bounds.radius_q16} * bounds.radius_q16;
    const std::int64_t widest = shorter_side * kWidestFocalPerSideQ16;
    constexpr std::int64_t kNarrowest = ((std::int64_t{1} << 31) - 1) << kQ16;
    if (bounds.radius_q16 == 0) return kNarrowest;
    if (d2_q32 <= r2_q32) return widest;
    const std::int64_t tangent_q16 = isqrt64(static_cast<std::uint64_t>(d2_q32 - r2_q32));
    const std::int64_t focal = div_round(shorter_side * tangent_q16 * kOneQ16 * kFitMarginDenominator,
                                         make_divisor(2 * kFitMarginNumerator * std::int64_t{bounds.radius_q16}));
    return focal < widest ? widest : focal > kNarrowest ? kNarrowest : focal;
}

// sin(angle between the view direction and view-up) must be at least 2^-16 (0.00087 degrees).
constexpr std::int64_t kMinCrossQ60 = std::int64_t{1} << 44;

}  // namespace

Status make_view(const Camera& camera, Viewport viewport, Bounds bounds, View& view) {
    if (viewport.width < 1 || viewport.height < 1 || viewport.width > kMaxFrameSide ||
        viewport.height > kMaxFrameSide) {
        return Status::bad_frame_size;
    }
    if (!in_scene_range(camera.eye) || !in_scene_range(camera.target) || !in_scene_range(camera.up) ||
        !in_scene_range(bounds.centre) || bounds.radius_q16 < 0 || bounds.radius_q16 > kMaxSceneQ16) {
        return Status::out_of_range;
    }
    const bool lab = camera.projection.kind == Projection::Kind::lab;
    const bool orthographic = camera.projection.kind == Projection::Kind::orthographic;
    const std::int32_t fov_deg_q16 = camera.projection.vertical_degrees.raw;
    if (!lab && !orthographic &&
        (camera.projection.kind != Projection::Kind::field_of_view || fov_deg_q16 < kMinFovQ16 ||
         fov_deg_q16 >= 180 * kOneQ16)) {
        return Status::out_of_range;
    }
    const std::int32_t window_half_q16 = camera.projection.window_half.raw;
    if ((lab || orthographic) && (window_half_q16 < 0 || window_half_q16 > kMaxSceneQ16)) return Status::out_of_range;

    // View basis: z along G - O, x = z x up (right-handed world, so x points right on the screen),
    // y = x x z, the view-up vector made perpendicular to z.
    const Vec3q16 eye_to_target = camera.target - camera.eye;  // |c| <= 2048 units: fits int32
    const Vec3q30 forward = normalize_q30(widen(eye_to_target));
    const Vec3q30 up_unit = normalize_q30(widen(camera.up));
    const Vec3<std::int64_t, 2 * kQ30> side = cross64(forward, up_unit);  // Q4.60
    if (abs_u64(side.x) < kMinCrossQ60 && abs_u64(side.y) < kMinCrossQ60 && abs_u64(side.z) < kMinCrossQ60) {
        return Status::bad_camera;  // also catches O = G and up = 0: forward or up_unit is zero
    }
    view.eye = camera.eye;
    view.forward = forward;
    view.right = normalize_q30(side);
    view.up = normalize_q30(cross64(view.right, forward));

    const std::int64_t shorter_side = viewport.width < viewport.height ? viewport.width : viewport.height;
    view.orthographic = orthographic;
    if (orthographic) {
        // Pixels per unit: (shorter_side / 2) / half, the fitted half the sphere's radius and an
        // eighth (at least 2^-16 units, a sphere of a point).
        const std::int64_t fitted =
            (std::int64_t{bounds.radius_q16} * kFitMarginNumerator + kFitMarginDenominator - 1) / kFitMarginDenominator;
        const std::int64_t half_q16 = window_half_q16 != 0 ? window_half_q16 : (fitted > 0 ? fitted : 1);
        view.focal_q16 = div_round(shorter_side * kOneQ16 * kOneQ16, make_divisor(2 * half_q16));
    } else if (lab && window_half_q16 == 0) {
        view.focal_q16 = fitted_focal_q16(camera.eye, bounds, shorter_side);
    } else if (lab) {
        // H = |O - G|: a point on the projection plane at (xp, yp) lands xp * pixels_per_unit from
        // the centre, where pixels_per_unit = (shorter_side / 2) / window_half.
        const std::int64_t h_q16 = isqrt64(static_cast<std::uint64_t>(dot64(eye_to_target, eye_to_target)));
        view.focal_q16 = div_round(h_q16 * shorter_side * kOneQ16, make_divisor(2 * std::int64_t{window_half_q16}));
    } else {
        // gluPerspective: f = cot(fov/2) maps y/z = tan(fov/2) to the top edge, height/2 pixels up.
        const SinCos half = sin_cos_deg(fov_deg_q16 / 2);
        view.focal_q16 =
            div_round(std::int64_t{half.cos_q30} * viewport.height * (kOneQ16 / 2), make_divisor(half.sin_q30));
    }
    if (view.focal_q16 < 1) view.focal_q16 = 1;  // an eye within a few 2^-16 of G: all at the centre
    view.centre_x_q8 = viewport.width * (1 << kSubpixelBits) / 2;
    view.centre_y_q8 = viewport.height * (1 << kSubpixelBits) / 2;

    // Depth range: the bounding sphere's extent along z, with near no closer than kNearMinQ16.
    const std::int32_t centre_z = to_view_space(view, bounds.centre).z;
    std::int32_t near_q16 = centre_z - bounds.radius_q16;
    if (near_q16 < kNearMinQ16) near_q16 = kNearMinQ16;
    std::int32_t far_q16 = centre_z + bounds.radius_q16;
    if (far_q16 < near_q16 + kNearMinQ16) far_q16 = near_q16 + kNearMinQ16;
    view.near_q16 = near_q16;
    view.far_q16 = far_q16;
    view.depth_span = make_small_quotient_divisor(static_cast<std::uint32_t>(far_q16 - near_q16));  // < 2^29
    return Status::ok;
}

Vec3q16 to_view_space(const View& view, const Vec3q16& p) {
    const Vec3q16 d = p - view.eye;  // both within 1024 units
    if constexpr (!kNativeWideMultiply) {
        return {view_coordinate_words(view.right, d), view_coordinate_words(view.up, d),
                view_coordinate_words(view.forward, d)};
    }
    // Q2.30 x Q16.16 summed three times stays below 2^59; back to Q16.16 with rounding.
    return {static_cast<std::int32_t>(shift_round_bounded(dot64(view.right, d), kQ30)),
            static_cast<std::int32_t>(shift_round_bounded(dot64(view.up, d), kQ30)),
            static_cast<std::int32_t>(shift_round_bounded(dot64(view.forward, d), kQ30))};
}

namespace {

// The depth's steps that both projections take, inlined into each as they were written there (at
// -Os too: they run for every vertex).
// z clamped to the view's depth range [n, f].
FXR_FORCE_INLINE inline std::int32_t clamped_to_depth_range(const View& view, std::int32_t z) {
    return z < view.near_q16 ? view.near_q16 : (z > view.far_q16 ? view.far_q16 : z);
}

// (z - n) / (f - n) in Q2.30 (0 to 2^30) for z clamped to [n, f], exact, through the view's divisor
// of the span: (z - n) 2^30 / (f - n) <= 2^30, since z - n <= f - n < 2^bits: its top bits for the
// divisor, (z - n) 2^30 / 2^(bits - 1), are (z - n) 2^(31 - bits), and its low word (z - n) 2^30.
FXR_FORCE_INLINE inline std::uint32_t depth_span_fraction_q30(const View& view, std::int32_t z) {
    const auto along = static_cast<std::uint32_t>(clamped_to_depth_range(view, z) - view.near_q16);
    const SmallQuotientDivisor& span = view.depth_span;
    auto along_q30 = static_cast<std::uint32_t>(umul_wide(along << (31 - span.bits), span.reciprocal) >> 32);
    for (std::uint32_t remainder = (along << kQ30) - along_q30 * span.d; remainder >= span.d; remainder -= span.d)
        ++along_q30;
    return along_q30;
}

// The orthographic projection of a view-space point: x' = x f in 24.8, rounded half away from
// zero, within the guard band (|x| f <= kGuardPx); the depth (z - n) / (f - n), linear in z.
ScreenVertex project_orthographic(const View& view, const Vec3q16& v) {
    ScreenVertex out{0, 0, 0, false};
    if (v.z < kNearMinQ16) return out;
    const std::uint64_t bound = std::uint64_t{kGuardPx} << (2 * kQ16);
    const auto focal = static_cast<std::uint64_t>(view.focal_q16);
    const auto screen_q8 = [&](std::int32_t c, bool& inside) {
        const std::uint32_t magnitude = abs_u32(c);
        inside = inside && product_at_most(magnitude, focal, bound);
        if (!inside) return std::int32_t{0};
        // |c| f < 2^45 here: Q16.16 times Q16.16 to 24.8.
        const auto q = static_cast<std::int32_t>(
            (magnitude * focal + (std::uint64_t{1} << (2 * kQ16 - kSubpixelBits - 1))) >> (2 * kQ16 - kSubpixelBits));
        return c < 0 ? -q : q;
    };
    bool inside = true;
    const std::int32_t x = screen_q8(v.x, inside), y = screen_q8(v.y, inside);
    if (!inside) return out;
    out.x_q8 = view.centre_x_q8 + x;
    out.y_q8 = view.centre_y_q8 - y;
    out.depth_q30 = static_cast<std::int32_t>(depth_span_fraction_q30(view, v.z));
    out.drawable = true;
    return out;
}

}  // namespace

ScreenVertex project_view_point(const View& view, const Vec3q16& v) {
    if (view.orthographic) [[unlikely]]
        return project_orthographic(view, v);
    ScreenVertex out{0, 0, 0, false};
    if (v.z < kNearMinQ16) return out;
    // No 64-bit division per vertex: the guard band is a product compared, the depth's
    // (z - n) / (f - n) goes through the view's divisor of the span, and the three quotients by z
    // (x', y', the depth) share one SmallQuotientDivisor of z, each exact.
    // Guard band: |c| * f <= z * kGuardPx for c = x and y, so that 24.8 stays below 2^22; the
    // bound z kGuardPx 2^16 is below 2^60. With f below 2^32 (any view but the narrowest) |c| f is
    // one 32 x 32-bit product, compared as it is; otherwise it can pass 2^64 and product_at_most
    // compares it exactly first. After it, |c| * f <= 2^60, the product modulo 2^64 is the product.
    const auto z = static_cast<std::uint32_t>(v.z);
    const std::uint64_t bound = std::uint64_t{z} * kGuardPx * kOneQ16;
    const auto focal = static_cast<std::uint64_t>(view.focal_q16);
    const auto focal_low = static_cast<std::uint32_t>(focal), focal_high = static_cast<std::uint32_t>(focal >> 32);
    const std::uint32_t x_magnitude = abs_u32(v.x), y_magnitude = abs_u32(v.y);
    std::uint64_t x_scaled = 0, y_scaled = 0;  // |x| f, |y| f: Q32.32
    if (focal_high == 0) {
        x_scaled = umul_wide(x_magnitude, focal_low);
        y_scaled = umul_wide(y_magnitude, focal_low);
    } else {
        if (!product_at_most(x_magnitude, focal, bound) || !product_at_most(y_magnitude, focal, bound)) return out;
        x_scaled = umul_wide(x_magnitude, focal_low) + (std::uint64_t{x_magnitude * focal_high} << 32);
        y_scaled = umul_wide(y_magnitude, focal_low) + (std::uint64_t{y_magnitude * focal_high} << 32);
    }
    if (x_scaled > bound || y_scaled > bound) return out;
    // z < 2^28 (points within 2048 sqrt(3) units of the eye).
    const SmallQuotientDivisor by_z = make_small_quotient_divisor_estimate(z);
    // x' = x * f / z (exercise 5), from Q16.16 * Q16.16 / Q16.16 to 24.8: x f / (256 z) rounded
    // half away from zero, floor((|x f| + 128 z) / 256) / z floored (nested floors are one); the
    // quotient is at most kGuardPx * 256 = 2^21.
    const auto screen_q8 = [&](std::uint64_t scaled, std::int32_t c) {
        const auto q = static_cast<std::int32_t>(small_quotient((scaled + std::uint64_t{128} * z) >> 8, by_z));
        return c < 0 ? -q : q;
    };
    out.x_q8 = view.centre_x_q8 + screen_q8(x_scaled, v.x);
    out.y_q8 = view.centre_y_q8 - screen_q8(y_scaled, v.y);
    // depth = (1/n - 1/z) / (1/n - 1/f) = (z - n)/(f - n) * f/z, each factor in [0, 1].
    const std::int32_t clamped = clamped_to_depth_range(view, v.z);
    const std::uint32_t along_q30 = depth_span_fraction_q30(view, v.z);
    const std::uint64_t along_far =
        umul_wide(along_q30, static_cast<std::uint32_t>(view.far_q16));  // < 2^59, / z <= 2^30
    const auto clamped_z = static_cast<std::uint32_t>(clamped);
    out.depth_q30 = static_cast<std::int32_t>(
        small_quotient(along_far, clamped_z == z ? by_z : make_small_quotient_divisor_estimate(clamped_z)));
    out.drawable = true;
    return out;
}

ScreenVertex project(const View& view, const Vec3q16& p) { return project_view_point(view, to_view_space(view, p)); }

}  // namespace detail
FXR_END_NAMESPACE
