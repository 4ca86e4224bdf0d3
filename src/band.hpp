// Bands: a target may hold only some rows of the frame (strip rendering for small RAM). Its pixel
// at frame row y, column x is at index (y - band.begin) * width + x. A target without a `band`
// member holds the whole frame.
#pragma once

#include <cstdint>

namespace fxr {

struct RowRange {
    int begin;  // first frame row held, >= 0
    int end;    // one past the last
};
inline constexpr RowRange kEveryRow{0, 0x7FFFFFFF};

// The frame rows `target` holds: its band, ending at the frame's last row at most.
template <typename Target>
constexpr RowRange rows_held(const Target& target) {
    if constexpr (requires { target.band; }) {
        return {target.band.begin, target.band.end > target.height ? target.height : target.band.end};
    } else {
        return {0, target.height};
    }
}

} // namespace fxr
