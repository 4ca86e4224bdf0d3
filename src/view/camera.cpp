#include <fxr/config.hpp>
#include <fxr/detail/view.hpp>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include <fxr/detail/normalize.hpp>
#include "view/trig.hpp"

FXR_BEGIN_NAMESPACE
namespace {

bool in_scene_range(const Vec3q16& v) {
    const auto ok = [](std::int32_t c) { return c >= -kMaxSceneQ16 && c <= kMaxSceneQ16; };
    return ok(v.x) && ok(v.y) && ok(v.z);
}

// Half-size of the projection-plane square that the lab form maps onto the viewport: 1.5 units.
constexpr std::int64_t kLabWindowHalfQ16 = 3 * kOneQ16 / 2;

// sin(angle between the view direction and view-up) must be at least 2^-16 (0.00087 degrees).
constexpr std::int64_t kMinCrossQ60 = std::int64_t{1} << 44;

} // namespace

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
    const std::int32_t fov_deg_q16 = camera.projection.vertical_degrees.raw;
    if (!lab && (camera.projection.kind != Projection::Kind::field_of_view || fov_deg_q16 < kMinFovQ16 ||
                 fov_deg_q16 >= 180 * kOneQ16)) {
        return Status::out_of_range;
    }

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
    if (lab) {
        // H = |O - G|: a point on the projection plane at (xp, yp) lands xp * pixels_per_unit from
        // the centre, where pixels_per_unit = (shorter_side / 2) / 1.5.
        const std::int64_t h_q16 = isqrt64(static_cast<std::uint64_t>(dot64(eye_to_target, eye_to_target)));
        view.focal_q16 = div_round(h_q16 * shorter_side * kOneQ16, 2 * kLabWindowHalfQ16);
    } else {
        // gluPerspective: f = cot(fov/2) maps y/z = tan(fov/2) to the top edge, height/2 pixels up.
        const SinCos half = sin_cos_deg(fov_deg_q16 / 2);
        view.focal_q16 = div_round(std::int64_t{half.cos_q30} * viewport.height * (kOneQ16 / 2), half.sin_q30);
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
    return Status::ok;
}

Vec3q16 to_view_space(const View& view, const Vec3q16& p) {
    const Vec3q16 d = p - view.eye;  // both within 1024 units
    // Q2.30 x Q16.16 summed three times stays below 2^59; back to Q16.16 with rounding.
    return {static_cast<std::int32_t>(shift_round_bounded(dot64(view.right, d), kQ30)),
            static_cast<std::int32_t>(shift_round_bounded(dot64(view.up, d), kQ30)),
            static_cast<std::int32_t>(shift_round_bounded(dot64(view.forward, d), kQ30))};
}

ScreenVertex project_view_point(const View& view, const Vec3q16& v) {
    ScreenVertex out{0, 0, 0, false};
    if (v.z < kNearMinQ16) return out;
    // Five 64-bit divisions per vertex: on 32-bit CPUs libgcc's (per vertex, never per triangle or
    // pixel; measured cheaper there than exact division by a reciprocal).
    // Guard band: |x| * f <= z * kGuardPx, so that 24.8 stays below 2^22. Tested as
    // |x| <= z * kGuardPx / f (below 2^56 / f), which cannot overflow for any focal length; after it,
    // |x| * f <= 2^56 as the projection below needs.
    const std::int64_t limit = std::int64_t{v.z} * kGuardPx * kOneQ16 / view.focal_q16;
    if (static_cast<std::int64_t>(abs_u64(v.x)) > limit || static_cast<std::int64_t>(abs_u64(v.y)) > limit) return out;
    // x' = x * f / z (exercise 5), from Q16.16 * Q16.16 / Q16.16 to 24.8: divide by z * 2^8.
    const std::int64_t z_to_q8 = std::int64_t{v.z} << (kQ16 - kSubpixelBits);
    out.x_q8 = view.centre_x_q8 + static_cast<std::int32_t>(div_round(v.x * view.focal_q16, z_to_q8));
    out.y_q8 = view.centre_y_q8 - static_cast<std::int32_t>(div_round(v.y * view.focal_q16, z_to_q8));
    // depth = (1/n - 1/z) / (1/n - 1/f) = (z - n)/(f - n) * f/z, each factor in [0, 1].
    const std::int64_t z = v.z < view.near_q16 ? view.near_q16 : (v.z > view.far_q16 ? view.far_q16 : v.z);
    const std::int64_t along_q30 = ((z - view.near_q16) << kQ30) / (view.far_q16 - view.near_q16);
    out.depth_q30 = static_cast<std::int32_t>(along_q30 * view.far_q16 / z);
    out.drawable = true;
    return out;
}

ScreenVertex project(const View& view, const Vec3q16& p) { return project_view_point(view, to_view_space(view, p)); }

FXR_END_NAMESPACE
