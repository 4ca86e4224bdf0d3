#include "loaded_body.hpp"

#include <new>

#include "file_io.hpp"

namespace fxr::host {

bool LoadedBody::load(std::string_view text, const std::string& source, std::string& error, const BodyOptions& options) {
    const BodyNeeds needs = body_needs(text, options);
    if (needs.status != Status::ok) {
        error = source + ": " + status_text(needs.status);
        return false;
    }
    try {
        arena_.assign(needs.arena_bytes, std::byte{0});
    } catch (const std::bad_alloc&) {
        arena_ = std::vector<std::byte>();
        error = source + ": out of memory: preparing " + std::to_string(needs.vertices) + " vertices and " +
                std::to_string(needs.triangles) + " triangles needs " + megabytes(needs.arena_bytes) + " (" +
                std::to_string(needs.triangles == 0 ? 0 : needs.arena_bytes / needs.triangles) + " bytes a triangle)";
        return false;
    }
    report_ = prepare_body(text, arena_, body_, options);
    if (report_.status == Status::ok) return true;
    error = source;
    if (report_.line != 0) error += ':' + std::to_string(report_.line);
    error += std::string(": ") + status_text(report_.status);
    return false;
}

bool load_model(const std::optional<std::string>& path, const BodyOptions& options, LoadedBody& body,
                std::string& source, std::string& error) {
    std::string storage;
    std::string_view text = default_body_text();
    source = kDefaultBodyName;
    if (path) {
        if (!read_file(*path, storage, error)) return false;
        text = storage;
        source = *path;
    }
    return body.load(text, source, error, options);
}

} // namespace fxr::host
