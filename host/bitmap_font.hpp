// A 5x9 bitmap font (5x7 letters, two rows of descender) of the few characters fxr compare's panel labels use ("fxr", "float",
// "opengl", "|error|"), and a label drawn with it: light text on a dark box, legible on any
// background. Hand-written rather than a font library: a dozen glyphs do not need FreeType and a
// font package (and deps_named's packages) for every build.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include <fxr/color.hpp>

namespace fxr::host {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 9;                 // rows 0-6 down to the baseline, 7-8 the descenders
inline constexpr int kGlyphAdvance = kGlyphWidth + 1;  // a column between characters

// The rows of `c`'s glyph, top first, bit 4 the leftmost column; nothing for a character the font
// lacks (it has a e f g l n o p r t x, '|' and the space).
std::optional<std::array<std::uint8_t, kGlyphHeight>> glyph(char c);

inline constexpr Rgb888 kLabelText{0xFF, 0xFF, 0xFF};
inline constexpr Rgb888 kLabelBox{0x20, 0x20, 0x20};

// Where a label was drawn, in pixels of the image (clipped).
struct LabelBox {
    int x = 0, y = 0, width = 0, height = 0;
};

// Draws `text` at (x, y) of an RGB888 image (3 bytes a pixel, row-major, `width` x `height`):
// kLabelText glyphs, each font pixel `scale` x `scale` image pixels, on a kLabelBox box with one
// font pixel of margin around them; a character the font lacks is a blank. Nothing is drawn at or
// right of column `clip_right` (a panel's right edge) or outside the image; an image smaller than
// width x height x 3 is left alone. Returns the box as drawn.
LabelBox draw_label(std::span<std::uint8_t> rgb, int width, int height, int x, int y, int clip_right,
                    std::string_view text, int scale);

}  // namespace fxr::host
