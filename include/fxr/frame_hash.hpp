// The fingerprint of an RGB565 frame: FNV-1a (64-bit) of its pixels, each as two bytes, the low
// byte first. The golden frames are pinned by it (tests/golden/cases.txt) and the Cortex-M programs
// print it, so a port of fxr to a board of your own can render a golden case and compare: the
// frames are bit-identical on every CPU.
#pragma once

#include <fxr/config.hpp>  // first: below C++20 it stops with what fxr needs

#include <cstdint>
#include <span>

FXR_BEGIN_NAMESPACE

constexpr std::uint64_t frame_hash(std::span<const std::uint16_t> pixels) {
    std::uint64_t hash = 0xcbf29ce484222325ull;  // FNV-1a's offset basis; its prime is 2^40 + 0x1b3
    for (const std::uint16_t p : pixels) {
        hash = (hash ^ (p & 0xFFu)) * 0x100000001b3ull;
        hash = (hash ^ (p >> 8)) * 0x100000001b3ull;
    }
    return hash;
}

FXR_END_NAMESPACE
