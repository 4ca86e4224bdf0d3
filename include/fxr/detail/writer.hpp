// How the rasteriser writes to a target (target.hpp): through its writer() where it has one, and
// through a pen where the writer offers one.
#pragma once

#include <cstddef>
#include <cstdint>

#include <fxr/config.hpp>

FXR_BEGIN_NAMESPACE

// The target's writer() where it has one, else the target itself.
template <typename Target>
constexpr decltype(auto) writer_of(Target& target) {
    if constexpr (requires { target.writer(); }) {
        return target.writer();
    } else {
        return (target);
    }
}

// A pen for `level` from `out` (a writer or a target): its own where it has one, else one that
// calls out.put(i, level).
template <typename Out>
struct LevelPen {
    Out* out;
    std::uint8_t level;
    void put(std::size_t i) const { out->put(i, level); }
};
template <typename Out>
constexpr auto pen_of(Out& out, std::uint8_t level) {
    if constexpr (requires { out.pen(level); }) {
        return out.pen(level);
    } else {
        return LevelPen<Out>{&out, level};
    }
}

FXR_END_NAMESPACE
