// The pipeline compiled for the built-in 4-bit grey target, nearest or dithered (config.hpp:
// FXR_TARGET_GRAY4).
#include <fxr/config.hpp>
#include <fxr/custom_target.hpp>

#if FXR_TARGET_GRAY4
FXR_BEGIN_NAMESPACE

template Status render(const Body&, const Scene&, const FrameScratch&, Gray4Target&, RenderStats&);
template Status render_bands(const Body&, const Scene&, const FrameScratch&, Gray4Target&, int,
                             const BandSink<Gray4Target>&, RenderStats&);
template Status render_scene(std::span<const SceneBody>, const Scene&, DrawOrder, const SceneScratch&, Gray4Target&,
                             SceneStats&);
template Status render_scene_bands(std::span<const SceneBody>, const Scene&, DrawOrder, const SceneScratch&,
                                   Gray4Target&, int, const BandSink<Gray4Target>&, SceneStats&);

FXR_END_NAMESPACE
#endif
