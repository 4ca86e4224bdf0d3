// A frame's drawing (frame.hpp's third stage): each drawn face's polygon through the shader of the
// mode, its edges for the wireframe, and the rows a face touches (for bands). A face of a body
// with a surface takes its material's lighting and, where it is textured, a textured shader.
#pragma once

#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/render.hpp>

#include <fxr/detail/frame_faces.hpp>
#include <fxr/detail/frame_setup.hpp>
#include <fxr/detail/line.hpp>
#include <fxr/detail/raster.hpp>
#include <fxr/detail/raster_textured.hpp>
#include <fxr/detail/shading.hpp>

FXR_BEGIN_NAMESPACE
namespace detail::pipeline {

// The edges of face i (drawn whole) but those a face drawn whole before it shares, which drew them:
// each edge of the mesh once, with the pixels of either face's (draw_line orders its ends).
// Flattened: the lines' set-up inlined, without a call per line.
template <typename Target>
[[gnu::flatten]] void draw_shared_outline(Target& target, const Frame& f, std::size_t i) {
    target.begin_face(static_cast<std::uint32_t>(i));
    const Triangle& t = f.body.triangles[i];
    const std::uint32_t corner[3] = {t.a, t.b, t.c};
    const ScreenVertex* const screen = f.scratch.screen.data();
    for (std::size_t k = 0; k < 3; ++k) {
        const std::uint32_t across = f.body.neighbours[3 * i + k];
        if (across < i && drawn_whole(f, across)) continue;
        const ScreenVertex& from = screen[corner[k]];
        const ScreenVertex& to = screen[corner[k == 2 ? 0 : k + 1]];
        draw_line(target, from.x_q8, from.y_q8, to.x_q8, to.y_q8, 255);
    }
}

// The polygon as a fan from corner 0, each triangle through `shader`, or through the perspective
// correction around it.
template <typename Target, typename Shader>
void fill_polygon(Target& target, const Frame& f, const FacePolygon& polygon, const Shader& shader) {
    const RasterVertex* const v = polygon.corners;
    if (kWithPerspective && f.perspective) {
        const PerspectiveShader<Shader> corrected{shader};
        for (int k = 1; k + 1 < polygon.count; ++k)
            fill_triangle(target, v[0], v[k], v[k + 1], corrected, polygon.fan_area2[k - 1]);
    } else {
        for (int k = 1; k + 1 < polygon.count; ++k)
            fill_triangle(target, v[0], v[k], v[k + 1], shader, polygon.fan_area2[k - 1]);
    }
}

// The polygon's outline (wire): a clipped face shows its edge along the near plane.
template <typename Target>
void draw_outline(Target& target, const FacePolygon& polygon) {
    const RasterVertex* const v = polygon.corners;
    for (int k = 0; k < polygon.count; ++k) {
        const RasterVertex& from = v[k];
        const RasterVertex& to = v[k + 1 < polygon.count ? k + 1 : 0];
        draw_line(target, from.x_q8, from.y_q8, to.x_q8, to.y_q8, 255);
    }
}

template <typename Target>
void draw_polygon(Target& target, const Frame& f, std::size_t i, const FacePolygon& polygon) {
    target.begin_face(static_cast<std::uint32_t>(i));
    const bool rgb = f.channels == kChannels;
    // Each mode and each channel count compiled only where config.hpp keeps it (render() refused
    // a scene asking for one left out).
    switch (f.scene.mode) {
    case ShadeMode::wire:
        if constexpr (kWithWire) draw_outline(target, polygon);
        break;
    case ShadeMode::flat:
        if constexpr (kWithFlat) {
            // Constant shading: the model once per face, at the face's centre (where the point matters).
            const Triangle& t = f.body.triangles[i];
            const Vec3q16 centre = f.uses_point
                                       ? centroid(f.body.positions[t.a], f.body.positions[t.b], f.body.positions[t.c])
                                       : Vec3q16{0, 0, 0};
            const Vec3q14& normal = f.body.face_normals[i];
            const Shade shade = shade_q8(f.light, polygon.back && two_sided(f, i) ? negated(normal) : normal, centre);
            const auto level = [&](std::size_t c) { return level_of(ranged_q8(shade.q8[c], f.range_scale_q16)); };
            if (kWithRgb && rgb) {
                fill_polygon(target, f, polygon, FlatColorShader{{level(0), level(1), level(2)}});
            } else {
                fill_polygon(target, f, polygon, FlatShader{level(0)});
            }
        }
        break;
    case ShadeMode::gouraud:
        if constexpr (kWithGouraud) {
            if (kWithRgb && rgb) {
                fill_polygon(target, f, polygon, GouraudRgbShader{});
            } else {
                fill_polygon(target, f, polygon, GouraudShader{});
            }
        }
        break;
    case ShadeMode::phong:
        if constexpr (kWithPhong) {
            // The position interpolated only where the model needs it (make_frame's attributes).
            const bool point = f.attributes == static_cast<int>(kPhongAttributes);
            if (kWithRgb && rgb) {
                if (point) {
                    fill_polygon(target, f, polygon, PhongShader<true>{&f.light, f.range_scale_q16});
                } else {
                    fill_polygon(target, f, polygon,
                                 DirectionalPhongShader<true>{{&f.light, f.range_scale_q16}, &f.directional});
                }
            } else if (point) {
                fill_polygon(target, f, polygon, PhongShader<false>{&f.light, f.range_scale_q16});
            } else {
                fill_polygon(target, f, polygon,
                             DirectionalPhongShader<false>{{&f.light, f.range_scale_q16}, &f.directional});
            }
        }
        break;
    }
}

// A face of a body with a surface: the fan through `shader`, perspective-corrected where the face's
// lighting is (untextured faces; a textured shader divides its texture coordinates itself).
template <typename Target, typename Shader>
void fill_surface_polygon(Target& target, const FaceSurface& face, const FacePolygon& polygon, const Shader& shader) {
    const RasterVertex* const v = polygon.corners;
    if (kWithPerspective && face.perspective) {
        const PerspectiveShader<Shader> corrected{shader};
        for (int k = 1; k + 1 < polygon.count; ++k)
            fill_triangle(target, v[0], v[k], v[k + 1], corrected, polygon.fan_area2[k - 1]);
    } else {
        for (int k = 1; k + 1 < polygon.count; ++k)
            fill_triangle(target, v[0], v[k], v[k + 1], shader, polygon.fan_area2[k - 1]);
    }
}

// A textured face: `light`'s modulations of its texture's texels, sampled as the texture asks (the
// textured shader divides its texture coordinates by q itself; the lighting stays linear).
template <typename Target, typename Light>
void fill_textured(Target& target, const FaceSurface& face, const FacePolygon& polygon, const Light& light) {
    const TexturedShader<Light> shader{light, face.source, face.texels.origin, face.fetch};
    const RasterVertex* const v = polygon.corners;
    for (int k = 1; k + 1 < polygon.count; ++k)
        fill_triangle(target, v[0], v[k], v[k + 1], shader, polygon.fan_area2[k - 1]);
}

// A face of a body with a surface on the frame's channels: three (each channel its level, the
// texel's channels each theirs), or one (a build without RGB, or grey textured materials under
// one-channel light: the texel times the one level; untextured faces through the target's palette).
template <typename Target>
void draw_surface_polygon(Target& target, const Frame& f, std::size_t i, const FacePolygon& polygon,
                          const FaceSurface& face) {
    target.begin_face(static_cast<std::uint32_t>(i));
    const bool rgb = kWithRgb && f.channels == kChannels;
    const bool textured = face.texture != nullptr;
    const LightTerms& light = *face.light;
    if (textured && face.plain_texels && f.scene.mode != ShadeMode::wire) {
        fill_textured(target, face, polygon, GouraudLevels<1>{});  // its corners carry the full level (face_surface)
        return;
    }
    switch (f.scene.mode) {
    case ShadeMode::wire:
        if constexpr (kWithWire) draw_outline(target, polygon);
        break;
    case ShadeMode::flat:
        if constexpr (kWithFlat) {
            const Triangle& t = f.body.triangles[i];
            const Vec3q16 centre = face.uses_point
                                       ? centroid(f.body.positions[t.a], f.body.positions[t.b], f.body.positions[t.c])
                                       : Vec3q16{0, 0, 0};
            const Vec3q14& normal = f.body.face_normals[i];
            const Shade shade = shade_q8(light, polygon.back && two_sided(f, i) ? negated(normal) : normal, centre);
            const auto level = [&](std::size_t c) {
                return level_of(ranged_q8(shade.q8[rgb ? c : 0], f.range_scale_q16));
            };
            if (kWithRgb && textured && rgb) {
                fill_textured(
                    target, face, polygon,
                    ConstantLevels<3>{{modulation_of(level(0)), modulation_of(level(1)), modulation_of(level(2))}});
            } else if (textured) {
                fill_textured(target, face, polygon, ConstantLevels<1>{{modulation_of(level(0))}});
            } else if (kWithRgb && rgb) {
                fill_surface_polygon(target, face, polygon, FlatColorShader{{level(0), level(1), level(2)}});
            } else {
                fill_surface_polygon(target, face, polygon, FlatShader{level(0)});
            }
        }
        break;
    case ShadeMode::gouraud:
        if constexpr (kWithGouraud) {
            if (kWithRgb && textured && rgb) {
                fill_textured(target, face, polygon, GouraudLevels<3>{});
            } else if (textured) {
                fill_textured(target, face, polygon, GouraudLevels<1>{});
            } else if (kWithRgb && rgb) {
                fill_surface_polygon(target, face, polygon, GouraudRgbShader{});
            } else {
                fill_surface_polygon(target, face, polygon, GouraudShader{});
            }
        }
        break;
    case ShadeMode::phong:
        if constexpr (kWithPhong) {
            const PhongShader<true> point{&light, f.range_scale_q16};
            const DirectionalPhongShader<true> directional{{&light, f.range_scale_q16}, face.directional};
            if (kWithRgb && textured && rgb) {
                if (face.uses_point) {
                    fill_textured(target, face, polygon, PhongLevels<true, true>{point});
                } else {
                    fill_textured(target, face, polygon, DirectionalPhongLevels<true>{directional});
                }
            } else if (textured) {
                if (face.uses_point) {
                    fill_textured(target, face, polygon, PhongLevels<false, true>{{&light, f.range_scale_q16}});
                } else {
                    fill_textured(target, face, polygon,
                                  DirectionalPhongLevels<false>{{{&light, f.range_scale_q16}, face.directional}});
                }
            } else if (kWithRgb && rgb && face.uses_point) {
                fill_surface_polygon(target, face, polygon, point);
            } else if (kWithRgb && rgb) {
                fill_surface_polygon(target, face, polygon, directional);
            } else if (face.uses_point) {
                fill_surface_polygon(target, face, polygon, PhongShader<false>{&light, f.range_scale_q16});
            } else {
                fill_surface_polygon(target, face, polygon,
                                     DirectionalPhongShader<false>{{&light, f.range_scale_q16}, face.directional});
            }
        }
        break;
    }
}

// A drawn face: its polygon, or (wire with shared edges, a face drawn whole) its edges.
template <bool kSurface = false, typename Target>
FXR_FORCE_INLINE inline void draw(Target& target, const Frame& f, std::size_t i, const FacePolygon& polygon,
                                  Verdict verdict, const FaceSurface& face = kPlainFace) {
    if (drawn_as_edges(f, verdict)) {
        draw_shared_outline(target, f, i);
    } else if constexpr (kSurface) {
        draw_surface_polygon(target, f, i, polygon, face);
    } else {
        draw_polygon(target, f, i, polygon);
    }
}

inline void count(RenderStats& stats, Verdict verdict) {
    switch (verdict) {
    case Verdict::culled: ++stats.culled; break;
    case Verdict::rejected: ++stats.rejected; break;
    case Verdict::drawn: ++stats.drawn; break;
    case Verdict::clipped:
        ++stats.drawn;
        ++stats.clipped;
        break;
    }
}

// The rows of a drawn face's corners' pixels, which hold every pixel its fill or its edges can
// write: the polygon's corners, or the screen vertices' where classify() left no polygon.
struct RowSpan {
    std::int32_t top, bottom;  // frame rows, not clipped
};
FXR_FORCE_INLINE inline RowSpan row_span(const Frame& f, std::size_t i, const FacePolygon& polygon, Verdict verdict) {
    const auto row = [](std::int32_t y_q8) { return y_q8 >> kSubpixelBits; };
    const auto take = [&](RowSpan& span, std::int32_t y_q8) {
        const std::int32_t y = row(y_q8);
        span.top = y < span.top ? y : span.top;
        span.bottom = y > span.bottom ? y : span.bottom;
    };
    if (drawn_as_edges(f, verdict)) {
        const Triangle& t = f.body.triangles[i];
        const ScreenVertex* const screen = f.scratch.screen.data();
        RowSpan span{row(screen[t.a].y_q8), row(screen[t.a].y_q8)};
        take(span, screen[t.b].y_q8);
        take(span, screen[t.c].y_q8);
        return span;
    }
    RowSpan span{row(polygon.corners[0].y_q8), row(polygon.corners[0].y_q8)};
    for (int k = 1; k < polygon.count; ++k) take(span, polygon.corners[k].y_q8);
    return span;
}
// The bands a drawn face touches: its rows clipped to the frame.
struct BandSpan {
    std::uint32_t first, last;  // last < first: no row of the frame
};
inline BandSpan band_span(const Frame& f, std::size_t i, const FacePolygon& polygon, Verdict verdict, int height,
                          int band_rows) {
    const RowSpan rows = row_span(f, i, polygon, verdict);
    std::int32_t top = rows.top, bottom = rows.bottom;
    if (top < 0) top = 0;
    if (bottom >= height) bottom = height - 1;
    if (bottom < top) return {1, 0};
    return {static_cast<std::uint32_t>(top / band_rows), static_cast<std::uint32_t>(bottom / band_rows)};
}

// What the scene asks for that this build of the core leaves out (config.hpp).
inline bool built_for(const Scene& scene) {
    const Lighting& l = scene.lighting;
    bool specular = false;
    for (const Q15 ks : l.specular_k) specular = specular || ks.raw != 0;
    switch (scene.mode) {
    case ShadeMode::wire:
        if (!kWithWire) return false;
        break;
    case ShadeMode::flat:
        if (!kWithFlat) return false;
        break;
    case ShadeMode::gouraud:
        if (!kWithGouraud) return false;
        break;
    case ShadeMode::phong:
        if (!kWithPhong) return false;
        break;
    }
    return (kWithPerspective || !scene.perspective_correct) && (kWithRgb || !l.rgb) && (kWithSpecular || !specular) &&
           (kWithDistance || !l.distance_k.has_value());
}

// The target holds `rows` rows of `width` pixels, colour and depth.
template <typename Target>
bool holds_rows(const Target& target, int rows) {
    return static_cast<std::size_t>(target.width) * static_cast<std::size_t>(rows > 0 ? rows : 0) <=
           target.pixels_held();
}

}  // namespace detail::pipeline
FXR_END_NAMESPACE
