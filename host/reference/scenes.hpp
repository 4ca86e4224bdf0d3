// The float reference for a scene of several bodies: each body arranged as the core arranges it
// (p' = s p + t, src/frame/arrange.hpp, in double), rendered alone by render_reference, and the frames
// composited per pixel as one shared depth buffer would: in the filled modes the nearest body's
// pixel (the reference's depth; the first body on a tie), in wire the last body drawing the pixel
// (wire has no depth test, and the core keeps the order as given there).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frame/arrange.hpp"
#include <fxr/color.hpp>
#include "reference.hpp"
#include "result.hpp"
#include "scene_file.hpp"

namespace fxr::host {

struct ReferenceSceneBody {
    ReferenceBody body;  // arranged into the scene
    Rgb888 color;
};

// p' = s p + t in double, s and t the Q16.16 values exactly; normals as they are.
void arrange_reference(const ReferenceBody& placed, const Placement& placement, ReferenceBody& arranged);

// The reference bodies of a parsed scene file: each model read and loaded as load_reference_body
// does (under the winding policy) and arranged; colours as LoadedScene gives them (`color` where a
// line has none). A failure's problem is "MODEL:LINE: message".
Result<> load_reference_scene(const std::vector<SceneFileBody>& lines, Rgb888 color, const BodyOptions& options,
                              std::vector<ReferenceSceneBody>& bodies);

struct ReferenceSceneFrame {
    // The composite: intensity, depth, rgb888, rgb565 and face of the pixel's body (faces numbered
    // for the scene, body k's after those of bodies 0..k-1, as render_scene numbers a FaceIdTarget);
    // projected: every body's vertices in turn; stats: summed.
    ReferenceFrame frame;
    std::vector<std::uint8_t> thin_faces;  // compare_command's thin_faces of each body, scene-numbered
};

// Errors as render_reference; no_vertices for a scene without bodies.
Status render_reference_scene(const std::vector<ReferenceSceneBody>& bodies, const Scene& scene, int width, int height,
                              Rgb888 background, ReferenceSceneFrame& out);

}  // namespace fxr::host
