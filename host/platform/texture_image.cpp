#include "texture_image.hpp"

#include <png.h>

#include <cctype>
#include <cstring>
#include <memory>
#include <utility>

#include <fxr/color.hpp>
#include <fxr/surface.hpp>

#include "file_io.hpp"

namespace fxr::host {
namespace {

std::string size_problem(int width, int height) {
    return std::to_string(width) + "x" + std::to_string(height) + " texels: a texture has 1 to " +
           std::to_string(kMaxTextureSide) + " a side";
}
bool size_ok(std::int64_t width, std::int64_t height) {
    return width >= 1 && height >= 1 && width <= kMaxTextureSide && height <= kMaxTextureSide;
}

// libpng's simplified reader on the file's bytes, as 8-bit RGBA.
Result<TextureImage> decode_png(const std::string& path, const std::string& bytes) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    if (png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()) == 0) {
        png_image_free(&image);  // frees its opaque part only: image.message stays
        return fail(path + ": damaged PNG (" + image.message + ")");
    }
    if (!size_ok(image.width, image.height)) {
        png_image_free(&image);
        return fail(path + ": " + size_problem(static_cast<int>(image.width), static_cast<int>(image.height)));
    }
    image.format = PNG_FORMAT_RGBA;
    std::vector<unsigned char> rgba(PNG_IMAGE_SIZE(image));
    if (png_image_finish_read(&image, nullptr, rgba.data(), 0, nullptr) == 0) {
        png_image_free(&image);  // frees its opaque part only: image.message stays
        return fail(path + ": damaged or truncated PNG (" + image.message + ")");
    }
    TextureImage out;
    out.width = static_cast<int>(image.width);
    out.height = static_cast<int>(image.height);
    out.texels.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height));
    for (std::size_t i = 0; i < out.texels.size(); ++i) {
        const unsigned char* p = &rgba[4 * i];
        out.texels[i] = pack_rgb565({p[0], p[1], p[2]});
        out.alpha_ignored = out.alpha_ignored || p[3] != 255;
    }
    return out;
}

// P6: "P6", width, height, maxval (blank-separated, '#' comments), one blank, then the samples.
Result<TextureImage> decode_ppm(const std::string& path, const std::string& bytes) {
    std::size_t pos = 2;
    long fields[3] = {0, 0, 0};
    for (long& field : fields) {
        for (;;) {
            while (pos < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[pos]))) ++pos;
            if (pos < bytes.size() && bytes[pos] == '#') {
                while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
                continue;
            }
            break;
        }
        const std::size_t start = pos;
        while (pos < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[pos])) && pos - start < 6) {
            field = field * 10 + (bytes[pos] - '0');
            ++pos;
        }
        if (pos == start || pos >= bytes.size() || !std::isspace(static_cast<unsigned char>(bytes[pos]))) {
            return fail(path + ": damaged PPM header");
        }
    }
    ++pos;  // the one blank after maxval
    const long width = fields[0], height = fields[1], maxval = fields[2];
    if (maxval < 1 || maxval > 65535) {
        return fail(path + ": damaged PPM header (maxval " + std::to_string(maxval) + ")");
    }
    if (!size_ok(width, height)) {
        return fail(path + ": " + size_problem(static_cast<int>(width), static_cast<int>(height)));
    }
    const std::size_t sample = maxval > 255 ? 2 : 1;
    const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    if (bytes.size() - pos < count * 3 * sample) {
        return fail(path + ": truncated PPM (" + std::to_string(bytes.size() - pos) + " of " +
                    std::to_string(count * 3 * sample) + " bytes of texels)");
    }
    const auto level = [&](std::size_t k) {
        const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + pos + k * sample);
        const long v = sample == 2 ? (p[0] << 8 | p[1]) : p[0];
        return static_cast<std::uint8_t>((v * 255 + maxval / 2) / maxval);
    };
    TextureImage out;
    out.width = static_cast<int>(width);
    out.height = static_cast<int>(height);
    out.texels.resize(count);
    for (std::size_t i = 0; i < count; ++i)
        out.texels[i] = pack_rgb565({level(3 * i), level(3 * i + 1), level(3 * i + 2)});
    return out;
}

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

}  // namespace

Result<TextureImage> read_texture_image(const std::string& path) {
    const Result<std::string> file = read_file(path);
    if (!file) return fail(file.error());
    const std::string& bytes = *file;
    if (bytes.size() >= sizeof kPngSignature && std::memcmp(bytes.data(), kPngSignature, sizeof kPngSignature) == 0) {
        return decode_png(path, bytes);
    }
    if (bytes.size() >= 3 && bytes[0] == 'P' && bytes[1] == '6' && std::isspace(static_cast<unsigned char>(bytes[2]))) {
        return decode_ppm(path, bytes);
    }
    return fail(path + ": not a PNG or binary PPM (P6) image");
}

TextureImage downsampled(const TextureImage& image, int side) {
    if (image.width <= side && image.height <= side) return image;
    const int longer = image.width > image.height ? image.width : image.height;
    const auto scaled = [&](int n) {
        const long v = (static_cast<long>(n) * side + longer / 2) / longer;
        return static_cast<int>(v < 1 ? 1 : v);
    };
    TextureImage out;
    out.width = scaled(image.width);
    out.height = scaled(image.height);
    out.alpha_ignored = image.alpha_ignored;
    out.texels.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height));
    for (int y = 0; y < out.height; ++y) {
        const int y0 = static_cast<int>(static_cast<long>(y) * image.height / out.height);
        const int y1 = static_cast<int>(static_cast<long>(y + 1) * image.height / out.height);
        for (int x = 0; x < out.width; ++x) {
            const int x0 = static_cast<int>(static_cast<long>(x) * image.width / out.width);
            const int x1 = static_cast<int>(static_cast<long>(x + 1) * image.width / out.width);
            long sum[3] = {0, 0, 0}, n = 0;
            for (int j = y0; j < (y1 > y0 ? y1 : y0 + 1); ++j) {
                for (int i = x0; i < (x1 > x0 ? x1 : x0 + 1); ++i) {
                    const Rgb888 c =
                        expand_rgb565(image.texels[static_cast<std::size_t>(j) * static_cast<std::size_t>(image.width) +
                                                   static_cast<std::size_t>(i)]);
                    sum[0] += c.r, sum[1] += c.g, sum[2] += c.b, ++n;
                }
            }
            const auto mean = [&](long s) { return static_cast<std::uint8_t>((s + n / 2) / n); };
            out.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(out.width) +
                       static_cast<std::size_t>(x)] = pack_rgb565({mean(sum[0]), mean(sum[1]), mean(sum[2])});
        }
    }
    return out;
}

}  // namespace fxr::host
