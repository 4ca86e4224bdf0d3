// Shared libraries opened when a command first needs them (dlopen), not when the program starts:
// fxr compare --reference opengl's OSMesa and GLU, the windows' SDL2 and Xlib (fxr view, fxr-panel
// --show-glass). Linked, they made every start of fxr load 68 libraries instead of 9 (LLVM through
// OSMesa, PulseAudio and Wayland through SDL2), which render, info and bake never call.
#pragma once

#include <string>
#include <string_view>

#include "result.hpp"

namespace fxr::host {

// An open shared library: dlopen's handle, given back (dlclose) when the object goes. Movable, not
// copyable; a moved-from object holds nothing.
class SharedLibrary {
public:
    // Opens `file` (a path, or a name the dynamic linker looks for as for a program's own
    // libraries), binding every symbol now (RTLD_NOW), with `flags` added (RTLD_GLOBAL,
    // RTLD_NODELETE, ...; RTLD_LOCAL without them). A failure is dlerror()'s line.
    static Result<SharedLibrary> open(const std::string& file, int flags = 0);
    SharedLibrary(SharedLibrary&& other) noexcept;
    SharedLibrary& operator=(SharedLibrary&& other) noexcept;
    SharedLibrary(const SharedLibrary&) = delete;
    SharedLibrary& operator=(const SharedLibrary&) = delete;
    ~SharedLibrary();

    // The function `name` of this library (or of one it loaded) as Function, its pointer type
    // (decltype(&SDL_CreateWindow): the declaration's own, so that the types cannot drift apart).
    // A failure is dlerror()'s line ("FILE: undefined symbol: NAME"). Not on a moved-from object.
    template <typename Function>
    Result<Function> symbol(const char* name) const {
        Result<void*> address = find(name);
        if (!address) return fail(std::move(address).error());
        return reinterpret_cast<Function>(*address);
    }

private:
    explicit SharedLibrary(void* handle) : handle_(handle) {}
    Result<void*> find(const char* name) const;  // dlsym; a null address is a failure

    void* handle_ = nullptr;
};

// A library only some commands need: its file (the soname fxr was built against), the Debian
// package that installs it, and the environment variable that names another file to load in its
// place where set and not empty (a Mesa or an SDL of one's own; for the tests, a missing one).
struct OptionalLibrary {
    std::string_view file;      // "libSDL2-2.0.so.0"
    std::string_view package;   // "libsdl2-2.0-0"
    std::string_view variable;  // "FXR_LOAD_SDL2"

    // The variable's file where it names one, else `file`.
    std::string file_to_load() const;
    // Opens file_to_load() with `flags` for the rest of the process (RTLD_NODELETE added): the
    // functions taken from it stay valid whatever is destroyed first at exit, and the library's own
    // exit-time teardown (Mesa's, LLVM's) and LeakSanitizer's suppressions by its name see it
    // mapped, as when it was linked. A failure is problem()'s line.
    Result<SharedLibrary> open(int flags = 0) const;
    // `function` set to the function `name` of `library` (this one, opened); a failure is problem()'s line.
    template <typename Function>
    Result<> take(const SharedLibrary& library, const char* name, Function& function) const {
        Result<Function> found = library.symbol<Function>(name);
        if (!found) return fail(problem(found.error()));
        function = *found;
        return {};
    }
    // The user's one line for a library that does not load: "cannot load FILE (install PACKAGE):
    // REASON", REASON a failure of SharedLibrary's without the file's name it starts with.
    std::string problem(std::string_view reason) const;
};

}  // namespace fxr::host
