// The golden frames of tests/golden/cases.txt and how each is rendered: its scene options parsed as
// fxr render parses them, the body prepared with their --winding and --open, the frame rendered into
// an RGB565 target (whole, or in bands of `band_rows`) as fxr render draws it. Core and platform
// library only, so that the same code runs on the host and, cross-built, under qemu.
#pragma once

#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <fxr/fxr.hpp>

#include "file_io.hpp"
#include "loaded_body.hpp"
#include "result.hpp"
#include "scene_options.hpp"

namespace fxr::test {

struct GoldenCase {
    std::string name;   // tests/golden/NAME.txt, NAME.png
    std::string model;  // under tests/data/models/
    std::vector<std::string> options;
};

// The cases of `path` (cases.txt: NAME MODEL [OPTIONS], '#' comments) into `cases`; a failure says
// why not (`cases` then holds those before the line at fault).
inline host::Result<> read_golden_cases(const std::string& path, std::vector<GoldenCase>& cases) {
    const host::Result<std::string> text = host::read_file(path);
    if (!text) return host::fail(text.error());
    std::istringstream lines(*text);
    int number = 0;
    for (std::string line; std::getline(lines, line);) {
        ++number;
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        GoldenCase c;
        if (!(words >> c.name >> c.model))
            return host::fail(path + ":" + std::to_string(number) + ": expected NAME MODEL [OPTIONS]");
        for (std::string word; words >> word;) c.options.push_back(word);
        cases.push_back(std::move(c));
    }
    return {};
}

struct CaseFrame {
    int width = 0, height = 0;
    std::vector<std::uint16_t> pixels;  // RGB565
    RenderStats stats{};
};

// The frame of `body` under `options` (band_rows 0: whole), rendered as fxr render draws it; a
// failure says why not ("cannot render: ...").
inline host::Result<> render_frame_of_body(const Body& body, const host::SceneOptions& options, int band_rows,
                                           CaseFrame& frame) {
    frame.width = options.width;
    frame.height = options.height;
    const std::size_t pixels = static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height);
    frame.pixels.assign(pixels, 0);
    const Palette palette = make_palette(options.color);
    const std::uint16_t background = pack_rgb565(options.background);
    std::vector<ScreenVertex> screen(body.positions.size());
    std::vector<std::uint16_t> intensities(intensity_entries(body, options.scene));
    std::vector<std::uint32_t> drawn(drawn_face_words(body.triangles.size()));
    const FrameScratch scratch{screen, intensities, drawn};
    Status status;
    if (band_rows <= 0) {
        std::vector<std::uint16_t> depth(pixels);
        Rgb565Target target{frame.pixels, depth, options.width, options.height, &palette, kEveryRow, background};
        target.clear();
        status = render(body, options.scene, scratch, target, frame.stats);
    } else {
        const int rows = band_rows < options.height ? band_rows : options.height;
        const std::size_t band_pixels = static_cast<std::size_t>(options.width) * static_cast<std::size_t>(rows);
        std::vector<std::uint16_t> band_colour(band_pixels), depth(band_pixels);
        std::vector<std::uint32_t> bins(band_bin_entries(body.triangles.size(), options.height, rows));
        Rgb565Target band{band_colour, depth, options.width, options.height, &palette, kEveryRow, background};
        const auto copy = [](void* context, const Rgb565Target& b) {
            auto& out = *static_cast<std::vector<std::uint16_t>*>(context);
            const std::size_t first = static_cast<std::size_t>(b.band.begin) * static_cast<std::size_t>(b.width);
            const std::size_t count = static_cast<std::size_t>(b.band.end - b.band.begin) *
                                      static_cast<std::size_t>(b.width);
            for (std::size_t i = 0; i < count; ++i) out[first + i] = b.pixels[i];
            return Status::ok;
        };
        status = render_bands(body, options.scene, {screen, intensities, drawn, bins}, band, rows,
                              {&frame.pixels, copy}, frame.stats);
    }
    if (status != Status::ok) return host::fail(std::string("cannot render: ") + status_text(status));
    return {};
}

inline host::Result<> render_frame_of(const host::LoadedBody& body, const host::SceneOptions& options, int band_rows,
                                      CaseFrame& frame) {
    return render_frame_of_body(body.body(), options, band_rows, frame);
}

// The case's options (a --texture file named from models_dir) and its body, prepared as fxr render
// prepares the model: its material libraries and their textures read beside it. A failure says
// why not.
inline host::Result<> load_case(const GoldenCase& c, const std::string& models_dir, host::SceneOptions& options,
                                host::LoadedBody& body) {
    const std::vector<std::string_view> args(c.options.begin(), c.options.end());
    if (auto r = host::parse_scene_options(args, options); !r) return host::fail(c.name + ": " + r.error());
    if (options.textures.texture) options.textures.texture = models_dir + "/" + *options.textures.texture;
    const std::string path = models_dir + "/" + c.model;
    const host::Result<std::string> text = host::read_file(path);
    if (!text) return host::fail(text.error());
    if (auto r = body.load(*text, path, options.body, options.textures); !r) return r;
    host::fit_scene_to_body(options, body.body());
    return {};
}

// The case's frame (band_rows 0: whole).
inline host::Result<> render_case(const GoldenCase& c, const std::string& models_dir, int band_rows, CaseFrame& frame) {
    host::SceneOptions options;
    host::LoadedBody body;
    if (auto r = load_case(c, models_dir, options, body); !r) return r;
    if (auto r = render_frame_of(body, options, band_rows, frame); !r) return host::fail(c.name + ": " + r.error());
    return {};
}

}  // namespace fxr::test
