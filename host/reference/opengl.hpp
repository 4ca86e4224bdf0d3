// The OpenGL drawing of fxr compare --reference opengl (opengl_scene.hpp says what is drawn and
// how): opengl.cpp with OSMesa and GLU, loaded when first used (opengl_library.hpp), or
// opengl_unavailable.cpp in a build without their headers (host/CMakeLists.txt: FXR_HAVE_OSMESA).
// No GL header here.
#pragma once

#include <string>
#include <string_view>

#include "reference/opengl_scene.hpp"
#include "result.hpp"

namespace fxr::host {

// What a build without OSMesa and GLU says to --reference opengl, one line.
inline constexpr std::string_view kNoOpenGLReference =
    "this build has no OpenGL reference: it needs OSMesa and GLU when configured "
    "(Debian's libosmesa6-dev and libglu1-mesa-dev; scripts/install-deps.sh installs them)";

// Whether this build draws with OpenGL (false: draw_opengl returns kNoOpenGLReference).
bool opengl_reference_built();

// Loads OSMesa and GLU (the first call; later ones return its result). A failure is one line
// naming the Debian package to install: "cannot load libOSMesa.so.8 (install libosmesa6): ...";
// in a build without OpenGL, kNoOpenGLReference.
Result<> load_opengl();

// Draws `scene` in an off-screen OSMesa context of its camera's size (RGBA 8 bits, 24-bit depth,
// GL_LESS, no dithering): the levels, then the faces as colours, read back with glReadPixels, and
// each vertex through gluProject with the matrices GL holds. Fails, with a message, where the
// libraries do not load (load_opengl's), OSMesa gives no context or GL's matrices are not the
// camera's (a GLU bound to another libGL than OSMesa's would leave them untouched).
Result<> draw_opengl(const GlScene& scene, GlImage& image);

}  // namespace fxr::host
