// The pipeline compiled for the built-in Gray8Target (config.hpp: FXR_TARGET_GRAY8).
#include <fxr/config.hpp>
#include <fxr/custom_target.hpp>

#if FXR_TARGET_GRAY8
FXR_BEGIN_NAMESPACE

template Status render(const Body&, const Scene&, const FrameScratch&, Gray8Target&, RenderStats&);
template Status render_bands(const Body&, const Scene&, const FrameScratch&, Gray8Target&, int,
                             const BandSink<Gray8Target>&, RenderStats&);
template Status render_scene(std::span<const SceneBody>, const Scene&, DrawOrder, const SceneScratch&, Gray8Target&,
                             SceneStats&);
template Status render_scene_bands(std::span<const SceneBody>, const Scene&, DrawOrder, const SceneScratch&,
                                   Gray8Target&, int, const BandSink<Gray8Target>&, SceneStats&);

FXR_END_NAMESPACE
#endif
