#include "float_renderer.hpp"

#include <cmath>

#include "float_raster.hpp"
#include "float_target.hpp"
#include "float_view.hpp"
#include <fxr/detail/line.hpp>

namespace fxr::bench {
namespace {

float dot(const Float3& a, const Float3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Float3 sub(const Float3& a, const Float3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Float3 unit_or_zero(const Float3& v) {
    const float length = std::sqrt(dot(v, v));
    if (length == 0) return {0, 0, 0};
    const float inv = 1 / length;
    return {v.x * inv, v.y * inv, v.z * inv};
}

// (6.7) with Ia*ka and Ii*kd as 0..255 floats.
struct FloatLight {
    Float3 position;  // a point light, or for a directional one the unit direction towards it
    bool directional;
    float ambient;  // Ia * ka
    float diffuse;  // Ii * kd
};

FloatLight float_light(const Lighting& l) {
    const auto q16 = [](std::int32_t v) { return static_cast<float>(v) * (1.0f / 65536.0f); };
    // The twin renders the lab's model (6.7): channel 0 of the first light.
    const LightSource& source = l.lights[0];
    const Float3 position{q16(source.position.x), q16(source.position.y), q16(source.position.z)};
    const auto term = [](std::int32_t level, Q15 k) {
        return static_cast<float>(level) * static_cast<float>(k.raw) * (1.0f / 32768.0f);
    };
    const bool directional = source.kind == LightSource::Kind::directional;
    return {directional ? unit_or_zero(position) : position, directional, term(l.ambient_level[0], l.ambient_k[0]),
            term(source.level[0], l.diffuse_k[0])};
}

// I = Ia*ka + Ii*kd*max(0, L.N), L the unit vector from `point` to the light; at most 255.
float intensity(const FloatLight& light, const Float3& normal, const Float3& point) {
    const Float3 to_light = light.directional ? light.position : unit_or_zero(sub(light.position, point));
    const float cosine = dot(to_light, normal);
    const float i = light.ambient + (cosine > 0 ? light.diffuse * cosine : 0.0f);
    return i < 255.0f ? i : 255.0f;
}

std::uint8_t level_of(float intensity) { return static_cast<std::uint8_t>(intensity + 0.5f); }  // 0..255 in

Float3 centroid(const Float3& a, const Float3& b, const Float3& c) {
    return {(a.x + b.x + c.x) * (1.0f / 3), (a.y + b.y + c.y) * (1.0f / 3), (a.z + b.z + c.z) * (1.0f / 3)};
}

}  // namespace

template <typename Target>
Status render_float(const FloatBody& body, const Scene& scene, const FloatScratch& scratch, Target& target,
                    RenderStats& stats) {
    stats = {static_cast<std::uint32_t>(body.triangles.size()), 0, 0, 0};
    const std::size_t vertices = body.positions.size();
    if (scratch.screen.size() < vertices || scratch.intensity.size() < vertices) return Status::storage_too_small;
    // The twin is the lab's model for the bench: one white light, wire, flat and Gouraud.
    if (scene.mode == ShadeMode::phong || scene.lighting.rgb || scene.lighting.light_count != 1)
        return Status::out_of_range;
    FloatView view;
    const Status status =
        make_float_view(scene.camera, target.width, target.height, body.bounds_centre, body.bounds_radius, view);
    if (status != Status::ok) return status;
    if (target.depth.size() < static_cast<std::size_t>(target.width) * static_cast<std::size_t>(target.height)) {
        return Status::storage_too_small;
    }

    const FloatLight light = float_light(scene.lighting);
    const bool gouraud = scene.mode == ShadeMode::gouraud;
    const bool textured = !body.uvs.empty() && !body.texture.texels.empty() && scene.texturing.use != TextureUse::off;
    const bool unlit = scene.texturing.use == TextureUse::unlit;
    const auto texture_width = static_cast<float>(body.texture.width),
               texture_height = static_cast<float>(body.texture.height);
    for (std::size_t v = 0; v < vertices; ++v) {
        scratch.screen[v] = project(view, body.positions[v]);
        if (gouraud) scratch.intensity[v] = intensity(light, body.vertex_normals[v], body.positions[v]);
    }

    for (std::size_t i = 0; i < body.triangles.size(); ++i) {
        const Triangle& t = body.triangles[i];
        // The scene test (6.1): N.(O - V1) > 0.
        if (scene.cull == CullMode::scene && !(dot(body.face_normals[i], sub(view.eye, body.positions[t.a])) > 0)) {
            ++stats.culled;
            continue;
        }
        const FloatScreenVertex& sa = scratch.screen[t.a];
        const FloatScreenVertex& sb = scratch.screen[t.b];
        const FloatScreenVertex& sc = scratch.screen[t.c];
        if (!sa.drawable || !sb.drawable || !sc.drawable) {
            ++stats.rejected;
            continue;
        }
        const auto corner = [&](const FloatScreenVertex& s, std::uint32_t v) {
            return FloatCorner{s.x_q8, s.y_q8, s.depth, gouraud ? scratch.intensity[v] : 0.0f};
        };
        const FloatCorner a = corner(sa, t.a);
        FloatCorner b = corner(sb, t.b), c = corner(sc, t.c);
        std::uint32_t vertex_b = t.b, vertex_c = t.c;
        if (!(signed_area2(a, b, c) > 0)) {
            if (scene.cull != CullMode::none) {  // the screen test (6.3)
                ++stats.culled;
                continue;
            }
            const FloatCorner swap = b;  // cull none: both orientations drawn
            b = c;
            c = swap;
            vertex_b = t.c, vertex_c = t.b;
        }
        ++stats.drawn;
        target.begin_face(static_cast<std::uint32_t>(i));
        if (textured && scene.mode != ShadeMode::wire) {
            // A textured face (tgx's textured shader): the texel times the shade, or alone unlit.
            const auto textured_corner = [&](const FloatCorner& corner_at, std::uint32_t v) {
                const Float2& uv = body.uvs[v];
                const float inv_z = scratch.screen[v].inv_z;
                return FloatTexturedCorner{corner_at, uv.u * texture_width * inv_z, (1 - uv.v) * texture_height * inv_z,
                                           inv_z};
            };
            const FloatTexturedCorner ta = textured_corner(a, t.a), tb = textured_corner(b, vertex_b),
                                      tc = textured_corner(c, vertex_c);
            if (unlit) {
                fill_float_textured_triangle<false>(target, ta, tb, tc, body.texture, 255.0f);
            } else if (scene.mode == ShadeMode::flat) {
                const Float3 centre = centroid(body.positions[t.a], body.positions[t.b], body.positions[t.c]);
                fill_float_textured_triangle<false>(target, ta, tb, tc, body.texture,
                                                    intensity(light, body.face_normals[i], centre));
            } else {
                fill_float_textured_triangle<true>(target, ta, tb, tc, body.texture, 0);
            }
            continue;
        }
        switch (scene.mode) {
        case ShadeMode::wire:
            detail::draw_line(target, a.x_q8, a.y_q8, b.x_q8, b.y_q8, 255);
            detail::draw_line(target, b.x_q8, b.y_q8, c.x_q8, c.y_q8, 255);
            detail::draw_line(target, c.x_q8, c.y_q8, a.x_q8, a.y_q8, 255);
            break;
        case ShadeMode::flat: {
            const Float3 centre = centroid(body.positions[t.a], body.positions[t.b], body.positions[t.c]);
            fill_float_triangle<false>(target, a, b, c, level_of(intensity(light, body.face_normals[i], centre)));
            break;
        }
        case ShadeMode::gouraud: fill_float_triangle<true>(target, a, b, c, 0); break;
        case ShadeMode::phong:  // rejected above
            break;
        }
    }
    return Status::ok;
}

template Status render_float(const FloatBody&, const Scene&, const FloatScratch&, FloatRgb565Target&, RenderStats&);
template Status render_float(const FloatBody&, const Scene&, const FloatScratch&, FloatLevelTarget&, RenderStats&);

}  // namespace fxr::bench
