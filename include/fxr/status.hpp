// Errors are values: every fallible function of the core returns a Status (and, for OBJ text, the
// 1-based line where it stopped); status_text() turns one into a message. docs/api.md lists what
// each means and which functions return it.
#pragma once

#include <fxr/config.hpp>  // first: below C++20 it stops with what fxr needs

#include <cstdint>

FXR_BEGIN_NAMESPACE

enum class Status : std::uint8_t {
    ok,
    // parsing
    bad_number,           // a coordinate is not a decimal number
    missing_coordinate,   // a vertex with fewer than three coordinates
    bad_corner,           // a face corner that is not i, i/t, i/t/n or i//n with integers
    number_out_of_range,  // |coordinate| >= 2^30, the raw format's limit (see fixed.hpp)
    bad_index,            // a face index is 0, past the vertices read so far, or not a number
    too_few_corners,      // a face with fewer than 3 corners
    too_many_vertices,    // more vertices than the caller's storage holds
    too_many_faces,       // more triangles than the caller's storage holds
    no_vertices,
    no_faces,
    // placement
    zero_extent,  // all vertices at one point: the body cannot be scaled to [-1,1]
    // scene and frame
    bad_camera,         // eye equals the view point, or view-up parallel to the view direction
    out_of_range,       // a scene value outside the range its fixed-point format holds
    bad_frame_size,     // width or height 0 or above kMaxFrameSide
    storage_too_small,  // a span the caller passed is shorter than the mesh needs
    not_built,          // the scene asks for a feature this build of the core leaves out (config.hpp)
    sink_failed,        // a band sink could not take a band (its own failure, returned as it is)
    // per-corner data and materials (OBJ and MTL text)
    bad_texture_index,   // a corner's vt index is 0 or past the texture coordinates read so far
    bad_normal_index,    // a corner's vn index likewise (read with Normals::file)
    unknown_material,    // usemtl names a material no found library defines
    too_many_materials,  // more than kMaxMaterials in a body, or in the libraries; more than kMaxLibraries libraries
    bad_statement,       // an MTL statement without the values it needs, or before any newmtl
    bad_texture,         // a texture of no texels, or beyond kMaxTextureSide texels a side
};

// A short English description, for error messages.
const char* status_text(Status status);

FXR_END_NAMESPACE
