#include "sdl_library.hpp"

#include <utility>

#include "shared_library.hpp"

namespace fxr::host {

namespace {

constexpr OptionalLibrary kSdl2{"libSDL2-2.0.so.0", "libsdl2-2.0-0", "FXR_LOAD_SDL2"};

// The library, open for as long as the functions taken from it are used.
struct LoadedSdl {
    SharedLibrary library;
    SdlFunctions functions;
};

Result<LoadedSdl> load() {
    Result<SharedLibrary> library = kSdl2.open();
    if (!library) return fail(library.error());
    SdlFunctions f;
#define FXR_TAKE_SDL(name) \
    if (auto r = kSdl2.take(*library, #name, f.name); !r) return fail(r.error());
    FXR_SDL_FUNCTIONS(FXR_TAKE_SDL)
#undef FXR_TAKE_SDL
    return LoadedSdl{std::move(*library), f};
}

}  // namespace

Result<const SdlFunctions*> sdl_functions() {
    static const Result<LoadedSdl> loaded = load();
    if (!loaded) return fail(loaded.error());
    return &loaded->functions;
}

}  // namespace fxr::host
