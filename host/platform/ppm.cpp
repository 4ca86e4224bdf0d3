#include "ppm.hpp"

#include <string>

#include <fxr/color.hpp>

namespace fxr::host {

std::vector<unsigned char> to_rgb888(std::span<const std::uint16_t> rgb565) {
    std::vector<unsigned char> rgb;
    rgb.reserve(rgb565.size() * 3);
    for (const std::uint16_t p : rgb565) {
        const Rgb888 c = expand_rgb565(p);
        rgb.insert(rgb.end(), {c.r, c.g, c.b});
    }
    return rgb;
}

std::vector<unsigned char> encode_ppm_rgb888(std::span<const unsigned char> rgb, int width, int height) {
    const std::string header = "P6\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n";
    std::vector<unsigned char> out(header.begin(), header.end());
    out.insert(out.end(), rgb.begin(), rgb.end());
    return out;
}

std::vector<unsigned char> encode_ppm(std::span<const std::uint16_t> rgb565, int width, int height) {
    return encode_ppm_rgb888(to_rgb888(rgb565), width, height);
}

}  // namespace fxr::host
