// The OBJ reader (lab 6.2's body files and what real files hold), from a memory buffer into storage
// the caller provides.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "mesh/decimal.hpp"
#include "mesh/mtl_parse.hpp"
#include "mesh/raw_mesh.hpp"
#include <fxr/body.hpp>
#include <fxr/color.hpp>
#include <fxr/config.hpp>
#include <fxr/status.hpp>
#include <fxr/surface.hpp>

FXR_BEGIN_NAMESPACE

// Upper bounds on what parse_obj will store for a text, found by a quick scan, so that a caller can
// size its storage before parsing: the number of `v` lines, and the sum over `f` lines of
// (corners - 2). They are exact for a text that parses without error. The rest says which of the
// per-corner data the text has.
struct ObjCounts {
    std::uint32_t vertices;
    std::uint32_t triangles;
    std::uint32_t texcoords = 0;  // vt lines
    std::uint32_t normals = 0;    // vn lines
    bool colors = false;          // a v line with six numbers (x y z r g b)
    bool corner_uvs = false;      // a corner i/t or i/t/n
    bool corner_normals = false;  // a corner i/t/n or i//n
    bool materials = false;       // a usemtl line
    bool groups = false;          // an `s N` line with N a number other than 0
};
ObjCounts count_obj(std::string_view text);

// A corner's reference to no texture coordinate or normal.
inline constexpr std::uint32_t kNoReference = 0xFFFFFFFFu;

// Where a face's usemtl names are looked up: the materials of every found library, in order, and
// whether a library the text names was not found (names then fall back to the default material).
struct MaterialCatalog {
    std::span<const MtlMaterial> materials;
    bool some_missing = false;
    bool any = false;  // libraries were given (else usemtl lines are only counted)
};

// Storage for parse_obj. vertices and triangles are required; each other span may be empty, and
// then that data is not stored (only checked, where said).
struct ObjStorage {
    std::span<Vec3q32> vertices;
    std::span<Triangle> triangles;
    std::span<TexCoord> texcoords = {};            // vt
    std::span<Vec3q14> normals = {};               // vn, unit (Normals::file)
    std::span<Rgb888> colors = {};                 // one per vertex (as many as vertices)
    std::span<std::uint32_t> corner_uvs = {};      // 3 per triangle: the vt index of each corner or kNoReference
    std::span<std::uint32_t> corner_normals = {};  // 3 per triangle: the vn index (with normals stored)
    std::span<std::uint16_t> face_materials = {};  // 1 per triangle: an index into the catalog, or kNoCatalogMaterial
    std::span<std::uint32_t> face_groups = {};     // 1 per triangle: its smoothing group (0: off)
    MaterialCatalog catalog{};
    bool surface = false;  // read vt, usemtl and s lines and check the corners' vt indices (else skipped)
    // The vertices' x y z are stored as the file's values times 10^decimal_shift (decimal.hpp:
    // exact before rounding to Q32.32); colours and the other lines' numbers are not shifted.
    std::int64_t decimal_shift = 0;
};
inline constexpr std::uint16_t kNoCatalogMaterial = 0xFFFF;

struct ObjResult {
    Status status;
    std::uint32_t line;  // 1-based line of the error; 0 when status is ok
    std::uint32_t vertex_count;
    std::uint32_t triangle_count;
    std::uint32_t texcoord_count = 0;
    std::uint32_t normal_count = 0;
    PolygonReport polygons{};  // the faces of four or more corners read so far
    ObjExtras extras{};
    std::uint32_t colored_vertices = 0;
    std::uint32_t colors_clamped = 0;          // colour components outside [0, 1], clamped
    std::uint32_t corners_without_uv = 0;      // with corner_uvs stored: corners that name no vt
    std::uint32_t corners_without_normal = 0;  // with corner_normals stored: corners that name no vn
    // The decimal order of the largest |x|, |y| or |z| of the vertices read (decimal.hpp, unshifted;
    // kZeroOrder when all are 0), and whether the error is a vertex coordinate out of Q32.32's range.
    std::int64_t largest_order = kZeroOrder;
    bool coordinate_out_of_range = false;
};

// The decimal order of the largest |x|, |y| or |z| of the text's `v` lines (kZeroOrder when all are
// 0 or none can be read): where parse_obj stopped at a coordinate out of range, the shift that
// brings the body into range.
std::int64_t largest_vertex_order(std::string_view text);

// Reads `v x y z` and `f i j k ...` lines, and the per-corner data where storage is given. Faces
// with more than three corners become corners - 2 triangles: convex ones fan-split (0,k,k+1),
// concave ones ear-clipped (polygon.hpp); corners may be written `i`, `i/t`, `i/t/n` or `i//n`;
// negative indices count back from the last vertex (texture coordinate, normal) read. Lines
// starting with any other keyword and `#` comments are skipped (ObjExtras counts the ones that
// hold geometry not drawn), as are blank lines; text_lines.hpp has the line rules.
//
// With `surface` (else only v and f lines are read, as a body of one colour needs):
//   v x y z [r g b]    three numbers (decimal.hpp); six: a vertex colour, each in [0, 1] (clamped);
//                      other counts: the numbers after z ignored (ObjExtras::extra_numbers)
//   vt u [v [w]]       texture coordinates, |u|, |v| <= 32767 (Q16.16, rounded); w ignored
//   vn x y z           a normal, normalised to Q1.14 (zero stays zero)
//   usemtl NAME        the faces after it are of material NAME (looked up in the catalog)
//   s N | s off        the faces after it are of smoothing group N (off, 0: none)
//
// Errors, each with its line: bad_number or number_out_of_range for a coordinate; bad_index for a
// corner that is not of the forms above or whose index is 0, overflows, or points past the vertices
// read so far (no forward references); bad_texture_index for a vt index past the vt lines read so
// far; bad_normal_index likewise for vn, where normals are stored; unknown_material for a usemtl
// name no library defines, where every library was found; too_few_corners; too_many_vertices /
// too_many_faces when the storage is full (a bad corner on the same line is reported first). After
// the last line: no_vertices, then no_faces, with line 0. On an error the counts say how much was
// stored before it.
ObjResult parse_obj(std::string_view text, const ObjStorage& storage);

FXR_END_NAMESPACE
