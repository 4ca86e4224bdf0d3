// What a frame shows: the camera, the lights and the lighting model, the shading mode and the
// culling. Every type here has valid defaults, so `fxr::Scene scene;` renders a placed body the
// way `fxr render` does: the eye at (2,1.5,3) looking at the origin (the lab's projection fitted to
// the body's sphere), a point
// light at (-2,4,5), ambient 0.2 and diffuse 0.8 of level 255, Gouraud shading, back faces culled
// in the scene. Positions are scene units (the placed body spans [-1,1]), within +-1024.
#pragma once

#include <fxr/config.hpp>  // first: below C++20 it stops with what fxr needs

#include <array>
#include <concepts>
#include <cstdint>
#include <optional>

#include <fxr/color.hpp>
#include <fxr/fixed.hpp>
#include <fxr/vec.hpp>

FXR_BEGIN_NAMESPACE

inline constexpr int kMaxFrameSide = 4096;  // pixels; with the guard band, 24.8 stays below 2^22

// The narrowest field of view, 1/16 degree (Q16.16): the focal length stays below 2^31 px at 4096 px.
inline constexpr std::int32_t kMinFovQ16 = 1 << 12;

// How view space becomes the screen: one of three named projections.
struct Projection {
    enum class Kind : std::uint8_t { lab, field_of_view, orthographic };
    Kind kind = Kind::lab;
    Q16 vertical_degrees{};  // field_of_view only: in [1/16, 180)
    Q16 window_half{};       // lab, orthographic: the square's half-size, in (0, 1024] units; 0: fitted

    // The lab's (exercise 5): x' = x H / z, y' = y H / z with H = |O - G|, a square of the plane
    // through G mapped onto the largest centred square of the frame.
    //   lab_fitted() (the default): the square the scene's sphere (Scene::bounds, else Body::bounds)
    //     fills seen from the eye, with an eighth to spare: the whole body shows from any distance
    //     and direction (nearer, the perspective is stronger; farther, flatter; never cropped nor
    //     shrunk). An eye inside the sphere sees 120 degrees across the shorter side. The fit
    //     takes the sphere about the view axis: a view point G away from the sphere's centre moves
    //     the body off centre, and part of it can leave the frame.
    //   lab_window(half): the square [-half, half]^2, half in (0, 1024] units; it grows with H, so
    //     moving the eye back does not zoom out, and near parts of a body can leave the frame.
    //   lab(): lab_window(1.5), the lab exercise's square: a placed body fills about two thirds of
    //     the shorter side seen from afar.
    static constexpr Projection lab_fitted() { return {}; }
    static constexpr Projection lab_window(Q16 half) { return {Kind::lab, Q16{}, half}; }
    static constexpr Projection lab() { return lab_window(1.5_q16); }
    // gluPerspective(vertical_degrees, width / height) with gluLookAt: the frame's height spans
    // the vertical field of view; moving the eye back zooms out.
    static constexpr Projection field_of_view(Q16 vertical_degrees) {
        return {Kind::field_of_view, vertical_degrees, Q16{}};
    }
    // Parallel projection along the view direction (CAD and isometric views): x' = x s, y' = y s,
    // the square [-half, half]^2 of view space on the largest centred square of the frame, half in
    // (0, 1024] units; 0: fitted, the scene's sphere with an eighth to spare. Depth is linear in z
    // (every attribute is then linear on the screen); back faces are found on the screen (6.3) under
    // CullMode::scene too, the eye being at infinity; points behind the eye's plane are clipped.
    static constexpr Projection orthographic(Q16 half = Q16{}) { return {Kind::orthographic, Q16{}, half}; }

    friend constexpr bool operator==(const Projection&, const Projection&) = default;
};

// Eye O, view point G and view-up, Q16.16, each within +-1024 units; up not along G - O.
struct Camera {
    Vec3q16 eye{2_q16, 1.5_q16, 3_q16};
    Vec3q16 target{};
    Vec3q16 up{0_q16, 1_q16, 0_q16};
    Projection projection = Projection::lab_fitted();
};

constexpr Camera look_at(const Vec3q16& eye, const Vec3q16& target, const Vec3q16& up = {0_q16, 1_q16, 0_q16},
                         Projection projection = Projection::lab_fitted()) {
    return {eye, target, up, projection};
}

// The camera with its eye turned by `degrees` (any value) about the vertical line (+y) through its
// target: a body turning in front of the eye (sin and cos from an integer CORDIC, the eye rounded
// once to Q16.16; its height and distance from the line kept within rounding).
Camera orbited(const Camera& camera, Q16 degrees);

inline constexpr int kChannels = 3;  // red, green, blue; a one-channel scene uses channel 0 alone
// A value on each channel (red, green, blue), indexed as an array: `{r, g, b}` sets each, and one
// value assigned sets all three (`lighting.specular_k = 0.4_q15`). An aggregate, as std::array is:
// `{{{a}, {b}, {c}}}` (what `fxr bake` writes) initialises it too.
template <typename T>
struct PerChannel {
    T values[kChannels];

    // A template, so that `= {}` stays the copy assignment (every channel zero), not ambiguous.
    template <std::same_as<T> U>
    constexpr PerChannel& operator=(U all) {
        for (T& v : values) v = all;
        return *this;
    }
    constexpr T& operator[](std::size_t c) { return values[c]; }
    constexpr const T& operator[](std::size_t c) const { return values[c]; }
    static constexpr std::size_t size() { return kChannels; }
    constexpr T* begin() { return values; }
    constexpr T* end() { return values + kChannels; }
    constexpr const T* begin() const { return values; }
    constexpr const T* end() const { return values + kChannels; }
    friend constexpr bool operator==(const PerChannel&, const PerChannel&) = default;
};
using ChannelLevels = PerChannel<std::int32_t>;  // levels 0-255 per channel
using ChannelK = PerChannel<Q15>;                // coefficients in [0, 1] per channel
inline constexpr ChannelLevels kFullLevel{255, 255, 255};

constexpr ChannelK same_k(Q15 k) { return {k, k, k}; }
constexpr ChannelLevels same_level(std::int32_t level) { return {level, level, level}; }
constexpr ChannelLevels levels_of(Rgb888 c) { return {c.r, c.g, c.b}; }

// A light of level Ii per channel: at a point of the scene, or at infinity in a direction.
struct LightSource {
    enum class Kind : std::uint8_t { point, directional };
    Kind kind = Kind::point;
    Vec3q16 position{};  // point: where it is; directional: the direction towards it (not zero)
    ChannelLevels level = kFullLevel;
};

constexpr LightSource point_light(const Vec3q16& position, ChannelLevels level = kFullLevel) {
    return {LightSource::Kind::point, position, level};
}
constexpr LightSource directional_light(const Vec3q16& towards, ChannelLevels level = kFullLevel) {
    return {LightSource::Kind::directional, towards, level};
}
// One level (0-255) for every channel.
constexpr LightSource point_light(const Vec3q16& position, std::int32_t level) {
    return point_light(position, same_level(level));
}
constexpr LightSource directional_light(const Vec3q16& towards, std::int32_t level) {
    return directional_light(towards, same_level(level));
}

// Where the sum of the terms exceeds 255 (several lights, specular highlights):
enum class RangePolicy : std::uint8_t {
    clamp,      // each channel saturates at 255 (the default)
    frame_max,  // the whole frame is scaled by 255 / its largest intensity when that exceeds 255,
                // taken over the vertices (Gouraud, Phong) or the face centres (flat) of the body;
                // Phong's highlights between vertices saturate. The scale changes from frame to
                // frame with the view, so an animation flickers: meant for still images.
};

inline constexpr int kMaxShininess = 1024;

// The lighting model (lab 6.7-6.10), 0-255 levels per channel:
//   I = Ia ka + sum over lights of  Ii f(r) (kd max(0, L.N) + ks max(0, R.V)^n)      (6.8)/(6.9)
//   R = 2 (L.N) N - L,   f(r) = (r0 + k) / (r + k)                                 (6.9), (6.10)
// with L towards the light, N the unit normal, V towards the eye, r the distance from the eye and
// r0 = |O - G| (a light keeps its level at the view point's distance). One channel (`rgb` false):
// channel 0 alone, coloured by the target's palette of the surface colour.
struct Lighting {
    ChannelLevels ambient_level = kFullLevel;  // Ia
    ChannelK ambient_k = same_k(0.2_q15);      // ka
    ChannelK diffuse_k = same_k(0.8_q15);      // kd
    ChannelK specular_k{};                     // ks (0: no specular term)
    std::int32_t shininess = 1;                // n, 0 .. kMaxShininess
    std::array<LightSource, kMaxLights> lights{point_light({-2_q16, 4_q16, 5_q16})};
    std::int32_t light_count = 1;     // 0 .. kMaxLights
    std::optional<Q16> distance_k{};  // (6.10)'s k, 0 .. 1024 units; none: no distance term
    bool rgb = false;                 // three channels
    RangePolicy range = RangePolicy::clamp;
};

// The lab's single light on one channel (6.7): I = Ia ka + Ii kd max(0, L.N). For example
//   lab_lighting({.light = directional_light({1_q16, 1_q16, 1_q16}), .ambient_k = 0.3_q15, .diffuse_k = 0.7_q15})
struct LabLighting {
    LightSource light = point_light({-2_q16, 4_q16, 5_q16});
    std::int32_t ambient_level = 255;  // Ia
    Q15 ambient_k = 0.2_q15;           // ka
    Q15 diffuse_k = 0.8_q15;           // kd; Ii is the light's level
};
constexpr Lighting lab_lighting(const LabLighting& lab) {
    Lighting lighting;
    lighting.ambient_level = same_level(lab.ambient_level);
    lighting.ambient_k = same_k(lab.ambient_k);
    lighting.diffuse_k = same_k(lab.diffuse_k);
    lighting.lights[0] = lab.light;
    return lighting;
}

enum class ShadeMode : std::uint8_t {
    wire,     // edges of the faces that survive culling, in the full surface colour
    flat,     // constant shading: one intensity (6.7) per face, from its centre
    gouraud,  // intensities (6.7) at the vertices, interpolated over each face
    phong,    // normals (6.4) at the vertices, interpolated and renormalised per pixel, where the
              // lighting model is evaluated (6.5)
};

enum class CullMode : std::uint8_t {
    scene,   // the eye in the face's plane equation (6.1)
    screen,  // the orientation of the projected corners (6.3)
    none,    // every face drawn; the depth buffer alone decides
};

// Textured faces (a body's materials with a texture, surface.hpp): the texel times the lighting
// level (lit), the texel alone (unlit: every surface shows its colour, no light), or no textures
// (off: the materials' colours).
enum class TextureUse : std::uint8_t { lit, unlit, off };
struct Texturing {
    TextureUse use = TextureUse::lit;
    // Texture coordinates interpolated perspective-correctly (by 1/z; the lighting of a textured
    // face stays linear on the screen), or linearly on the screen.
    bool perspective = true;
};

struct Scene {
    Camera camera{};
    Lighting lighting{};
    ShadeMode mode = ShadeMode::gouraud;
    CullMode cull = CullMode::scene;
    // Gouraud and Phong: interpolate intensities / normals and positions linearly in view space
    // (perspective-correct, by 1/z) instead of linearly on the screen.
    bool perspective_correct = false;
    // The sphere that sets the depth range and the fitted lab projection's square; none: the body's
    // own (Body::bounds). render_scene sets the scene's.
    std::optional<Bounds> bounds{};
    Texturing texturing{};
};

// The scene whose frame shows its body turned by `degrees` (any value; counter-clockwise seen from
// above) about the vertical line (+y) through the camera's target, under lights that stay where
// they are: a body turning on a turntable in a lit room. Made by turning the eye and every light
// by -degrees about that line instead (a directional light's direction about +y), which gives the
// same view and lighting and needs no storage for turned positions and normals. (orbited turns
// the eye alone: the body seen from around, the lights turning with the body.)
Scene turned_body(const Scene& scene, Q16 degrees);

// The reference scene for comparisons with other renderers (`fxr render --preset bench`): the eye at
// (0,0,3) looking at the origin, up +y, a vertical field of view of 2 atan(8/21) = 41.709 degrees
// (the frustum +-(1/3)(8/7) at near 1), a directional light from (1,1,1), intensity
// 0.3 + 0.7 max(0, N.L), back faces culled in the scene; drawn white on grey 40 (kBenchSurface,
// kBenchBackground), open parts one-sided, 240x240.
constexpr Scene bench_scene(ShadeMode mode = ShadeMode::gouraud) {
    Scene scene;
    scene.camera =
        look_at({0_q16, 0_q16, 3_q16}, {}, {0_q16, 1_q16, 0_q16}, Projection::field_of_view(41.70892333984375_q16));
    scene.lighting =
        lab_lighting({.light = directional_light({1_q16, 1_q16, 1_q16}), .ambient_k = 0.3_q15, .diffuse_k = 0.7_q15});
    scene.mode = mode;
    return scene;
}
inline constexpr Rgb888 kBenchSurface{255, 255, 255};
inline constexpr Rgb888 kBenchBackground{40, 40, 40};

FXR_END_NAMESPACE
