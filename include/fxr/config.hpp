// What this build of the core holds: compile-time switches, so that a small part pays only for
// what it uses. Each is 0 or 1 (FXR_MAX_LIGHTS: 1 to 8) and defaults to everything on.
//
// Set them for the library and every file that includes fxr, the same everywhere:
//   CMake        cmake -DFXR_WITH_PHONG=OFF -DFXR_MAX_LIGHTS=1 ...  (exported with fxr::core, so a
//                program linking the target compiles with the same values)
//   by hand      -DFXR_WITH_PHONG=0 on every compile line, or a header named by FXR_USER_CONFIG
//                (-DFXR_USER_CONFIG='"my_fxr_config.hpp"') that #defines them
// The values are part of the library's symbol names (namespace fxr::FXR_ABI_NAMESPACE): a program
// compiled with other values than its library fails to link instead of misreading a Scene.
//
// A scene that asks for something left out (Phong shading in a Gouraud-only build, a second light
// where FXR_MAX_LIGHTS is 1, ...) makes render() return Status::not_built.
#pragma once

// fxr is C++20 (concepts, <span>, <bit>, defaulted comparisons): every public header includes this
// one first, so that an older language level stops here and says so.
#if defined(_MSVC_LANG) ? _MSVC_LANG < 202002L : __cplusplus < 202002L
#error "fxr needs C++20: compile with -std=c++20 (or /std:c++20) or later"
#endif

#ifdef FXR_USER_CONFIG
#include FXR_USER_CONFIG
#endif

// Shading modes (ShadeMode).
#ifndef FXR_WITH_WIRE
#define FXR_WITH_WIRE 1
#endif
#ifndef FXR_WITH_FLAT
#define FXR_WITH_FLAT 1
#endif
#ifndef FXR_WITH_GOURAUD
#define FXR_WITH_GOURAUD 1
#endif
#ifndef FXR_WITH_PHONG
#define FXR_WITH_PHONG 1
#endif
// Perspective-correct interpolation of Gouraud's intensities and Phong's normals and positions.
#ifndef FXR_WITH_PERSPECTIVE
#define FXR_WITH_PERSPECTIVE 1
#endif
// Three-channel (RGB) lighting; without it one channel, coloured by the surface's palette.
#ifndef FXR_WITH_RGB
#define FXR_WITH_RGB 1
#endif
// The specular term (6.8, 6.9) and the distance term (6.10) of the lighting model.
#ifndef FXR_WITH_SPECULAR
#define FXR_WITH_SPECULAR 1
#endif
#ifndef FXR_WITH_DISTANCE
#define FXR_WITH_DISTANCE 1
#endif
// Bodies with a surface beyond one colour (surface.hpp): textures, materials, vertex colours. Without
// it such a body renders in the target's one colour, as a body without them does.
#ifndef FXR_WITH_TEXTURES
#define FXR_WITH_TEXTURES 1
#endif
// Lights a scene may hold, 1 to 8 (each costs 48 bytes in a Lighting).
#ifndef FXR_MAX_LIGHTS
#define FXR_MAX_LIGHTS 8
#endif
// Built-in targets the library compiles render() for (target.hpp); your own need none of these.
#ifndef FXR_TARGET_RGB565
#define FXR_TARGET_RGB565 1
#endif
#ifndef FXR_TARGET_GRAY8
#define FXR_TARGET_GRAY8 1
#endif
#ifndef FXR_TARGET_GRAY4
#define FXR_TARGET_GRAY4 1
#endif

#if FXR_MAX_LIGHTS < 1 || FXR_MAX_LIGHTS > 8
#error "FXR_MAX_LIGHTS must be 1 to 8"
#endif
#if !(FXR_WITH_WIRE || FXR_WITH_FLAT || FXR_WITH_GOURAUD || FXR_WITH_PHONG)
#error "fxr needs at least one shading mode (FXR_WITH_WIRE, _FLAT, _GOURAUD or _PHONG)"
#endif

#define FXR_DETAIL_CHECK_SWITCH(x) ((x) == 0 || (x) == 1)
#if !(FXR_DETAIL_CHECK_SWITCH(FXR_WITH_WIRE) && FXR_DETAIL_CHECK_SWITCH(FXR_WITH_FLAT) &&         \
      FXR_DETAIL_CHECK_SWITCH(FXR_WITH_GOURAUD) && FXR_DETAIL_CHECK_SWITCH(FXR_WITH_PHONG) &&     \
      FXR_DETAIL_CHECK_SWITCH(FXR_WITH_PERSPECTIVE) && FXR_DETAIL_CHECK_SWITCH(FXR_WITH_RGB) &&   \
      FXR_DETAIL_CHECK_SWITCH(FXR_WITH_SPECULAR) && FXR_DETAIL_CHECK_SWITCH(FXR_WITH_DISTANCE) && \
      FXR_DETAIL_CHECK_SWITCH(FXR_WITH_TEXTURES) && FXR_DETAIL_CHECK_SWITCH(FXR_TARGET_RGB565) && \
      FXR_DETAIL_CHECK_SWITCH(FXR_TARGET_GRAY8) && FXR_DETAIL_CHECK_SWITCH(FXR_TARGET_GRAY4))
#error "each FXR_WITH_* and FXR_TARGET_* switch must be 0 or 1"
#endif

// The switches that shape the library's types and symbols as one number, and the library's own
// where the build says it: fxr::core (CMake) and fxr.pc pass FXR_LIBRARY_CONFIG, this number for
// the switches the library was built with. A file compiled with other values (-DFXR_WITH_PHONG=0 in
// a program, not in the library) stops here in words, instead of failing to link on fxr::cfg_...
// names (docs/api.md, "Configuration").
#define FXR_CONFIG_ID                                                                                            \
    (FXR_WITH_WIRE + 2 * FXR_WITH_FLAT + 4 * FXR_WITH_GOURAUD + 8 * FXR_WITH_PHONG + 16 * FXR_WITH_PERSPECTIVE + \
     32 * FXR_WITH_RGB + 64 * FXR_WITH_SPECULAR + 128 * FXR_WITH_DISTANCE + 256 * FXR_WITH_TEXTURES +            \
     512 * FXR_MAX_LIGHTS)
#if defined(FXR_LIBRARY_CONFIG) && FXR_LIBRARY_CONFIG != FXR_CONFIG_ID
#error \
    "fxr: this file is compiled with other FXR_WITH_* or FXR_MAX_LIGHTS values than the fxr library it links was built with: set them when the library is built (cmake -DFXR_WITH_PHONG=OFF ...) and let the program take them from fxr::core or fxr.pc (docs/api.md, Configuration)"
#endif

// The configuration in the library's symbol names: fxr::cfg_WFGP_ARSDT_L, one digit per switch
// (wire, flat, Gouraud, Phong; perspective, RGB, specular, distance, textures) and the lights, e.g.
// fxr::cfg_1111_11111_8 for everything on. Every public name lives in this inline namespace.
#define FXR_DETAIL_ABI_NAME(w, f, g, p, a, r, s, d, t, l) cfg_##w##f##g##p##_##a##r##s##d##t##_##l
#define FXR_DETAIL_ABI_EXPAND(...) FXR_DETAIL_ABI_NAME(__VA_ARGS__)
#define FXR_ABI_NAMESPACE                                                                                       \
    FXR_DETAIL_ABI_EXPAND(FXR_WITH_WIRE, FXR_WITH_FLAT, FXR_WITH_GOURAUD, FXR_WITH_PHONG, FXR_WITH_PERSPECTIVE, \
                          FXR_WITH_RGB, FXR_WITH_SPECULAR, FXR_WITH_DISTANCE, FXR_WITH_TEXTURES, FXR_MAX_LIGHTS)
#define FXR_BEGIN_NAMESPACE \
    namespace fxr {         \
    inline namespace FXR_ABI_NAMESPACE {
#define FXR_END_NAMESPACE \
    }                     \
    }

// A function the rasteriser's paths inline whatever the compiler's estimate (their set-up and rows
// fold into each other). FXR_NO_FORCED_INLINE leaves it to the compiler: the sanitizer build, whose
// -Og took twice the time to compile the pipeline's templates with every path forced inline; the
// same code, only inlined otherwise.
#if defined(FXR_NO_FORCED_INLINE)
#define FXR_FORCE_INLINE
#else
#define FXR_FORCE_INLINE __attribute__((always_inline))
#endif

// A per-pixel function the rasteriser's loops inline (a call a pixel costs some 12 instructions
// on a Cortex-M); at -Os (__OPTIMIZE_SIZE__) a call, since each copy of the loops would hold it.
#if defined(__OPTIMIZE_SIZE__)
#define FXR_PIXEL_INLINE
#else
#define FXR_PIXEL_INLINE FXR_FORCE_INLINE
#endif

FXR_BEGIN_NAMESPACE

// The switches as constants, for `if constexpr` in the core and in programs.
inline constexpr bool kWithWire = FXR_WITH_WIRE != 0;
inline constexpr bool kWithFlat = FXR_WITH_FLAT != 0;
inline constexpr bool kWithGouraud = FXR_WITH_GOURAUD != 0;
inline constexpr bool kWithPhong = FXR_WITH_PHONG != 0;
inline constexpr bool kWithPerspective = FXR_WITH_PERSPECTIVE != 0;
inline constexpr bool kWithRgb = FXR_WITH_RGB != 0;
inline constexpr bool kWithSpecular = FXR_WITH_SPECULAR != 0;
inline constexpr bool kWithDistance = FXR_WITH_DISTANCE != 0;
inline constexpr bool kWithTextures = FXR_WITH_TEXTURES != 0;
inline constexpr int kMaxLights = FXR_MAX_LIGHTS;

FXR_END_NAMESPACE
