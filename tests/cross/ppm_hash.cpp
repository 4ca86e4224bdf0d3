// fxr_ppm_hash IMAGE.ppm: prints "fnv1a64 HASH" of the RGB565 frame that `fxr render` wrote as
// IMAGE.ppm, the same hash as the golden tests and the Cortex-M3 program print. The PPM's 8-bit
// channels are RGB565 expanded by bit replication (expand_rgb565), so taking the top 5/6/5 bits
// recovers the frame exactly; a pixel that is not such an expansion is reported as an error.
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

#include <fxr/color.hpp>
#include "file_io.hpp"
#include "frame_hash.hpp"

namespace {

// The pixels of a binary PPM with maxval 255, as written by host::encode_ppm. Returns an error
// message, or an empty string on success.
std::string rgb565_of_ppm(const std::string& bytes, std::vector<std::uint16_t>& pixels) {
    std::size_t at = 0;
    std::string fields[4];
    for (std::string& field : fields) {
        while (at < bytes.size() && (bytes[at] == ' ' || bytes[at] == '\n')) ++at;
        while (at < bytes.size() && bytes[at] != ' ' && bytes[at] != '\n') field += bytes[at++];
    }
    ++at;  // the single whitespace before the raster
    const auto is_size = [](const std::string& f) {
        return !f.empty() && f.size() <= 4 && f.find_first_not_of("0123456789") == std::string::npos;
    };
    if (fields[0] != "P6" || !is_size(fields[1]) || !is_size(fields[2]) || fields[3] != "255") {
        return "not a binary PPM of at most 9999x9999 with maxval 255";
    }
    const std::size_t count = std::stoul(fields[1]) * std::stoul(fields[2]);
    if (bytes.size() != at + 3 * count) return "raster size does not match the header";
    pixels.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        const auto channel = [&](std::size_t c) { return static_cast<std::uint8_t>(bytes[at + 3 * i + c]); };
        const fxr::Rgb888 rgb{channel(0), channel(1), channel(2)};
        pixels[i] = static_cast<std::uint16_t>(((rgb.r >> 3) << 11) | ((rgb.g >> 2) << 5) | (rgb.b >> 3));
        if (fxr::expand_rgb565(pixels[i]) != rgb) return "pixel " + std::to_string(i) + " is not an RGB565 colour";
    }
    return "";
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: fxr_ppm_hash IMAGE.ppm\n";
        return 2;
    }
    const fxr::host::Result<std::string> file = fxr::host::read_file(argv[1]);
    if (!file) {
        std::cerr << "fxr_ppm_hash: " << file.error() << "\n";
        return 1;
    }
    const std::string& bytes = *file;
    std::vector<std::uint16_t> pixels;
    if (const std::string problem = rgb565_of_ppm(bytes, pixels); !problem.empty()) {
        std::cerr << "fxr_ppm_hash: " << argv[1] << ": " << problem << "\n";
        return 1;
    }
    std::cout << "fnv1a64 " << fxr::test::hex64(fxr::frame_hash(pixels)) << "\n";
    return 0;
}
