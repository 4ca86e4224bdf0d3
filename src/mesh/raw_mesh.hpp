// A mesh as read, before it is placed: raw Q32.32 coordinates and triangles (the stages of
// body preparation work on it; prepare.cpp ties them together).
#pragma once

#include <span>

#include <fxr/body.hpp>
#include <fxr/config.hpp>
#include <fxr/vec.hpp>

FXR_BEGIN_NAMESPACE

struct RawMesh {
    std::span<const Vec3q32> vertices;
    std::span<const Triangle> triangles;
};

FXR_END_NAMESPACE
