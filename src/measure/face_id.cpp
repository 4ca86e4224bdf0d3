// The pipeline compiled for FaceIdTarget (fxr_measure).
#include <fxr/config.hpp>
#include <fxr/custom_target.hpp>

#include "measure/measure_targets.hpp"

FXR_BEGIN_NAMESPACE

template Status render(const Body&, const Scene&, const FrameScratch&, FaceIdTarget&, RenderStats&);
template Status render_scene(std::span<const SceneBody>, const Scene&, DrawOrder, const SceneScratch&, FaceIdTarget&,
                             SceneStats&);

FXR_END_NAMESPACE
