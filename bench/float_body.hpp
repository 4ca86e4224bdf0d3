// The float twin's bodies on the host: the GLM reference's body (placement and normals in double),
// each value rounded to float once, in vectors that FloatBody views.
#pragma once

#include <vector>

#include "float_renderer.hpp"
#include "reference.hpp"

namespace fxr::bench {

struct FloatBodyStorage {
    std::vector<Float3> positions;
    std::vector<Triangle> triangles;
    std::vector<Float3> face_normals;
    std::vector<Float3> vertex_normals;
    Float3 bounds_centre{0, 0, 0};
    float bounds_radius = 1.7320508f;
    // A textured body: the texture coordinates and the (first) texture of its materials.
    std::vector<Float2> uvs;
    std::vector<std::uint16_t> texels;
    int texture_width = 0, texture_height = 0;
    bool bilinear = false, clamp = false;

    // Valid while this storage lives and is not changed.
    FloatBody view() const {
        return {positions,     triangles,     face_normals, vertex_normals,
                bounds_centre, bounds_radius, uvs,          {texels, texture_width, texture_height, bilinear, clamp}};
    }
};

FloatBodyStorage make_float_body(const host::ReferenceBody& body);

}  // namespace fxr::bench
