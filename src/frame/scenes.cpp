#include <fxr/config.hpp>
#include <fxr/scenes.hpp>

#include <fxr/detail/minimax.hpp>

FXR_BEGIN_NAMESPACE
using namespace detail;  // the core's own helpers (fxr/detail/, src/*.hpp)

Bounds scene_bounds(std::span<const SceneBody> bodies) {
    if (bodies.empty()) return kWorkSpaceBounds;
    Box3 box = bodies[0].box;
    for (const SceneBody& body : bodies) box = box_union(box, body.box);
    return bounding_sphere(box);
}

FXR_END_NAMESPACE
