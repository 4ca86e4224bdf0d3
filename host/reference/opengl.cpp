// The drawing with Mesa's OSMesa (a software OpenGL drawing into memory, no display) and GLU,
// through the functions opengl_library.hpp loads. Legacy fixed-function GL 1.x calls only.
#include "reference/opengl.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "measure/measure_targets.hpp"  // kNoFace
#include "reference/numbers.hpp"
#include "reference/opengl_library.hpp"

namespace fxr::host {

bool opengl_reference_built() { return true; }

Result<> load_opengl() {
    if (auto gl = opengl_functions(); !gl) return fail(gl.error());
    return {};
}

}  // namespace fxr::host

#if defined(__SANITIZE_ADDRESS__)
// Mesa's OSMesa keeps the framebuffer of every size it was made current on in a list it never
// frees (and a few bytes of its own beyond that): LeakSanitizer would report them at the exit of
// every sanitizer build's run of --reference opengl. Its leaks alone are left out, without the
// summary of them on stderr; every program that links this file (fxr, fxr_tests) takes these
// defaults (LSAN_OPTIONS still overrides them).
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }
#endif

namespace fxr::host {

namespace {

// An OSMesa context, current on a colour buffer of its own for its lifetime.
class OffscreenContext {
public:
    OffscreenContext(const GlFunctions& gl, int width, int height)
        : gl_(gl), buffer_(4 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
        context_ = gl_.OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);  // 24-bit depth, no stencil
        current_ = context_ != nullptr &&
                   gl_.OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height) == GL_TRUE;
    }
    ~OffscreenContext() {
        if (context_ == nullptr) return;
        if (current_) gl_.OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
        gl_.OSMesaDestroyContext(context_);
    }
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;

    bool current() const { return current_; }

private:
    const GlFunctions& gl_;
    std::vector<unsigned char> buffer_;
    OSMesaContext context_ = nullptr;
    bool current_ = false;
};

std::string gl_string(const GlFunctions& gl, GLenum name) {
    const GLubyte* text = gl.glGetString(name);
    return text != nullptr ? reinterpret_cast<const char*>(text) : "?";
}

// The camera's two matrices: the lab's loaded as they are, the field of view's made by GLU.
void load_camera(const GlFunctions& gl, const GlCamera& c) {
    gl.glViewport(0, 0, c.width, c.height);
    gl.glMatrixMode(GL_PROJECTION);
    if (c.lab) {
        gl.glLoadMatrixd(glm::value_ptr(c.projection));
    } else {
        gl.glLoadIdentity();
        gl.gluPerspective(c.fov_deg, c.aspect, c.near_z, c.far_z);
    }
    gl.glMatrixMode(GL_MODELVIEW);
    if (c.lab) {
        gl.glLoadMatrixd(glm::value_ptr(c.view));
    } else {
        gl.glLoadIdentity();
        gl.gluLookAt(c.eye.x, c.eye.y, c.eye.z, c.target.x, c.target.y, c.target.z, c.up.x, c.up.y, c.up.z);
    }
}

// Whether GL's matrix equals `expected` within single precision (Mesa holds matrices in float).
bool same_matrix(const GLdouble (&held)[16], const glm::dmat4& expected) {
    const double* e = glm::value_ptr(expected);
    double largest = 1, difference = 0;
    for (int k = 0; k < 16; ++k) {
        largest = std::max(largest, std::abs(e[k]));
        difference = std::max(difference, std::abs(held[k] - e[k]));
    }
    return difference <= 1e-5 * largest;
}

// The faces GL culls on the screen, then those drawn both ways: each corner's levels, or the face's
// number + 1 as a colour (24 bits; GL_FLAT keeps it exact).
void draw_faces(const GlFunctions& gl, const GlScene& scene, bool face_numbers) {
    for (const bool culled : {true, false}) {
        if (culled) {
            gl.glEnable(GL_CULL_FACE);
        } else {
            gl.glDisable(GL_CULL_FACE);
        }
        gl.glBegin(GL_TRIANGLES);
        for (const GlTriangle& t : scene.triangles) {
            if (t.gl_culls != culled) continue;
            for (std::size_t k = 0; k < 3; ++k) {
                if (face_numbers) {
                    const std::uint32_t n = t.face + 1;
                    gl.glColor3ub(static_cast<GLubyte>(n & 0xFF), static_cast<GLubyte>((n >> 8) & 0xFF),
                                  static_cast<GLubyte>((n >> 16) & 0xFF));
                } else {
                    const glm::dvec3 c = t.levels[k] / 255.0;
                    gl.glColor3d(c.r, c.g, c.b);
                }
                const glm::dvec3& p = scene.positions[t.corners[k]];
                gl.glVertex3d(p.x, p.y, p.z);
            }
        }
        gl.glEnd();
    }
}

// glReadPixels of the whole frame, rows turned top-down, `components` values a pixel.
template <typename T>
std::vector<T> read_pixels(const GlFunctions& gl, int width, int height, GLenum format, GLenum type,
                           std::size_t components) {
    const std::size_t row = components * static_cast<std::size_t>(width);
    std::vector<T> bottom_up(row * static_cast<std::size_t>(height)), top_down(bottom_up.size());
    gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.glReadPixels(0, 0, width, height, format, type, bottom_up.data());
    for (std::size_t y = 0; y < static_cast<std::size_t>(height); ++y) {
        const auto from = bottom_up.begin() + static_cast<long>((static_cast<std::size_t>(height) - 1 - y) * row);
        std::copy(from, from + static_cast<long>(row), top_down.begin() + static_cast<long>(y * row));
    }
    return top_down;
}

constexpr std::uint32_t kMaxFaceNumber = 0xFFFFFF;  // face + 1 in 24 bits of colour

}  // namespace

Result<> draw_opengl(const GlScene& scene, GlImage& image) {
    const int width = scene.camera.width, height = scene.camera.height;
    if (scene.face_margin.size() >= kMaxFaceNumber) return fail("the OpenGL reference numbers at most 16777214 faces");
    const Result<const GlFunctions*> functions = opengl_functions();
    if (!functions) return fail(functions.error());
    const GlFunctions& gl = **functions;
    OffscreenContext context(gl, width, height);
    if (!context.current()) return fail("OSMesa gave no OpenGL context (OSMesaCreateContextExt / OSMesaMakeCurrent)");
    image = GlImage{};
    image.width = width;
    image.height = height;
    image.renderer = gl_string(gl, GL_RENDERER) + ", OpenGL " + gl_string(gl, GL_VERSION);

    load_camera(gl, scene.camera);
    GLdouble model_view[16], projection[16];
    GLint viewport[4];
    gl.glGetDoublev(GL_MODELVIEW_MATRIX, model_view);
    gl.glGetDoublev(GL_PROJECTION_MATRIX, projection);
    gl.glGetIntegerv(GL_VIEWPORT, viewport);
    if (!same_matrix(model_view, scene.camera.view) || !same_matrix(projection, scene.camera.projection)) {
        return fail("OpenGL's matrices are not the reference camera's (is GLU bound to another libGL than OSMesa's?)");
    }

    const bool wire = scene.mode == ShadeMode::wire;
    gl.glDisable(GL_DITHER);
    gl.glDisable(GL_LIGHTING);
    gl.glDisable(GL_BLEND);
    gl.glFrontFace(
        GL_CCW);  // fxr's front faces: counter-clockwise on the screen (raster.hpp's signed area > 0, y down)
    gl.glCullFace(GL_BACK);
    gl.glPolygonMode(GL_FRONT_AND_BACK, wire ? GL_LINE : GL_FILL);
    if (wire) {
        gl.glDisable(GL_DEPTH_TEST);  // the core's lines have no depth test
    } else {
        gl.glEnable(GL_DEPTH_TEST);
        gl.glDepthFunc(GL_LESS);
        gl.glDepthRange(0, 1);
    }
    gl.glClearColor(0, 0, 0, 0);
    gl.glClearDepth(1);

    gl.glShadeModel(scene.mode == ShadeMode::gouraud ? GL_SMOOTH : GL_FLAT);
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_faces(gl, scene, false);
    const std::vector<std::uint8_t> rgba = read_pixels<std::uint8_t>(gl, width, height, GL_RGBA, GL_UNSIGNED_BYTE, 4);
    image.depth = read_pixels<float>(gl, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, 1);

    gl.glShadeModel(GL_FLAT);
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_faces(gl, scene, true);
    const std::vector<std::uint8_t> numbers =
        read_pixels<std::uint8_t>(gl, width, height, GL_RGBA, GL_UNSIGNED_BYTE, 4);
    if (const GLenum error = gl.glGetError(); error != GL_NO_ERROR) {
        char text[64];
        std::snprintf(text, sizeof text, "OpenGL error 0x%04x while drawing", error);
        return fail(std::string(text));
    }

    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    image.rgb.resize(3 * pixels);
    image.face.assign(pixels, kNoFace);
    for (std::size_t i = 0; i < pixels; ++i) {
        for (std::size_t k = 0; k < 3; ++k) image.rgb[3 * i + k] = rgba[4 * i + k];
        const std::uint32_t n = numbers[4 * i] | (std::uint32_t{numbers[4 * i + 1]} << 8) |
                                (std::uint32_t{numbers[4 * i + 2]} << 16);
        if (n == 0) continue;
        if (n > scene.face_margin.size())
            return fail("OpenGL drew face number " + std::to_string(n) + ", which the body has not");
        image.face[i] = n - 1;
    }

    image.projected.assign(scene.positions.size(), {kNaN, kNaN});
    for (std::size_t v = 0; v < scene.positions.size(); ++v) {
        const glm::dvec3& p = scene.positions[v];
        GLdouble x = 0, y = 0, z = 0;
        if (gl.gluProject(p.x, p.y, p.z, model_view, projection, viewport, &x, &y, &z) == GL_TRUE) {
            image.projected[v] = {x, height - y};  // GL's window y runs up
        }
    }
    return {};
}

}  // namespace fxr::host
