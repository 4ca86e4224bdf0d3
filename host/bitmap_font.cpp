#include "bitmap_font.hpp"

#include <algorithm>

namespace fxr::host {

namespace {

struct Glyph {
    char c;
    std::array<std::uint8_t, kGlyphHeight> rows;
};

// Lower case on the x-height of rows 2-6, ascenders from row 0, descenders (g, p) in rows 7-8.
constexpr Glyph kGlyphs[] = {
    {' ', {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}},
    {'a', {0x00, 0x00, 0x0E, 0x01, 0x0F, 0x11, 0x0F, 0x00, 0x00}},
    {'e', {0x00, 0x00, 0x0E, 0x11, 0x1F, 0x10, 0x0E, 0x00, 0x00}},
    {'f', {0x06, 0x09, 0x08, 0x1C, 0x08, 0x08, 0x08, 0x00, 0x00}},
    {'g', {0x00, 0x00, 0x0F, 0x11, 0x11, 0x11, 0x0F, 0x01, 0x0E}},
    {'l', {0x0C, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E, 0x00, 0x00}},
    {'n', {0x00, 0x00, 0x16, 0x19, 0x11, 0x11, 0x11, 0x00, 0x00}},
    {'o', {0x00, 0x00, 0x0E, 0x11, 0x11, 0x11, 0x0E, 0x00, 0x00}},
    {'p', {0x00, 0x00, 0x1E, 0x11, 0x11, 0x11, 0x1E, 0x10, 0x10}},
    {'r', {0x00, 0x00, 0x16, 0x19, 0x10, 0x10, 0x10, 0x00, 0x00}},
    {'t', {0x08, 0x08, 0x1C, 0x08, 0x08, 0x09, 0x06, 0x00, 0x00}},
    {'x', {0x00, 0x00, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x00, 0x00}},
    {'|', {0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
};

}  // namespace

std::optional<std::array<std::uint8_t, kGlyphHeight>> glyph(char c) {
    for (const Glyph& g : kGlyphs) {
        if (g.c == c) return g.rows;
    }
    return std::nullopt;
}

LabelBox draw_label(std::span<std::uint8_t> rgb, int width, int height, int x, int y, int clip_right,
                    std::string_view text, int scale) {
    scale = std::max(scale, 1);
    const std::size_t pixels = static_cast<std::size_t>(std::max(width, 0)) *
                               static_cast<std::size_t>(std::max(height, 0));
    if (rgb.size() < 3 * pixels || text.empty()) return {};
    const int right = std::min(clip_right, width);
    const auto put = [&](int px, int py, Rgb888 c) {
        if (px < 0 || py < 0 || px >= right || py >= height) return;
        const std::size_t i =
            3 * (static_cast<std::size_t>(py) * static_cast<std::size_t>(width) + static_cast<std::size_t>(px));
        rgb[i] = c.r;
        rgb[i + 1] = c.g;
        rgb[i + 2] = c.b;
    };
    // The box: the text's columns (the last character without its gap) and rows, a font pixel around.
    const int box_width = (static_cast<int>(text.size()) * kGlyphAdvance - 1 + 2) * scale;
    const int box_height = (kGlyphHeight + 2) * scale;
    for (int py = y; py < y + box_height; ++py) {
        for (int px = x; px < x + box_width; ++px) put(px, py, kLabelBox);
    }
    for (std::size_t k = 0; k < text.size(); ++k) {
        const auto rows = glyph(text[k]);
        if (!rows) continue;
        const int left = x + (1 + static_cast<int>(k) * kGlyphAdvance) * scale, top = y + scale;
        for (int row = 0; row < kGlyphHeight; ++row) {
            for (int column = 0; column < kGlyphWidth; ++column) {
                if ((((*rows)[static_cast<std::size_t>(row)] >> (kGlyphWidth - 1 - column)) & 1) == 0) continue;
                for (int sy = 0; sy < scale; ++sy) {
                    for (int sx = 0; sx < scale; ++sx)
                        put(left + column * scale + sx, top + row * scale + sy, kLabelText);
                }
            }
        }
    }
    const int clipped_x = std::clamp(x, 0, std::max(right, 0)), clipped_y = std::clamp(y, 0, std::max(height, 0));
    return {clipped_x, clipped_y, std::clamp(x + box_width, 0, std::max(right, 0)) - clipped_x,
            std::clamp(y + box_height, 0, std::max(height, 0)) - clipped_y};
}

}  // namespace fxr::host
