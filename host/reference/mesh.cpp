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

}  // namespace

Status make_reference_body(std::span<const Vec3q32> raw_positions, std::span<const Triangle> triangles,
                           ReferenceBody& body) {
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

namespace {

// The core's surface spans, copied: texture coordinates as exact doubles.
void copy_surface(const Body& core, ReferenceBody& body) {
    body.uvs.clear();
    for (const TexCoord& uv : core.uvs) body.uvs.emplace_back(from_q16(uv.u.raw), from_q16(uv.v.raw));
    body.colors.assign(core.colors.begin(), core.colors.end());
    body.face_materials.assign(core.face_materials.begin(), core.face_materials.end());
    body.materials.assign(core.materials.begin(), core.materials.end());
    body.textures.clear();
    for (const Texture& texture : core.textures) body.textures.push_back(reference_texture(texture));
}

constexpr std::uint32_t kNoPosition = 0xFFFFFFFFu;

// The position of each of `vertices` vertices: corner k of face i names vertex split[i][k] and
// position plain[i][k]; kNoPosition for a vertex no corner names. bad_index where two corners of
// one vertex name different positions.
Status vertex_positions(std::span<const Triangle> split, std::span<const Triangle> plain, std::size_t vertices,
                        std::vector<std::uint32_t>& position_of) {
    if (split.size() != plain.size()) return Status::bad_index;
    position_of.assign(vertices, kNoPosition);
    for (std::size_t i = 0; i < split.size(); ++i) {
        const std::uint32_t vertex[3] = {split[i].a, split[i].b, split[i].c};
        const std::uint32_t position[3] = {plain[i].a, plain[i].b, plain[i].c};
        for (int k = 0; k < 3; ++k) {
            if (vertex[k] >= vertices) return Status::bad_index;
            std::uint32_t& p = position_of[vertex[k]];
            if (p != kNoPosition && p != position[k]) return Status::bad_index;
            p = position[k];
        }
    }
    return Status::ok;
}

// The reference of a split body: `positions`, the reference of the same faces on the positions,
// carried to the vertices.
Status split_reference(const Body& core, const ReferenceBody& positions, std::span<const Vec3q16> placed,
                       std::span<const Triangle> plain_triangles, ReferenceBody& body) {
    std::vector<std::uint32_t> position_of;
    const Status status = vertex_positions(core.triangles, plain_triangles, core.positions.size(), position_of);
    if (status != Status::ok) return status;
    body.positions.clear();
    body.vertex_normals.clear();
    for (std::size_t v = 0; v < core.positions.size(); ++v) {
        const std::uint32_t p = position_of[v];
        if (p == kNoPosition) {  // on no face (drawn nowhere): the core's point
            body.positions.push_back(from_q16(core.positions[v]));
            body.vertex_normals.push_back(glm::dvec3(0));
            continue;
        }
        // The core placed both alike: a vertex is its position's point.
        if (p >= placed.size() || !(placed[p] == core.positions[v])) return Status::bad_index;
        body.positions.push_back(positions.positions[p]);
        body.vertex_normals.push_back(positions.vertex_normals[p]);
    }
    body.triangles.assign(core.triangles.begin(), core.triangles.end());
    body.face_normals = positions.face_normals;
    return Status::ok;
}

// The core's vertex normals (Q1.14) as unit doubles.
void take_core_normals(const Body& core, ReferenceBody& body) {
    body.vertex_normals.clear();
    for (const Vec3q14& n : core.vertex_normals) {
        body.vertex_normals.push_back(unit_or_zero(glm::dvec3(n.x, n.y, n.z)));
    }
}

}  // namespace

Status reference_body_of(const LoadedBody& core, ReferenceBody& body) {
    const Body& split = core.body();
    Status status = Status::ok;
    if (core.split_text().empty()) {
        status = make_reference_body(core.raw_positions(), split.triangles, body);
    } else {
        // The same text without its per-corner data: the same faces, welded and wound alike, on the positions.
        BodyOptions plain_options = core.options();
        plain_options.surface = false;
        plain_options.shared_edges = false;
        LoadedBody plain;
        if (!plain.load(core.split_text(), "", plain_options)) return Status::bad_index;
        ReferenceBody positions;
        status = make_reference_body(plain.raw_positions(), plain.body().triangles, positions);
        if (status == Status::ok)
            status = split_reference(split, positions, plain.body().positions, plain.body().triangles, body);
    }
    if (status != Status::ok) return status;
    const CornerReport& corners = core.report().corners;
    if (corners.smoothing_groups || corners.normals_used || core.options().crease) take_core_normals(split, body);
    body.two_sided.assign(split.two_sided.begin(), split.two_sided.end());
    body.bounds = split.bounds;
    copy_surface(split, body);
    return Status::ok;
}

Result<> load_reference_body(std::string_view text, const std::string& source, ReferenceBody& body,
                             const BodyOptions& options, const TextureOptions& textures) {
    LoadedBody core;  // the core's own preparation: the same triangles, wound and two-sided as it draws them
    if (Result<> r = core.load(text, source, options, textures); !r) return r;
    const Status status = reference_body_of(core, body);
    if (status == Status::ok) return {};
    return fail(source + ": " + status_text(status));
}

}  // namespace fxr::host
