// The functions opengl.cpp calls, from Mesa's OSMesa (its context and the GL 1.x calls) and GLU,
// loaded the first time fxr compare --reference opengl draws (platform/shared_library.hpp): fxr
// links neither, so that its other commands start without them (and without LLVM, which OSMesa
// loads). The headers give the types: each pointer is decltype(&name) of the function's own
// declaration. Only opengl.cpp and its loader include this file (GL's headers).
#pragma once

#include <GL/osmesa.h>  // GL/gl.h
#include <GL/glu.h>

#include "result.hpp"

// Each function once, as X(name): the table's members and what the loader takes (by hand: the
// formatter would wrap the list as one line).
// clang-format off
#define FXR_OSMESA_FUNCTIONS(X)                                                              \
    X(OSMesaCreateContextExt) X(OSMesaMakeCurrent) X(OSMesaDestroyContext)                   \
    X(glBegin) X(glClear) X(glClearColor) X(glClearDepth) X(glColor3d) X(glColor3ub)         \
    X(glCullFace) X(glDepthFunc) X(glDepthRange) X(glDisable) X(glEnable) X(glEnd)           \
    X(glFrontFace) X(glGetDoublev) X(glGetError) X(glGetIntegerv) X(glGetString)             \
    X(glLoadIdentity) X(glLoadMatrixd) X(glMatrixMode) X(glPixelStorei) X(glPolygonMode)     \
    X(glReadPixels) X(glShadeModel) X(glVertex3d) X(glViewport)
#define FXR_GLU_FUNCTIONS(X) X(gluLookAt) X(gluPerspective) X(gluProject)
// clang-format on

namespace fxr::host {

// The OpenGL functions, each named as its declaration: gl.glViewport(...).
struct GlFunctions {
#define FXR_GL_POINTER(name) decltype(&::name) name = nullptr;
    FXR_OSMESA_FUNCTIONS(FXR_GL_POINTER)
    FXR_GLU_FUNCTIONS(FXR_GL_POINTER)
#undef FXR_GL_POINTER
};

// The functions, loaded on the first call and kept for the process (later calls return the
// first's result, from any thread): libOSMesa.so.8 with RTLD_GLOBAL, then libGLU.so.1, so that
// GLU's own calls (gluLookAt's and gluPerspective's glMultMatrixd) bind to OSMesa's GL, not to
// libOpenGL's, which libGLU.so.1 names (a link ensured the same with OSMesa before GLU). A failure
// is the user's line, naming the Debian package to install (OptionalLibrary::problem);
// FXR_LOAD_OSMESA and FXR_LOAD_GLU name other files to load.
Result<const GlFunctions*> opengl_functions();

}  // namespace fxr::host
