// FNV-1a (64-bit) of a frame's RGB565 pixels, little-endian: the golden images' fingerprint.
#pragma once

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>

namespace fxr::test {

inline std::uint64_t fnv1a64(std::span<const std::uint16_t> pixels) {
    std::uint64_t hash = 0xcbf29ce484222325ull;
    for (const std::uint16_t p : pixels) {
        for (const std::uint16_t byte : {static_cast<std::uint16_t>(p & 0xFF), static_cast<std::uint16_t>(p >> 8)}) {
            hash ^= byte;
            hash *= 0x100000001b3ull;
        }
    }
    return hash;
}

inline std::string hex64(std::uint64_t v) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
    return text;
}

}  // namespace fxr::test
