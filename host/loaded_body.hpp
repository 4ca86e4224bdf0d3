// A body read from OBJ text, owning the storage that the core's spans point into.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "body.hpp"

namespace fxr::host {

class LoadedBody {
public:
    // Parses and prepares `text`. On failure returns false and sets `error` to
    // "SOURCE:LINE: message" (or "SOURCE: message" where no line applies).
    bool load(std::string_view text, const std::string& source, std::string& error);

    const Body& body() const { return body_; }
    std::size_t vertex_count() const { return raw_vertices_.size(); }

private:
    std::vector<Vec3q32> raw_vertices_;
    std::vector<Triangle> triangles_;
    std::vector<Vec3q16> positions_;
    std::vector<Vec3q14> face_normals_;
    std::vector<Vec3q14> vertex_normals_;
    Body body_{};
};

// The built-in default body (real/cow.obj, CGAL sample mesh, CC0-1.0), embedded at build time.
std::string_view default_body_text();
inline constexpr const char* kDefaultBodyName = "<built-in cow>";

} // namespace fxr::host
