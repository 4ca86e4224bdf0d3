// The image writers: RGB565 expanded to 8 bits by bit replication, PPM bytes, PNG read back.
#include <gtest/gtest.h>

#include <png.h>

#include <cstring>
#include <string>
#include <vector>

#include "png.hpp"

namespace fxr {
namespace {

TEST(ImageIo, PpmHoldsHeaderAndReplicatedChannels) {
    // Red 5-bit 31, green 6-bit 63, blue 5-bit 16 -> 255, 255, 132 (16 << 3 | 16 >> 2).
    const std::vector<std::uint16_t> frame{0xF800, 0x07E0, 0x0010};
    const std::vector<unsigned char> ppm = host::encode_ppm(frame, 3, 1);
    const std::string header = "P6\n3 1\n255\n";
    ASSERT_EQ(ppm.size(), header.size() + 9);
    EXPECT_EQ(std::string(ppm.begin(), ppm.begin() + static_cast<long>(header.size())), header);
    const std::vector<unsigned char> pixels(ppm.begin() + static_cast<long>(header.size()), ppm.end());
    EXPECT_EQ(pixels, (std::vector<unsigned char>{255, 0, 0, 0, 255, 0, 0, 0, 132}));
}

TEST(ImageIo, PngDecodesToTheSamePixels) {
    std::vector<std::uint16_t> frame(7 * 5);
    for (std::size_t i = 0; i < frame.size(); ++i) frame[i] = static_cast<std::uint16_t>(i * 1877u + 3u);
    const std::vector<unsigned char> png = host::encode_png(frame, 7, 5);
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    ASSERT_TRUE(png_image_begin_read_from_memory(&image, png.data(), png.size()));
    image.format = PNG_FORMAT_RGB;
    ASSERT_EQ(image.width, 7u);
    ASSERT_EQ(image.height, 5u);
    std::vector<unsigned char> decoded(PNG_IMAGE_SIZE(image));
    ASSERT_TRUE(png_image_finish_read(&image, nullptr, decoded.data(), 0, nullptr));
    EXPECT_EQ(decoded, host::to_rgb888(frame));
}

}  // namespace
}  // namespace fxr
