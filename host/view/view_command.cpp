#include "view_command.hpp"

#include <chrono>
#include <cstdio>
#include <memory>
#include <ostream>

#include "file_io.hpp"
#include "frame_window.hpp"
#include "png.hpp"
#include "sdl_events.hpp"
#include "view_state.hpp"

namespace fxr::host {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kTickPeriod = std::chrono::milliseconds(33);  // space: about 30 steps a second
constexpr int kMaxSavedFiles = 1000;

// The window's title: the core's time for the frame, its faces, the eye and the mode.
std::string status_line(const ViewState& s, const Frame& frame, Clock::duration render_time) {
    const auto us = std::chrono::duration_cast<std::chrono::microseconds>(render_time).count();
    const Vec3q16& eye = s.options.scene.camera.eye;
    char text[256];
    std::snprintf(text, sizeof text, "fxr view: %lld.%02lld ms, %u drawn, %u culled | eye %.3f,%.3f,%.3f | %s, cull %s",
                  static_cast<long long>(us / 1000), static_cast<long long>(us % 1000 / 10), frame.stats.drawn,
                  frame.stats.culled, eye.x / 65536.0, eye.y / 65536.0, eye.z / 65536.0,
                  std::string(kModeNames[static_cast<std::size_t>(s.options.scene.mode)]).c_str(),
                  std::string(kCullNames[static_cast<std::size_t>(s.options.scene.cull)]).c_str());
    std::string title = text;
    if (s.options.band_rows > 0) title += ", bands of " + std::to_string(s.options.band_rows);
    if (s.turning) title += ", turning";
    return title;
}

// fxr-view-001.png, -002, ...: the first name not taken in the working directory.
std::optional<std::string> free_png_name() {
    for (int n = 1; n <= kMaxSavedFiles; ++n) {
        char name[32];
        std::snprintf(name, sizeof name, "fxr-view-%03d.png", n);
        if (std::FILE* f = std::fopen(name, "rb")) {
            std::fclose(f);
            continue;
        }
        return std::string(name);
    }
    return std::nullopt;
}

class Viewer {
public:
    Viewer(const LoadedBody& body, ViewState state, FrameWindow& window, std::ostream& out)
        : body_(body), state_(std::move(state)), window_(window), out_(out) {}

    // Shows frames until the window is closed. Returns a message on a failure.
    std::optional<std::string> run() {
        if (auto problem = draw()) return problem;
        Clock::time_point next_tick = Clock::now() + kTickPeriod;
        for (;;) {
            SDL_Event e;
            bool got = false;
            if (state_.turning) {
                const auto wait =
                    std::chrono::duration_cast<std::chrono::milliseconds>(next_tick - Clock::now()).count();
                got = SDL_WaitEventTimeout(&e, wait > 0 ? static_cast<int>(wait) : 0) != 0;
                if (Clock::now() >= next_tick) {
                    next_tick = Clock::now() + kTickPeriod;
                    if (auto problem = handle({ViewEvent::Kind::tick})) return problem;
                }
            } else {
                // A timeout, so that a window another client destroyed (lost) is seen without an event.
                constexpr int kLostCheckMs = 200;
                got = SDL_WaitEventTimeout(&e, kLostCheckMs) != 0;
                if (got) next_tick = Clock::now() + kTickPeriod;
            }
            // This event and every one already waiting, then one frame for all of them.
            while (got && !quit_) {
                if (auto problem = handle_sdl(e)) return problem;
                got = SDL_PollEvent(&e) != 0;
            }
            if (quit_ || window_.lost()) return std::nullopt;  // closed, or destroyed by another client: exit 0
            if (dirty_) {
                if (auto problem = draw()) return problem;
            }
        }
    }

private:
    std::optional<std::string> handle_sdl(const SDL_Event& e) {
        const ViewInput input = view_input_of(e, held_);
        switch (input.kind) {
        case ViewInput::Kind::ignored: return std::nullopt;
        case ViewInput::Kind::redraw: return window_.redraw();
        case ViewInput::Kind::quit: quit_ = true; return std::nullopt;
        case ViewInput::Kind::view_event: return handle(input.event);
        }
        return std::nullopt;
    }

    std::optional<std::string> handle(const ViewEvent& event) {
        ViewUpdate update = apply_view_event(state_, event);
        state_ = std::move(update.state);
        dirty_ = dirty_ || update.changed;
        if (update.action == ViewAction::none) return std::nullopt;
        if (update.action == ViewAction::quit) {
            quit_ = true;
            return std::nullopt;
        }
        // Save and print act on what the window shows: the frame of the state so far.
        if (dirty_) {
            if (auto problem = draw()) return problem;
        }
        if (update.action == ViewAction::print) {
            out_ << render_command_line(state_, "fxr") << "\n" << std::flush;
        } else if (const auto name = free_png_name()) {
            std::string error;
            if (!write_file_atomic(*name, encode_png(frame_.pixels, frame_.width, frame_.height), error)) {
                out_ << "cannot save " << error << "\n" << std::flush;
            } else {
                out_ << "saved " << *name << "\n" << std::flush;
            }
        } else {
            out_ << "cannot save: fxr-view-001.png to -" << kMaxSavedFiles << ".png all exist\n" << std::flush;
        }
        return std::nullopt;
    }

    std::optional<std::string> draw() {
        const Clock::time_point begin = Clock::now();
        if (auto problem = render_frame(body_, state_.options, frame_)) return problem;
        const Clock::duration took = Clock::now() - begin;
        if (auto problem = window_.show(frame_.pixels)) return problem;
        window_.set_title(status_line(state_, frame_, took));
        dirty_ = false;
        return std::nullopt;
    }

    const LoadedBody& body_;
    ViewState state_;
    FrameWindow& window_;
    std::ostream& out_;
    Frame frame_;
    HeldKeys held_;
    bool dirty_ = false, quit_ = false;
};

}  // namespace

int run_view(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    ViewState state;
    int zoom = 0;
    if (auto problem = parse_view_args(args, state, zoom)) return usage_error(err, "fxr view", *problem);
    std::string source, error;
    LoadedBody body;
    if (!load_model(state.options.model_path, state.options.body, body, source, error, state.options.textures)) {
        err << "fxr view: " << error << "\n";
        return 1;
    }
    print_notes(err, "fxr view", source, body);
    fit_scene_to_body(state.options, body.body());
    std::unique_ptr<FrameWindow> window;
    if (auto problem = FrameWindow::open("fxr view", state.options.width, state.options.height, zoom, window)) {
        err << "fxr view: " << *problem << "\n";
        return 1;
    }
    Viewer viewer(body, std::move(state), *window, out);
    if (auto problem = viewer.run()) {
        err << "fxr view: " << source << ": " << *problem << "\n";
        return 1;
    }
    return 0;
}

}  // namespace fxr::host
