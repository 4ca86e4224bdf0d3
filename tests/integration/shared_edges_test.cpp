// The wireframe draws each edge two drawn faces share once (Body::neighbours with
// FrameScratch::drawn_faces): the frame must be bit-identical to drawing every face's whole
// outline, whole or in bands, from eyes outside, inside (near-plane clipping) and among the open
// parts of a two-sided body, under each culling method. (What it saves is counted by the bench:
// bench/count_instructions.sh.)
#include <gtest/gtest.h>

#include "measure/measure_targets.hpp"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include <fxr/render.hpp>
#include "render_command.hpp"
#include "test_bodies.hpp"

namespace fxr {
namespace {

using test::load_body;

struct WireFrame {
    std::vector<std::uint8_t> levels;
    RenderStats stats;
};

constexpr int kSide = 160;

WireFrame render_wire(const Body& body, const Scene& scene, bool shared_edges) {
    std::vector<ScreenVertex> screen(body.positions.size());
    std::vector<std::uint32_t> drawn(shared_edges ? drawn_face_words(body.triangles.size()) : 0);
    std::vector<std::uint16_t> depth(kSide * kSide);
    std::vector<std::uint8_t> levels(kSide * kSide, 0);
    Intensity8Target target{levels, depth, kSide, kSide};
    RenderStats stats{};
    EXPECT_EQ(render(body, scene, {screen, {}, drawn}, target, stats), Status::ok);
    return {levels, stats};
}

// The frame in bands of `rows`, as one RGB565 image (white on black: level 255 or 0).
std::vector<std::uint16_t> render_wire_bands(const Body& body, const Scene& scene, int rows) {
    std::vector<ScreenVertex> screen(body.positions.size());
    std::vector<std::uint32_t> drawn(drawn_face_words(body.triangles.size()));
    std::vector<std::uint16_t> pixels(kSide * static_cast<std::size_t>(rows)), depth(pixels.size());
    std::vector<std::uint32_t> bins(band_bin_entries(body.triangles.size(), kSide, rows));
    const Palette palette = make_palette({255, 255, 255});
    struct Copy {
        std::vector<std::uint16_t> frame = std::vector<std::uint16_t>(kSide * kSide);
        static Status deliver(void* context, const Rgb565Target& band) {
            auto& frame = static_cast<Copy*>(context)->frame;
            const std::size_t first = static_cast<std::size_t>(band.band.begin) * kSide;
            for (std::size_t i = 0; i < static_cast<std::size_t>(band.band.end - band.band.begin) * kSide; ++i) {
                frame[first + i] = band.pixels[i];
            }
            return Status::ok;
        }
    } copy;
    RenderStats stats{};
    Rgb565Target band{pixels, depth, kSide, kSide, &palette, kEveryRow, 0};  // on black, as as_rgb565
    EXPECT_EQ(render_bands(body, scene, {screen, {}, drawn, bins}, band, rows, {&copy, &Copy::deliver}, stats),
              Status::ok);
    return copy.frame;
}

std::vector<std::uint16_t> as_rgb565(const std::vector<std::uint8_t>& levels) {
    const Palette palette = make_palette({255, 255, 255});
    std::vector<std::uint16_t> out(levels.size());
    for (std::size_t i = 0; i < levels.size(); ++i) out[i] = levels[i] == 0 ? 0 : palette.entries[levels[i]];
    return out;
}

TEST(SharedEdges, SameFrameAsEveryOutline) {
    const std::vector<Vec3q16> eyes = {
        {0, 0, 3 * kOneQ16},
        {kOneQ16, kOneQ16, 3 * kOneQ16},
        {-2 * kOneQ16, kOneQ16 / 2, -kOneQ16},
        {0, 4 * kOneQ16, kOneQ16 / 8},
        {kOneQ16 / 8, 0, kOneQ16 / 16},  // inside the body: clipped faces
        {kOneQ16 / 2, kOneQ16 / 3, kOneQ16 * 6 / 5},
    };
    for (const char* name : {"fer/kocka.obj", "real/bunny.obj", "fer/teapot.obj", "fer/frog.obj"}) {
        host::LoadedBody loaded;
        load_body(name, loaded);
        ASSERT_EQ(loaded.body().neighbours.size(), 3 * loaded.body().triangles.size()) << name;
        Body every_outline = loaded.body();
        every_outline.neighbours = {};
        for (const CullMode cull : {CullMode::scene, CullMode::screen, CullMode::none}) {
            for (const Vec3q16& eye : eyes) {
                Scene scene = Scene{};
                scene.mode = ShadeMode::wire;
                scene.cull = cull;
                scene.camera.eye = eye;
                const std::string where = std::string(name) + " cull " + std::to_string(static_cast<int>(cull)) +
                                          " eye " + std::to_string(eye.x) + "," + std::to_string(eye.y) + "," +
                                          std::to_string(eye.z);
                const WireFrame shared = render_wire(loaded.body(), scene, true);
                const WireFrame every = render_wire(every_outline, scene, false);
                ASSERT_EQ(shared.levels, every.levels) << where;
                EXPECT_EQ(shared.stats.drawn, every.stats.drawn) << where;
                EXPECT_EQ(shared.stats.clipped, every.stats.clipped) << where;
                const std::vector<std::uint16_t> whole = as_rgb565(shared.levels);
                for (const int rows : {16, 7, 1}) {
                    ASSERT_EQ(render_wire_bands(loaded.body(), scene, rows), whole) << where << " bands of " << rows;
                }
            }
        }
    }
}

TEST(SharedEdges, ShortStorageIsRefused) {
    host::LoadedBody loaded;
    load_body("fer/kocka.obj", loaded);
    Scene scene = Scene{};
    scene.mode = ShadeMode::wire;
    std::vector<ScreenVertex> screen(loaded.body().positions.size());
    std::vector<std::uint32_t> drawn(1);
    std::vector<std::uint16_t> depth(kSide * kSide);
    std::vector<std::uint8_t> levels(kSide * kSide, 0);
    Intensity8Target target{levels, depth, kSide, kSide};
    RenderStats stats{};
    Body short_neighbours = loaded.body();
    short_neighbours.neighbours = short_neighbours.neighbours.first(35);  // 12 triangles need 36
    EXPECT_EQ(render(short_neighbours, scene, {screen, {}, drawn}, target, stats), Status::storage_too_small);
    host::LoadedBody bunny;
    load_body("real/bunny.obj", bunny);
    std::vector<ScreenVertex> bunny_screen(bunny.body().positions.size());
    EXPECT_EQ(render(bunny.body(), scene, {bunny_screen, {}, drawn}, target, stats), Status::storage_too_small);
    EXPECT_EQ(std::count(levels.begin(), levels.end(), 0), kSide * kSide);  // nothing drawn
}

}  // namespace
}  // namespace fxr
