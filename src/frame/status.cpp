#include <fxr/render.hpp>
#include <fxr/status.hpp>

FXR_BEGIN_NAMESPACE

const char* status_text(Status status) {
    switch (status) {
    case Status::ok: return "ok";
    case Status::bad_number: return "malformed number";
    case Status::missing_coordinate: return "vertex with fewer than 3 coordinates";
    case Status::bad_corner: return "face corner is not an index (i, i/t, i/t/n or i//n)";
    case Status::number_out_of_range: return "number out of range (|x| must be below 2^30)";
    case Status::bad_index: return "face index out of range";
    case Status::too_few_corners: return "face with fewer than 3 corners";
    case Status::too_many_vertices: return "more vertices than the storage holds";
    case Status::too_many_faces: return "more faces than the storage holds";
    case Status::no_vertices: return "no vertices";
    case Status::no_faces: return "no faces";
    case Status::zero_extent:
        return "all vertices are at one point (zero extent): equal, or closer together than 2^-32 of the largest "
               "coordinate, the step of Q32.32 to which the file's exact decimals are rounded";
    case Status::bad_camera: return "eye equals view point, or view-up is parallel to the view direction";
    case Status::out_of_range: return "value out of range";
    case Status::bad_frame_size: return "bad frame size";
    case Status::storage_too_small: return "storage too small for this mesh";
    case Status::not_built: return "not built into this core (see fxr/config.hpp)";
    case Status::sink_failed: return "the band sink could not take a band";
    case Status::bad_texture_index: return "texture coordinate index (vt) out of range";
    case Status::bad_normal_index: return "normal index (vn) out of range";
    case Status::unknown_material: return "usemtl names a material no material library defines";
    case Status::too_many_materials: return "more than 256 materials";
    case Status::bad_statement: return "material statement without its values, or before any newmtl";
    case Status::bad_texture: return "texture with no texels or beyond 4096 texels a side";
    }
    return "unknown error";
}

const char* storage_name(Storage buffer) {
    switch (buffer) {
    case Storage::none: return "none";
    case Storage::body_surface: return "Body::uvs, colors, face_materials or materials";
    case Storage::scratch_screen: return "FrameScratch::screen";
    case Storage::scratch_intensity: return "FrameScratch::intensity_q8";
    case Storage::body_neighbours: return "Body::neighbours";
    case Storage::scratch_drawn_faces: return "FrameScratch::drawn_faces";
    case Storage::target_pixels: return "the target's pixels or depth";
    case Storage::band_bins: return "FrameScratch::band_bins";
    }
    return "unknown buffer";
}

FXR_END_NAMESPACE
