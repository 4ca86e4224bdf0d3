#include "reference/opengl_library.hpp"

#include <dlfcn.h>

#include <utility>

#include "shared_library.hpp"

namespace fxr::host {

namespace {

constexpr OptionalLibrary kOSMesa{"libOSMesa.so.8", "libosmesa6", "FXR_LOAD_OSMESA"};
constexpr OptionalLibrary kGlu{"libGLU.so.1", "libglu1-mesa", "FXR_LOAD_GLU"};

// The libraries, open for as long as the functions taken from them are used.
struct LoadedGl {
    SharedLibrary osmesa, glu;
    GlFunctions functions;
};

Result<LoadedGl> load() {
    Result<SharedLibrary> osmesa = kOSMesa.open(RTLD_GLOBAL);  // before GLU: GLU's GL calls are OSMesa's
    if (!osmesa) return fail(osmesa.error());
    Result<SharedLibrary> glu = kGlu.open();
    if (!glu) return fail(glu.error());
    GlFunctions f;
#define FXR_TAKE_OSMESA(name) \
    if (auto r = kOSMesa.take(*osmesa, #name, f.name); !r) return fail(r.error());
#define FXR_TAKE_GLU(name) \
    if (auto r = kGlu.take(*glu, #name, f.name); !r) return fail(r.error());
    FXR_OSMESA_FUNCTIONS(FXR_TAKE_OSMESA)
    FXR_GLU_FUNCTIONS(FXR_TAKE_GLU)
#undef FXR_TAKE_GLU
#undef FXR_TAKE_OSMESA
    return LoadedGl{std::move(*osmesa), std::move(*glu), f};
}

}  // namespace

Result<const GlFunctions*> opengl_functions() {
    static const Result<LoadedGl> loaded = load();
    if (!loaded) return fail(loaded.error());
    return &loaded->functions;
}

}  // namespace fxr::host
