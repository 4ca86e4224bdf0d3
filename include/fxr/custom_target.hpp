// Rendering into a target of your own: a pixel format the built-in targets (target.hpp) do not
// write, such as 4-bit grey packed two pixels a byte, or a display's framebuffer itself. Write a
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
