#include "reference/camera.hpp"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include <fxr/detail/view.hpp>

#include "reference/numbers.hpp"

namespace fxr::host {

ReferenceCameraSpec to_reference(const Camera& camera) {
    const bool fov = camera.projection.kind == Projection::Kind::field_of_view;
    ReferenceCameraSpec spec{from_q16(camera.eye), from_q16(camera.target), from_q16(camera.up),
                             fov ? from_q16(camera.projection.vertical_degrees.raw) : 0.0,
                             from_q16(camera.projection.window_half.raw)};
    spec.orthographic = camera.projection.kind == Projection::Kind::orthographic;
    return spec;
}

ReferenceCameraSpec to_reference(const Scene& scene, const Bounds& body_bounds) {
    ReferenceCameraSpec spec = to_reference(scene.camera);
    const Bounds b = scene.bounds.value_or(body_bounds);
    if (b.radius_q16 != kWorkSpaceBounds.radius_q16 || !(b.centre == kWorkSpaceBounds.centre)) {
        spec.bounds_centre = from_q16(b.centre);
        spec.bounds_radius = from_q16(b.radius_q16);
    }
    return spec;
}

glm::dmat4 lab_view_matrix(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up) {
    const glm::dmat4 identity(1.0);
    const glm::dvec3 y_axis(0, 1, 0), z_axis(0, 0, 1);
    const glm::dmat4 t1 = glm::translate(identity, -eye);
    // T2: about z by -alpha, so that G - O lies in the xz plane with x >= 0.
    const glm::dvec3 d = target - eye;
    const glm::dmat4 t2 = glm::rotate(identity, -std::atan2(d.y, d.x), z_axis);
    // T3: about y by -beta, so that G - O lies on +z at distance H.
    const glm::dvec4 d2 = t2 * glm::dvec4(d, 0);
    const glm::dmat4 t3 = glm::rotate(identity, -std::atan2(d2.x, d2.z), y_axis);
    // T4: about z, so that view-up (as T3 T2 leave it) points along +y.
    const glm::dvec4 up3 = t3 * t2 * glm::dvec4(up, 0);
    const glm::dmat4 t4 = glm::rotate(identity, std::acos(-1.0) / 2 - std::atan2(up3.y, up3.x), z_axis);
    // T5: x mirrored, so that x runs to the right of the screen as seen looking along +z.
    const glm::dmat4 t5 = glm::scale(identity, glm::dvec3(-1, 1, 1));
    return t5 * t4 * t3 * t2 * t1;
}

glm::dvec3 to_view_space(const ReferenceCamera& camera, const glm::dvec3& p) {
    const glm::dvec4 v = camera.view * glm::dvec4(p, 1);
    return camera.lab ? glm::dvec3(v) : glm::dvec3(v.x, v.y, -v.z);  // glm::lookAt looks down -z
}

Status make_reference_camera(const ReferenceCameraSpec& spec, int width, int height, ReferenceCamera& camera) {
    if (width < 1 || height < 1 || width > kMaxFrameSide || height > kMaxFrameSide) return Status::bad_frame_size;
    if (!(spec.fov_deg >= 0 && spec.fov_deg < 180)) return Status::out_of_range;
    const glm::dvec3 forward = unit_or_zero(spec.target - spec.eye);
    if (glm::length(glm::cross(forward, unit_or_zero(spec.up))) < std::ldexp(1.0, -16)) return Status::bad_camera;

    camera.lab = spec.fov_deg == 0 || spec.orthographic;
    camera.orthographic = spec.orthographic;
    camera.width = width;
    camera.height = height;
    const double shorter_side = std::min(width, height);
    if (spec.orthographic) {  // the square [-half, half]^2 on the shorter side; fitted: 9/8 of the sphere's radius
        const double half = spec.window_half > 0 ? spec.window_half
                                                 : std::max(spec.bounds_radius * 1.125, std::ldexp(1.0, -16));
        camera.focal_px = shorter_side / 2 / half;
    } else if (spec.window_half > 0) {  // the plane square [-w, w]^2 through G on the shorter side
        camera.focal_px = glm::length(spec.target - spec.eye) * shorter_side / 2 / spec.window_half;
    } else {  // fitted: the sphere's outline on 8/9 of the shorter side, 120 degrees at the widest
        const double d = glm::length(spec.bounds_centre - spec.eye), r = spec.bounds_radius;
        const double widest = shorter_side / (2 * std::sqrt(3.0));
        camera.focal_px = d > r ? std::max(widest, shorter_side * std::sqrt(d * d - r * r) / (2 * 1.125 * r)) : widest;
    }
    camera.view = camera.lab ? lab_view_matrix(spec.eye, spec.target, spec.up)
                             : glm::lookAt(spec.eye, spec.target, spec.up);
    // The depth range: the bounding sphere's extent along the view direction, near >= 1/64.
    const double centre_z = to_view_space(camera, spec.bounds_centre).z;
    camera.near_z = std::max(centre_z - spec.bounds_radius, kNearMin);
    camera.far_z = std::max(centre_z + spec.bounds_radius, camera.near_z + kNearMin);
    camera.projection =
        camera.lab ? glm::dmat4(1.0)
                   : glm::perspective(glm::radians(spec.fov_deg), double(width) / height, camera.near_z, camera.far_z);
    return Status::ok;
}

ReferenceVertex project(const ReferenceCamera& camera, const glm::dvec3& p) {
    return project_view_point(camera, to_view_space(camera, p));
}

ReferenceVertex project_view_point(const ReferenceCamera& camera, const glm::dvec3& v) {
    ReferenceVertex out{{kNaN, kNaN}, v.z, kNaN, false};
    if (v.z < kNearMin) return out;
    const double cx = camera.width / 2.0, cy = camera.height / 2.0;
    if (camera.orthographic) {
        // Parallel along z: x' = x f, y' = y f; the depth (z - n) / (f - n), linear in z.
        out.screen = {cx + v.x * camera.focal_px, cy - v.y * camera.focal_px};
        const double z = std::clamp(v.z, camera.near_z, camera.far_z);
        out.depth = (z - camera.near_z) / (camera.far_z - camera.near_z);
    } else if (camera.lab) {
        // Exercise 5: x' = x H / z, y' = y H / z on the plane through G, its square onto the
        // shorter side: x / z times the focal length in pixels.
        out.screen = {cx + v.x / v.z * camera.focal_px, cy - v.y / v.z * camera.focal_px};
        const double z = std::clamp(v.z, camera.near_z, camera.far_z);
        out.depth = (1 / camera.near_z - 1 / z) / (1 / camera.near_z - 1 / camera.far_z);
    } else {
        // gluPerspective, then the viewport with y flipped: NDC [-1, 1] onto [0, W] x [H, 0].
        // Back from the core's view space (z forward) to glm::lookAt's (z backward).
        const glm::dvec4 clip = camera.projection * glm::dvec4(v.x, v.y, -v.z, 1);
        const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
        out.screen = {(ndc.x + 1) * cx, (1 - ndc.y) * cy};
        out.depth = std::clamp((ndc.z + 1) / 2, 0.0, 1.0);  // glm's default depth range is [-1, 1]
    }
    const double guard = static_cast<double>(detail::kGuardPx);
    out.drawable = std::abs(out.screen.x - cx) <= guard && std::abs(out.screen.y - cy) <= guard;
    if (!out.drawable) out.screen = {kNaN, kNaN};
    return out;
}

}  // namespace fxr::host
