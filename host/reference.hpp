// The float reference: the integer core's pipeline redone in double with GLM, host only, one file
// per stage of the core's, under the same names (host/reference/ beside src/ and
// include/fxr/detail/):
//   mesh      placement 6.2, normals 4.9 and 6.4, the split's vertices    (src/mesh/)
//   camera    exercise 5's view and projection, the depth                 (src/view/camera.cpp)
//   clip      near-plane clipping                                         (src/view/clip.cpp)
//   light     the lighting model 6.7-6.10, both range policies, materials (src/light/light.cpp)
//   surface   each face's material, tint and texture; the channels        (detail/frame_setup.hpp)
//   texture   texel coordinates, nearest and bilinear, the modulation     (detail/texture_sampling.hpp)
//   raster    edge functions and the top-left rule, LESS, interpolation   (detail/raster.hpp, line.hpp)
//   frame     culling 6.1/6.3, the modes, the final colours               (detail/frame.hpp)
//   scenes    several bodies in one frame                                 (src/frame/, detail/scene_frame.hpp)
// It follows the core's conventions exactly but rounds nothing until the final colours, so that
// `fxr compare` can measure how close the integer core gets.
#pragma once

#include "reference/camera.hpp"
#include "reference/frame.hpp"
#include "reference/light.hpp"
#include "reference/mesh.hpp"
#include "reference/numbers.hpp"
#include "reference/surface.hpp"
#include "reference/texture.hpp"
