#include "uv_sphere.hpp"

#include <cmath>
#include <cstdio>

namespace fxr::bench {

std::string uv_sphere_obj(int rings, int segments) {
    std::string obj = "# UV sphere, " + std::to_string(rings) + " rings x " + std::to_string(segments) + " segments\n";
    const auto vertex = [&obj](double x, double y, double z) {
        char line[96];
        std::snprintf(line, sizeof line, "v %.7f %.7f %.7f\n", x, y, z);
        obj += line;
    };
    const double pi = std::acos(-1.0);
    vertex(0, 1, 0);  // vertex 1: the north pole
    for (int ring = 1; ring < rings; ++ring) {
        const double polar = pi * ring / rings;
        for (int segment = 0; segment < segments; ++segment) {
            const double azimuth = 2 * pi * segment / segments;
            vertex(std::sin(polar) * std::cos(azimuth), std::cos(polar), std::sin(polar) * std::sin(azimuth));
        }
    }
    vertex(0, -1, 0);  // the south pole
    // OBJ indices are 1-based: ring r (1..rings-1), segment s is 2 + (r - 1) * segments + s. The
    // azimuth turns from +x towards +z, clockwise seen from above, so outward faces list the next
    // segment first.
    const auto at = [segments](int ring, int segment) { return 2 + (ring - 1) * segments + segment % segments; };
    const int south = 2 + (rings - 1) * segments;
    const auto face = [&obj](int a, int b, int c) {
        obj += "f " + std::to_string(a) + ' ' + std::to_string(b) + ' ' + std::to_string(c) + '\n';
    };
    for (int s = 0; s < segments; ++s) {
        face(1, at(1, s + 1), at(1, s));
        for (int ring = 1; ring + 1 < rings; ++ring) {
            face(at(ring, s), at(ring, s + 1), at(ring + 1, s + 1));
            face(at(ring, s), at(ring + 1, s + 1), at(ring + 1, s));
        }
        face(south, at(rings - 1, s), at(rings - 1, s + 1));
    }
    return obj;
}

}  // namespace fxr::bench
