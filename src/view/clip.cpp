#include <fxr/config.hpp>
#include <fxr/detail/clip.hpp>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {
namespace {

// p + (q - p) * num / den rounded to nearest, for |q - p| < 2^31 and 0 <= num <= den < 2^29: the
// product stays below 2^60. One Divisor per edge: no 64-bit library division on 32-bit CPUs.
std::int32_t along(std::int32_t p, std::int32_t q, std::int64_t num, const Divisor& den) {
    return static_cast<std::int32_t>(p + div_round((std::int64_t{q} - p) * num, den));
}

// The point where the edge from `in` (z > near) to `out` (z < near) crosses z = near.
ViewCorner intersection(const ViewCorner& in, const ViewCorner& out, std::int32_t near_q16, int attributes) {
    const std::int64_t num = std::int64_t{in.position.z} - near_q16;                 // > 0
    const Divisor den = make_divisor(std::int64_t{in.position.z} - out.position.z);  // > num
    ViewCorner corner{
        {along(in.position.x, out.position.x, num, den), along(in.position.y, out.position.y, num, den), near_q16}, {}};
    for (int k = 0; k < attributes; ++k) {
        const auto i = static_cast<std::size_t>(k);
        corner.attribute[i] = along(in.attribute[i], out.attribute[i], num, den);
    }
    return corner;
}

}  // namespace

ClippedPolygon clip_to_near(const ViewCorner& a, const ViewCorner& b, const ViewCorner& c, std::int32_t near_q16,
                            int attributes) {
    ClippedPolygon polygon{{}, 0};
    const ViewCorner* const corners[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) {
        const ViewCorner& p = *corners[k];
        const ViewCorner& q = *corners[(k + 1) % 3];
        const bool p_in_front = p.position.z >= near_q16;
        if (p_in_front) polygon.corners[polygon.count++] = p;
        // A new corner only where the edge crosses the plane strictly: a corner on it is kept itself.
        if (p.position.z > near_q16 && q.position.z < near_q16) {
            polygon.corners[polygon.count++] = intersection(p, q, near_q16, attributes);
        } else if (p.position.z < near_q16 && q.position.z > near_q16) {
            polygon.corners[polygon.count++] = intersection(q, p, near_q16, attributes);
        }
    }
    return polygon;
}

}  // namespace detail
FXR_END_NAMESPACE
