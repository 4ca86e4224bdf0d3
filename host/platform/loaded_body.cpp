#include "loaded_body.hpp"

#include "file_io.hpp"

namespace fxr::host {

bool LoadedBody::load(std::string_view text, const std::string& source, std::string& error, const BodyOptions& options) {
    const BodyNeeds needs = body_needs(text, options);
    if (needs.status != Status::ok) {
        error = source + ": " + status_text(needs.status);
        return false;
    }
    arena_.assign(needs.arena_bytes, std::byte{0});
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
