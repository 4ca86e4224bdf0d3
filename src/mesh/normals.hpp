// Face normals (lab 4.4, 4.9) and vertex normals (6.4).
#pragma once

#include <cstdint>
#include <span>

#include "mesh/raw_mesh.hpp"
#include <fxr/config.hpp>
#include <fxr/status.hpp>
#include <fxr/vec.hpp>

FXR_BEGIN_NAMESPACE

// The face plane's normal (A, B, C) = (V2 - V1) x (V3 - V1) (4.9), unit length in Q2.30. It is
// taken from the raw Q32.32 coordinates, each edge pair rescaled to 30 significant bits, so that a
// tiny face of a large body keeps the same relative precision as a large one. Placement (6.2) is a
// uniform scale and a translation, so the direction is also the placed body's. Degenerate faces
// get the zero vector: zero area, or (when the edges had to be rescaled) a corner angle whose sine
// is below 2^-27, where the rescaling's rounding could decide the direction.
Vec3q30 face_normal_q30(std::span<const Vec3q32> raw, const Triangle& t);

// Unit face normals, Q1.14, one per triangle.
Status compute_face_normals(std::span<const Vec3q32> raw, std::span<const Triangle> triangles,
                            std::span<Vec3q14> face_normals);

// Vertex normals (6.4): the average of the unit normals of the faces around each vertex, then
// normalised; Q1.14. `sums` is the caller's scratch, one int64 vector per vertex, for the Q2.30 sums.
// A vertex with no non-degenerate face, or whose face normals cancel (every component of the sum
// below kMinNormalSum, 2^-16: opposite faces sharing it, as in a two-sided sheet), has no defined
// normal: it gets the zero vector, and the ambient term alone. Normalising such a sum would turn
// its rounding into a direction.
inline constexpr std::int64_t kMinNormalSumQ30 = std::int64_t{1} << 14;
Status compute_vertex_normals(std::span<const Vec3q32> raw, std::span<const Triangle> triangles,
                              std::span<Vec3<std::int64_t, kQ30>> sums, std::span<Vec3q14> vertex_normals);

FXR_END_NAMESPACE
