#include "png.hpp"

#include <png.h>

#include <stdexcept>
#include <string>

#include "ppm.hpp"

namespace fxr::host {

namespace {

void append_to_vector(png_structp png, png_bytep data, png_size_t length) {
    auto* out = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
    out->insert(out->end(), data, data + length);
}

// libpng reports errors by longjmp to here; nothing between has a destructor to skip.
bool write_png(png_structp png, png_infop info, const unsigned char* rgb, int width, int height) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    const std::size_t stride = static_cast<std::size_t>(width) * 3;
    for (int y = 0; y < height; ++y) png_write_row(png, rgb + static_cast<std::size_t>(y) * stride);
    png_write_end(png, nullptr);
    return true;
}

}  // namespace

std::vector<unsigned char> encode_png_rgb888(std::span<const unsigned char> rgb, int width, int height) {
    std::vector<unsigned char> out;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
    bool ok = info != nullptr;
    if (ok) {
        png_set_write_fn(png, &out, append_to_vector, nullptr);
        ok = write_png(png, info, rgb.data(), width, height);
    }
    png_destroy_write_struct(&png, &info);
    if (!ok) throw std::runtime_error("PNG encoding failed");
    return out;
}

std::vector<unsigned char> encode_png(std::span<const std::uint16_t> rgb565, int width, int height) {
    return encode_png_rgb888(to_rgb888(rgb565), width, height);
}

}  // namespace fxr::host
