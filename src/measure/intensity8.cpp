// The pipeline compiled for Intensity8Target (fxr_measure).
#include <fxr/config.hpp>
#include <fxr/custom_target.hpp>

#include "measure/measure_targets.hpp"

FXR_BEGIN_NAMESPACE

template Status render(const Body&, const Scene&, const FrameScratch&, Intensity8Target&, RenderStats&);
template Status render_scene(std::span<const SceneBody>, const Scene&, DrawOrder, const SceneScratch&,
                             Intensity8Target&, SceneStats&);

FXR_END_NAMESPACE
