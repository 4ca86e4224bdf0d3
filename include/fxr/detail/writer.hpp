// How the rasteriser writes to a target (target.hpp): through its writer() where it has one, and
// through a pen where the writer offers one.
#pragma once

#include <cstddef>
#include <cstdint>

#include <fxr/color.hpp>
#include <fxr/config.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {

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

// Pixel i of `out` (a writer or a target) set to an RGB565 colour: its put_rgb565 where it has one,
// else put_color of the colour's 8-bit levels.
template <typename Out>
FXR_FORCE_INLINE inline void put_rgb565_of(Out& out, std::size_t i, std::uint16_t c) {
    if constexpr (requires { out.put_rgb565(i, c); }) {
        out.put_rgb565(i, c);
    } else {
        out.put_color(i, expand_rgb565(c));
    }
}

}  // namespace detail
FXR_END_NAMESPACE
