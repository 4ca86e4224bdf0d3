// Animated GIF images of RGB565 frames (giflib), for fxr render --turntable. Debian 12's libpng
// has no APNG support (its png.h has no acTL/fcTL), so the animation is a GIF.
//
// Each frame has its own colour table holding the frame's colours, each RGB565 channel expanded to
// 8 bits as PNG and PPM output expands it (expand_rgb565): a frame of at most 256 colours decodes
// to exactly the pixels of the still PNG. A frame with more (several coloured lights) is reduced
// to 256 by giflib's median cut (GifQuantizeBuffer), and add_frame says so.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "result.hpp"

struct GifFileType;

namespace fxr::host {

class GifAnimation {
public:
    // An animation of width x height frames (1..4096 each), each shown delay_cs hundredths of a
    // second, looping for ever. Fails, with the message, when giflib cannot start one.
    static Result<> start(int width, int height, int delay_cs, std::unique_ptr<GifAnimation>& animation);
    ~GifAnimation();
    GifAnimation(const GifAnimation&) = delete;
    GifAnimation& operator=(const GifAnimation&) = delete;

    // Appends a frame of width x height RGB565 pixels; `exact` false when it had more than 256
    // colours and was quantised. Fails, with the message, when giflib does.
    Result<> add_frame(std::span<const std::uint16_t> rgb565, bool& exact);
    // Ends the file and hands over its bytes; the animation takes no frame after this.
    Result<> finish(std::vector<unsigned char>& bytes);

private:
    GifAnimation(int width, int height, int delay_cs) : width_(width), height_(height), delay_cs_(delay_cs) {}
    static int append(GifFileType* gif, const unsigned char* data, int length);

    GifFileType* gif_ = nullptr;  // owned: EGifCloseFile in finish or the destructor
    std::vector<unsigned char> bytes_;
    int width_, height_, delay_cs_;
};

}  // namespace fxr::host
