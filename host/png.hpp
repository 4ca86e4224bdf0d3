// PNG images of RGB565 or 8-bit RGB frames (libpng), each channel of RGB565 expanded to 8 bits by
// bit replication (expand_rgb565). Host programs only: the panel program writes PPM (ppm.hpp).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "ppm.hpp"

namespace fxr::host {

std::vector<unsigned char> encode_png(std::span<const std::uint16_t> rgb565, int width, int height);
std::vector<unsigned char> encode_png_rgb888(std::span<const unsigned char> rgb, int width, int height);

}  // namespace fxr::host
