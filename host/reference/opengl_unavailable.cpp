// opengl.hpp in a build without OSMesa's and GLU's headers (host/CMakeLists.txt): no OpenGL reference.
#include "reference/opengl.hpp"

namespace fxr::host {

bool opengl_reference_built() { return false; }

Result<> load_opengl() { return fail(std::string(kNoOpenGLReference)); }

Result<> draw_opengl(const GlScene&, GlImage&) { return fail(std::string(kNoOpenGLReference)); }

}  // namespace fxr::host
