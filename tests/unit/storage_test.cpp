// Status::storage_too_small says which buffer: storage_shortfall names the one render() and
// render_bands() found short, with its entries needed and given, and agrees with them on every size.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <fxr/fxr.hpp>

#include "test_bodies.hpp"

namespace fxr {
namespace {

Status no_band(void*, const Rgb565Target&) { return Status::ok; }

// A frame's buffers, each `short_by` entries below what it needs (0: exactly enough).
struct Buffers {
    std::vector<ScreenVertex> screen;
    std::vector<std::uint16_t> intensities;
    std::vector<std::uint32_t> drawn_faces;
    std::vector<std::uint16_t> pixels, depth;
    std::vector<std::uint32_t> bins;
    FrameScratch scratch() { return {screen, intensities, drawn_faces, bins}; }
};

TEST(Storage, ShortfallNamesTheBufferAndItsEntries) {
    host::LoadedBody loaded;
    test::load_body("fer/kocka.obj", loaded);
    const Body& body = loaded.body();
    Scene scene;
    scene.mode = ShadeMode::gouraud;
    scene.lighting.rgb = true;
    const std::size_t vertices = body.positions.size(), triangles = body.triangles.size();
    Buffers b{std::vector<ScreenVertex>(vertices),
              std::vector<std::uint16_t>(intensity_entries(body, scene)),
              std::vector<std::uint32_t>(drawn_face_words(triangles)),
              std::vector<std::uint16_t>(64 * 48),
              std::vector<std::uint16_t>(64 * 48),
              std::vector<std::uint32_t>(band_bin_entries(triangles, 48, 16))};
    const auto target = [&](int rows) { return Rgb565Target{b.pixels, b.depth, 64, 48, &kWhitePalette, {0, rows}}; };
    const auto render_whole = [&] {
        Rgb565Target t = target(48);
        t.clear();
        return render(body, scene, b.scratch(), t);
    };
    EXPECT_EQ(render_whole(), Status::ok);
    EXPECT_EQ(storage_shortfall(body, scene, b.scratch(), target(48)).buffer, Storage::none);

    const auto expect_short = [&](Storage buffer, std::size_t needed, std::size_t given) {
        EXPECT_EQ(render_whole(), Status::storage_too_small) << storage_name(buffer);
        const StorageShortfall s = storage_shortfall(body, scene, b.scratch(), target(48));
        EXPECT_EQ(s.buffer, buffer) << storage_name(s.buffer);
        EXPECT_EQ(s.needed, needed) << storage_name(buffer);
        EXPECT_EQ(s.given, given) << storage_name(buffer);
    };
    b.intensities.pop_back();  // Gouraud in RGB: three a vertex
    expect_short(Storage::scratch_intensity, 3 * vertices, 3 * vertices - 1);
    b.screen.pop_back();  // checked first
    expect_short(Storage::scratch_screen, vertices, vertices - 1);
    b.screen.resize(vertices), b.intensities.resize(3 * vertices);
    b.drawn_faces.assign(1, 0);
    if (drawn_face_words(triangles) > 1) expect_short(Storage::scratch_drawn_faces, drawn_face_words(triangles), 1);
    b.drawn_faces.resize(drawn_face_words(triangles));
    b.pixels.resize(64 * 48 - 1);
    expect_short(Storage::target_pixels, 64 * 48, 64 * 48 - 1);
    EXPECT_STREQ(storage_name(Storage::scratch_intensity), "FrameScratch::intensity_q8");

    // Bands: the target holds a band's rows, the bins their entries.
    const auto band_status = [&] {
        Rgb565Target band = target(16);
        RenderStats counted;
        return render_bands(body, scene, b.scratch(), band, 16, BandSink<Rgb565Target>{nullptr, no_band}, counted);
    };
    b.pixels.resize(64 * 16), b.depth.resize(64 * 16);
    EXPECT_EQ(band_status(), Status::ok);
    EXPECT_EQ(storage_shortfall(body, scene, b.scratch(), target(16), 16).buffer, Storage::none);
    b.bins.pop_back();
    Rgb565Target band = target(16);
    RenderStats stats;
    EXPECT_EQ(render_bands(body, scene, b.scratch(), band, 16, BandSink<Rgb565Target>{nullptr, no_band}, stats),
              Status::storage_too_small);
    const StorageShortfall bins = storage_shortfall(body, scene, b.scratch(), target(16), 16);
    EXPECT_EQ(bins.buffer, Storage::band_bins);
    EXPECT_EQ(bins.needed, band_bin_entries(triangles, 48, 16));
}

TEST(Storage, ABodysShortSurfaceArraysAreNamed) {
    host::LoadedBody loaded;
    test::load_with_surface("textured/numbered_cube.obj", loaded);
    Body body = loaded.body();
    ASSERT_FALSE(body.uvs.empty());
    body.uvs = body.uvs.first(body.uvs.size() - 1);
    std::vector<ScreenVertex> screen(body.positions.size());
    std::vector<std::uint16_t> intensities(3 * body.positions.size()), pixels(32 * 32), depth(32 * 32);
    Rgb565Target target{pixels, depth, 32, 32};
    EXPECT_EQ(render(body, Scene{}, {screen, intensities}, target), Status::storage_too_small);
    const StorageShortfall s = storage_shortfall(body, Scene{}, {screen, intensities}, target);
    EXPECT_EQ(s.buffer, Storage::body_surface);
    EXPECT_EQ(s.needed, body.positions.size());
    EXPECT_EQ(s.given, body.positions.size() - 1);
}

// On every size of each buffer from none to one past enough, in each mode, render() and
// render_bands() fail exactly where storage_shortfall names a buffer.
TEST(Storage, RenderAndShortfallAgreeOnEverySize) {
    host::LoadedBody loaded;
    test::load_body("fer/teddy.obj", loaded);
    const Body& body = loaded.body();
    std::mt19937 random(30);
    const std::size_t vertices = body.positions.size(), triangles = body.triangles.size();
    int short_frames = 0, whole_frames = 0;
    for (int n = 0; n < 300; ++n) {
        Scene scene;
        scene.mode = static_cast<ShadeMode>(random() % 4);
        scene.lighting.rgb = random() % 2 == 0;
        const auto around = [&](std::size_t needed) {
            return random() % 4 == 0 ? needed - std::min<std::size_t>(needed, random() % 3) : needed + random() % 2;
        };
        std::vector<ScreenVertex> screen(around(vertices));
        std::vector<std::uint16_t> intensities(around(intensity_entries(body, scene)));
        std::vector<std::uint32_t> drawn(random() % 2 == 0 ? 0 : around(drawn_face_words(triangles)));
        const int rows = 1 + static_cast<int>(random() % 40);
        const bool bands = random() % 2 == 0;
        const std::size_t pixels_needed = 40 * static_cast<std::size_t>(bands ? rows : 40);
        std::vector<std::uint16_t> pixels(around(pixels_needed)), depth(pixels_needed + 1);
        std::vector<std::uint32_t> bins(around(band_bin_entries(triangles, 40, rows)));
        const FrameScratch scratch{screen, intensities, drawn, bins};
        Rgb565Target target{pixels, depth, 40, 40};
        RenderStats stats;
        const Status status =
            bands ? render_bands(body, scene, scratch, target, rows, BandSink<Rgb565Target>{nullptr, no_band}, stats)
                  : (target.clear(), render(body, scene, scratch, target, stats));
        const StorageShortfall s = storage_shortfall(body, scene, scratch, target, bands ? rows : 0);
        ASSERT_EQ(status == Status::storage_too_small, s.buffer != Storage::none)
            << n << ": " << status_text(status) << " / " << storage_name(s.buffer) << (bands ? " (bands)" : "");
        if (s.buffer == Storage::none) {
            ASSERT_EQ(status, Status::ok) << n;
        }
        (s.buffer == Storage::none ? whole_frames : short_frames) += 1;
    }
    EXPECT_GT(short_frames, 50);  // both kinds drawn
    EXPECT_GT(whole_frames, 30);
}

}  // namespace
}  // namespace fxr
