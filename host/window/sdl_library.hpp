// The SDL2 functions the window calls (frame_window.cpp), from libSDL2-2.0.so.0 loaded when the
// first window opens (platform/shared_library.hpp): fxr and fxr-panel link no SDL, so that what
// opens no window (fxr render, info, bake, compare; fxr-panel on a board) starts without it and the
// 47 libraries it brings (PulseAudio, ALSA, Wayland, X11). SDL.h gives the types: each pointer
// is decltype(&name) of the function's own declaration.
#pragma once

#include <SDL.h>

#include "result.hpp"

// Each function once, as X(name): the table's members and what the loader takes (by hand: the
// formatter would wrap the list as one line).
// clang-format off
#define FXR_SDL_FUNCTIONS(X)                                                                  \
    X(SDL_CreateRenderer) X(SDL_CreateTexture) X(SDL_CreateWindow)                            \
    X(SDL_DestroyRenderer) X(SDL_DestroyTexture) X(SDL_DestroyWindow)                         \
    X(SDL_GetCurrentVideoDriver) X(SDL_GetDisplayUsableBounds) X(SDL_GetError)                \
    X(SDL_InitSubSystem) X(SDL_QuitSubSystem) X(SDL_PollEvent) X(SDL_WaitEventTimeout)        \
    X(SDL_RenderCopy) X(SDL_RenderDrawRect) X(SDL_RenderPresent) X(SDL_SetRenderDrawColor)    \
    X(SDL_SetTextureScaleMode) X(SDL_SetWindowTitle) X(SDL_UpdateTexture)
// clang-format on

namespace fxr::host {

// The SDL2 functions, each named as its declaration: sdl.SDL_CreateWindow(...).
struct SdlFunctions {
#define FXR_SDL_POINTER(name) decltype(&::name) name = nullptr;
    FXR_SDL_FUNCTIONS(FXR_SDL_POINTER)
#undef FXR_SDL_POINTER
};

// The functions, loaded on the first call and kept for the process (later calls return the
// first's result). A failure is the user's line, naming the Debian package to install: "cannot
// load libSDL2-2.0.so.0 (install libsdl2-2.0-0): ..." (OptionalLibrary::problem); FXR_LOAD_SDL2
// names another file to load.
Result<const SdlFunctions*> sdl_functions();

}  // namespace fxr::host
