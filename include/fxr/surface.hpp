// What a face's surface is made of beyond one colour: textures (RGB565 texels in the caller's
// storage, RAM or flash), texture coordinates, and materials (an MTL file's Ka, Kd, Ks, Ns and
// map_Kd). A Body (body.hpp) refers to them by spans; a body without them renders as before.
#pragma once

#include <fxr/config.hpp>  // first: below C++20 it stops with what fxr needs

#include <array>
#include <cstdint>
#include <span>

#include <fxr/fixed.hpp>
#include <fxr/scene.hpp>

FXR_BEGIN_NAMESPACE

inline constexpr int kMaxTextureSide = 4096;  // texels each way: texel coordinates stay below 2^21

enum class Sampling : std::uint8_t {
    nearest,   // the texel whose square holds the point
    bilinear,  // the four texels around it, weighted in 1/32 texel steps, per RGB565 channel
};

// Texture coordinates outside [0, 1]: the texture repeated (period 1), or its edge texels.
enum class Wrap : std::uint8_t { repeat, clamp };

// A texture: RGB565 texels (the framebuffer's format), row-major, row 0 the image's top row, in
// storage that outlives the renders (a baked constant array in flash, or RAM). Any size from 1x1
// to kMaxTextureSide each way, a power of two or not (powers of two wrap with a mask, others with
// a multiplication). Texture coordinate (0, 0) is the image's bottom-left corner, (1, 1) its
// top-right (OBJ's vt); texel (x, y) covers [x, x + 1) x [y, y + 1) of (u W, (1 - v) H).
struct Texture {
    std::span<const std::uint16_t> texels;  // width * height
    int width = 0;
    int height = 0;
    Sampling sampling = Sampling::nearest;
    Wrap wrap = Wrap::repeat;
};

// Whether the texture is usable: a size within 1 .. kMaxTextureSide and its texels all there.
constexpr bool texture_valid(const Texture& t) {
    return t.width >= 1 && t.width <= kMaxTextureSide && t.height >= 1 && t.height <= kMaxTextureSide &&
           t.texels.size() >= static_cast<std::size_t>(t.width) * static_cast<std::size_t>(t.height);
}

// A vertex's texture coordinates, Q16.16, each within +-32767 units (kMaxTexCoordQ16).
struct TexCoord {
    Q16 u, v;
    friend constexpr bool operator==(const TexCoord&, const TexCoord&) = default;
};
inline constexpr std::int32_t kMaxTexCoordQ16 = 32767 * kOneQ16;

inline constexpr std::uint16_t kNoTexture = 0xFFFF;
inline constexpr int kMaxMaterials = 256;  // a body's, the default one (faces before any usemtl) included

// A material (an MTL file's newmtl block). A face of it is lit on three channels with
//   ka_c = Lighting::ambient_k_c Ka_c,  kd_c = Lighting::diffuse_k_c Kd_c       (the scene's strengths,
//   ks_c = Ks_c, n = Ns           where the material gives Ks or Ns, else the  the material's colours)
//                                 Lighting's ks and n
// and, where it has a texture (map_Kd), the texel multiplies the face's levels. A one-channel scene
// lights such a face with each light's (and the ambient's) channel-0 level on all three channels.
struct Material {
    ChannelK ambient_k = same_k(Q15{kOneQ15});  // Ka, [0, 1] per channel
    ChannelK diffuse_k = same_k(Q15{kOneQ15});  // Kd
    ChannelK specular_k{};                      // Ks (own_specular)
    std::int32_t shininess = 1;                 // Ns, 0 .. kMaxShininess (own_specular)
    bool own_specular = false;                  // Ks or Ns given: the scene's ks and n do not apply
    std::uint16_t texture = kNoTexture;         // map_Kd: an index into Body::textures, or none
    friend constexpr bool operator==(const Material&, const Material&) = default;
};

// The material of faces no usemtl names: white, the scene's coefficients.
inline constexpr Material kDefaultMaterial{};

FXR_END_NAMESPACE
