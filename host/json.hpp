// The JSON of `fxr compare` and `fxr info --json`: nlohmann::json, keys in the order written.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace fxr::host {

using Json = nlohmann::ordered_json;

// One line, no newline. A file name is bytes, not always UTF-8: invalid sequences become U+FFFD
// rather than an exception.
inline std::string dump_json(const Json& json) { return json.dump(-1, ' ', false, Json::error_handler_t::replace); }

} // namespace fxr::host
