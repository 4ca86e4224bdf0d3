// The bitmap font (host/bitmap_font.hpp) and the labels fxr compare --panels draws with it: every
// label's characters are in the font, a label's pixels are its glyphs' on its box and nothing
// beyond, and the panels of a comparison carry them in their top-left corners over pictures
// otherwise unchanged.
#include <gtest/gtest.h>

#include <bit>
#include <string>
#include <vector>

#include "bitmap_font.hpp"
#include "compare_command.hpp"
#include "measure/measure_targets.hpp"
#include "reference/opengl.hpp"
#include "ppm.hpp"  // to_rgb888
#include "test_bodies.hpp"

namespace fxr::host {
namespace {

Rgb888 pixel_at(const std::vector<std::uint8_t>& rgb, int width, int x, int y) {
    const std::size_t i = 3 *
                          (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

bool same(Rgb888 a, Rgb888 b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

// The set pixels of `text`'s glyphs.
std::size_t glyph_pixels(std::string_view text) {
    std::size_t n = 0;
    for (const char c : text) {
        const auto rows = glyph(c);
        for (const std::uint8_t row : rows.value()) n += static_cast<std::size_t>(std::popcount(row));
    }
    return n;
}

TEST(PanelLabels, EveryLabelIsInTheFont) {
    for (const std::string_view label :
         {std::string_view("fxr"), kReferenceNames[0], kReferenceNames[1], kHeatMapLabel}) {
        for (const char c : label) EXPECT_TRUE(glyph(c)) << "'" << c << "' of " << label;
    }
    EXPECT_FALSE(glyph('Q'));
    for (const char c : std::string_view("aefglnoprtx|")) {
        EXPECT_GT(glyph_pixels(std::string(1, c)), 4u) << c;
        const auto rows = glyph(c);
        for (const std::uint8_t row : rows.value()) EXPECT_LT(row, 1u << kGlyphWidth) << c;  // 5 columns
    }
}

// On a mid-grey image: the box of (3 + 2) x (9 + 2) font pixels at scale 2, the glyphs' pixels
// white inside it, the rest untouched; nothing at or right of the clip column.
TEST(PanelLabels, ALabelIsItsGlyphsOnItsBox) {
    const int width = 60, height = 40;
    const Rgb888 grey{128, 128, 128};
    std::vector<std::uint8_t> image(3 * width * height, 128);
    const LabelBox box = draw_label(image, width, height, 3, 2, width, "fxr", 2);
    EXPECT_EQ(box.x, 3);
    EXPECT_EQ(box.y, 2);
    EXPECT_EQ(box.width, (3 * kGlyphAdvance - 1 + 2) * 2);
    EXPECT_EQ(box.height, (kGlyphHeight + 2) * 2);
    std::size_t text = 0, box_pixels = 0, untouched = 0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const Rgb888 p = pixel_at(image, width, x, y);
            const bool inside = x >= box.x && x < box.x + box.width && y >= box.y && y < box.y + box.height;
            if (!inside) {
                untouched += same(p, grey) ? 1u : 0u;
                continue;
            }
            text += same(p, kLabelText) ? 1u : 0u;
            box_pixels += same(p, kLabelBox) ? 1u : 0u;
        }
    }
    EXPECT_EQ(untouched, static_cast<std::size_t>(width * height - box.width * box.height));
    EXPECT_EQ(text, 4 * glyph_pixels("fxr"));  // each font pixel 2 x 2
    EXPECT_EQ(text + box_pixels, static_cast<std::size_t>(box.width * box.height));
    EXPECT_TRUE(same(pixel_at(image, width, box.x, box.y), kLabelBox));  // the margin is box

    std::vector<std::uint8_t> clipped(3 * width * height, 128);
    const LabelBox narrow = draw_label(clipped, width, height, 3, 2, 10, "fxr", 2);
    EXPECT_EQ(narrow.width, 7);
    for (int y = 0; y < height; ++y) {
        for (int x = 10; x < width; ++x) ASSERT_TRUE(same(pixel_at(clipped, width, x, y), grey)) << x << "," << y;
    }
}

// compare --panels: each panel's top-left corner holds its label's box and text; outside the
// boxes the panels are the core's frame and the heat map as compare_scene gives them unlabelled.
TEST(PanelLabels, ComparePanelsCarryTheirLabels) {
    LoadedBody core;
    ReferenceBody reference;
    test::load_body("fer/teddy.obj", core);
    ASSERT_EQ(reference_body_of(core, reference), Status::ok);
    RenderOptions options;
    options.width = 160;
    options.height = 120;
    options.scene.mode = ShadeMode::flat;
    options.background = {250, 250, 250};  // a light background: the box must still stand out
    CompareResult result;
    std::vector<std::uint8_t> panels, heat;
    ASSERT_TRUE(compare_scene(core, reference, options, result, &panels, true));
    ASSERT_TRUE(compare_scene(core, reference, options, result, &heat, false));
    Frame frame;
    ASSERT_TRUE(render_frame(core, options, frame));
    const std::vector<unsigned char> core_rgb = to_rgb888(frame.pixels);
    const int w = options.width, h = options.height, scale = panel_label_scale(h);
    ASSERT_EQ(scale, 1);
    ASSERT_EQ(panels.size(), 3u * 3u * static_cast<std::size_t>(w * h));
    const std::string_view labels[] = {"fxr", "float", kHeatMapLabel};
    for (int k = 0; k < 3; ++k) {
        const int box_width = (static_cast<int>(labels[k].size()) * kGlyphAdvance + 1) * scale;
        const int box_height = (kGlyphHeight + 2) * scale;
        std::size_t text = 0, differs = 0;
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                const Rgb888 p = pixel_at(panels, 3 * w, k * w + x, y);
                const bool in_box = x >= scale && x < scale + box_width && y >= scale && y < scale + box_height;
                if (in_box) {
                    EXPECT_TRUE(same(p, kLabelText) || same(p, kLabelBox)) << labels[k] << " " << x << "," << y;
                    text += same(p, kLabelText) ? 1u : 0u;
                } else if (k != 1) {
                    const Rgb888 unlabelled = k == 0 ? pixel_at(core_rgb, w, x, y) : pixel_at(heat, w, x, y);
                    differs += same(p, unlabelled) ? 0u : 1u;
                }
            }
        }
        EXPECT_EQ(text, glyph_pixels(labels[k])) << labels[k];
        EXPECT_EQ(differs, 0u) << labels[k];
        EXPECT_TRUE(same(pixel_at(panels, 3 * w, k * w + scale, scale), kLabelBox)) << labels[k];
        if (k == 1) {
            EXPECT_TRUE(same(pixel_at(panels, 3 * w, 2 * w - 1, 0), options.background)) << "the reference's corner";
        }
    }
}

// With OpenGL as the reference, the middle panel says so.
TEST(PanelLabels, TheOpenGLPanelSaysOpenGL) {
    if (!opengl_reference_built()) GTEST_SKIP() << "this build has no OpenGL reference";
    LoadedBody core;
    ReferenceBody reference;
    test::load_body("fer/kocka.obj", core);
    ASSERT_EQ(reference_body_of(core, reference), Status::ok);
    RenderOptions options;
    options.width = options.height = 200;
    CompareResult result;
    std::vector<std::uint8_t> panels;
    ASSERT_TRUE(compare_scene(core, reference, options, result, &panels, true, ReferenceKind::opengl));
    const int scale = panel_label_scale(options.height);
    ASSERT_EQ(scale, 2);
    const int box_width = (6 * kGlyphAdvance + 1) * scale, box_height = (kGlyphHeight + 2) * scale;
    std::size_t text = 0;
    for (int y = scale; y < scale + box_height; ++y) {
        for (int x = scale; x < scale + box_width; ++x) {
            const Rgb888 p = pixel_at(panels, 3 * options.width, options.width + x, y);
            ASSERT_TRUE(same(p, kLabelText) || same(p, kLabelBox)) << x << "," << y;
            text += same(p, kLabelText) ? 1u : 0u;
        }
    }
    EXPECT_EQ(text, 4 * glyph_pixels("opengl"));
}

}  // namespace
}  // namespace fxr::host
