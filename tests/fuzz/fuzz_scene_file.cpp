// libFuzzer target: the scene-file parser (host/scene_file.hpp, parse_scene) on arbitrary text.
// It must fail with a message "FILE:LINE: ..." (LINE within the text) or "FILE: ..." for a scene
// without bodies, or give 1 to kMaxSceneBodies bodies, each on a line of its own in order, with a
// path without blanks or '#', a scale in (0, 1024], an offset within +-1024 and a turn within
// +-3600 degrees (docs/scenes.md).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <fxr/fixed.hpp>

#include "scene_file.hpp"

namespace {

const std::string kFile = "dir/fuzz.scene";

bool in_scene(std::int32_t c) { return c >= -fxr::kMaxSceneQ16 && c <= fxr::kMaxSceneQ16; }

// The physical lines: LF, CRLF or a lone CR ends one (OBJ's rules, text_lines.hpp).
int lines_of(std::string_view text) {
    int lines = 0;
    for (std::size_t at = 0; at < text.size(); ++lines) {
        const std::size_t end = text.find_first_of("\r\n", at);
        if (end == std::string_view::npos) break;
        at = end + (text.compare(end, 2, "\r\n") == 0 ? 2 : 1);
    }
    return lines + (text.empty() || text.back() == '\n' || text.back() == '\r' ? 0 : 1);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const int lines = lines_of(text);
    std::vector<fxr::host::SceneFileBody> bodies;
    if (const auto parsed = fxr::host::parse_scene(text, kFile, bodies); !parsed) {
        const std::string& error = parsed.error();
        if (error.rfind(kFile + ": ", 0) == 0) return 0;  // no body
        if (error.rfind(kFile + ":", 0) != 0) std::abort();
        const int line = std::atoi(error.c_str() + kFile.size() + 1);
        if (line < 1 || line > lines) std::abort();
        return 0;
    }
    if (bodies.empty() || bodies.size() > fxr::host::kMaxSceneBodies) std::abort();
    int previous_line = 0;
    for (const fxr::host::SceneFileBody& body : bodies) {
        if (body.line <= previous_line || body.line > lines) std::abort();
        previous_line = body.line;
        if (body.path.empty() || body.path.find_first_of(" \t\v\f\r\n#") != std::string::npos) std::abort();
        if (body.model != body.path && body.model != "dir/" + body.path) std::abort();
        if (body.placement.scale.raw <= 0 || body.placement.scale.raw > fxr::kMaxSceneQ16) std::abort();
        if (body.placement.turn.raw < -3600 * 65536 || body.placement.turn.raw > 3600 * 65536) std::abort();
        const fxr::Vec3q16& t = body.placement.offset;
        if (!in_scene(t.x) || !in_scene(t.y) || !in_scene(t.z)) std::abort();
    }
    return 0;
}
