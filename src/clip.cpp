#include "clip.hpp"

#include "fixed.hpp"

namespace fxr {
namespace {

// p + (q - p) * num / den rounded to nearest, for |q - p| < 2^29 and 0 <= num <= den < 2^29: the
// product stays below 2^58.
std::int32_t along(std::int32_t p, std::int32_t q, std::int64_t num, std::int64_t den) {
    return static_cast<std::int32_t>(p + div_round((std::int64_t{q} - p) * num, den));
}

// The point where the edge from `in` (z > near) to `out` (z < near) crosses z = near.
ViewCorner intersection(const ViewCorner& in, const ViewCorner& out, std::int32_t near_q16) {
    const std::int64_t num = std::int64_t{in.position.z} - near_q16;  // > 0
    const std::int64_t den = std::int64_t{in.position.z} - out.position.z;  // > num
    const std::int32_t intensity = along(in.intensity_q8, out.intensity_q8, num, den);
    return {{along(in.position.x, out.position.x, num, den), along(in.position.y, out.position.y, num, den), near_q16},
            static_cast<std::uint16_t>(intensity)};
}

} // namespace

ClippedPolygon clip_to_near(const ViewCorner& a, const ViewCorner& b, const ViewCorner& c, std::int32_t near_q16) {
    ClippedPolygon polygon{{}, 0};
    const ViewCorner* const corners[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) {
        const ViewCorner& p = *corners[k];
        const ViewCorner& q = *corners[(k + 1) % 3];
        const bool p_in_front = p.position.z >= near_q16;
        if (p_in_front) polygon.corners[polygon.count++] = p;
        // A new corner only where the edge crosses the plane strictly: a corner on it is kept itself.
        if (p.position.z > near_q16 && q.position.z < near_q16) {
            polygon.corners[polygon.count++] = intersection(p, q, near_q16);
        } else if (p.position.z < near_q16 && q.position.z > near_q16) {
            polygon.corners[polygon.count++] = intersection(q, p, near_q16);
        }
    }
    return polygon;
}

} // namespace fxr
