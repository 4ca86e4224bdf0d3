// The MTL reader: the materials of a material library (an OBJ file's `mtllib`), from a memory
// buffer into storage the caller provides. The lines follow text_lines.hpp's rules. Read:
//
//   newmtl NAME            starts a material (NAME: the rest of the line)
//   Ka r [g b]             ambient colour, Kd diffuse, Ks specular: decimals in [0, 1] (one number:
//   Kd ..., Ks ...         grey), clamped into it
//   Ns n                   the specular exponent, rounded, clamped to 0 .. kMaxShininess
//   map_Kd [options] FILE  the diffuse texture; of the options `-clamp on` is used (Wrap::clamp)
//
// and read without being used (MaterialReport::ignored says which): d, Tr, illum, Ni, Ke, Tf, the
// other maps (map_Ka, map_Ks, map_Ns, map_d, bump / map_bump, disp, decal, refl), the PBR
// extension's P* keywords, and map_Kd's other options. Other keywords are counted as unknown.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include <fxr/body.hpp>
#include <fxr/config.hpp>
#include <fxr/status.hpp>
#include <fxr/surface.hpp>

FXR_BEGIN_NAMESPACE

struct MtlMaterial {
    std::string_view name;
    std::uint32_t line = 0;     // its newmtl line
    std::uint16_t library = 0;  // its library (ObjInput::libraries)
    Material material{};        // Material::texture left kNoTexture (prepare.cpp numbers them)
    std::string_view texture;   // map_Kd's file, or empty
    std::uint32_t texture_line = 0;
    bool texture_clamp = false;  // -clamp on
    std::uint32_t clamped = 0;   // values clamped into their range
};

struct MtlResult {
    Status status;
    std::uint32_t line;   // 1-based line of the error; 0 when ok
    std::uint32_t count;  // materials stored
};

// The newmtl lines of a text (saturating): what parse_mtl stores for it.
std::uint32_t count_mtl(std::string_view text);

// Reads the materials of `text` (ObjInput::libraries[library]) into `out` (at most out.size();
// too_many_materials beyond) and adds what it did not use to `report`. Errors, each with its line: bad_number or number_out_of_range
// for a value, bad_statement for a statement without its values (newmtl without a name, a colour
// without numbers or with two, map_Kd without a file) or one before any newmtl.
MtlResult parse_mtl(std::string_view text, std::uint16_t library, std::span<MtlMaterial> out, MaterialReport& report);

FXR_END_NAMESPACE
