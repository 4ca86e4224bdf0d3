// Image files from RGB565 frames: binary PPM (P6) and PNG, each channel expanded to 8 bits by bit
// replication (expand_rgb565).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace fxr::host {

std::vector<unsigned char> encode_ppm(std::span<const std::uint16_t> rgb565, int width, int height);
std::vector<unsigned char> encode_png(std::span<const std::uint16_t> rgb565, int width, int height);

// An 8-bit RGB image, for the PNG writer and for comparisons on the host.
std::vector<unsigned char> to_rgb888(std::span<const std::uint16_t> rgb565);
std::vector<unsigned char> encode_png_rgb888(std::span<const unsigned char> rgb, int width, int height);
std::vector<unsigned char> encode_ppm_rgb888(std::span<const unsigned char> rgb, int width, int height);

} // namespace fxr::host
