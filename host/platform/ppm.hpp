// Binary PPM (P6) images of RGB565 or 8-bit RGB frames, for the CLI and the panel emulator.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace fxr::host {

// RGB565 pixels expanded to 8-bit R, G, B (color.hpp's expand_rgb565), three bytes a pixel.
std::vector<unsigned char> to_rgb888(std::span<const std::uint16_t> rgb565);

std::vector<unsigned char> encode_ppm(std::span<const std::uint16_t> rgb565, int width, int height);
std::vector<unsigned char> encode_ppm_rgb888(std::span<const unsigned char> rgb, int width, int height);

}  // namespace fxr::host
