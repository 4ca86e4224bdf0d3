// The OBJ reader (lab 6.2's body files and what real files hold), from a memory buffer into storage
// the caller provides.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "mesh/raw_mesh.hpp"
#include <fxr/config.hpp>
#include <fxr/status.hpp>

FXR_BEGIN_NAMESPACE

// Upper bounds on what parse_obj will store for a text, found by a quick scan, so that a caller can
// size its storage before parsing: the number of `v` lines, and the sum over `f` lines of
// (corners - 2). They are exact for a text that parses without error.
struct ObjCounts {
    std::uint32_t vertices;
    std::uint32_t triangles;
};
ObjCounts count_obj(std::string_view text);

struct ObjStorage {
    std::span<Vec3q32> vertices;
    std::span<Triangle> triangles;
};

struct ObjResult {
    Status status;
    std::uint32_t line;  // 1-based line of the error; 0 when status is ok
    std::uint32_t vertex_count;
    std::uint32_t triangle_count;
    PolygonReport polygons;  // the faces of four or more corners read so far
};

// Reads `v x y z` and `f i j k ...` lines. Faces with more than three corners become corners - 2
// triangles: convex ones fan-split (0,k,k+1), concave ones ear-clipped (polygon.hpp); corners may be written `i`, `i/t`, `i/t/n` or `i//n`; negative indices count back from
// the last vertex read. Lines starting with any other keyword (g, o, s, usemtl, mtllib, vn, vt, ...)
// and `#` comments are skipped, as are blank lines. LF, CRLF and lone CR line ends are accepted, a
// UTF-8 byte-order mark at the start is skipped, and a backslash right before a line end continues
// the line (errors in a continued line report its first line).
//
// A `v` line needs three numbers (decimal.hpp); further numbers (w, vertex colours) must be
// numbers too but are ignored. Errors, each with its line: bad_number or number_out_of_range for a
// coordinate; bad_index for a corner that is not of the forms above or whose index is 0, overflows,
// or points past the vertices read so far (no forward references); too_few_corners;
// too_many_vertices / too_many_faces when the storage is full (a bad corner on the same line is
// reported first). After the last line: no_vertices, then no_faces, with line 0. On an error the
// counts say how much was stored before it.
ObjResult parse_obj(std::string_view text, ObjStorage storage);

FXR_END_NAMESPACE
