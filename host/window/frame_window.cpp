#include "frame_window.hpp"

#ifdef FXR_HAVE_X11
#include "x11_errors.hpp"
#endif

#include <SDL.h>

#include <algorithm>
#include <cstdlib>

#include <fxr/color.hpp>

#include "sdl_library.hpp"

namespace fxr::host {

namespace {

std::string sdl_problem(const SdlFunctions& sdl, const std::string& what) { return what + ": " + sdl.SDL_GetError(); }

// The largest whole factor at which width x height fits nine tenths of the usable screen.
int fitting_zoom(const SdlFunctions& sdl, int width, int height) {
    SDL_Rect usable{};
    if (sdl.SDL_GetDisplayUsableBounds(0, &usable) != 0) return 1;
    const int zoom = std::min(usable.w * 9 / 10 / width, usable.h * 9 / 10 / height);
    return std::max(zoom, 1);
}

}  // namespace

FrameWindow::VideoSubsystem::~VideoSubsystem() {
    if (started != nullptr) started->SDL_QuitSubSystem(SDL_INIT_VIDEO);
}

// The texture, the renderer, the window, then the subsystem. A window another client destroyed is
// left as it is: SDL's teardown would destroy it again (X_DestroyWindow) after putting Xlib's own
// error handler back, which ends the process with status 1; the connection closes with the process.
FrameWindow::~FrameWindow() {
    if (!lost()) return;
    (void)texture_.release();
    (void)renderer_.release();
    (void)window_.release();
    video_.started = nullptr;
}

Result<> FrameWindow::open(const std::string& title, int width, int height, int zoom,
                           std::unique_ptr<FrameWindow>& window) {
    // No display named: said before SDL loads and starts, which would print lines of its own first
    // (its XDG_RUNTIME_DIR warning) and then fall back to a window in memory.
    const auto set = [](const char* name) { return std::getenv(name) != nullptr && *std::getenv(name) != '\0'; };
    if (!set("DISPLAY") && !set("WAYLAND_DISPLAY") && !set("SDL_VIDEODRIVER")) {
        return fail("cannot open a window: no display (DISPLAY or WAYLAND_DISPLAY is not set to a running server)");
    }
    const Result<const SdlFunctions*> functions = sdl_functions();
    if (!functions) return fail(functions.error());
    const SdlFunctions& sdl = **functions;
    std::unique_ptr<FrameWindow> w(new FrameWindow(sdl, width, height));
    if (sdl.SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
        return fail(sdl_problem(sdl, "cannot open a window (is DISPLAY set to a running X server?)"));
    }
    w->video_.started = &sdl;
    // Without a display SDL falls back to a window in memory (its "offscreen" driver): no window
    // anyone sees, so refused unless SDL_VIDEODRIVER asked for it.
    const char* current = sdl.SDL_GetCurrentVideoDriver();
    const std::string driver = current != nullptr ? current : "";
    if ((driver == "offscreen" || driver == "dummy") && std::getenv("SDL_VIDEODRIVER") == nullptr) {
        return fail("cannot open a window: no display (DISPLAY or WAYLAND_DISPLAY is not set to a running server)");
    }
    w->zoom_ = zoom > 0 ? zoom : fitting_zoom(sdl, width, height);
    const int window_width = width * w->zoom_, window_height = height * w->zoom_;
    w->window_ = {sdl.SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, window_width,
                                       window_height, SDL_WINDOW_SHOWN),
                  {sdl.SDL_DestroyWindow}};
    if (!w->window_) return fail(sdl_problem(sdl, "cannot open a window"));
#ifdef FXR_HAVE_X11
    if (driver == "x11") {  // after SDL's own handler: a destroyed window is closed
        if (auto r = watch_x11_errors(); !r) return r;
    }
#endif
    w->renderer_ = {sdl.SDL_CreateRenderer(w->window_.get(), -1, 0), {sdl.SDL_DestroyRenderer}};
    if (!w->renderer_) return fail(sdl_problem(sdl, "cannot draw in the window"));
    w->texture_ = {
        sdl.SDL_CreateTexture(w->renderer_.get(), SDL_PIXELFORMAT_RGB24, SDL_TEXTUREACCESS_STREAMING, width, height),
        {sdl.SDL_DestroyTexture}};
    if (!w->texture_) return fail(sdl_problem(sdl, "cannot make the frame's texture"));
    if (sdl.SDL_SetTextureScaleMode(w->texture_.get(), SDL_ScaleModeNearest) != 0)
        return fail(sdl_problem(sdl, "cannot scale the frame"));
    w->rgb_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
    window = std::move(w);
    return {};
}

Result<> FrameWindow::show(std::span<const std::uint16_t> rgb565, std::span<const FrameRect> outlines,
                           std::uint32_t outline_rgb) {
    if (rgb565.size() * 3 != rgb_.size()) return fail(std::string("a frame of the wrong size for the window"));
    for (std::size_t i = 0; i < rgb565.size(); ++i) {
        const Rgb888 c = expand_rgb565(rgb565[i]);
        rgb_[3 * i] = c.r;
        rgb_[3 * i + 1] = c.g;
        rgb_[3 * i + 2] = c.b;
    }
    if (sdl_.SDL_UpdateTexture(texture_.get(), nullptr, rgb_.data(), width_ * 3) != 0)
        return fail(sdl_problem(sdl_, "cannot update the frame"));
    outlines_.assign(outlines.begin(), outlines.end());
    outline_rgb_ = outline_rgb;
    return redraw();
}

Result<> FrameWindow::redraw() {
    SDL_Renderer* r = renderer_.get();
    const SDL_Rect whole{0, 0, width_ * zoom_, height_ * zoom_};
    if (sdl_.SDL_RenderCopy(r, texture_.get(), nullptr, &whole) != 0)
        return fail(sdl_problem(sdl_, "cannot draw the frame"));
    sdl_.SDL_SetRenderDrawColor(r, static_cast<Uint8>(outline_rgb_ >> 16), static_cast<Uint8>(outline_rgb_ >> 8),
                                static_cast<Uint8>(outline_rgb_), SDL_ALPHA_OPAQUE);
    for (const FrameRect& o : outlines_) {
        const SDL_Rect box{o.x0 * zoom_, o.y0 * zoom_, (o.x1 - o.x0 + 1) * zoom_, (o.y1 - o.y0 + 1) * zoom_};
        sdl_.SDL_RenderDrawRect(r, &box);
    }
    sdl_.SDL_RenderPresent(r);
    return {};
}

void FrameWindow::set_title(const std::string& title) { sdl_.SDL_SetWindowTitle(window_.get(), title.c_str()); }

}  // namespace fxr::host

namespace fxr::host {

bool FrameWindow::lost() const {
#ifdef FXR_HAVE_X11
    return x11_window_lost();
#else
    return false;
#endif
}

bool FrameWindow::closes(const void* sdl_event) {
    const SDL_Event& e = *static_cast<const SDL_Event*>(sdl_event);
    if (lost()) return true;
    if (e.type == SDL_QUIT) return true;
    if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_CLOSE) return true;
    if (e.type == SDL_KEYDOWN && (e.key.keysym.sym == SDLK_q || e.key.keysym.sym == SDLK_ESCAPE)) return true;
    // Best effort: a redraw that fails here fails again, reported, in the next show().
    if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_EXPOSED) static_cast<void>(redraw());
    return false;
}

bool FrameWindow::close_requested() {
    SDL_Event e;
    bool close = false;
    while (poll_event(e)) close = closes(&e) || close;
    close = close || lost();
    return close;
}

void FrameWindow::wait_for_close(const std::atomic<bool>& stop) {
    constexpr int kStopCheckMs = 100;
    SDL_Event e;
    while (!stop.load() && !lost()) {
        if (wait_event(e, kStopCheckMs) && closes(&e)) return;
    }
}

bool FrameWindow::wait_event(SDL_Event& event, int timeout_ms) {
    return sdl_.SDL_WaitEventTimeout(&event, timeout_ms) != 0;
}

bool FrameWindow::poll_event(SDL_Event& event) { return sdl_.SDL_PollEvent(&event) != 0; }

}  // namespace fxr::host
