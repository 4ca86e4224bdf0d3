// A body read from OBJ text, owning the storage that the core's spans point into.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "body.hpp"
#include "winding.hpp"

namespace fxr::host {

// What happens to the file's winding (winding.hpp): turned outward and made consistent, or kept.
enum class WindingPolicy : std::uint8_t { repair, trust };

// How the faces of open parts are drawn (Body::two_sided): from both sides, or culled from behind
// like the faces of closed bodies.
enum class OpenParts : std::uint8_t { two_sided, one_sided };

// The core's winding analysis of a mesh as the file has it, in owning storage.
struct WindingAnalysis {
    WindingReport report{};
    std::vector<WindingPart> parts;
    std::vector<std::uint32_t> face_part;  // per triangle: its part, or kNoPart (a repeated index)
};

// Per triangle, 1 where the face belongs to an open or non-orientable part (which can be seen from
// behind), else 0.
std::vector<std::uint8_t> two_sided_faces(const WindingAnalysis& analysis);

// Analyses the winding of `triangles` into `analysis` and, under repair, turns over in place the
// faces repair_winding marks. Fails only as analyze_winding does (bad_index).
Status apply_winding(std::span<const Vec3q32> vertices, std::span<Triangle> triangles, WindingPolicy policy,
                     WindingAnalysis& analysis);

class LoadedBody {
public:
    // Parses `text`, applies the winding policy (so that face and vertex normals follow the repaired
    // winding) and prepares the body. On failure returns false and sets `error` to
    // "SOURCE:LINE: message" (or "SOURCE: message" where no line applies).
    bool load(std::string_view text, const std::string& source, std::string& error,
              WindingPolicy winding = WindingPolicy::repair, OpenParts open = OpenParts::two_sided);

    const Body& body() const { return body_; }
    std::size_t vertex_count() const { return raw_vertices_.size(); }
    // The mesh as rendered: raw coordinates and the triangles after the winding policy.
    RawMesh raw_mesh() const { return {raw_vertices_, triangles_}; }
    // The file's winding before repair, and what repair changed (or would change, under trust).
    const WindingAnalysis& winding() const { return winding_; }

private:
    std::vector<Vec3q32> raw_vertices_;
    std::vector<Triangle> triangles_;
    std::vector<Vec3q16> positions_;
    std::vector<Vec3q14> face_normals_;
    std::vector<Vec3q14> vertex_normals_;
    std::vector<std::uint8_t> two_sided_;
    std::vector<std::uint32_t> neighbours_;  // Body::neighbours
    WindingAnalysis winding_;
    Body body_{};
};

// The built-in default body (real/cow.obj, CGAL sample mesh, CC0-1.0), embedded at build time.
std::string_view default_body_text();
inline constexpr const char* kDefaultBodyName = "<built-in cow>";

} // namespace fxr::host
