#include "shared_library.hpp"

#include <dlfcn.h>

#include <cassert>
#include <cstdlib>
#include <utility>

namespace fxr::host {

namespace {

// dlerror()'s line (which clears it), or `otherwise` where it has none.
std::string last_error(std::string otherwise) {
    const char* error = dlerror();
    return error != nullptr ? std::string(error) : otherwise;
}

}  // namespace

Result<SharedLibrary> SharedLibrary::open(const std::string& file, int flags) {
    void* handle = dlopen(file.c_str(), RTLD_NOW | flags);
    if (handle == nullptr) return fail(last_error("dlopen failed"));
    return SharedLibrary(handle);
}

SharedLibrary::SharedLibrary(SharedLibrary&& other) noexcept : handle_(std::exchange(other.handle_, nullptr)) {}

SharedLibrary& SharedLibrary::operator=(SharedLibrary&& other) noexcept {
    if (this != &other) {
        if (handle_ != nullptr) dlclose(handle_);
        handle_ = std::exchange(other.handle_, nullptr);
    }
    return *this;
}

SharedLibrary::~SharedLibrary() {
    if (handle_ != nullptr) dlclose(handle_);
}

Result<void*> SharedLibrary::find(const char* name) const {
    assert(handle_ != nullptr);  // a moved-from library's null handle is dlsym's RTLD_DEFAULT: every library
    dlerror();                   // cleared: only dlerror tells a missing symbol from one whose value is null
    void* address = dlsym(handle_, name);
    if (address == nullptr) return fail(last_error(std::string(name) + " has a null address"));
    return address;
}

std::string OptionalLibrary::file_to_load() const {
    const std::string name(variable);
    const char* chosen = std::getenv(name.c_str());
    return chosen != nullptr && *chosen != '\0' ? chosen : std::string(file);
}

Result<SharedLibrary> OptionalLibrary::open(int flags) const {
    Result<SharedLibrary> library = SharedLibrary::open(file_to_load(), flags | RTLD_NODELETE);
    if (!library) return fail(problem(library.error()));
    return library;
}

std::string OptionalLibrary::problem(std::string_view reason) const {
    const std::string loaded = file_to_load();
    if (reason.starts_with(loaded + ": ")) reason.remove_prefix(loaded.size() + 2);
    return "cannot load " + loaded + " (install " + std::string(package) + "): " + std::string(reason);
}

}  // namespace fxr::host
