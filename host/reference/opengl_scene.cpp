#include "reference/opengl_scene.hpp"

#include <algorithm>
#include <cmath>

#include "reference/light.hpp"
#include "measure/measure_targets.hpp"  // kNoFace
#include "reference/numbers.hpp"
#include "reference/opengl.hpp"
#include "reference/raster.hpp"
#include "reference/surface.hpp"
#include "reference/texture.hpp"
#include "render_command.hpp"

namespace fxr::host {

Result<> check_opengl_support(const ReferenceBody& body, const Scene& scene) {
    if (scene.mode == ShadeMode::phong) {
        return fail(
            "--reference opengl compares wire, flat and gouraud: fixed-function OpenGL lights vertices, not "
            "each pixel (phong)");
    }
    if (scene.camera.projection.kind == Projection::Kind::orthographic) {
        return fail(
            "--reference opengl takes the lab's camera or --fov's, not --ortho (the float reference, whose "
            "matrices it uses, draws --ortho: compare with it)");
    }
    for (std::size_t i = 0; i < body.triangles.size(); ++i) {
        if (texture_of(body, scene, material_of(body, i)) != nullptr) {
            return fail(
                "--reference opengl draws no textures (fixed-function OpenGL samples and modulates them its own "
                "way): add --textures off");
        }
    }
    return {};
}

glm::dmat4 lab_projection(const ReferenceCamera& camera) {
    const double n = camera.near_z, f = camera.far_z;
    glm::dmat4 p(0.0);  // p[column][row]
    p[0][0] = 2 * camera.focal_px / camera.width;
    p[1][1] = 2 * camera.focal_px / camera.height;
    // ndc z = A + B / z: -1 at the near plane, +1 at the far one; window z = (ndc z + 1) / 2.
    p[2][2] = (f + n) / (f - n);
    p[3][2] = -2 * f * n / (f - n);
    p[2][3] = 1;  // clip w = z: the lab's view space looks along +z
    return p;
}

namespace {

// Whether the face shows its back on the screen, by the float reference's projected corners
// (raster.hpp's signed area, y down); false where a corner is not drawable (clipped: the scene test
// decides there).
bool facing_away_on_screen(const ReferenceFrame& float_frame, const Triangle& t) {
    const glm::dvec2 a = float_frame.projected[t.a], b = float_frame.projected[t.b], c = float_frame.projected[t.c];
    const double area2 = signed_area2(a, b, c);
    return !std::isnan(area2) && !(area2 > 0);
}

}  // namespace

Status make_gl_scene(const ReferenceBody& body, const Scene& scene, int width, int height,
                     const ReferenceFrame& float_frame, GlScene& gl) {
    const ReferenceCameraSpec spec = to_reference(scene, body.bounds);
    ReferenceCamera camera{};
    if (const Status status = make_reference_camera(spec, width, height, camera); status != Status::ok) return status;
    gl = GlScene{};
    gl.camera = {camera.lab,
                 camera.view,
                 camera.lab ? lab_projection(camera) : camera.projection,
                 spec.eye,
                 spec.target,
                 spec.up,
                 spec.fov_deg,
                 static_cast<double>(width) / height,
                 camera.near_z,
                 camera.far_z,
                 width,
                 height};
    gl.mode = scene.mode;
    gl.positions = body.positions;
    gl.face_margin.assign(body.triangles.size(), kInfinity);

    // The lighting as frame.cpp has it: the scene's for every face, or each face's material and tint.
    const bool surface = has_surface(body);
    const ReferenceLighting lighting = to_reference(scene.lighting, spec.eye, spec.target);
    const std::vector<ReferenceLighting> lightings = surface ? face_lightings(body, scene, spec.eye, spec.target)
                                                             : std::vector<ReferenceLighting>{};
    const std::vector<const ReferenceLighting*> vertex_lighting =
        surface ? vertex_lightings(body, lightings)
                : std::vector<const ReferenceLighting*>(body.positions.size(), &lighting);
    const double scale = float_frame.range_scale;
    const bool projected = float_frame.projected.size() == body.positions.size();

    for (std::size_t i = 0; i < body.triangles.size(); ++i) {
        const Triangle& t = body.triangles[i];
        const bool two_sided = !body.two_sided.empty() && body.two_sided[i] != 0;
        // The scene test (6.1): N.(O - V1) > 0; a two-sided face failing it is drawn from behind.
        const bool behind = scene.cull == CullMode::scene &&
                            !(glm::dot(body.face_normals[i], spec.eye - body.positions[t.a]) > 0);
        if (behind && !two_sided) continue;
        GlTriangle face;
        face.face = static_cast<std::uint32_t>(i);
        face.corners = {t.a, t.b, t.c};
        // A one-sided face: GL culls it where it faces away (under cull none, drawn both ways, lit
        // from the front). A two-sided one under the scene test: behind it, drawn both ways and lit
        // from behind; else culled on the screen as the core's screen test does. Under screen or
        // none: drawn both ways, lit from the side the screen shows.
        bool lit_back = false;
        if (!two_sided) {
            face.gl_culls = scene.cull != CullMode::none;
        } else if (scene.cull == CullMode::scene) {
            face.gl_culls = !behind;
            lit_back = behind;
        } else {
            face.gl_culls = false;
            lit_back = projected && facing_away_on_screen(float_frame, t);
        }
        const double side = lit_back ? -1 : 1;
        double& margin = gl.face_margin[i];
        if (scene.mode == ShadeMode::wire) {
            face.levels.fill(glm::dvec3(255));
        } else if (scene.mode == ShadeMode::flat) {
            // The model once per face, at its centroid with the face normal.
            const ReferenceLighting& face_lighting = surface ? lightings[i] : lighting;
            const glm::dvec3 centroid = (body.positions[t.a] + body.positions[t.b] + body.positions[t.c]) / 3.0;
            const glm::dvec3 normal = side * body.face_normals[i];
            face.levels.fill(ranged(shade(face_lighting, normal, centroid), scale));
            margin = terminator_margin(face_lighting, normal, centroid);
        } else {
            // Gouraud: the model at each corner with its vertex normal, tinted by its colour.
            for (std::size_t k = 0; k < 3; ++k) {
                const std::uint32_t v = face.corners[k];
                const glm::dvec3 normal = side * body.vertex_normals[v];
                glm::dvec3 levels = ranged(shade(*vertex_lighting[v], normal, body.positions[v]), scale);
                if (!body.colors.empty())
                    levels *= glm::dvec3(body.colors[v].r, body.colors[v].g, body.colors[v].b) / 255.0;
                face.levels[k] = levels;
                margin = std::min(margin, terminator_margin(*vertex_lighting[v], normal, body.positions[v]));
            }
        }
        gl.triangles.push_back(face);
    }
    return Status::ok;
}

namespace {

// 0-255 levels as RGB565 fields, unrounded (frame.cpp's).
glm::dvec3 fields_of_levels(const glm::dvec3& levels) { return levels * kFieldMax / 255.0; }

std::uint8_t rounded(double level) { return static_cast<std::uint8_t>(std::clamp(std::lround(level), 0L, 255L)); }

}  // namespace

void opengl_frame(const GlImage& image, const GlScene& scene, const ReferenceFrame& float_frame, Rgb888 color,
                  Rgb888 background, ReferenceFrame& frame) {
    const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    frame = ReferenceFrame{};
    frame.width = image.width;
    frame.height = image.height;
    frame.rgb = float_frame.rgb;
    frame.surface = float_frame.surface;
    frame.peak = float_frame.peak;
    frame.range_scale = float_frame.range_scale;
    frame.stats = float_frame.stats;
    frame.stats.drawn = static_cast<std::uint32_t>(scene.triangles.size());  // handed to GL; GL culls some
    frame.projected = image.projected;
    for (std::size_t v = 0; v < frame.projected.size() && v < float_frame.projected.size(); ++v) {
        if (std::isnan(float_frame.projected[v].x)) frame.projected[v] = {kNaN, kNaN};
    }
    frame.face = image.face;
    frame.depth = image.depth;
    frame.intensity.assign(pixels, static_cast<float>(kNaN));
    frame.channels.assign(3 * pixels, static_cast<float>(kNaN));
    frame.fields.assign(3 * pixels, static_cast<float>(kNaN));
    frame.terminator.assign(pixels, static_cast<float>(kInfinity));
    frame.rgb888.resize(3 * pixels);
    frame.rgb565.resize(pixels);
    frame.texels.assign(2 * pixels, -1);
    frame.face_textures.assign(scene.face_margin.size(), -1);
    // As write_colours: three channels are the colour (not in wire); one is the level of `color`.
    const bool levels_are_colour = frame.rgb && scene.mode != ShadeMode::wire;
    const Palette palette = make_palette(color);
    const glm::dvec3 surface(color.r, color.g, color.b);
    for (std::size_t i = 0; i < pixels; ++i) {
        const std::uint32_t face = image.face[i];
        if (face == kNoFace) {
            frame.rgb888[3 * i] = background.r;
            frame.rgb888[3 * i + 1] = background.g;
            frame.rgb888[3 * i + 2] = background.b;
            frame.rgb565[i] = pack_rgb565(background);
            continue;
        }
        const Rgb888 drawn{image.rgb[3 * i], image.rgb[3 * i + 1], image.rgb[3 * i + 2]};
        // One channel: GL drew the level on all three; channel 0 is it.
        const glm::dvec3 levels = levels_are_colour ? glm::dvec3(drawn.r, drawn.g, drawn.b) : glm::dvec3(drawn.r);
        const glm::dvec3 colour = levels_are_colour ? levels : surface * levels.x / 255.0;
        frame.intensity[i] = static_cast<float>(levels.x);
        for (int k = 0; k < 3; ++k) {
            const auto c = static_cast<std::size_t>(k);
            frame.channels[3 * i + c] = static_cast<float>(levels[k]);
            frame.fields[3 * i + c] = static_cast<float>(fields_of_levels(colour)[k]);
            frame.rgb888[3 * i + c] = rounded(colour[k]);
        }
        frame.rgb565[i] = levels_are_colour ? pack_rgb565(drawn) : palette.entries[drawn.r];
        if (face < scene.face_margin.size()) frame.terminator[i] = static_cast<float>(scene.face_margin[face]);
    }
}

Result<> render_opengl(const ReferenceBody& body, const RenderOptions& options, const ReferenceFrame& float_frame,
                       ReferenceFrame& frame, std::string* renderer) {
    if (!opengl_reference_built()) return fail(std::string(kNoOpenGLReference));
    if (auto r = check_opengl_support(body, options.scene); !r) return r;
    GlScene scene;
    if (const Status status = make_gl_scene(body, options.scene, options.width, options.height, float_frame, scene);
        status != Status::ok) {
        return fail(std::string("cannot render the OpenGL reference: ") + status_text(status));
    }
    GlImage image;
    if (auto r = draw_opengl(scene, image); !r) return r;
    opengl_frame(image, scene, float_frame, options.color, options.background, frame);
    if (renderer != nullptr) *renderer = image.renderer;
    return {};
}

}  // namespace fxr::host
