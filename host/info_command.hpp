// `fxr info`: what a model file holds and what winding repair does to it (winding.hpp): counts,
// bounds, degenerate faces, edges, and per connected part closed or open, winding and faces turned.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "loaded_body.hpp"
#include "result.hpp"

namespace fxr::host {

struct InfoOptions {
    std::optional<std::string> model_path;  // none: the built-in body
    bool json = false;
    BodyOptions body{};  // --weld, --no-weld, --normals, --crease (repaired, open parts two-sided)
};

// Parses the arguments after `info`; a failure's problem is the usage error.
Result<> parse_info_options(std::span<const std::string_view> args, InfoOptions& options);

// The winding of one part in words: "outward", "inward" or "zero" (closed), "consistent" (open),
// "non-orientable", with ", mixed" when some faces of the file disagree with the rest.
std::string part_winding_text(const WindingPart& part);

// The report on a loaded body (loaded with WindingPolicy::repair): human-readable text listing the
// first `listed_parts` parts, or one line of JSON listing every part.
std::string info_text(const LoadedBody& body, const std::string& source, std::size_t listed_parts);
std::string info_json(const LoadedBody& body, const std::string& source);

// The whole command: exit status 0 on success, 1 on a runtime failure, 2 on bad usage.
int run_info(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

std::string info_usage();

}  // namespace fxr::host
