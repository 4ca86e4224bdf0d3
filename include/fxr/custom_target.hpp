// Rendering into a target of your own: a pixel format the built-in targets (target.hpp) do not
// write, such as one bit a pixel, or a display's framebuffer itself. Write a pixel format and take
// fxr::PixelTarget<YourFormat> (target.hpp: the format says how a shaded pixel is stored), or write a
// struct with the members target.hpp lists (width, height, depth, depth_closer, put, put_color,
// begin_face, pixels_held, and band and clear() for strip rendering: the concepts fxr::Target and
// fxr::BandTarget, which a call with a type lacking one refuses, naming it), include this header in the
// one .cpp file that renders into it, and call fxr::render / fxr::render_bands with it as with a
// built-in target: the pipeline's templates are compiled there for your type, as fast as for the
// built-in ones. examples/custom_target/ is one.
//
// The headers under fxr/detail/ are the pipeline's implementation, included for this; their
// contents may change between versions. Only the names in the other fxr headers are the interface.
#pragma once

#include <fxr/config.hpp>  // first: below C++20 it stops with what fxr needs

#include <fxr/render.hpp>
#include <fxr/scenes.hpp>

#include <fxr/detail/frame.hpp>
#include <fxr/detail/scene_frame.hpp>

// The pipeline compiled for TARGET in the one .cpp file of a library that ships it, beside the
// `extern template` declarations its users see (src/frame/target_rgb565.cpp, src/measure/face_id.cpp),
// between FXR_BEGIN_NAMESPACE and FXR_END_NAMESPACE: FXR_INSTANTIATE_RENDER(TARGET) instantiates
// render() and render_scene() for it, FXR_INSTANTIATE_RENDER_BANDS(TARGET) those and render_bands()
// and render_scene_bands(), in the order the compiler then lays them out and inlines across them (the
// Arm instruction counts were measured with it). A program rendering into a target of its own needs
// neither: its calls instantiate what they use.
#define FXR_INSTANTIATE_RENDER(TARGET)                                                                              \
    template Status render(const Body&, const Scene&, const FrameScratch&, TARGET&, RenderStats&);                  \
    template Status render_scene(std::span<const SceneBody>, const Scene&, DrawOrder, const SceneScratch&, TARGET&, \
                                 SceneStats&)
#define FXR_INSTANTIATE_RENDER_BANDS(TARGET)                                                                        \
    template Status render(const Body&, const Scene&, const FrameScratch&, TARGET&, RenderStats&);                  \
    template Status render_bands(const Body&, const Scene&, const FrameScratch&, TARGET&, int,                      \
                                 const BandSink<TARGET>&, RenderStats&);                                            \
    template Status render_scene(std::span<const SceneBody>, const Scene&, DrawOrder, const SceneScratch&, TARGET&, \
                                 SceneStats&);                                                                      \
    template Status render_scene_bands(std::span<const SceneBody>, const Scene&, DrawOrder, const SceneScratch&,    \
                                       TARGET&, int, const BandSink<TARGET>&, SceneStats&)
