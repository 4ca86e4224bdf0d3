// fxr compare --reference opengl: the scene the float reference draws, handed to a real OpenGL
// (Mesa's off-screen OSMesa, legacy fixed-function GL, GLU's cameras), and what OpenGL drew turned
// into a ReferenceFrame, so that fxr compare measures it as it measures the float reference. No GL
// header here: opengl.cpp draws (opengl_unavailable.cpp in a build without OSMesa and GLU).
//
// What OpenGL is given, from the float reference's own pieces:
//   camera    the same matrices: the lab's view transform (lab_view_matrix) and its projection
//             x H / z as a matrix (lab_projection), loaded with glLoadMatrixd; or, with --fov,
//             gluLookAt and gluPerspective of the same eye, target, up, field of view and depth range
//   lighting  the float reference's model (light.hpp, surface.hpp) evaluated on the CPU, as
//             fixed-function GL has no such model: flat, one colour a face (its centroid and face
//             normal, GL_FLAT); gouraud, a colour a vertex (its vertex normal, GL_SMOOTH); wire, 255
//   culling   the scene test (6.1) on the CPU, back faces on the screen (6.3) by GL_CULL_FACE
//             (fxr's front faces are counter-clockwise on the screen: glFrontFace(GL_CCW)); two-sided
//             faces drawn both ways, lit from the side they show
// What differs by design: OpenGL interpolates colours perspective-correct (the core on the screen
// unless --perspective), draws faces beyond the core's guard band instead of rejecting them, rounds
// colours to 8 bits itself, holds its matrices in single precision (Mesa) and walks lines by its
// own rule.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <fxr/color.hpp>
#include <fxr/scene.hpp>
#include <fxr/status.hpp>

#include "reference/camera.hpp"
#include "reference/frame.hpp"
#include "reference/mesh.hpp"
#include "result.hpp"

namespace fxr::host {

struct RenderOptions;

// Whether fixed-function OpenGL can draw the scene as the core does: a failure says why not, one line:
// Phong (GL lights vertices, not pixels), textured faces (GL samples and modulates its own way),
// the orthographic projection (the float reference, whose matrices GL takes, has none).
Result<> check_opengl_support(const ReferenceBody& body, const Scene& scene);

// The lab's projection (camera.hpp: x' = cx + f x / z, y' = cy - f y / z, the depth
// (1/n - 1/z) / (1/n - 1/f)) as an OpenGL projection matrix on the lab's view space (x right, y up,
// z forward): clip w = z, x times 2 f / W, y times 2 f / H, window z the float reference's depth.
glm::dmat4 lab_projection(const ReferenceCamera& camera);

// The camera as OpenGL is given it, and the matrices it must end up with.
struct GlCamera {
    bool lab = false;                           // the lab's: glLoadMatrixd of both; else gluLookAt and gluPerspective
    glm::dmat4 view{1.0};                       // lab_view_matrix, or glm::lookAt (what gluLookAt makes)
    glm::dmat4 projection{1.0};                 // lab_projection, or glm::perspective (what gluPerspective makes)
    glm::dvec3 eye{0.0}, target{0.0}, up{0.0};  // gluLookAt's
    double fov_deg = 0, aspect = 1, near_z = 1, far_z = 2;  // gluPerspective's (near and far: the lab's too)
    int width = 0, height = 0;                              // the viewport
};

// One face as OpenGL draws it.
struct GlTriangle {
    std::uint32_t face = 0;                  // the body's triangle
    std::array<std::uint32_t, 3> corners{};  // its vertices, in the core's order
    std::array<glm::dvec3, 3> levels{};      // each corner's 0-255 channels, after the range policy
    bool gl_culls = true;                    // drawn with GL_CULL_FACE on; false: both orientations
};

struct GlScene {
    GlCamera camera;
    ShadeMode mode = ShadeMode::gouraud;  // wire, flat or gouraud
    std::vector<glm::dvec3> positions;    // the body's placed vertices (glVertex3d)
    std::vector<GlTriangle> triangles;    // the faces not culled by the scene test
    std::vector<double> face_margin;  // per body triangle: its pixels' terminator margin (ReferenceFrame::terminator)
};

// The scene of `scene` on `body` as OpenGL draws it, lit by the float reference's model under the
// range scale of `float_frame` (the float reference's frame of the same scene). Errors as
// make_reference_camera; check_opengl_support scenes are the caller's to refuse first.
Status make_gl_scene(const ReferenceBody& body, const Scene& scene, int width, int height,
                     const ReferenceFrame& float_frame, GlScene& gl);

// What OpenGL drew, rows top-down (glReadPixels' bottom-up rows turned over).
struct GlImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;      // 3 bytes a pixel: the 0-255 levels
    std::vector<std::uint32_t> face;    // the face at each pixel (a second pass, faces as colours); kNoFace where none
    std::vector<float> depth;           // window z, 0 near .. 1 far; 1 where nothing was filled
    std::vector<glm::dvec2> projected;  // gluProject of each vertex with GL's matrices, pixels, y down;
                                        // NaN where it fails (clip w = 0)
    std::string renderer;               // GL_RENDERER and GL_VERSION
};

// The image as the metrics see a reference: covered where a face was drawn, levels and faces as
// drawn, and the final colours (rgb888, rgb565, fields) made from the levels as the float reference
// makes them from its intensities (write_colours: `color` times the level in one channel, the
// levels themselves in three), the projected vertices gluProject's (NaN where the float
// reference's are: not drawable by the core's rule), each pixel's terminator margin its face's.
// Textures and texels: none.
void opengl_frame(const GlImage& image, const GlScene& scene, const ReferenceFrame& float_frame, Rgb888 color,
                  Rgb888 background, ReferenceFrame& frame);

// check_opengl_support, make_gl_scene, draw_opengl (opengl.hpp) and opengl_frame: the OpenGL frame of
// the scene of `options`. `renderer` gets GL_RENDERER and GL_VERSION. Fails with the message of what
// went wrong.
Result<> render_opengl(const ReferenceBody& body, const RenderOptions& options, const ReferenceFrame& float_frame,
                       ReferenceFrame& frame, std::string* renderer = nullptr);

}  // namespace fxr::host
