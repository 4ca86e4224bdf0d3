// The pipeline compiled for the built-in Rgb565Target (config.hpp: FXR_TARGET_RGB565).
#include <fxr/config.hpp>
#include <fxr/custom_target.hpp>

#if FXR_TARGET_RGB565
FXR_BEGIN_NAMESPACE

template Status render(const Body&, const Scene&, const FrameScratch&, Rgb565Target&, RenderStats&);
template Status render_bands(const Body&, const Scene&, const FrameScratch&, Rgb565Target&, int,
                             const BandSink<Rgb565Target>&, RenderStats&);
template Status render_scene(std::span<const SceneBody>, const Scene&, DrawOrder, const SceneScratch&, Rgb565Target&,
                             SceneStats&);
template Status render_scene_bands(std::span<const SceneBody>, const Scene&, DrawOrder, const SceneScratch&,
                                   Rgb565Target&, int, const BandSink<Rgb565Target>&, SceneStats&);

FXR_END_NAMESPACE
#endif
