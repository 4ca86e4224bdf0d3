// fxr view's controls without a window: what each event does to the view, and that the command
// line `p` prints renders, through fxr render's own parser, the frame the view shows.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "view_state.hpp"

namespace fxr::host {
namespace {

ViewState parsed(std::vector<std::string_view> args, int* zoom_out = nullptr) {
    ViewState state;
    int zoom = -1;
    const auto read = parse_view_args(args, state, zoom);
    EXPECT_TRUE(read) << read.error();
    if (zoom_out != nullptr) *zoom_out = zoom;
    return state;
}

ViewUpdate after(const ViewState& s, ViewEvent::Kind kind, int dx = 0, int dy = 0) {
    ViewEvent e{kind};
    e.dx = dx;
    e.dy = dy;
    e.notches = dx;
    return apply_view_event(s, e);
}

ViewUpdate pressed(const ViewState& s, ViewKey key) {
    ViewEvent e{ViewEvent::Kind::key};
    e.key = key;
    return apply_view_event(s, e);
}

double units(std::int32_t q16) { return q16 / 65536.0; }
double distance(const Vec3q16& a, const Vec3q16& b) {
    return std::hypot(units(a.x - b.x), units(a.y - b.y), units(a.z - b.z));
}

// The words of a line render_command_line printed (single quotes as a shell reads them).
std::vector<std::string> shell_words(const std::string& line) {
    std::vector<std::string> words;
    std::string word;
    bool quoted = false, any = false;
    for (const char c : line) {
        if (c == '\'') {
            quoted = !quoted;
            any = true;
        } else if (c == ' ' && !quoted) {
            if (any) words.push_back(word);
            word.clear();
            any = false;
        } else {
            word += c;
            any = true;
        }
    }
    if (any) words.push_back(word);
    return words;
}

// The frame fxr render makes of the command line `p` prints for `state`, and the view's frame.
void expect_command_line_renders_view(const ViewState& state) {
    const std::string line = render_command_line(state, "fxr");
    const std::vector<std::string> words = shell_words(line);
    ASSERT_GE(words.size(), 2u);
    ASSERT_EQ(words[0], "fxr");
    ASSERT_EQ(words[1], "render");
    const std::vector<std::string_view> args(words.begin() + 2, words.end());
    RenderOptions render;
    const auto read = parse_render_options(args, render);
    ASSERT_TRUE(read) << read.error() << " in " << line;
    LoadedBody body;
    std::string source;
    const auto loaded = load_model(std::nullopt, render.body, body, source);
    ASSERT_TRUE(loaded) << loaded.error();
    Frame from_line, shown;
    ASSERT_TRUE(render_frame(body, render, from_line));
    ASSERT_TRUE(render_frame(body, state.options, shown));
    EXPECT_EQ(render.band_rows, state.options.band_rows) << line;
    EXPECT_EQ(from_line.width, shown.width);
    EXPECT_TRUE(from_line.pixels == shown.pixels) << line;
}

TEST(ViewState, ParsesRenderSceneOptionsAndPassesOnTheOnesItDoesNotControl) {
    int zoom = 0;
    const ViewState s = parsed({"--size", "40x30", "--zoom=3", "--eye", "1,2,3", "--mode", "wire", "--cull", "none",
                                "--color", "ff0000", "--light", "1,1,1", "--band-rows", "8"},
                               &zoom);
    EXPECT_EQ(zoom, 3);
    EXPECT_EQ(s.options.width, 40);
    EXPECT_EQ(s.options.height, 30);
    EXPECT_EQ(s.options.scene.mode, ShadeMode::wire);
    EXPECT_EQ(s.options.scene.cull, CullMode::none);
    EXPECT_EQ(s.options.band_rows, 8);
    EXPECT_EQ(s.options.scene.camera.eye, (Vec3q16{1 << 16, 2 << 16, 3 << 16}));
    EXPECT_EQ(s.home_camera.eye, s.options.scene.camera.eye);
    EXPECT_EQ(s.passed_on, (std::vector<std::string>{"--size", "40x30", "--color", "ff0000"}));
    EXPECT_EQ(s.lights_given, (std::vector<std::string>{"--light", "1,1,1"}));
}

TEST(ViewState, RefusesTheOptionsOfAStillAndBadZoom) {
    for (const std::vector<std::string_view>& args : {std::vector<std::string_view>{"-o", "x.png"},
                                                      {"--turntable", "4"},
                                                      {"--scene", "s.txt"},
                                                      {"--zoom", "0"},
                                                      {"--zoom", "65"},
                                                      {"--mode", "gouraudd"}}) {
        ViewState s;
        int zoom = 0;
        EXPECT_FALSE(parse_view_args(args, s, zoom)) << args[0];
    }
    ViewState s;
    int zoom = 0;
    const auto refused = parse_view_args(std::vector<std::string_view>{"--output", "x.png"}, s, zoom);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error(),
              "option --output is not for fxr view: `s` saves the frame shown, `p` prints its fxr render command");
}

TEST(ViewState, DragTurnsTheEyeAboutTheViewPointKeepingItsDistance) {
    const ViewState s = parsed({});
    const ViewUpdate right = after(s, ViewEvent::Kind::drag, 40, 0);
    EXPECT_TRUE(right.changed);
    const Camera& before = s.options.scene.camera;
    const Camera& turned = right.state.options.scene.camera;
    EXPECT_NE(turned.eye, before.eye);
    EXPECT_EQ(turned.eye.y, before.eye.y);  // a horizontal drag keeps the height
    EXPECT_NEAR(distance(turned.eye, turned.target), distance(before.eye, before.target), 1e-4);
    // 40 pixels at half a degree each: 20 degrees about the vertical axis, the eye to the left.
    const double turned_by = std::atan2(units(before.eye.x), units(before.eye.z)) -
                             std::atan2(units(turned.eye.x), units(turned.eye.z));
    EXPECT_NEAR(turned_by * 180 / 3.14159265358979323846, 20, 1e-3);
    // Down shows the body from above.
    const ViewUpdate down = after(s, ViewEvent::Kind::drag, 0, 20);
    EXPECT_GT(down.state.options.scene.camera.eye.y, before.eye.y);
    EXPECT_FALSE(after(s, ViewEvent::Kind::drag, 0, 0).changed);
}

TEST(ViewState, TheEyeStopsShortOfThePoles) {
    ViewState s = parsed({});
    for (int i = 0; i < 10; ++i) s = after(s, ViewEvent::Kind::drag, 0, 100).state;
    const Vec3q16& eye = s.options.scene.camera.eye;
    const double height = units(eye.y), across = std::hypot(units(eye.x), units(eye.z));
    EXPECT_NEAR(std::atan2(height, across) * 180 / 3.14159265358979323846, kMaxElevation, 1e-3);
    expect_command_line_renders_view(s);  // still a valid camera (up not along the view)
}

TEST(ViewState, TheWheelMovesTheEyeNearerAndFarther) {
    const ViewState s = parsed({});
    const double d = distance(s.options.scene.camera.eye, s.options.scene.camera.target);
    const ViewUpdate nearer = after(s, ViewEvent::Kind::wheel, 2);
    EXPECT_NEAR(distance(nearer.state.options.scene.camera.eye, {}), d * kWheelStep * kWheelStep, 1e-4);
    const ViewUpdate farther = after(s, ViewEvent::Kind::wheel, -1);
    EXPECT_NEAR(distance(farther.state.options.scene.camera.eye, {}), d / kWheelStep, 1e-4);
    ViewState close = s;
    for (int i = 0; i < 100; ++i) close = after(close, ViewEvent::Kind::wheel, 5).state;
    EXPECT_GT(distance(close.options.scene.camera.eye, {}), 0.01);  // never reaches the view point
}

TEST(ViewState, KeysSwitchModeCullAndBands) {
    const ViewState s = parsed({});
    EXPECT_EQ(pressed(s, ViewKey::wire).state.options.scene.mode, ShadeMode::wire);
    EXPECT_EQ(pressed(s, ViewKey::flat).state.options.scene.mode, ShadeMode::flat);
    EXPECT_EQ(pressed(s, ViewKey::phong).state.options.scene.mode, ShadeMode::phong);
    ViewState cycled = s;
    for (int i = 0; i < 4; ++i) cycled = pressed(cycled, ViewKey::next_mode).state;
    EXPECT_EQ(cycled.options.scene.mode, s.options.scene.mode);
    EXPECT_EQ(pressed(s, ViewKey::next_mode).state.options.scene.mode, ShadeMode::phong);  // after gouraud
    EXPECT_EQ(pressed(s, ViewKey::next_cull).state.options.scene.cull, CullMode::screen);
    EXPECT_EQ(pressed(pressed(pressed(s, ViewKey::next_cull).state, ViewKey::next_cull).state, ViewKey::next_cull)
                  .state.options.scene.cull,
              CullMode::scene);
    const ViewUpdate bands = pressed(s, ViewKey::bands);
    EXPECT_TRUE(bands.changed);
    EXPECT_EQ(bands.state.options.band_rows, kViewBandRows);
    EXPECT_EQ(pressed(bands.state, ViewKey::bands).state.options.band_rows, 0);
}

TEST(ViewState, TicksTurnTheEyeOnlyWhileTurning) {
    const ViewState s = parsed({});
    const ViewUpdate idle = after(s, ViewEvent::Kind::tick);
    EXPECT_FALSE(idle.changed);
    EXPECT_EQ(idle.state.options.scene.camera.eye, s.options.scene.camera.eye);
    const ViewUpdate turn = pressed(s, ViewKey::turn);
    EXPECT_TRUE(turn.state.turning);
    const ViewUpdate ticked = after(turn.state, ViewEvent::Kind::tick);
    EXPECT_TRUE(ticked.changed);
    EXPECT_NE(ticked.state.options.scene.camera.eye, s.options.scene.camera.eye);
    EXPECT_FALSE(pressed(ticked.state, ViewKey::turn).state.turning);
    // r: back to the first eye.
    EXPECT_EQ(pressed(ticked.state, ViewKey::home).state.options.scene.camera.eye, s.options.scene.camera.eye);
}

TEST(ViewState, SavePrintAndQuitAreActionsThatChangeNothing) {
    const ViewState s = parsed({});
    for (const auto& [key, action] :
         {std::pair{ViewKey::save, ViewAction::save}, std::pair{ViewKey::print, ViewAction::print},
          std::pair{ViewKey::quit, ViewAction::quit}}) {
        const ViewUpdate u = pressed(s, key);
        EXPECT_EQ(u.action, action);
        EXPECT_FALSE(u.changed);
        EXPECT_EQ(u.state.options.scene.camera.eye, s.options.scene.camera.eye);
    }
    EXPECT_EQ(pressed(s, ViewKey::flat).action, ViewAction::none);
}

TEST(ViewState, TheLightTurnsWithShiftDragAndArrows) {
    const ViewState s = parsed({"--light", "2,0,0:ff8000", "--light", "0,3,0"});
    EXPECT_FALSE(s.light_moved);
    const ViewUpdate u = pressed(s, ViewKey::light_right);
    EXPECT_TRUE(u.changed);
    EXPECT_TRUE(u.state.light_moved);
    const LightSource& moved = u.state.options.scene.lighting.lights[0];
    EXPECT_NEAR(std::atan2(units(moved.position.x), units(moved.position.z)) * 180 / 3.14159265358979323846,
                90 + kKeyDegrees, 1e-3);
    EXPECT_EQ(u.state.options.scene.lighting.lights[1].position, s.options.scene.lighting.lights[1].position);
    const std::string line = render_command_line(u.state, "fxr");
    EXPECT_NE(line.find(":ff8000 --light 0,3,0 "), std::string::npos) << line;
    EXPECT_EQ(line.find("--light 2,0,0"), std::string::npos) << line;
    expect_command_line_renders_view(u.state);
    expect_command_line_renders_view(after(s, ViewEvent::Kind::light_drag, 30, -20).state);
}

TEST(ViewState, TheCommandLineRendersWhatTheViewShows) {
    ViewState s = parsed({"--size", "48x36", "--preset", "bench", "--size", "48x36", "--eye", "0.3,0.2,2",
                          "--background", "102030", "--specular", "0.4,12", "--cull", "screen"});
    expect_command_line_renders_view(s);
    s = after(s, ViewEvent::Kind::drag, 33, -17).state;
    s = after(s, ViewEvent::Kind::wheel, 3).state;
    s = pressed(s, ViewKey::wire).state;
    s = pressed(s, ViewKey::next_cull).state;
    s = pressed(s, ViewKey::bands).state;
    s = pressed(s, ViewKey::light_up).state;  // the bench preset's sun, which no --sun gave
    const std::string line = render_command_line(s, "fxr");
    EXPECT_EQ(
        line.rfind("fxr render --size 48x36 --preset bench --size 48x36 --background 102030 --specular 0.4,12 --sun ",
                   0),
        0u)
        << line;
    EXPECT_NE(line.find(" --mode wire --cull none --band-rows 16"), std::string::npos) << line;
    expect_command_line_renders_view(s);
}

TEST(ViewState, ArgumentsWithSpacesAreQuoted) {
    ViewState s = parsed({});
    s.passed_on = {"my model's.obj"};
    EXPECT_EQ(render_command_line(s, "fxr").rfind("fxr render 'my model'\\''s.obj' --eye 2,1.5,3", 0), 0u);
}

TEST(OrbitPoint, TurnsAboutTheVerticalLineThroughTheCentre) {
    const Vec3q16 centre{1 << 16, 0, 0};
    const Vec3q16 p = orbit_point({1 << 16, 0, 2 << 16}, centre, 90, 0, 1);  // (0,0,2) from the centre
    EXPECT_EQ(p, (Vec3q16{3 << 16, 0, 0}));
    EXPECT_EQ(orbit_point({1 << 16, 0, 2 << 16}, centre, 360, 0, 1), (Vec3q16{1 << 16, 0, 2 << 16}));
    EXPECT_EQ(orbit_point({0, 0, 4 << 16}, {}, 0, 0, 0.5), (Vec3q16{0, 0, 2 << 16}));
}

}  // namespace
}  // namespace fxr::host
