// An SDL2 window that shows RGB565 frames scaled up by a whole factor, nearest neighbour, so that
// each of the frame's pixels is a zoom x zoom square of the window's (a panel's pixels stay
// visible). The window's pixels are the frame's channels expanded as PNG and PPM output expands
// them (fxr::expand_rgb565): a screenshot equals the image fxr render writes, scaled.
//
// One FrameWindow owns SDL's video subsystem, the window, its renderer and the frame's texture,
// and releases them in that order's reverse. Only one thread may use it (SDL's rule for video).
// SDL itself is loaded when the first window opens (sdl_library.hpp): a program that opens none
// never loads it.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "result.hpp"

struct SDL_Window;
struct SDL_Renderer;
struct SDL_Texture;
union SDL_Event;

namespace fxr::host {

struct SdlFunctions;

// Destroys an SDL object with SDL's function for it (SDL_DestroyWindow, ...), for FrameWindow's
// unique_ptrs (here, not inside the class, so that it is default-constructible there).
template <typename T>
struct SdlDestroy {
    void (*destroy)(T*) = nullptr;
    void operator()(T* object) const { destroy(object); }
};

// A rectangle of the frame's pixels, corners inclusive, drawn as an outline over the frame.
struct FrameRect {
    int x0, y0, x1, y1;
};

class FrameWindow {
public:
    // Opens a window `width` x `height` frame pixels (1..4096 each) times `zoom` (>= 1), or, with
    // zoom 0, times the largest factor that fits nine tenths of the screen's usable area (at least
    // 1). Fails, with the message, when there is no display (DISPLAY unset, no X server), SDL does
    // not load (the line names the package to install) or SDL fails.
    static Result<> open(const std::string& title, int width, int height, int zoom,
                         std::unique_ptr<FrameWindow>& window);
    ~FrameWindow();
    FrameWindow(const FrameWindow&) = delete;
    FrameWindow& operator=(const FrameWindow&) = delete;

    // Shows `rgb565` (width x height, row-major), then each of `outlines` one window pixel wide in
    // `outline_rgb` (0xRRGGBB). Fails, with the message, when SDL does.
    Result<> show(std::span<const std::uint16_t> rgb565, std::span<const FrameRect> outlines = {},
                  std::uint32_t outline_rgb = 0xFF00FF);
    // Draws the last frame and outlines again (after the window was exposed).
    Result<> redraw();
    void set_title(const std::string& title);
    // Handles the events waiting, without blocking: true when the window was closed or q or
    // Escape was pressed in it; an exposed window is drawn again.
    bool close_requested();
    // Blocks until the window is closed (or q / Escape), or `stop` is set (checked every 100 ms).
    void wait_for_close(const std::atomic<bool>& stop);
    // The next of SDL's events into `event`, waiting up to `timeout_ms` for one (SDL_WaitEventTimeout),
    // or not at all (SDL_PollEvent): whether one came.
    bool wait_event(SDL_Event& event, int timeout_ms);
    bool poll_event(SDL_Event& event);
    int zoom() const { return zoom_; }
    // Whether another client destroyed the window (X11: a BadWindow since it opened): closed.
    bool lost() const;

private:
    struct VideoSubsystem {  // SDL_InitSubSystem(SDL_INIT_VIDEO) .. SDL_QuitSubSystem
        VideoSubsystem() = default;
        VideoSubsystem(const VideoSubsystem&) = delete;
        VideoSubsystem& operator=(const VideoSubsystem&) = delete;
        ~VideoSubsystem();
        const SdlFunctions* started = nullptr;  // SDL's functions, once it started
    };
    FrameWindow(const SdlFunctions& sdl, int width, int height) : sdl_(sdl), width_(width), height_(height) {}

    const SdlFunctions& sdl_;
    VideoSubsystem video_;
    std::unique_ptr<SDL_Window, SdlDestroy<SDL_Window>> window_;
    std::unique_ptr<SDL_Renderer, SdlDestroy<SDL_Renderer>> renderer_;
    std::unique_ptr<SDL_Texture, SdlDestroy<SDL_Texture>> texture_;
    int width_, height_, zoom_ = 1;
    // One event: true when it asks to close the window.
    bool closes(const void* sdl_event);

    std::vector<unsigned char> rgb_;  // the frame expanded to R, G, B bytes, for the texture
    std::vector<FrameRect> outlines_;
    std::uint32_t outline_rgb_ = 0;
};

}  // namespace fxr::host
