#include "reference/mesh.hpp"

#include <algorithm>
#include <cmath>

#include "loaded_body.hpp"
#include "mesh/normals.hpp"
#include "mesh/raw_mesh.hpp"
#include "reference/numbers.hpp"

namespace fxr::host {

namespace {

// (6.2): centred on the bounding box, scaled by 2 / max extent.
Status place(const std::vector<glm::dvec3>& raw, std::vector<glm::dvec3>& placed) {
    glm::dvec3 lo = raw[0], hi = raw[0];
    for (const glm::dvec3& v : raw) {
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
    }
    const glm::dvec3 size = hi - lo;
    const double extent = std::max({size.x, size.y, size.z});
    if (extent == 0) return Status::zero_extent;
    const glm::dvec3 centre = (lo + hi) / 2.0;
    placed.clear();
    for (const glm::dvec3& v : raw) placed.push_back((v - centre) * (2 / extent));
    return Status::ok;
}

// (4.9): (V2 - V1) x (V3 - V1), normalised; zero for a degenerate face.
glm::dvec3 face_normal(const std::vector<glm::dvec3>& v, const Triangle& t) {
    return unit_or_zero(glm::cross(v[t.b] - v[t.a], v[t.c] - v[t.a]));
}

} // namespace

Status make_reference_body(std::span<const Vec3q32> raw_positions, std::span<const Triangle> triangles, ReferenceBody& body) {
    const RawMesh raw{raw_positions, triangles};
    if (raw.triangles.empty()) return Status::no_faces;
    for (const Triangle& t : raw.triangles) {
        if (t.a >= raw.vertices.size() || t.b >= raw.vertices.size() || t.c >= raw.vertices.size()) {
            return Status::bad_index;
        }
    }
    if (raw.vertices.empty()) return Status::no_vertices;
    std::vector<glm::dvec3> coordinates;
    for (const Vec3q32& v : raw.vertices) coordinates.push_back(from_q32(v));
    const Status placed = place(coordinates, body.positions);
    if (placed != Status::ok) return placed;

    body.triangles.assign(raw.triangles.begin(), raw.triangles.end());
    body.face_normals.clear();
    // (6.4): the sum of the unit normals of the faces around each vertex, normalised.
    std::vector<glm::dvec3> sums(coordinates.size(), glm::dvec3(0));
    for (const Triangle& t : body.triangles) {
        body.face_normals.push_back(face_normal(coordinates, t));
        for (std::uint32_t corner : {t.a, t.b, t.c}) sums[corner] += body.face_normals.back();
    }
    body.vertex_normals.clear();
    // As the core: a sum whose every component is below kMinNormalSumQ30 (2^-16) has no direction.
    const double min_sum = std::ldexp(static_cast<double>(kMinNormalSumQ30), -kQ30);
    for (const glm::dvec3& s : sums) {
        const bool cancels = std::abs(s.x) < min_sum && std::abs(s.y) < min_sum && std::abs(s.z) < min_sum;
        body.vertex_normals.push_back(cancels ? glm::dvec3(0) : unit_or_zero(s));
    }
    return Status::ok;
}

Status reference_body_of(const LoadedBody& core, ReferenceBody& body) {
    const Status status = make_reference_body(core.raw_positions(), core.body().triangles, body);
    body.two_sided.assign(core.body().two_sided.begin(), core.body().two_sided.end());
    body.bounds = core.body().bounds;
    return status;
}

bool load_reference_body(std::string_view text, const std::string& source, ReferenceBody& body, std::string& error,
                         const BodyOptions& options) {
    LoadedBody core;  // the core's own preparation: the same triangles, wound and two-sided as it draws them
    if (!core.load(text, source, error, options)) return false;
    const Status status = reference_body_of(core, body);
    if (status == Status::ok) return true;
    error = source + ": " + status_text(status);
    return false;
}

} // namespace fxr::host
