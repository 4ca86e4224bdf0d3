// The float reference's near-plane clipping (src/view/clip.cpp, include/fxr/detail/clip.hpp):
// Sutherland-Hodgman against z = near in view space, the attributes interpolated along the edges.
#pragma once

#include <algorithm>

#include <glm/glm.hpp>

#include "reference/numbers.hpp"

namespace fxr::host {

// What a corner carries to the pixels, interpolated over the face: Gouraud's intensities (after the
// range policy, and a vertex colour's tint) and terminator margin, Phong's normal and scene
// position, a textured face's texture coordinates (linear in view space, as the core's texel
// coordinates are).
struct Attributes {
    glm::dvec3 shade{0};
    glm::dvec3 normal{0};
    glm::dvec3 position{0};
    double margin = kInfinity;  // Gouraud: terminator_margin at the vertex; a mix of two: the smaller
    glm::dvec2 uv{0};
};

// from + (to - from) t, member by member.
inline Attributes lerp(const Attributes& from, const Attributes& to, double t) {
    return {from.shade + (to.shade - from.shade) * t, from.normal + (to.normal - from.normal) * t,
            from.position + (to.position - from.position) * t, std::min(from.margin, to.margin),
            from.uv + (to.uv - from.uv) * t};
}

// A view-space corner and its attributes.
struct ViewPoint {
    glm::dvec3 v;
    Attributes attributes;
};

// clip.hpp's clip_to_near in double: corners on the plane kept, new corners where an edge crosses
// it strictly, interpolated from the corner in front. Returns the corners written to `out`.
int clip_to_near(const ViewPoint (&in)[3], double near, ViewPoint (&out)[4]);

}  // namespace fxr::host
