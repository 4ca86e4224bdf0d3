#include "float_view.hpp"

#include <cmath>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

namespace fxr::bench {
namespace {

constexpr float kNearMin = 1.0f / 64;  // the core's kNearMinQ16
constexpr float kGuard = 8192.0f;      // the core's kGuardPx
constexpr float kSubpixel = 256.0f;    // 24.8

float from_q16(std::int32_t v) { return static_cast<float>(v) * (1.0f / 65536.0f); }
Float3 from_q16(const Vec3q16& v) { return {from_q16(v.x), from_q16(v.y), from_q16(v.z)}; }

Float3 sub(const Float3& a, const Float3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
float dot(const Float3& a, const Float3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Float3 cross(const Float3& a, const Float3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Float3 unit_or_zero(const Float3& v) {
    const float length = std::sqrt(dot(v, v));
    if (length == 0) return {0, 0, 0};
    const float inv = 1 / length;
    return {v.x * inv, v.y * inv, v.z * inv};
}

// One matrix row a.x x + a.y y + a.z z + w for the row vector (a, w).
void set_row(float (&row)[4], const Float3& a, float w) {
    row[0] = a.x;
    row[1] = a.y;
    row[2] = a.z;
    row[3] = w;
}

}  // namespace

Status make_float_view(const Camera& camera, int width, int height, const Float3& bounds_centre, float bounds_radius,
                       FloatView& view) {
    if (width < 1 || height < 1 || width > kMaxFrameSide || height > kMaxFrameSide) return Status::bad_frame_size;
    const bool lab = camera.projection.kind == Projection::Kind::lab;
    const std::int32_t fov_deg_q16 = camera.projection.vertical_degrees.raw;
    if (!lab && (fov_deg_q16 < kMinFovQ16 || fov_deg_q16 >= 180 * kOneQ16)) return Status::out_of_range;
    const Float3 eye = from_q16(camera.eye);
    const Float3 to_target = sub(from_q16(camera.target), eye);
    // The basis of make_view: z along G - O, x = z x up (right on the screen), y = x x z.
    const Float3 forward = unit_or_zero(to_target);
    const Float3 side = cross(forward, unit_or_zero(from_q16(camera.up)));
    if (std::fabs(side.x) < 0x1p-16f && std::fabs(side.y) < 0x1p-16f && std::fabs(side.z) < 0x1p-16f) {
        return Status::bad_camera;
    }
    const Float3 right = unit_or_zero(side);
    const Float3 up = cross(right, forward);

    const float shorter_side = static_cast<float>(width < height ? width : height);
    float focal = 0;
    const float window_half = from_q16(camera.projection.window_half.raw);
    if (lab && window_half > 0) {
        focal = std::sqrt(dot(to_target, to_target)) * shorter_side / 2 / window_half;  // H (shorter / 2) / half
    } else if (lab) {
        // The core's fitted lab square (src/view/camera.cpp): the sphere's outline on 8/9 of the side.
        const Float3 to_centre = sub(bounds_centre, eye);
        const float d2 = dot(to_centre, to_centre), r = bounds_radius;
        const float widest = shorter_side / (2 * std::sqrt(3.0f));
        focal = d2 > r * r ? std::fmax(widest, shorter_side * std::sqrt(d2 - r * r) / (2 * 1.125f * r)) : widest;
    } else {
        const float half_rad = from_q16(fov_deg_q16) * (3.14159265f / 360);
        focal = static_cast<float>(height) / 2 / std::tan(half_rad);
    }
    view.centre_x = static_cast<float>(width) / 2;
    view.centre_y = static_cast<float>(height) / 2;
    view.eye = eye;

    const float centre_z = dot(forward, sub(bounds_centre, eye));  // the sphere's centre in view z
    const float near_z = std::fmax(centre_z - bounds_radius, kNearMin);
    const float far_z = std::fmax(centre_z + bounds_radius, near_z + kNearMin);
    const float inv_range = 1 / (1 / near_z - 1 / far_z);  // depth = inv_range / near - inv_range / z

    const float ox = -dot(right, eye), oy = -dot(up, eye), oz = -dot(forward, eye);
    const auto scaled = [](const Float3& a, float s) { return Float3{a.x * s, a.y * s, a.z * s}; };
    const auto sum = [](const Float3& a, const Float3& b) { return Float3{a.x + b.x, a.y + b.y, a.z + b.z}; };
    set_row(view.m[0], sum(scaled(right, focal), scaled(forward, view.centre_x)), focal * ox + view.centre_x * oz);
    set_row(view.m[1], sum(scaled(up, -focal), scaled(forward, view.centre_y)), -focal * oy + view.centre_y * oz);
    const float a = inv_range / near_z;
    set_row(view.m[2], scaled(forward, a), a * oz - inv_range);
    set_row(view.m[3], forward, oz);
    return Status::ok;
}

FloatScreenVertex project(const FloatView& view, const Float3& p) {
    const auto row = [&p](const float(&r)[4]) { return r[0] * p.x + r[1] * p.y + r[2] * p.z + r[3]; };
    const float w = row(view.m[3]);
    FloatScreenVertex out{0, 0, 0, false};
    if (!(w >= kNearMin)) return out;
    const float inv_w = 1 / w;
    const float x = row(view.m[0]) * inv_w, y = row(view.m[1]) * inv_w;
    if (!(std::fabs(x - view.centre_x) <= kGuard && std::fabs(y - view.centre_y) <= kGuard)) return out;
    const float depth = row(view.m[2]) * inv_w;
    out.x_q8 = static_cast<std::int32_t>(std::lrint(x * kSubpixel));
    out.y_q8 = static_cast<std::int32_t>(std::lrint(y * kSubpixel));
    out.depth = depth < 0 ? 0 : (depth > 1 ? 1 : depth);
    out.drawable = true;
    out.inv_z = inv_w;
    return out;
}

}  // namespace fxr::bench
