// Placing a body in the work space [-1,1] (lab 6.2).
#pragma once

#include <span>

#include <fxr/body.hpp>
#include <fxr/config.hpp>
#include <fxr/status.hpp>
#include <fxr/vec.hpp>

FXR_BEGIN_NAMESPACE

// Centres the body on its bounding box and scales it by 2 / max(size_x, size_y, size_z) (6.2), so
// that its longest side spans [-1,1] exactly. Input Q32.32 raw coordinates, output Q16.16.
// Fails with zero_extent when all vertices are at one point, no_vertices when there are none.
Status place_in_work_space(std::span<const Vec3q32> raw, std::span<Vec3q16> placed);

// The file's up axis turned to +y (body.hpp's UpAxis), in place: the raw positions and the file's
// normals. Exact (axes permuted, signs changed; |raw| < 2^30 in Q32.32 and |normal| <= 1 in Q1.14
// negate without overflow).
void turn_up_to_y(UpAxis up, std::span<Vec3q32> raw, std::span<Vec3q14> normals);

FXR_END_NAMESPACE
