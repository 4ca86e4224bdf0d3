// The golden images' fingerprint (fxr::frame_hash, fxr/frame_hash.hpp) as the hex text cases.txt holds.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include <fxr/frame_hash.hpp>

namespace fxr::test {

inline std::string hex64(std::uint64_t v) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
    return text;
}

}  // namespace fxr::test
