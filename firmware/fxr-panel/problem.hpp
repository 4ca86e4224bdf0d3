// fxr-panel's failures (Linux side): a message for the user; nullopt is success.
#pragma once

#include <optional>
#include <string>

namespace fxr::panel {

using Problem = std::optional<std::string>;

}  // namespace fxr::panel
