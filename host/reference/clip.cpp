#include "reference/clip.hpp"

namespace fxr::host {

int clip_to_near(const ViewPoint (&in)[3], double near, ViewPoint (&out)[4]) {
    int count = 0;
    const auto cross = [near](const ViewPoint& front, const ViewPoint& behind) {
        const double t = (front.v.z - near) / (front.v.z - behind.v.z);
        glm::dvec3 v = front.v + (behind.v - front.v) * t;
        v.z = near;
        return ViewPoint{v, lerp(front.attributes, behind.attributes, t)};
    };
    for (int k = 0; k < 3; ++k) {
        const ViewPoint& p = in[k];
        const ViewPoint& q = in[(k + 1) % 3];
        if (p.v.z >= near) out[count++] = p;
        if (p.v.z > near && q.v.z < near) {
            out[count++] = cross(p, q);
        } else if (p.v.z < near && q.v.z > near) {
            out[count++] = cross(q, p);
        }
    }
    return count;
}

}  // namespace fxr::host
