// The JSON of `fxr compare` and `fxr info --json`: nlohmann::json, keys in the order written.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace fxr::host {

using Json = nlohmann::ordered_json;

// One line, no newline. A file name is bytes, not always UTF-8: invalid sequences become U+FFFD
// rather than an exception.
// One line (indent -1), or indented by `indent` spaces a level (for a terminal).
inline std::string dump_json(const Json& json, int indent = -1) {
    return json.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace fxr::host
