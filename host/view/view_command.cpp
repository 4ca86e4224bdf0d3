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

    // Shows frames until the window is closed; a failure carries the message.
    Result<> run() {
        if (auto r = draw(); !r) return r;
        Clock::time_point next_tick = Clock::now() + kTickPeriod;
        for (;;) {
            SDL_Event e;
            bool got = false;
            if (state_.turning) {
                const auto wait =
                    std::chrono::duration_cast<std::chrono::milliseconds>(next_tick - Clock::now()).count();
                got = window_.wait_event(e, wait > 0 ? static_cast<int>(wait) : 0);
                if (Clock::now() >= next_tick) {
                    next_tick = Clock::now() + kTickPeriod;
                    if (auto r = handle({ViewEvent::Kind::tick}); !r) return r;
                }
            } else {
                // A timeout, so that a window another client destroyed (lost) is seen without an event.
                constexpr int kLostCheckMs = 200;
                got = window_.wait_event(e, kLostCheckMs);
                if (got) next_tick = Clock::now() + kTickPeriod;
            }
            // This event and every one already waiting, then one frame for all of them.
            while (got && !quit_) {
                if (auto r = handle_sdl(e); !r) return r;
                got = window_.poll_event(e);
            }
            if (quit_ || window_.lost()) return {};  // closed, or destroyed by another client: exit 0
            if (dirty_) {
                if (auto r = draw(); !r) return r;
            }
        }
    }

private:
    Result<> handle_sdl(const SDL_Event& e) {
        const ViewInput input = view_input_of(e, held_);
        switch (input.kind) {
        case ViewInput::Kind::ignored: return {};
        case ViewInput::Kind::redraw: return window_.redraw();
        case ViewInput::Kind::quit: quit_ = true; return {};
        case ViewInput::Kind::view_event: return handle(input.event);
        }
        return {};
    }

    Result<> handle(const ViewEvent& event) {
        ViewUpdate update = apply_view_event(state_, event);
        state_ = std::move(update.state);
        dirty_ = dirty_ || update.changed;
        if (update.action == ViewAction::none) return {};
        if (update.action == ViewAction::quit) {
            quit_ = true;
            return {};
        }
        // Save and print act on what the window shows: the frame of the state so far.
        if (dirty_) {
            if (auto r = draw(); !r) return r;
        }
        if (update.action == ViewAction::print) {
            out_ << render_command_line(state_, "fxr") << "\n" << std::flush;
        } else if (const auto name = free_png_name()) {
            if (auto r = write_file_atomic(*name, encode_png(frame_.pixels, frame_.width, frame_.height)); !r) {
                out_ << "cannot save " << r.error() << "\n" << std::flush;
            } else {
                out_ << "saved " << *name << "\n" << std::flush;
            }
        } else {
            out_ << "cannot save: fxr-view-001.png to -" << kMaxSavedFiles << ".png all exist\n" << std::flush;
        }
        return {};
    }

    Result<> draw() {
        const Clock::time_point begin = Clock::now();
        if (auto r = render_frame(body_, state_.options, frame_); !r) return r;
        const Clock::duration took = Clock::now() - begin;
        if (auto r = window_.show(frame_.pixels); !r) return r;
        window_.set_title(status_line(state_, frame_, took));
        dirty_ = false;
        return {};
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
    if (auto r = parse_view_args(args, state, zoom); !r) return usage_error(err, "fxr view", r.error());
    std::string source;
    LoadedBody body;
    if (auto r = load_model(state.options.model_path, state.options.body, body, source, state.options.textures); !r) {
        err << "fxr view: " << r.error() << "\n";
        return 1;
    }
    print_notes(err, "fxr view", source, body);
    fit_scene_to_body(state.options, body.body());
    std::unique_ptr<FrameWindow> window;
    if (auto r = FrameWindow::open("fxr view", state.options.width, state.options.height, zoom, window); !r) {
        err << "fxr view: " << r.error() << "\n";
        return 1;
    }
    Viewer viewer(body, std::move(state), *window, out);
    if (auto r = viewer.run(); !r) {
        err << "fxr view: " << source << ": " << r.error() << "\n";
        return 1;
    }
    return 0;
}

}  // namespace fxr::host
