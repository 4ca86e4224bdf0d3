// A body read from OBJ text, owning the arena the core prepared it in (fxr::prepare_body), and the
// model a program's options name: a file, or the built-in body.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fxr/body.hpp>

namespace fxr::host {

class LoadedBody {
public:
    LoadedBody() = default;
    LoadedBody(const LoadedBody&) = delete;  // the body's spans point into this object's arena
    LoadedBody& operator=(const LoadedBody&) = delete;
    LoadedBody(LoadedBody&&) = default;  // the arena moves with its storage: the spans stay valid
    LoadedBody& operator=(LoadedBody&&) = default;

    // Prepares the body of `text` with `options` in an arena of body_needs(text).arena_bytes. On
    // failure returns false and sets `error` to "SOURCE:LINE: message" (or "SOURCE: message" where no
    // line applies; "SOURCE: out of memory: ... needs N MB" when the arena cannot be allocated).
    bool load(std::string_view text, const std::string& source, std::string& error, const BodyOptions& options = {});

    const Body& body() const { return body_; }
    std::size_t vertex_count() const { return body_.positions.size(); }
    // The positions as the file gives them (Q32.32), for the float reference.
    std::span<const Vec3q32> raw_positions() const { return report_.raw_positions; }
    // The file's winding before repair, and what repair changed (or would change, under trust).
    const WindingReport& winding() const { return report_.winding; }
    std::span<const WindingPart> parts() const { return report_.parts; }
    // How the file's polygons were split, and what welding did.
    const PolygonReport& polygons() const { return report_.polygons; }
    const WeldReport& weld() const { return report_.weld; }

private:
    std::vector<std::byte> arena_;
    Body body_{};
    BodyReport report_{};
};

// The built-in default body (real/cow.obj, CGAL sample mesh, CC0-1.0), embedded at build time.
std::string_view default_body_text();
inline constexpr const char* kDefaultBodyName = "<built-in cow>";

// Reads and prepares the model at `path` (none: the built-in body); `source` names it for messages.
// On failure returns false and sets `error` ("SOURCE:LINE: message" where a line applies).
bool load_model(const std::optional<std::string>& path, const BodyOptions& options, LoadedBody& body,
                std::string& source, std::string& error);

} // namespace fxr::host
