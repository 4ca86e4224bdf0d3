#include "loaded_body.hpp"

#include "edges.hpp"
#include "obj_parse.hpp"

namespace fxr::host {

Status apply_winding(std::span<const Vec3q32> vertices, std::span<Triangle> triangles, WindingPolicy policy,
                     WindingAnalysis& analysis) {
    const WindingSizes sizes = winding_scratch_sizes(triangles.size());
    std::vector<WindingHalfEdge> half_edges(sizes.half_edges);
    std::vector<WindingFace> faces(sizes.faces);
    std::vector<WindingPartSums> part_sums(sizes.part_sums);
    analysis.parts.assign(sizes.parts, {});
    const WindingScratch scratch{half_edges, faces, part_sums};
    const Status status = policy == WindingPolicy::repair
                              ? repair_winding(vertices, triangles, scratch, analysis.parts, analysis.report)
                              : analyze_winding({vertices, triangles}, scratch, analysis.parts, analysis.report);
    analysis.parts.resize(status == Status::ok ? analysis.report.parts : 0);
    analysis.face_part.clear();
    if (status == Status::ok) {
        for (const WindingFace& face : faces) analysis.face_part.push_back(face.part);
    }
    return status;
}

std::vector<std::uint8_t> two_sided_faces(const WindingAnalysis& analysis) {
    std::vector<std::uint8_t> two_sided(analysis.face_part.size(), 0);
    for (std::size_t i = 0; i < two_sided.size(); ++i) {
        const std::uint32_t part = analysis.face_part[i];
        if (part != kNoPart && (!analysis.parts[part].closed || !analysis.parts[part].orientable)) two_sided[i] = 1;
    }
    return two_sided;
}

bool LoadedBody::load(std::string_view text, const std::string& source, std::string& error, WindingPolicy winding,
                      OpenParts open) {
    const ObjCounts counts = count_obj(text);
    raw_vertices_.assign(counts.vertices, {});
    triangles_.assign(counts.triangles, {});
    const ObjResult parsed = parse_obj(text, {raw_vertices_, triangles_});
    if (parsed.status != Status::ok) {
        error = source;
        if (parsed.line != 0) {
            error += ':';
            error += std::to_string(parsed.line);
        }
        error += std::string(": ") + status_text(parsed.status);
        return false;
    }
    raw_vertices_.resize(parsed.vertex_count);
    triangles_.resize(parsed.triangle_count);
    const Status wound = apply_winding(raw_vertices_, triangles_, winding, winding_);
    if (wound != Status::ok) {
        error = source + ": " + status_text(wound);
        return false;
    }

    positions_.assign(raw_vertices_.size(), {});
    face_normals_.assign(triangles_.size(), {});
    vertex_normals_.assign(raw_vertices_.size(), {});
    std::vector<Vec3<std::int64_t>> normal_sums(raw_vertices_.size());
    const Status prepared = prepare_body({raw_vertices_, triangles_},
                                         {positions_, face_normals_, vertex_normals_, normal_sums}, body_);
    if (prepared != Status::ok) {
        error = source + ": " + status_text(prepared);
        return false;
    }
    two_sided_ = two_sided_faces(winding_);
    if (open == OpenParts::two_sided) body_.two_sided = two_sided_;
    std::vector<EdgeKey> edge_keys(3 * triangles_.size());
    neighbours_.resize(3 * triangles_.size());  // find_neighbours writes every entry
    const Status paired = find_neighbours(triangles_, edge_keys, neighbours_);
    if (paired != Status::ok) {
        error = source + ": " + status_text(paired);
        return false;
    }
    body_.neighbours = neighbours_;
    return true;
}

} // namespace fxr::host
