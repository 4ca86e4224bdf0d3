// The golden images' fingerprint (fxr::frame_hash: FNV-1a of the RGB565 pixels), and as hex text.
#pragma once

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>

#include <fxr/frame_hash.hpp>

namespace fxr::test {

// fxr::frame_hash (fxr/frame_hash.hpp), under the name the tests have used.
inline std::uint64_t fnv1a64(std::span<const std::uint16_t> pixels) { return frame_hash(pixels); }

inline std::string hex64(std::uint64_t v) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
    return text;
}

}  // namespace fxr::test
