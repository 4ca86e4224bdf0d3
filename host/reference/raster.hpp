// The float reference's rasteriser (include/fxr/detail/raster.hpp, line.hpp, shading.hpp): every
// pixel centre tested with edge functions and the top-left rule, the depth test LESS, attributes
// interpolated linearly on the screen or perspective-correct, the lighting model per pixel for
// Phong, a textured face's texture sampled per pixel (raster_textured.hpp); lines by the core's
// own rule.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include <fxr/scene.hpp>

#include "reference/clip.hpp"
#include "reference/light.hpp"
#include "reference/numbers.hpp"
#include "reference/texture.hpp"

namespace fxr::host {

struct Corner {
    glm::dvec2 p;
    double depth;
    double view_z;  // for perspective-correct weights
    Attributes attributes;
};

// Twice the signed area, positive for a front face (raster.hpp's signed_area2, y down).
inline double signed_area2(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return (c.x - a.x) * (b.y - a.y) - (c.y - a.y) * (b.x - a.x);
}

// A face as it is filled: a convex polygon of 3 or 4 corners (clipped), a fan from corners[0].
struct Polygon {
    Corner corners[4];
    int count = 0;
};

inline double polygon_area2(const Polygon& polygon) {
    double area2 = 0;
    for (int k = 1; k + 1 < polygon.count; ++k) {
        area2 += signed_area2(polygon.corners[0].p, polygon.corners[k].p, polygon.corners[k + 1].p);
    }
    return area2;
}

// corners[0] kept, the rest in reverse order (a triangle: b and c swapped).
inline void reverse_polygon(Polygon& polygon) { std::reverse(polygon.corners + 1, polygon.corners + polygon.count); }

inline const glm::dvec3 kBackgroundShade(kNaN);
inline const glm::dvec3 kNoFields(kNaN);   // Canvas::fields of a pixel not textured
inline const glm::ivec2 kNoTexel(-1, -1);  // Canvas::texel of a pixel not textured

struct Canvas {
    int width, height;
    std::vector<double> depth;        // cleared to far (1)
    std::vector<glm::dvec3> shade;    // per channel, after the range policy; NaN: background
    std::vector<std::uint32_t> face;  // kNoFace: background
    std::vector<double> margin;       // ReferenceFrame::terminator
    std::vector<glm::dvec3> fields;   // a textured pixel's colour: RGB565 fields (texture.hpp); kNoFields elsewhere
    std::vector<glm::ivec2> texel;    // a textured pixel's texel holding the sample point; kNoTexel elsewhere

    std::size_t index(long x, long y) const { return static_cast<std::size_t>(y * width + x); }
};

// How a face's pixels get their shade.
struct Shading {
    ShadeMode mode;   // flat, gouraud or phong
    glm::dvec3 flat;  // flat: the face's shade
    double margin;    // flat: the face's terminator margin; Gouraud: its corners'
    bool perspective_correct;
    const ReferenceLighting* lighting;  // phong: the model per pixel
    double scale;                       // phong: the range policy's
    // A textured face: its texture (else null), sampled at the texture coordinates interpolated
    // perspective-correct (weights w_i / z_i) or linearly on the screen, times the pixel's level
    // of each channel, or of channel 0 on all three where the body is lit on one (lit_channels).
    // The core interpolates a textured face's lighting on the screen: perspective_correct is false.
    const ReferenceTexture* texture = nullptr;
    bool perspective_texels = true;
    bool one_level = false;
};

// Fills a triangle of positive signed area: edge functions at pixel centres, depth test LESS,
// depth interpolated linearly on the screen, the attributes linearly on the screen (weights w_i
// over their sum, twice the area) or perspective-correct (w_i / z_i over their sum); a textured
// face's texture coordinates likewise by perspective_texels, and its sample at the pixel.
void fill_triangle(Canvas& canvas, std::uint32_t face, const Corner& a, const Corner& b, const Corner& c,
                   const Shading& shading);

// The core's line rule (line.hpp) between the pixels holding the end points; no depth test.
void draw_line(Canvas& canvas, std::uint32_t face, const glm::dvec2& p, const glm::dvec2& q);

}  // namespace fxr::host
