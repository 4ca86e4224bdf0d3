// `fxr compare`: the integer core against a reference on the same scene, as one line of JSON: the
// float reference (reference.hpp), or with --reference opengl the scene drawn by OpenGL
// (reference/opengl_scene.hpp), measured by the same metrics. The pieces are pure functions so that
// tests can drive them in-process.
//
// Coverage. Filled modes: a core pixel is covered when its depth buffer entry is not kDepthFar (a
// write needs depth16 < the stored value, so a drawn pixel is always below kDepthFar, whatever its
// level, even level 0). Wire mode has no depth buffer; the core draws every line at level 255 into
// an Intensity8Target cleared to 0, so there a pixel is covered when its level is not 0. (Comparing
// the RGB565 frame with the background would fail when the surface colour equals the background.)
// A reference pixel is covered when its intensity is not NaN, in every mode.
//
// Channels. A one-channel scene compares the core's levels with the reference's intensities. A scene
// with rgb lighting, or a body with a surface (materials, vertex colours, textures: the colour of a
// pixel comes from them), compares R, G and B: the core renders into a Levels888Target, the
// reference gives its per-channel values; a pixel's error is the largest of its three channels'
// errors, and each channel is also measured alone. A textured pixel's levels are its RGB565
// colour's (the core's expanded by expand_rgb565, the reference's unrounded sample by the same map),
// so the core's rounding to 5 and 6 bits shows in them (up to 4 levels of red and blue).
//
// Surfaces. A body with a surface is also measured in RGB565 fields, the format the core writes: its
// RGB565 frame against the reference's unrounded fields (ReferenceFrame::fields), in steps of each
// field; and, where it is textured, by the texel each renderer's sample point falls in (the core's
// found by rendering the body with textures whose texels hold their own indices, unlit).
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "loaded_body.hpp"
#include "options.hpp"  // q16_decimal
#include "reference.hpp"
#include "render_command.hpp"
#include "result.hpp"

namespace fxr::host {

// ---- the core's levels ---------------------------------------------------------------------------

// The core's own 0-255 levels (Intensity8Target; Levels888Target for rgb lighting), before colour and
// RGB565 rounding.
struct LevelFrame {
    int width = 0;
    int height = 0;
    int channels = 1;                   // levels a pixel: 1, or 3 (R, G, B) for rgb lighting
    std::vector<std::uint8_t> levels;   // row-major, `channels` a pixel; 0 where not covered
    std::vector<std::uint8_t> covered;  // 1 where the core drew (see the coverage note above)
    std::vector<std::uint32_t> faces;   // the face shown at each pixel; kNoFace where none
    RenderStats stats{};
};

// Renders the scene of `options` (size and scene; colours play no part) of `body` into `frame`.
// Fails with the message ("cannot render: ...").
Result<> render_levels(const LoadedBody& body, const RenderOptions& options, LevelFrame& frame);

// Whether `body` is lit on three channels under `options`: rgb lighting, or a surface (has_surface).
bool three_channels(const LoadedBody& body, const RenderOptions& options);

// The reference's intensities rounded to the nearest level (as its rgb565 image does), and its
// coverage: one level a pixel, or three (R, G, B) when frame.rgb.
void reference_levels(const ReferenceFrame& frame, std::vector<std::uint8_t>& levels,
                      std::vector<std::uint8_t>& covered);

// ---- the metrics (pure) --------------------------------------------------------------------------

struct LevelMetrics {
    std::size_t covered_int = 0;        // pixels the core covers
    std::size_t covered_float = 0;      // pixels the reference covers
    std::size_t coverage_mismatch = 0;  // pixels covered by exactly one of them
    std::size_t both_covered = 0;       // the pixels the level figures are over
    int max_abs_err = 0;                // levels, pixel against the same pixel
    double mean_abs_err = 0;            // levels; 0 when no pixel is covered by both
    double within_1 = 1;                // fraction of both_covered within one level; 1 when there are none
    std::size_t bad_pixels = 0;         // coverage_mismatch + both-covered pixels more than one level apart
    // The pixels both cover, split by what they show. An edge whose corners the core rounds to
    // 1/256 pixel can fall on the other side of a pixel centre than in the reference, and two
    // surfaces closer than a depth step can be ordered the other way: such a pixel shows another
    // face (face_mismatch) and its error is the step between two faces, not an error of shading.
    // The *_same_face figures are over the pixels that show the same face in both: the shading.
    std::size_t face_mismatch = 0;
    int max_abs_err_same_face = 0;
    double within_1_same_face = 1;
    // The same-face maximum without the faces thinner than half a pixel (smallest altitude in the
    // reference): a sliver's interpolated intensity changes by its whole range across a fraction
    // of a pixel, so the 1/256 px rounding of its corners moves a pixel's level by many steps
    // there, an ill-conditioned spot rather than a shading error. Left out too: the pixels lit
    // where the model itself jumps (terminator_pixels).
    int max_abs_err_shading = 0;
    double within_1_shading = 1;
    double mean_abs_err_shading = 0;  // a bias of the rounding shows here first: 0.5 where every level is one off
    // Coverage mismatches with no pixel of the other renderer's in their 3x3 neighbourhood: for
    // wire, where a line one pixel over makes its whole length a mismatch.
    std::size_t coverage_mismatch_1px = 0;
    // Intersection over union of the two coverages: both_covered / pixels either covers; 1 when
    // neither covers any.
    double coverage_iou = 1;
};

// One renderer's frame as the metrics see it: width x height pixels of `channels` levels each,
// coverage (nonzero = covered) and the face shown at each pixel. Levels and faces of uncovered
// pixels are ignored.
struct LevelView {
    std::span<const std::uint8_t> levels;
    std::span<const std::uint8_t> covered;
    std::span<const std::uint32_t> faces;
    int channels = 1;
};

// What the *_shading figures leave out, each optional (nonzero = left out).
struct IllConditioned {
    std::span<const std::uint8_t> faces;   // one entry a face: thin_faces
    std::span<const std::uint8_t> pixels;  // one entry a pixel: terminator_pixels
};

// The two views have the same channels; a pixel's error is the largest over them, or with
// `channel` that channel's alone. Views of other sizes or channels give no figures (the defaults).
LevelMetrics compare_levels(int width, int height, const LevelView& core, const LevelView& reference,
                            const IllConditioned& left_out = {}, std::optional<int> channel = std::nullopt);

// Marks the faces whose projection in the reference frame is thinner than half a pixel.
std::vector<std::uint8_t> thin_faces(const ReferenceBody& body, const ReferenceFrame& frame);

// With a specular term the model jumps by f Ii ks (R.V)^n where L.N passes 0 (reference.hpp,
// terminator_margin): a pixel lit within the core's error of L.N from a terminator may take the
// other side there, a discontinuity of the model rather than a shading error. That error: unit
// vectors of Q1.14 (about 2^-13), and in Phong the per-pixel normal, whose interpolation weights
// come from corners rounded to 1/256 px: on a face of a few pixels whose vertex normals differ by
// most of a radian that moves the normal by up to 1e-3 (measured on bunny: a flip at L.N = -0.0010).
// Measured over 16 eyes on bunny and teddy with four lights, 2^-9 leaves out 0.2-0.7 % of the
// same-face pixels.
inline constexpr double kTerminatorMargin = 1.0 / 512;

// Marks the pixels whose reference value was lit within kTerminatorMargin of a terminator.
std::vector<std::uint8_t> terminator_pixels(const ReferenceFrame& frame);

// The shading error as a PSNR: the core's 0-255 levels against the reference's unrounded values
// (frame.intensity, or frame.channels when frame.rgb; clamped to 0-255 as levels are), over the
// pixels both cover and every channel: 10 log10(255^2 / MSE). No RGB565 rounding and no colour
// enter it. Nothing when no pixel is covered by both or the MSE is 0; the JSON prints null.
std::optional<double> levels_psnr_db(const LevelView& core, const ReferenceFrame& frame);

// ---- a surface's colours: RGB565 fields and texels ------------------------------------------------

// The core's RGB565 pixels against the reference's unrounded fields, in steps of each field (red and
// blue 1/31 of their range, green 1/63), over the pixels the *_shading level figures are over (the
// same face in both; thin faces and pixels lit at a terminator left out), or over those of them the
// reference textures whose sample points fall in the same texel in both (`core_texels`, as
// core_texels gives them; empty: every textured one): there the error is the lighting's, the
// modulation's and, bilinear, the weights', not a texel taken for its neighbour. The core rounds to
// whole fields: half a step is the least its error can be.
struct FieldMetrics {
    std::size_t pixels = 0;  // compared
    double max_step = 0;     // the largest field error
    double mean_step = 0;    // over pixels and fields
    double within_1 = 1;     // share of the pixels whose three fields are each within one step; 1 when none
};
enum class FieldPixels { all, textured };
FieldMetrics compare_fields(std::span<const std::uint16_t> core565, std::span<const std::uint32_t> core_faces,
                            const ReferenceFrame& frame, const IllConditioned& left_out, FieldPixels which,
                            std::span<const std::int32_t> core_texels = {});

// The texel the core's sample point falls in at each pixel, found by rendering `body` unlit, white
// and with nearest sampling, each texture's texels replaced by their own indices (x + y W: a texture
// of at most 65536 texels), in the scene of `options` otherwise (the same faces, texture coordinates
// and mapping): x, y, 2 a pixel, -1 where the core draws no textured face. `faces`: the faces the
// core shows (LevelFrame::faces), whose textures decode the indices. `measured` false (and `texels`
// empty) without textures, or where one is larger; a failure where the render fails.
Result<> core_texels(const LoadedBody& body, const RenderOptions& options, std::span<const std::uint32_t> faces,
                     std::vector<std::int32_t>& texels, bool& measured);

// The texels of the pixels that show the same textured face in both (thin faces left out): how many
// differ, and how many lie more than one texel step away on either axis (one step: across the
// texture's edge under repeat).
struct TexelMetrics {
    std::size_t pixels = 0;  // compared
    std::size_t other = 0;   // another texel
    std::size_t far = 0;     // more than one step away
};
TexelMetrics compare_texels(std::span<const std::int32_t> core_texels, std::span<const std::uint32_t> core_faces,
                            const ReferenceFrame& frame, const ReferenceBody& reference,
                            std::span<const std::uint8_t> thin);

struct ImageMetrics {
    // Over ALL pixels of the frame (background included): the fraction whose R5, G6 and B5 fields
    // (core RGB565 against the reference's rgb565) are each equal or one step apart.
    double within_565 = 1;
    // The images as a display shows them: the core's RGB565 expanded to 8 bits (expand_rgb565)
    // against the reference's rgb888 (not rounded to RGB565), over all pixels and channels:
    // 10 log10(255^2 / MSE). The RGB565 rounding of the core's image (up to 4 steps of 255 in R and
    // B) dominates it. Nothing when the two images are identical (MSE 0); the JSON prints null.
    std::optional<double> psnr_rgb565_db;
};

// core565 and ref565 one entry a pixel, ref888 three bytes a pixel.
ImageMetrics compare_images(std::span<const std::uint16_t> core565, std::span<const std::uint16_t> ref565,
                            std::span<const std::uint8_t> ref888);

// The largest distance in pixels between a vertex as the core projects it (make_view + project on
// the body's placed Q16.16 positions, kSubpixelBits fractional bits) and as the reference does (frame.projected),
// over the vertices drawable in both. `compared` gets their number, `drawable_mismatch` the number
// of vertices drawable in exactly one, `mean_px` (when given) the mean distance over them (0 for none).
double vertex_error_px(const LoadedBody& body, const Scene& scene, int width, int height, const ReferenceFrame& frame,
                       std::size_t& compared, std::size_t& drawable_mismatch, double* mean_px = nullptr);

// The heat map, 3 bytes a pixel: magenta (ff00ff) where exactly one covers; where both cover, black
// when the levels are equal and grey min(255, 64 |error|) otherwise (1 level: 64, 2: 128, 3: 192,
// 4 and more: white), the error the largest over the `channels` levels of a pixel; black where
// neither covers.
std::vector<std::uint8_t> diff_image(std::span<const std::uint8_t> int_levels,
                                     std::span<const std::uint8_t> int_covered,
                                     std::span<const std::uint8_t> float_levels,
                                     std::span<const std::uint8_t> float_covered, int channels = 1);

// ---- one scene, a grid of scenes -----------------------------------------------------------------

// What the core is compared with: the float reference (host/reference/), or the scene drawn by
// OpenGL (reference/opengl_scene.hpp: Mesa's OSMesa, fixed-function GL, GLU's cameras).
enum class ReferenceKind : std::uint8_t { float_glm, opengl };
inline constexpr std::string_view kReferenceNames[] = {"float", "opengl"};

// Whether the scene can be compared against `kind`: a failure says why not, one line: an OpenGL
// reference this build lacks (`opengl_built`: opengl_reference_built()), then what fixed-function
// OpenGL cannot draw as the core does (check_opengl_support).
Result<> check_reference(ReferenceKind kind, bool opengl_built, const ReferenceBody& body, const Scene& scene);

struct CompareResult {
    LevelMetrics levels;                       // rgb: each pixel's worst channel
    std::vector<LevelMetrics> channel_levels;  // rgb: R, G, B each alone; empty for one channel
    std::optional<double> psnr_levels_db;      // levels_psnr_db
    ImageMetrics image;
    double vertex_err_px = 0;
    double vertex_err_mean_px = 0;
    std::size_t vertices_compared = 0;
    std::size_t vertex_drawable_mismatch = 0;
    // A body with a surface (else the defaults): its fields, all and textured, and its texels (where
    // textured and measured: texels_measured).
    bool surface = false;
    FieldMetrics fields, textured_fields;
    bool texels_measured = false;
    TexelMetrics texels;
    std::string renderer;  // opengl: GL_RENDERER and GL_VERSION; empty for the float reference
};

// The labels of the three panels, in their top-left corners (bitmap_font.hpp's draw_label, a
// font pixel of panel_label_scale image pixels, that many from the panel's corner): "fxr", the
// reference's name (kReferenceNames), kHeatMapLabel. `panels` is 3 width x height RGB888 pixels.
inline constexpr std::string_view kHeatMapLabel = "|error|";
int panel_label_scale(int height);  // 1 up to 199 rows, then a step every 100, 4 at most
void label_panels(std::span<std::uint8_t> panels, int width, int height, ReferenceKind against);

// Renders the scene of `options` with the core (render_frame and render_levels) and the reference
// `against` (the float reference; OpenGL: the float reference too, whose range scale it takes), and
// measures. `diff`, when given, gets the heat map, or with `panels` three pictures side by side
// (3 width x height): the core's frame | the reference's frame (the float reference's unquantised)
// | the heat map, labelled (label_panels). Fails with the message of what could not be rendered.
Result<> compare_scene(const LoadedBody& body, const ReferenceBody& reference, const RenderOptions& options,
                       CompareResult& result, std::vector<std::uint8_t>* diff = nullptr, bool panels = false,
                       ReferenceKind against = ReferenceKind::float_glm);

// `n` eyes orbiting camera.target at the distance |eye - target|: azimuths 360k/n degrees around
// the up axis (k = 0 at the azimuth of camera.eye), and the sine of the elevation over the plane
// perpendicular to up going from +0.9 to -0.9 in n equal steps, (0.9 (1 - (2k + 1) / n)): one turn
// of a spiral, from above to below. Computed in double, rounded to Q16.16 (clamped just beyond
// +-1024 units so that the core reports out_of_range rather than the host overflowing).
std::vector<Vec3q16> grid_eyes(const Camera& camera, int n);

struct CompareOptions {
    RenderOptions render;                                // -o/--output and --png are refused: compare writes no frame
    std::optional<std::string> diff;                     // heat map, .ppm or .png
    bool panels = false;                                 // the diff file holds core | reference | heat map
    int grid = 0;                                        // 0: the one scene of the options
    ReferenceKind reference = ReferenceKind::float_glm;  // --reference
};

// Parses the arguments after `compare`; a failure's problem is the usage error.
Result<> parse_compare_options(std::span<const std::string_view> args, CompareOptions& options);

// The worst of each figure over the positions (one without --grid), and the eye where it occurred
// (the first such position on ties).
struct CompareSummary {
    int positions = 0;
    std::size_t covered_int = 0, covered_float = 0;  // the fewest over the positions
    std::size_t coverage_mismatch = 0;               // the most
    double mismatch_ratio = 0;                       // the most coverage_mismatch / max(covered_int, 1)
    double coverage_iou = 1;                         // the least
    int max_abs_err = 0;
    double mean_abs_err = 0;
    double within_1 = 1, within_565 = 1;    // the least
    std::size_t face_mismatch = 0;          // the most
    int max_abs_err_same_face = 0;          // the most
    int max_abs_err_shading = 0;            // the most
    double within_1_shading = 1;            // the least
    double mean_abs_err_shading = 0;        // the most
    double within_1_same_face = 1;          // the least
    std::size_t coverage_mismatch_1px = 0;  // the most
    std::optional<double> psnr_levels_db;   // the least; nothing only if no position has an error
    std::optional<double> psnr_rgb565_db;   // the least; nothing only if every position is identical
    double vertex_err_px = 0;
    double vertex_err_mean_px = 0;  // the most
    std::size_t vertex_drawable_mismatch = 0;
    std::string renderer;  // CompareResult::renderer
    struct Eyes {
        Vec3q16 coverage_mismatch, mismatch_ratio, coverage_iou, max_abs_err, mean_abs_err, within_1, face_mismatch,
            max_abs_err_same_face, max_abs_err_shading, within_1_same_face, within_1_shading, mean_abs_err_shading,
            coverage_mismatch_1px, within_565, psnr_levels_db, psnr_rgb565_db, vertex_err_px, bad_pixels;
    } worst_eye{};
    std::size_t bad_pixels = 0;  // the most: the position whose heat map --diff writes
    // rgb lighting: the figures of each channel alone (R, G, B), the worst over the positions.
    int channels = 1;
    struct Channel {
        int max_abs_err = 0;
        double mean_abs_err = 0;
        double within_1 = 1;
        int max_abs_err_same_face = 0;
        int max_abs_err_shading = 0;
        double within_1_shading = 1;
        double mean_abs_err_shading = 0;
    };
    std::array<Channel, kChannels> channel{};
    // A body with a surface: the fields' figures (the largest errors, the least within_1) and, where
    // textured, the texels' shares of the compared pixels (the most), each with its eye.
    bool surface = false;
    struct Fields {
        std::size_t pixels = 0;  // the fewest
        double max_step = 0, mean_step = 0, within_1 = 1;
        Vec3q16 max_step_eye{}, mean_step_eye{}, within_1_eye{};
    } fields, textured_fields;
    bool texels_measured = false;  // at every position
    std::size_t texel_pixels = 0;  // the fewest
    double texel_other_ratio = 0, texel_far_ratio = 0;
    Vec3q16 texel_other_eye{}, texel_far_eye{};
};

// Runs compare_scene over the positions; `diff` gets the heat map of the position with the most
// bad pixels (coverage mismatches plus pixels more than one level apart). With `progress`, the
// positions done are shown there on a terminal (long_work.hpp), and SIGINT / SIGTERM stop the run
// with a message that starts with kStoppedBySignal.
inline constexpr std::string_view kStoppedBySignal = "stopped";
Result<> run_comparison(const LoadedBody& body, const ReferenceBody& reference, const CompareOptions& options,
                        CompareSummary& summary, std::vector<std::uint8_t>* diff = nullptr,
                        std::ostream* progress = nullptr);

// The JSON object, one line without the newline (or indented by `indent` spaces a level: for a
// terminal). Eyes are arrays [x, y, z]; wire mode leaves out face_mismatch (its lines are not
// faces' pixels); figures that are not finite print null.
std::string summary_json(const std::string& model, const CompareOptions& options, const CompareSummary& summary,
                         int indent = -1);

// What the figures a reader meets first mean, for a terminal, below the indented JSON.
extern const char* const kCompareFiguresNote;

// The whole command: exit status 0 on success, 1 on a runtime failure, 2 on bad usage.
int run_compare(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

std::string compare_usage();

}  // namespace fxr::host
