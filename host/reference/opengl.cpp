// The one file with GL headers: Mesa's OSMesa (a software OpenGL drawing into memory, no display)
// and GLU. Legacy fixed-function GL 1.x calls only.
#include "reference/opengl.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <GL/osmesa.h>  // GL/gl.h
#include <GL/glu.h>
#include <glm/gtc/type_ptr.hpp>

#include "measure/measure_targets.hpp"  // kNoFace
#include "reference/numbers.hpp"

namespace fxr::host {

bool opengl_reference_built() { return true; }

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
    OffscreenContext(int width, int height)
        : buffer_(4 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
        context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);  // 24-bit depth, no stencil
        current_ = context_ != nullptr &&
                   OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height) == GL_TRUE;
    }
    ~OffscreenContext() {
        if (context_ == nullptr) return;
        if (current_) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(context_);
    }
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;

    bool current() const { return current_; }

private:
    std::vector<unsigned char> buffer_;
    OSMesaContext context_ = nullptr;
    bool current_ = false;
};

std::string gl_string(GLenum name) {
    const GLubyte* text = glGetString(name);
    return text != nullptr ? reinterpret_cast<const char*>(text) : "?";
}

// The camera's two matrices: the lab's loaded as they are, the field of view's made by GLU.
void load_camera(const GlCamera& c) {
    glViewport(0, 0, c.width, c.height);
    glMatrixMode(GL_PROJECTION);
    if (c.lab) {
        glLoadMatrixd(glm::value_ptr(c.projection));
    } else {
        glLoadIdentity();
        gluPerspective(c.fov_deg, c.aspect, c.near_z, c.far_z);
    }
    glMatrixMode(GL_MODELVIEW);
    if (c.lab) {
        glLoadMatrixd(glm::value_ptr(c.view));
    } else {
        glLoadIdentity();
        gluLookAt(c.eye.x, c.eye.y, c.eye.z, c.target.x, c.target.y, c.target.z, c.up.x, c.up.y, c.up.z);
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
void draw_faces(const GlScene& scene, bool face_numbers) {
    for (const bool culled : {true, false}) {
        if (culled) {
            glEnable(GL_CULL_FACE);
        } else {
            glDisable(GL_CULL_FACE);
        }
        glBegin(GL_TRIANGLES);
        for (const GlTriangle& t : scene.triangles) {
            if (t.gl_culls != culled) continue;
            for (std::size_t k = 0; k < 3; ++k) {
                if (face_numbers) {
                    const std::uint32_t n = t.face + 1;
                    glColor3ub(static_cast<GLubyte>(n & 0xFF), static_cast<GLubyte>((n >> 8) & 0xFF),
                               static_cast<GLubyte>((n >> 16) & 0xFF));
                } else {
                    const glm::dvec3 c = t.levels[k] / 255.0;
                    glColor3d(c.r, c.g, c.b);
                }
                const glm::dvec3& p = scene.positions[t.corners[k]];
                glVertex3d(p.x, p.y, p.z);
            }
        }
        glEnd();
    }
}

// glReadPixels of the whole frame, rows turned top-down, `components` values a pixel.
template <typename T>
std::vector<T> read_pixels(int width, int height, GLenum format, GLenum type, std::size_t components) {
    const std::size_t row = components * static_cast<std::size_t>(width);
    std::vector<T> bottom_up(row * static_cast<std::size_t>(height)), top_down(bottom_up.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, format, type, bottom_up.data());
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
    OffscreenContext context(width, height);
    if (!context.current()) return fail("OSMesa gave no OpenGL context (OSMesaCreateContextExt / OSMesaMakeCurrent)");
    image = GlImage{};
    image.width = width;
    image.height = height;
    image.renderer = gl_string(GL_RENDERER) + ", OpenGL " + gl_string(GL_VERSION);

    load_camera(scene.camera);
    GLdouble model_view[16], projection[16];
    GLint viewport[4];
    glGetDoublev(GL_MODELVIEW_MATRIX, model_view);
    glGetDoublev(GL_PROJECTION_MATRIX, projection);
    glGetIntegerv(GL_VIEWPORT, viewport);
    if (!same_matrix(model_view, scene.camera.view) || !same_matrix(projection, scene.camera.projection)) {
        return fail("OpenGL's matrices are not the reference camera's (is GLU bound to another libGL than OSMesa's?)");
    }

    const bool wire = scene.mode == ShadeMode::wire;
    glDisable(GL_DITHER);
    glDisable(GL_LIGHTING);
    glDisable(GL_BLEND);
    glFrontFace(GL_CCW);  // fxr's front faces: counter-clockwise on the screen (raster.hpp's signed area > 0, y down)
    glCullFace(GL_BACK);
    glPolygonMode(GL_FRONT_AND_BACK, wire ? GL_LINE : GL_FILL);
    if (wire) {
        glDisable(GL_DEPTH_TEST);  // the core's lines have no depth test
    } else {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthRange(0, 1);
    }
    glClearColor(0, 0, 0, 0);
    glClearDepth(1);

    glShadeModel(scene.mode == ShadeMode::gouraud ? GL_SMOOTH : GL_FLAT);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_faces(scene, false);
    const std::vector<std::uint8_t> rgba = read_pixels<std::uint8_t>(width, height, GL_RGBA, GL_UNSIGNED_BYTE, 4);
    image.depth = read_pixels<float>(width, height, GL_DEPTH_COMPONENT, GL_FLOAT, 1);

    glShadeModel(GL_FLAT);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_faces(scene, true);
    const std::vector<std::uint8_t> numbers = read_pixels<std::uint8_t>(width, height, GL_RGBA, GL_UNSIGNED_BYTE, 4);
    if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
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
        if (gluProject(p.x, p.y, p.z, model_view, projection, viewport, &x, &y, &z) == GL_TRUE) {
            image.projected[v] = {x, height - y};  // GL's window y runs up
        }
    }
    return {};
}

}  // namespace fxr::host
