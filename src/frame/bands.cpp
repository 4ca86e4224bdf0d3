#include <fxr/config.hpp>
#include <fxr/render.hpp>

FXR_BEGIN_NAMESPACE

std::size_t band_bin_entries(std::size_t triangles, int height, int band_rows) {
    const std::size_t bands = band_rows < 1 ? 0 : static_cast<std::size_t>((height + band_rows - 1) / band_rows);
    return 3 * triangles + bands + 1;
}

FXR_END_NAMESPACE
