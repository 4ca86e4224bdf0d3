// The RGB565 target of a render's options and the band sink that copies bands into a whole frame
// (render_command.hpp): what `fxr render` and the scene files' renders (scene_file.cpp) share, in a
// file of their own so that a program linking scene_file.cpp alone (the fuzz targets) has them.
#include <algorithm>

#include "render_command.hpp"

namespace fxr::host {

Rgb565Target rgb565_target(const RenderOptions& options, const Palette& palette, std::span<std::uint16_t> pixels,
                           std::span<std::uint16_t> depth) {
    return {pixels, depth, options.width, options.height, &palette, kEveryRow, pack_rgb565(options.background)};
}

Status BandCopy::deliver(void* context, const Rgb565Target& band) {
    auto& self = *static_cast<BandCopy*>(context);
    const std::size_t first = static_cast<std::size_t>(band.band.begin) * static_cast<std::size_t>(band.width);
    const std::size_t count = static_cast<std::size_t>(band.band.end - band.band.begin) *
                              static_cast<std::size_t>(band.width);
    std::copy_n(band.pixels.begin(), count, self.frame.begin() + static_cast<std::ptrdiff_t>(first));
    return Status::ok;
}

}  // namespace fxr::host
