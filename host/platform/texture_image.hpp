// Texture files to RGB565 texels, once, on loading (the core samples RGB565: fxr/surface.hpp): PNG
// (libpng: any of its colour types and depths) or binary PPM (P6, maxval up to 65535). Each channel
// to the nearest 5 or 6 bits (pack_rgb565).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "result.hpp"

namespace fxr::host {

struct TextureImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint16_t> texels;  // RGB565, row-major, row 0 the image's top
    bool alpha_ignored = false;         // the file has transparent texels: drawn opaque
};

// The image at `path`, or the problem ("PATH: reason": not a PNG or PPM image, a truncated or
// damaged file, a size beyond 4096 texels a side).
Result<TextureImage> read_texture_image(const std::string& path);

// The image resampled to at most `side` texels each way (its aspect kept, each side at least 1): a
// box filter over the texels each new one covers, per 8-bit channel. For `fxr bake --texture-size`.
TextureImage downsampled(const TextureImage& image, int side);

}  // namespace fxr::host
