#include "body.hpp"

#include "normals.hpp"
#include "place.hpp"

namespace fxr {

Status prepare_body(const RawMesh& raw, const BodyStorage& storage, Body& body) {
    if (raw.triangles.empty()) return Status::no_faces;
    if (storage.positions.size() < raw.vertices.size()) return Status::storage_too_small;
    for (const Triangle& t : raw.triangles) {
        if (t.a >= raw.vertices.size() || t.b >= raw.vertices.size() || t.c >= raw.vertices.size()) {
            return Status::bad_index;
        }
    }
    Status status = place_in_work_space(raw.vertices, storage.positions);
    if (status == Status::ok) status = compute_face_normals(raw.vertices, raw.triangles, storage.face_normals);
    if (status == Status::ok) {
        status = compute_vertex_normals(raw.vertices, raw.triangles, storage.normal_sums, storage.vertex_normals);
    }
    if (status != Status::ok) return status;
    const std::size_t vertices = raw.vertices.size(), triangles = raw.triangles.size();
    body = {storage.positions.first(vertices), raw.triangles, storage.face_normals.first(triangles),
            storage.vertex_normals.first(vertices)};
    return Status::ok;
}

} // namespace fxr
