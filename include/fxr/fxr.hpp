// fxr: a fixed-point 3D renderer for small boards. One include for a program that renders:
//   body.hpp    a Body, prepared from OBJ text or a mesh in your storage (or baked by `fxr bake`)
//   scene.hpp   the camera, the lights, the shading mode (valid defaults; bench_scene())
//   target.hpp  where pixels go: Rgb565Target, Gray8Target, Gray4Target, whole frames or bands of rows
//   render.hpp  render() and render_bands(), with per-frame scratch you provide
//   scenes.hpp  several bodies in one frame
// and the formats (fixed.hpp: 1.5_q16), vectors, colours and Status. A target of your own:
// custom_target.hpp. What the build holds: config.hpp. docs/api.md describes every type.
#pragma once

#include <fxr/config.hpp>  // first: below C++20 it stops with what fxr needs

#include <fxr/body.hpp>
#include <fxr/color.hpp>
#include <fxr/fixed.hpp>
#include <fxr/frame_hash.hpp>
#include <fxr/render.hpp>
#include <fxr/scene.hpp>
#include <fxr/scenes.hpp>
#include <fxr/status.hpp>
#include <fxr/target.hpp>
#include <fxr/vec.hpp>

// The version of this library (its CMake project version).
#define FXR_VERSION_MAJOR 0
#define FXR_VERSION_MINOR 2
#define FXR_VERSION_PATCH 0
