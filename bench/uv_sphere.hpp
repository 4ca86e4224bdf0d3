// Generated bodies for the cost slope: UV spheres of about 1k, 10k and 50k triangles. Every
// tessellation of the unit sphere covers (nearly) the same pixels, so the instruction counts of the
// three set the cost of a triangle apart from the cost of a pixel.
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace fxr::bench {

// `rings` bands of latitude (>= 2) by `segments` of longitude (>= 3): a vertex at each pole and
// (rings - 1) * segments between, 2 * segments * (rings - 1) triangles (a fan at each pole, two per
// quad between), counter-clockwise seen from outside. OBJ text, coordinates with 7 decimals.
std::string uv_sphere_obj(int rings, int segments);

struct SphereSpec {
    std::string_view name;
    int rings, segments;
    constexpr int triangles() const { return 2 * segments * (rings - 1); }
};

// 960, 9,800 and 49,728 triangles.
inline constexpr std::array<SphereSpec, 3> kSlopeSpheres{{
    {"sphere1k", 16, 32},
    {"sphere10k", 50, 100},
    {"sphere50k", 112, 224},
}};

}  // namespace fxr::bench
