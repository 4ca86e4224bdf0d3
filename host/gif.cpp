#include "gif.hpp"

#include <gif_lib.h>

#include <algorithm>
#include <array>
#include <cstring>

#include <fxr/color.hpp>

namespace fxr::host {

namespace {

constexpr int kMaxColors = 256;

std::string gif_problem(const char* what, int code) {
    const char* text = GifErrorString(code);
    return std::string(what) + ": " + (text != nullptr ? text : "giflib error " + std::to_string(code));
}

struct MapDeleter {
    void operator()(ColorMapObject* map) const { GifFreeMapObject(map); }
};
using ColorMap = std::unique_ptr<ColorMapObject, MapDeleter>;

// A frame as colour indices and its colour table (the table's size a power of two, as GIF needs).
struct IndexedFrame {
    std::vector<GifByteType> indices;
    std::vector<GifColorType> colors;
    bool exact = true;
};

IndexedFrame index_colors(std::span<const std::uint16_t> rgb565, int width, int height) {
    IndexedFrame frame;
    frame.indices.resize(rgb565.size());
    std::vector<std::int16_t> index_of(65536, -1);  // RGB565 -> its index, -1: not met yet
    for (std::size_t i = 0; i < rgb565.size(); ++i) {
        std::int16_t& index = index_of[rgb565[i]];
        if (index < 0) {
            if (frame.colors.size() == kMaxColors) {
                frame.exact = false;
                break;
            }
            const Rgb888 c = expand_rgb565(rgb565[i]);
            index = static_cast<std::int16_t>(frame.colors.size());
            frame.colors.push_back({c.r, c.g, c.b});
        }
        frame.indices[i] = static_cast<GifByteType>(index);
    }
    if (frame.exact) return frame;
    // More than 256 colours: giflib's median cut over the expanded channels.
    std::vector<GifByteType> red(rgb565.size()), green(rgb565.size()), blue(rgb565.size());
    for (std::size_t i = 0; i < rgb565.size(); ++i) {
        const Rgb888 c = expand_rgb565(rgb565[i]);
        red[i] = c.r;
        green[i] = c.g;
        blue[i] = c.b;
    }
    int size = kMaxColors;
    frame.colors.assign(kMaxColors, {});
    if (GifQuantizeBuffer(static_cast<unsigned>(width), static_cast<unsigned>(height), &size, red.data(), green.data(),
                          blue.data(), frame.indices.data(), frame.colors.data()) != GIF_OK) {
        frame.colors.clear();
        return frame;
    }
    frame.colors.resize(static_cast<std::size_t>(size));
    return frame;
}

}  // namespace

int GifAnimation::append(GifFileType* gif, const unsigned char* data, int length) {
    auto& bytes = static_cast<GifAnimation*>(gif->UserData)->bytes_;
    bytes.insert(bytes.end(), data, data + length);
    return length;
}

Result<> GifAnimation::start(int width, int height, int delay_cs, std::unique_ptr<GifAnimation>& animation) {
    std::unique_ptr<GifAnimation> a(new GifAnimation(width, height, delay_cs));
    int code = 0;
    a->gif_ = EGifOpen(a.get(), &GifAnimation::append, &code);
    if (a->gif_ == nullptr) return fail(gif_problem("cannot start a GIF", code));
    EGifSetGifVersion(a->gif_, true);  // GIF89a: the delays and the loop
    if (EGifPutScreenDesc(a->gif_, width, height, 8, 0, nullptr) != GIF_OK)
        return fail(gif_problem("cannot start a GIF", a->gif_->Error));
    // NETSCAPE2.0's loop count 0: for ever.
    const GifByteType netscape[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
    const GifByteType loop_forever[] = {1, 0, 0};
    if (EGifPutExtensionLeader(a->gif_, APPLICATION_EXT_FUNC_CODE) != GIF_OK ||
        EGifPutExtensionBlock(a->gif_, sizeof netscape, netscape) != GIF_OK ||
        EGifPutExtensionBlock(a->gif_, sizeof loop_forever, loop_forever) != GIF_OK ||
        EGifPutExtensionTrailer(a->gif_) != GIF_OK) {
        return fail(gif_problem("cannot start a GIF", a->gif_->Error));
    }
    animation = std::move(a);
    return {};
}

GifAnimation::~GifAnimation() {
    if (gif_ != nullptr) EGifCloseFile(gif_, nullptr);
}

Result<> GifAnimation::add_frame(std::span<const std::uint16_t> rgb565, bool& exact) {
    const IndexedFrame frame = index_colors(rgb565, width_, height_);
    if (frame.colors.empty()) return fail("cannot reduce a frame to 256 colours");
    exact = frame.exact;
    GraphicsControlBlock control{DISPOSE_DO_NOT, false, delay_cs_, NO_TRANSPARENT_COLOR};
    GifByteType extension[4];
    EGifGCBToExtension(&control, extension);
    // The table's size rounded up to a power of two (at least 2); the spare entries black.
    std::vector<GifColorType> table(frame.colors);
    table.resize(std::size_t{1} << std::max(1, GifBitSize(static_cast<int>(table.size()))), GifColorType{0, 0, 0});
    const ColorMap map(GifMakeMapObject(static_cast<int>(table.size()), table.data()));
    if (!map) return fail("out of memory for a GIF colour table");
    if (EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, sizeof extension, extension) != GIF_OK ||
        EGifPutImageDesc(gif_, 0, 0, width_, height_, false, map.get()) != GIF_OK) {
        return fail(gif_problem("cannot write a GIF frame", gif_->Error));
    }
    std::vector<GifPixelType> row(static_cast<std::size_t>(width_));
    for (int y = 0; y < height_; ++y) {
        const auto first = frame.indices.begin() + static_cast<std::ptrdiff_t>(y) * width_;
        std::copy(first, first + width_, row.begin());
        if (EGifPutLine(gif_, row.data(), width_) != GIF_OK)
            return fail(gif_problem("cannot write a GIF frame", gif_->Error));
    }
    return {};
}

Result<> GifAnimation::finish(std::vector<unsigned char>& bytes) {
    int code = 0;
    const int closed = EGifCloseFile(gif_, &code);
    gif_ = nullptr;
    if (closed != GIF_OK) return fail(gif_problem("cannot end the GIF", code));
    bytes = std::move(bytes_);
    return {};
}

}  // namespace fxr::host
