// Scenes of several bodies (src/frame/arrange.cpp, src/view/minimax.cpp, src/frame/scenes.cpp; host/scene_file.cpp,
// host/reference/scenes.cpp): the scene file, the minimax skips against the plain loop of render() they
// replace (bit-identical), strips, the scene's face numbers and pixel-write counts against
// independent computations, the float reference composited by depth within the accuracy bounds of
// tests/integration/accuracy_test.cpp, and golden frames.
#include <gtest/gtest.h>

#include "accuracy_bounds.hpp"
#include "test_scenes.hpp"

#include "measure/measure_targets.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

#include "compare_command.hpp"
#include "file_io.hpp"
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include "frame_hash.hpp"
#include "png.hpp"
#include "options.hpp"
#include "reference/scenes.hpp"
#include "scene_file.hpp"
#include <fxr/target.hpp>
#include "test_bodies.hpp"

namespace fxr::host {
namespace {
using namespace fxr::detail;  // the core's internals under test

std::string scene_path(const std::string& name) { return std::string(FXR_TEST_DATA) + "/scenes/" + name; }

void load_scene(const std::string& name, LoadedScene& scene) {
    const auto loaded = scene.load(scene_path(name), RenderOptions{}.color, BodyOptions{}, {}, false);
    ASSERT_TRUE(loaded) << loaded.error();
}

std::int32_t q16(std::string_view decimal) { return *parse_q16(decimal); }

// ---- the scene file ----

TEST(SceneFile, BodiesDefaultsAndComments) {
    const std::string text =
        "# a scene\n\nbody a.obj\r\n  body sub/b.obj scale 0.5 at 1,-2,0.25 color 00ff80  # note\n"
        "\tbody /abs/c.obj color FFFFFF scale 2\n";
    std::vector<SceneFileBody> bodies;
    const auto parsed = parse_scene(text, "dir/x.scene", bodies);
    ASSERT_TRUE(parsed) << parsed.error();
    ASSERT_EQ(bodies.size(), 3u);
    EXPECT_EQ(bodies[0].model, "dir/a.obj");
    EXPECT_EQ(bodies[0].line, 3);
    EXPECT_EQ(bodies[0].placement.scale.raw, kOneQ16);
    EXPECT_EQ(bodies[0].placement.offset, (Vec3q16{0, 0, 0}));
    EXPECT_FALSE(bodies[0].color);
    EXPECT_EQ(bodies[1].model, "dir/sub/b.obj");
    EXPECT_EQ(bodies[1].line, 4);
    EXPECT_EQ(bodies[1].placement.scale.raw, kOneQ16 / 2);
    EXPECT_EQ(bodies[1].placement.offset, (Vec3q16{kOneQ16, -2 * kOneQ16, kOneQ16 / 4}));
    EXPECT_EQ(bodies[1].color, (Rgb888{0x00, 0xFF, 0x80}));
    EXPECT_EQ(bodies[2].model, "/abs/c.obj");
    EXPECT_EQ(bodies[2].placement.scale.raw, 2 * kOneQ16);
    EXPECT_EQ(bodies[2].color, (Rgb888{0xFF, 0xFF, 0xFF}));
}

TEST(SceneFile, ErrorsNameTheFileAndLine) {
    const std::pair<const char*, const char*> cases[] = {
        {"body a.obj\nshape b.obj\n", "x.scene:2: unknown statement 'shape'"},
        {"body\n", "x.scene:1: body needs a model path"},
        {"body a.obj scale\n", "x.scene:1: scale needs a value"},
        {"body a.obj scale 0\n", "x.scene:1: bad value for scale: '0'"},
        {"body a.obj scale -1\n", "x.scene:1: bad value for scale: '-1'"},
        {"body a.obj scale 1024.0001\n", "x.scene:1: bad value for scale: '1024.0001'"},
        {"\nbody a.obj at 1,2\n", "x.scene:2: bad value for at: '1,2'"},
        {"body a.obj at 2000,0,0\n", "x.scene:1: bad value for at: '2000,0,0'"},
        {"body a.obj color red\n", "x.scene:1: bad value for color: 'red'"},
        {"body a.obj scale 1 scale 2\n", "x.scene:1: scale given twice"},
        {"body a.obj size 2\n", "x.scene:1: unknown setting 'size'"},
        {"# nothing\n\n", "x.scene: no body in the scene"},
        {"", "x.scene: no body in the scene"},
    };
    for (const auto& [text, message] : cases) {
        std::vector<SceneFileBody> bodies;
        const auto parsed = parse_scene(text, "x.scene", bodies);
        ASSERT_FALSE(parsed) << text;
        EXPECT_EQ(parsed.error().find(message), 0u) << "'" << text << "' gave: " << parsed.error();
    }
    std::string many;
    for (std::size_t i = 0; i <= kMaxSceneBodies; ++i) many += "body a.obj\n";
    std::vector<SceneFileBody> bodies;
    const auto parsed = parse_scene(many, "x.scene", bodies);
    ASSERT_FALSE(parsed);
    EXPECT_EQ(parsed.error().find("x.scene:257: more than 256 bodies"), 0u) << parsed.error();
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

TEST(SceneFile, LoadErrorsCarryTheSceneLine) {
    const std::string dir = testing::TempDir();
    const std::string kocka = test::model_path("fer/kocka.obj");
    write_text(dir + "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
    const std::pair<std::string, std::string> cases[] = {
        {"body " + kocka + "\nbody missing.obj\n", "load.scene:2: " + dir + "missing.obj: "},
        {"body bad.obj\n", "load.scene:1: " + dir + "bad.obj:4: face index out of range"},
        {"body " + kocka + " scale 1024 at 1024,0,0\n", "load.scene:1: the body reaches beyond +-1024 units"},
    };
    for (const auto& [text, message] : cases) {
        write_text(dir + "load.scene", text);
        LoadedScene scene;
        const auto loaded = scene.load(dir + "load.scene", {255, 255, 255}, BodyOptions{}, {}, false);
        ASSERT_FALSE(loaded);
        EXPECT_EQ(loaded.error().find(dir + message), 0u) << loaded.error();
    }
    LoadedScene scene;
    const auto loaded = scene.load(dir + "no-such.scene", {255, 255, 255}, BodyOptions{}, {}, false);
    ASSERT_FALSE(loaded);
    EXPECT_NE(loaded.error().find("no-such.scene"), std::string::npos) << loaded.error();
}

// A file named on several lines (by two paths) is prepared once: one body shared, its arrays the
// only arena kept, each line its own arranged positions; the frames are those of two loads.
TEST(SceneFile, OneFileNamedTwiceIsPreparedOnce) {
    const std::string dir = testing::TempDir();
    const std::string bunny = test::model_path("real/bunny.obj");
    write_text(dir + "twice.scene",
               "body " + bunny + " at -1,0,0\nbody " + test::model_path("real/../real/bunny.obj") + " at 1,0,0\n");
    LoadedScene scene;
    const auto loaded = scene.load(dir + "twice.scene", {255, 255, 255}, BodyOptions{}, {}, false);
    ASSERT_TRUE(loaded) << loaded.error();
    ASSERT_EQ(scene.bodies().size(), 2u);
    std::vector<std::string> paths;
    const std::vector<const LoadedBody*> prepared = scene.prepared_bodies(paths);
    ASSERT_EQ(prepared.size(), 1u);
    EXPECT_EQ(paths[0], bunny);
    // The body's arrays alone: below half of the arena body_needs asked for.
    LoadedBody whole;
    const auto text = read_file(bunny);
    ASSERT_TRUE(text) << text.error();
    const auto whole_loaded = whole.load(*text, bunny);
    ASSERT_TRUE(whole_loaded) << whole_loaded.error();
    EXPECT_LT(prepared[0]->arena_bytes(), whole.arena_bytes() / 2);
    const std::size_t vertices = prepared[0]->vertex_count();
    EXPECT_EQ(scene.held_bytes(), prepared[0]->arena_bytes() + 2 * vertices * sizeof(Vec3q16));
    // The kept body is the body: the same arrays as a whole load.
    EXPECT_TRUE(std::equal(prepared[0]->body().positions.begin(), prepared[0]->body().positions.end(),
                           whole.body().positions.begin(), whole.body().positions.end()));
    EXPECT_TRUE(std::equal(prepared[0]->body().neighbours.begin(), prepared[0]->body().neighbours.end(),
                           whole.body().neighbours.begin(), whole.body().neighbours.end()));
    EXPECT_TRUE(prepared[0]->raw_positions().empty());
}

// four.scene's cube (kocka.obj, 0..1 on each axis, placed at exactly [-1,1]) at scale 0.3 about
// (0.95, 0.55, -0.45): its box is the offset +- the scale, in the values the file's decimals parse to.
TEST(SceneFile, LoadArrangesEachBody) {
    LoadedScene scene;
    load_scene("four.scene", scene);
    ASSERT_EQ(scene.bodies().size(), 4u);
    const SceneBody& cube = scene.bodies()[1];
    const std::int32_t s = q16("0.3");
    EXPECT_EQ(cube.box.min, (Vec3q16{q16("0.95") - s, q16("0.55") - s, q16("-0.45") - s}));
    EXPECT_EQ(cube.box.max, (Vec3q16{q16("0.95") + s, q16("0.55") + s, q16("-0.45") + s}));
    EXPECT_EQ(cube.palette->entries, make_palette({0x7f, 0xc9, 0x7f}).entries);
    EXPECT_EQ(scene.bodies()[3].palette->entries, make_palette(RenderOptions{}.color).entries);  // no colour given
    EXPECT_EQ(scene.max_vertices(), scene.bodies()[0].body.positions.size());                    // the bunny
}

// Under RGB lighting each body's colour is a material of its own: white lights give each body its
// palette's colours within a level or two a channel (the palette rounds once from the colour, the
// material's terms from the coefficients), and a body's colour tints no other body.
TEST(SceneFile, RgbLightingTintsEachBodyByItsColour) {
    LoadedScene palette, rgb;
    const auto one_channel = palette.load(scene_path("four.scene"), RenderOptions{}.color, BodyOptions{}, {}, false);
    ASSERT_TRUE(one_channel) << one_channel.error();
    const auto three_channels = rgb.load(scene_path("four.scene"), RenderOptions{}.color, BodyOptions{}, {}, true);
    ASSERT_TRUE(three_channels) << three_channels.error();
    ASSERT_EQ(rgb.bodies()[1].body.materials.size(), 1u);
    EXPECT_EQ(rgb.bodies()[1].body.materials[0].diffuse_k[1], Q15{(0xc9 * kOneQ15 + 127) / 255});
    RenderOptions one, three;
    one.width = three.width = one.height = three.height = 120;
    ASSERT_TRUE(parse_render_options(std::vector<std::string_view>{"--rgb"}, three));
    Frame a, b;
    SceneStats stats;
    ASSERT_TRUE(render_scene_frame(palette, one, DrawOrder::nearest_first, false, a, stats));
    ASSERT_TRUE(render_scene_frame(rgb, three, DrawOrder::nearest_first, false, b, stats));
    std::size_t covered = 0, far = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        if (a.pixels[i] == pack_rgb565(RenderOptions{}.background)) continue;
        ++covered;
        const Rgb888 p = expand_rgb565(a.pixels[i]), q = expand_rgb565(b.pixels[i]);
        const auto gap = [](int x, int y) { return x > y ? x - y : y - x; };
        if (gap(p.r, q.r) > 16 || gap(p.g, q.g) > 16 || gap(p.b, q.b) > 16) ++far;
    }
    EXPECT_GT(covered, 1500u);
    EXPECT_LT(far, covered / 100);  // the same colours where the palette's and the material's rounding agree
}

// ---- the core: what the minimax checks skip changes nothing ----

struct Scratch {
    std::vector<ScreenVertex> screen;
    std::vector<std::uint16_t> intensities;
    std::vector<SceneBodyState> states;
    std::vector<std::uint32_t> order;
    std::vector<std::uint16_t> depth_before;
    SceneScratch view;
    Scratch(const LoadedScene& scene, std::size_t count_pixels = 0)
        : screen(scene.max_vertices()),
          intensities(kChannels * scene.max_vertices()),
          states(scene.bodies().size()),
          order(scene.bodies().size()),
          depth_before(count_pixels),
          view{{screen, intensities}, states, order, depth_before} {}
};

struct Frame565 {
    std::vector<std::uint16_t> pixels, depth;
    Rgb565Target target;
    Frame565(int width, int height, const Palette& palette)
        : pixels(static_cast<std::size_t>(width * height)), depth(pixels.size()), target{pixels, depth,    width,
                                                                                         height, &palette, kEveryRow,
                                                                                         0x1234} {
        target.clear();
    }
};

const Palette kGrey = make_palette({128, 128, 128});

// The bodies drawn one after another by render() alone, in `order`, in the scene's bounds: what
// render_scene does without its minimax checks.
std::vector<std::uint16_t> plain_frame(const LoadedScene& scene, const Scene& given,
                                       std::span<const std::uint32_t> order, int width, int height) {
    Scene bounded = given;
    bounded.bounds = scene_bounds(scene.bodies());
    Frame565 frame(width, height, kGrey);
    Scratch scratch(scene);
    for (const std::uint32_t k : order) {
        const SceneBody& body = scene.bodies()[k];
        frame.target.palette = body.palette;
        RenderStats stats{};
        EXPECT_EQ(render(body.body, bounded, scratch.view.frame, frame.target, stats), Status::ok);
    }
    return frame.pixels;
}

std::vector<std::uint16_t> scene_frame(const LoadedScene& scene, const Scene& given, DrawOrder order, int width,
                                       int height, SceneStats& stats,
                                       std::vector<std::uint32_t>* drawn_order = nullptr) {
    Frame565 frame(width, height, kGrey);
    Scratch scratch(scene);
    EXPECT_EQ(render_scene(scene.bodies(), given, order, scratch.view, frame.target, stats), Status::ok);
    if (drawn_order) *drawn_order = scratch.order;
    return frame.pixels;
}

// A camera, and the culling method it is used with.
struct Shot {
    Camera camera;
    CullMode cull = CullMode::scene;
};

Scene camera_scene(const Shot& shot, ShadeMode mode) {
    Scene scene = Scene{};
    scene.camera = shot.camera;
    scene.cull = shot.cull;
    scene.mode = mode;
    return scene;
}

// The ring's eye at its centre, turned towards `azimuth_deg`.
Camera inside_ring(double azimuth_deg, std::int32_t fov_q16) {
    const double a = azimuth_deg * std::acos(-1.0) / 180;
    const auto to = [](double v) { return static_cast<std::int32_t>(std::lround(v * kOneQ16)); };
    return test::camera_of({0, to(0.2), 0}, {to(1.2 * std::cos(a)), 0, to(1.2 * std::sin(a))}, {0, kOneQ16, 0},
                           fov_q16);
}

struct SceneCase {
    const char* file;
    std::vector<Shot> shots;
    bool eye_inside;  // among the bodies (near-plane clipping, bodies behind the eye)
};

std::vector<SceneCase> scene_cases() {
    std::vector<Shot> outside;
    const Camera standard = Scene{}.camera;
    for (const Vec3q16& eye : grid_eyes(standard, 6)) outside.push_back({{eye, standard.target, standard.up}});
    std::vector<Shot> inside;
    for (int k = 0; k < 6; ++k) inside.push_back({inside_ring(60.0 * k + 7, k % 2 == 0 ? q16("70") : 0)});
    // Inside the bunny, looking out past its faces (cull none: they are seen from behind), which
    // near-plane clipping cuts.
    inside.push_back(
        {test::camera_of({q16("1.2"), q16("0.05"), 0}, {q16("1.2"), q16("0.05"), kOneQ16}, {0, kOneQ16, 0}, q16("90")),
         CullMode::none});
    return {{"four.scene", outside, false}, {"ring.scene", inside, true}};
}

TEST(SceneRender, SkipsAndOrderChangeNoPixel) {
    std::uint32_t skipped = 0, clipped = 0, cases = 0;
    for (const SceneCase& c : scene_cases()) {
        LoadedScene scene;
        load_scene(c.file, scene);
        std::vector<std::uint32_t> given(scene.bodies().size());
        std::iota(given.begin(), given.end(), 0u);
        for (const Shot& shot : c.shots) {
            for (const ShadeMode mode : {ShadeMode::wire, ShadeMode::flat, ShadeMode::gouraud, ShadeMode::phong}) {
                const Scene s = camera_scene(shot, mode);
                const Camera& camera = shot.camera;
                const int width = mode == ShadeMode::flat ? 97 : 160, height = mode == ShadeMode::flat ? 61 : 120;
                SceneStats as_given{}, nearest{};
                std::vector<std::uint32_t> order;
                const auto given_frame = scene_frame(scene, s, DrawOrder::as_given, width, height, as_given);
                const auto nearest_frame =
                    scene_frame(scene, s, DrawOrder::nearest_first, width, height, nearest, &order);
                const std::string what = std::string(c.file) + " eye " + std::to_string(camera.eye.x) + "," +
                                         std::to_string(camera.eye.y) + "," + std::to_string(camera.eye.z) + " " +
                                         std::string(kModeNames[static_cast<std::size_t>(mode)]);
                EXPECT_EQ(given_frame, plain_frame(scene, s, given, width, height)) << what;
                EXPECT_EQ(nearest_frame, plain_frame(scene, s, order, width, height)) << what;
                // No body touches another and no two surfaces lie within a depth step (1/65536 of
                // the depth range) of each other, so the order decides no pixel.
                EXPECT_EQ(nearest_frame, given_frame) << what;
                if (mode == ShadeMode::wire) {
                    EXPECT_EQ(order, given) << "wire keeps the order as given";
                }
                EXPECT_EQ(nearest.faces.triangles + nearest.faces_skipped, scene.triangles()) << what;
                EXPECT_EQ(nearest.faces.culled + nearest.faces.rejected + nearest.faces.drawn, nearest.faces.triangles);
                EXPECT_EQ(nearest.bodies, scene.bodies().size());
                skipped += nearest.bodies_skipped;
                clipped += nearest.faces.clipped;
                ++cases;
            }
        }
    }
    // Inside the ring, the bodies behind the eye and beside the view are skipped; inside the bunny
    // faces are clipped.
    EXPECT_GT(skipped, cases);
    EXPECT_GT(clipped, 0u);
}

TEST(SceneRender, BandsAreBitIdenticalToTheWholeFrame) {
    for (const SceneCase& c : scene_cases()) {
        LoadedScene scene;
        load_scene(c.file, scene);
        const Scene s = camera_scene(c.shots[1], ShadeMode::gouraud);
        SceneStats whole{};
        const auto expected = scene_frame(scene, s, DrawOrder::nearest_first, 240, 240, whole);
        for (const int rows : {16, 7, 1}) {
            std::vector<std::uint16_t> frame(expected.size()), band_pixels(240u * static_cast<std::size_t>(rows)),
                band_depth(band_pixels.size());
            struct Copy {
                std::vector<std::uint16_t>& frame;
                static Status deliver(void* context, const Rgb565Target& band) {
                    auto& self = *static_cast<Copy*>(context);
                    std::copy(band.pixels.begin(), band.pixels.begin() + (band.band.end - band.band.begin) * band.width,
                              self.frame.begin() + band.band.begin * band.width);
                    return Status::ok;
                }
            } copy{frame};
            Scratch scratch(scene);
            SceneStats banded{};
            Rgb565Target band{band_pixels, band_depth, 240, 240, &kGrey, kEveryRow, 0x1234};
            ASSERT_EQ(render_scene_bands(scene.bodies(), s, DrawOrder::nearest_first, scratch.view, band, rows,
                                         {&copy, &Copy::deliver}, banded),
                      Status::ok);
            EXPECT_EQ(frame, expected) << c.file << " " << rows << "-row bands";
            EXPECT_EQ(banded.faces.drawn, whole.faces.drawn);
            EXPECT_EQ(banded.faces.culled, whole.faces.culled);
            EXPECT_EQ(banded.bodies_skipped, whole.bodies_skipped);
            const std::uint32_t bands = static_cast<std::uint32_t>((240 + rows - 1) / rows);
            EXPECT_EQ(banded.band_passes + banded.band_passes_skipped, (banded.bodies - banded.bodies_skipped) * bands);
            EXPECT_GT(banded.band_passes_skipped, 0u) << c.file << " " << rows;
        }
    }
}

// The FaceIdTarget's scene-wide numbers against a composite made without a shared buffer: each body
// alone in its own FaceIdTarget, then per pixel the nearest (first drawn on a tie, as LESS keeps it).
TEST(SceneRender, FaceNumbersAreTheScenes) {
    for (const SceneCase& c : scene_cases()) {
        LoadedScene scene;
        load_scene(c.file, scene);
        const Scene s = camera_scene(c.shots[2], ShadeMode::flat);
        const std::size_t pixels = 160 * 120;
        std::vector<std::uint32_t> faces(pixels);
        std::vector<std::uint16_t> depth(pixels);
        FaceIdTarget target{faces, depth, 160, 120};
        target.clear();
        Scratch scratch(scene);
        SceneStats stats{};
        ASSERT_EQ(render_scene(scene.bodies(), s, DrawOrder::nearest_first, scratch.view, target, stats), Status::ok);

        Scene bounded = s;
        bounded.bounds = scene_bounds(scene.bodies());
        std::vector<std::uint32_t> expected(pixels, kNoFace);
        std::vector<std::uint16_t> nearest(pixels, kDepthFar);
        std::vector<std::uint32_t> first(scene.bodies().size(), 0);
        for (std::size_t k = 1; k < first.size(); ++k) {
            first[k] = first[k - 1] + static_cast<std::uint32_t>(scene.bodies()[k - 1].body.triangles.size());
        }
        for (const std::uint32_t k : scratch.order) {
            std::vector<std::uint32_t> own(pixels);
            std::vector<std::uint16_t> own_depth(pixels);
            FaceIdTarget alone{own, own_depth, 160, 120};
            alone.clear();
            RenderStats body_stats{};
            ASSERT_EQ(render(scene.bodies()[k].body, bounded, scratch.view.frame, alone, body_stats), Status::ok);
            for (std::size_t i = 0; i < pixels; ++i) {
                if (own_depth[i] >= nearest[i]) continue;
                nearest[i] = own_depth[i];
                expected[i] = first[k] + own[i];
            }
        }
        EXPECT_EQ(faces, expected) << c.file;
        EXPECT_EQ(depth, nearest) << c.file;
    }
}

// The pixel writes of SceneStats against a count made body by body with copies of the depth buffer.
TEST(SceneRender, PixelWritesCountedAsEachBodyWrites) {
    LoadedScene scene;
    load_scene("four.scene", scene);
    const Scene s = camera_scene({Scene{}.camera}, ShadeMode::gouraud);
    SceneStats stats[2]{};
    const DrawOrder orders[2] = {DrawOrder::as_given, DrawOrder::nearest_first};
    for (int o = 0; o < 2; ++o) {
        Frame565 frame(240, 240, kGrey);
        Scratch scratch(scene, frame.pixels.size());
        ASSERT_EQ(render_scene(scene.bodies(), s, orders[o], scratch.view, frame.target, stats[o]), Status::ok);

        Scene bounded = s;
        bounded.bounds = scene_bounds(scene.bodies());
        Frame565 plain(240, 240, kGrey);
        std::uint64_t won = 0;
        for (const std::uint32_t k : scratch.order) {
            const std::vector<std::uint16_t> before = plain.depth;
            RenderStats body_stats{};
            ASSERT_EQ(render(scene.bodies()[k].body, bounded, scratch.view.frame, plain.target, body_stats),
                      Status::ok);
            for (std::size_t i = 0; i < before.size(); ++i) won += plain.depth[i] != before[i] ? 1u : 0u;
        }
        std::uint64_t covered = 0;
        for (const std::uint16_t d : plain.depth) covered += d != kDepthFar ? 1u : 0u;
        EXPECT_EQ(stats[o].pixels_won, won);
        EXPECT_EQ(stats[o].pixels_overwritten, won - covered);
    }
    // The file lists the bunny before the teddy in front of it: drawn as given, the teddy writes over
    // the bunny (511 pixels at the default view); nearest first, the bunny's hidden pixels fail the
    // depth test.
    EXPECT_GT(stats[0].pixels_overwritten, 300u);
    EXPECT_EQ(stats[1].pixels_overwritten, 0u);
    EXPECT_EQ(stats[0].pixels_won - stats[1].pixels_won, stats[0].pixels_overwritten - stats[1].pixels_overwritten);
}

// turned_body (the eye and the lights turned the other way) shows what turning the body itself
// shows (arrange_body's turn, positions and normals rotated): the same frame within the roundings
// of the two ways, under a point light, a directional light and a specular term, in each filled
// mode. Turning the eye alone (orbited) is another frame: the light turns with the body.
TEST(SceneRender, TurnedBodyIsTheBodyTurnedUnderFixedLights) {
    host::LoadedBody teddy;
    test::load_body("fer/teddy.obj", teddy);
    const Body& placed = teddy.body();
    test::ArrangedBuffers arranged(placed);
    constexpr int kSide = 96;
    const auto frame_of = [&](const Body& body, const Scene& scene) {
        std::vector<std::uint16_t> pixels(kSide * kSide), depth(kSide * kSide);
        std::vector<ScreenVertex> screen(body.positions.size());
        std::vector<std::uint16_t> intensities(intensity_entries(body, scene));
        Rgb565Target target{pixels, depth, kSide, kSide};
        target.clear();
        EXPECT_EQ(render(body, scene, {screen, intensities}, target), Status::ok);
        return pixels;
    };
    const auto far_apart = [](const std::vector<std::uint16_t>& a, const std::vector<std::uint16_t>& b) {
        int count = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            const Rgb888 x = expand_rgb565(a[i]), y = expand_rgb565(b[i]);
            count += std::abs(x.r - y.r) > 16 || std::abs(x.g - y.g) > 16 || std::abs(x.b - y.b) > 16 ? 1 : 0;
        }
        return count;
    };
    for (const ShadeMode mode : {ShadeMode::flat, ShadeMode::gouraud, ShadeMode::phong}) {
        Scene scene;
        scene.mode = mode;
        scene.bounds = placed.bounds;  // one depth range for both ways
        scene.lighting.lights[1] = directional_light({1_q16, 0_q16, -1_q16}, 120);
        scene.lighting.light_count = 2;
        scene.lighting.specular_k = 0.3_q15;
        scene.lighting.shininess = 8;
        for (const Q16 degrees : {Q16{30 << 16}, Q16{135 << 16}, Q16{-100 << 16}}) {
            Body turned{};
            ASSERT_EQ(arrange_body(placed, {1_q16, {}, degrees}, arranged.storage(), turned), Status::ok);
            const std::vector<std::uint16_t> body_turned = frame_of(turned, scene);
            const std::vector<std::uint16_t> scene_turned = frame_of(placed, turned_body(scene, degrees));
            Scene eye_only = scene;
            eye_only.camera = orbited(scene.camera, Q16{-degrees.raw});
            const std::vector<std::uint16_t> eye_turned = frame_of(placed, eye_only);
            // Edges move by a pixel where the two roundings differ: at most 3 % of the frame.
            const int mode_number = static_cast<int>(mode);
            EXPECT_LT(far_apart(body_turned, scene_turned), kSide * kSide * 3 / 100)
                << mode_number << " " << degrees.raw;
            EXPECT_GT(far_apart(body_turned, eye_turned), 4 * far_apart(body_turned, scene_turned) + 100)
                << mode_number << " " << degrees.raw;
        }
    }
}

TEST(SceneRender, Errors) {
    LoadedScene scene;
    load_scene("four.scene", scene);
    const Scene s = Scene{};
    Frame565 frame(64, 64, kGrey);
    SceneStats stats{};
    {
        Scratch scratch(scene);
        scratch.view.order = scratch.view.order.first(2);
        EXPECT_EQ(render_scene(scene.bodies(), s, DrawOrder::nearest_first, scratch.view, frame.target, stats),
                  Status::storage_too_small);
    }
    {
        Scratch scratch(scene, 10);  // depth_before shorter than the target
        EXPECT_EQ(render_scene(scene.bodies(), s, DrawOrder::nearest_first, scratch.view, frame.target, stats),
                  Status::storage_too_small);
    }
    // Bodies 2000 units apart: the scene's sphere exceeds the 1024 units make_view takes.
    std::vector<SceneBody> far(scene.bodies().begin(), scene.bodies().begin() + 2);
    far[0].box = {{-kMaxSceneQ16, 0, 0}, {-kMaxSceneQ16 + kOneQ16, kOneQ16, kOneQ16}};
    far[1].box = {{kMaxSceneQ16 - kOneQ16, 0, 0}, {kMaxSceneQ16, kOneQ16, kOneQ16}};
    Scratch scratch(scene);
    EXPECT_EQ(render_scene(far, s, DrawOrder::nearest_first, scratch.view, frame.target, stats), Status::out_of_range);
    // Lighting out of range fails as render() fails, even when every body is skipped (behind the eye).
    Scene bad = s;
    bad.camera = {{0, 0, 5 * kOneQ16}, {0, 0, 10 * kOneQ16}, {0, kOneQ16, 0}};
    EXPECT_EQ(render_scene(scene.bodies(), bad, DrawOrder::nearest_first, scratch.view, frame.target, stats),
              Status::ok);
    EXPECT_EQ(stats.bodies_skipped, 4u);
    bad.lighting.ambient_level[0] = 256;
    EXPECT_EQ(render_scene(scene.bodies(), bad, DrawOrder::nearest_first, scratch.view, frame.target, stats),
              Status::out_of_range);
    // No bodies: nothing drawn.
    Frame565 empty(8, 8, kGrey);
    EXPECT_EQ(render_scene({}, s, DrawOrder::nearest_first, scratch.view, empty.target, stats), Status::ok);
    EXPECT_EQ(empty.pixels, std::vector<std::uint16_t>(64, 0x1234));
}

// ---- against the float reference ----

// The core's levels, coverage and faces of a scene, as compare_command's render_levels for one body.
LevelFrame scene_levels(const LoadedScene& scene, const Scene& s, int width, int height) {
    LevelFrame frame;
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    frame.width = width;
    frame.height = height;
    frame.levels.assign(pixels, 0);
    frame.faces.assign(pixels, kNoFace);
    std::vector<std::uint16_t> depth(pixels);
    Scratch scratch(scene);
    SceneStats stats{};
    FaceIdTarget faces{frame.faces, depth, width, height};
    faces.clear();
    EXPECT_EQ(render_scene(scene.bodies(), s, DrawOrder::nearest_first, scratch.view, faces, stats), Status::ok);
    Intensity8Target levels{frame.levels, depth, width, height};
    levels.clear();
    EXPECT_EQ(render_scene(scene.bodies(), s, DrawOrder::nearest_first, scratch.view, levels, stats), Status::ok);
    frame.covered.assign(pixels, 0);
    for (std::size_t i = 0; i < pixels; ++i) {
        frame.covered[i] = (s.mode == ShadeMode::wire ? frame.levels[i] != 0 : depth[i] != kDepthFar) ? 1 : 0;
    }
    return frame;
}

TEST(SceneAccuracy, WithinTheBoundsOfOneBody) {
    for (const SceneCase& c : scene_cases()) {
        LoadedScene scene;
        load_scene(c.file, scene);
        const RenderOptions defaults;
        std::vector<ReferenceSceneBody> reference;
        const auto loaded = load_reference_scene(scene.lines(), defaults.color, BodyOptions{}, reference);
        ASSERT_TRUE(loaded) << loaded.error();
        // The reference maps depth over the work space's sphere (host/reference/camera.cpp), the core over the
        // scene's: the same order of depths wherever both hold the scene.
        for (const SceneBody& body : scene.bodies()) {
            for (const Vec3q16& p : body.body.positions) {
                ASSERT_LE(dot64(p, p), std::int64_t{kWorkSpaceBounds.radius_q16} * kWorkSpaceBounds.radius_q16)
                    << c.file;
            }
        }
        for (std::size_t e = 0; e < c.shots.size(); e += 2) {
            for (const ShadeMode mode : {ShadeMode::flat, ShadeMode::gouraud, ShadeMode::phong, ShadeMode::wire}) {
                const Scene s = camera_scene(c.shots[e], mode);
                const std::string what = std::string(c.file) + " camera " + std::to_string(e) + " " +
                                         std::string(kModeNames[static_cast<std::size_t>(mode)]);
                const LevelFrame core = scene_levels(scene, s, 240, 240);
                ReferenceSceneFrame ref;
                ASSERT_EQ(render_reference_scene(reference, s, 240, 240, defaults.background, ref), Status::ok);
                std::vector<std::uint8_t> ref_levels, ref_covered;
                reference_levels(ref.frame, ref_levels, ref_covered);
                const LevelMetrics m = compare_levels(240, 240, {core.levels, core.covered, core.faces},
                                                      {ref_levels, ref_covered, ref.frame.face},
                                                      IllConditioned{ref.thin_faces, {}});
                const double covered = static_cast<double>(m.covered_int);
                EXPECT_GT(m.covered_int, 1000u) << what;
                // Vertices: each body's projected by the core (in the scene's view) against the reference.
                View view{};
                Scene bounded = s;
                bounded.bounds = scene_bounds(scene.bodies());
                ASSERT_EQ(make_view(bounded.camera, {240, 240}, *bounded.bounds, view), Status::ok);
                double worst_px = 0;
                std::size_t vertex = 0, drawable_mismatch = 0;
                for (const SceneBody& body : scene.bodies()) {
                    for (const Vec3q16& p : body.body.positions) {
                        const ScreenVertex sv = project(view, p);
                        const glm::dvec2 r = ref.frame.projected[vertex++];
                        const bool ref_drawable = !std::isnan(r.x);
                        drawable_mismatch += sv.drawable != ref_drawable ? 1 : 0;
                        if (!sv.drawable || !ref_drawable) continue;
                        worst_px = std::max(worst_px, std::hypot(sv.x_q8 / 256.0 - r.x, sv.y_q8 / 256.0 - r.y));
                    }
                }
                EXPECT_EQ(vertex, ref.frame.projected.size());
                // From inside the ring (the eye inside the scene's sphere) a vertex a few 1/64 unit
                // from the eye moves by pixels for 2^-16 of view space, as for one body.
                if (!c.eye_inside) {
                    EXPECT_LE(worst_px, 1.0 / 64) << what;
                    EXPECT_EQ(drawable_mismatch, 0u) << what;
                }
                test::expect_within_pixel_bounds(m, mode, covered, what);
                if (mode == ShadeMode::wire) continue;
                RenderOptions options;
                options.scene = s;
                host::Frame frame;
                SceneStats stats{};
                ASSERT_TRUE(render_scene_frame(scene, options, DrawOrder::nearest_first, false, frame, stats));
                EXPECT_GE(compare_images(frame.pixels, ref.frame.rgb565, ref.frame.rgb888).within_565,
                          test::kMinWithinRgb565)
                    << what;
            }
        }
    }
}

// ---- golden frames (as tests/integration/golden_test.cpp: FXR_UPDATE_GOLDEN=1 rewrites them) ----

struct GoldenScene {
    const char* name;  // tests/golden/NAME.{txt,png}
    const char* file;
    ShadeMode mode;
    Camera camera;
    int width, height;
};

void PrintTo(const GoldenScene& g, std::ostream* os) { *os << g.name; }

class SceneGolden : public testing::TestWithParam<GoldenScene> {};

TEST_P(SceneGolden, FrameMatchesReviewedImage) {
    const GoldenScene& g = GetParam();
    LoadedScene scene;
    load_scene(g.file, scene);
    RenderOptions options;
    options.scene.mode = g.mode;
    options.scene.camera = g.camera;
    options.width = g.width;
    options.height = g.height;
    host::Frame frame;
    SceneStats stats{};
    ASSERT_TRUE(render_scene_frame(scene, options, DrawOrder::nearest_first, false, frame, stats));
    const std::string actual = "fnv1a64 " + test::hex64(frame_hash(frame.pixels)) + "\n";
    const std::string stem = std::string(FXR_GOLDEN_DIR) + "/" + g.name;
    if (std::getenv("FXR_UPDATE_GOLDEN") != nullptr) {
        const auto image = write_file_atomic(stem + ".png", encode_png(frame.pixels, frame.width, frame.height));
        ASSERT_TRUE(image) << image.error();
        const auto hash =
            write_file_atomic(stem + ".txt", {reinterpret_cast<const unsigned char*>(actual.data()), actual.size()});
        ASSERT_TRUE(hash) << hash.error();
        return;
    }
    const auto expected = read_file(stem + ".txt");
    ASSERT_TRUE(expected) << expected.error();
    if (*expected != actual) {
        const std::string review = testing::TempDir() + g.name + ".actual.png";
        static_cast<void>(write_file_atomic(review, encode_png(frame.pixels, frame.width, frame.height)));
        FAIL() << g.name << ": frame " << actual << "differs from the reviewed " << *expected << "the new frame is in "
               << review;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, SceneGolden,
    testing::Values(GoldenScene{"scene_four_gouraud", "four.scene", ShadeMode::gouraud, Scene{}.camera, 240, 240},
                    GoldenScene{"scene_ring_flat", "ring.scene", ShadeMode::flat,
                                test::camera_of({0, 16384, 0}, {78643, 0, 0}, {0, kOneQ16, 0}, 70 * kOneQ16), 320,
                                240}),
    [](const testing::TestParamInfo<GoldenScene>& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace fxr::host
