// opengl.hpp in a build without OSMesa and GLU (host/CMakeLists.txt): no OpenGL reference.
#include "reference/opengl.hpp"

namespace fxr::host {

bool opengl_reference_built() { return false; }

Result<> draw_opengl(const GlScene&, GlImage&) { return fail(std::string(kNoOpenGLReference)); }

}  // namespace fxr::host
