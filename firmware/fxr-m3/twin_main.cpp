// The Cortex-M program of the bench's float twin (bench/float_renderer.hpp): renders every baked
// twin body (baked_twin_bodies.hpp, from bench's fxr_bake_twin) in wire, flat and Gouraud (the twin
// has no Phong) on the bench scene with render_float() into an RGB565 frame and a 16-bit depth
// buffer, and prints one line per frame:
//   BODY MODE fnv1a64 HASH drawn N
// Built with the FPU (-mfloat-abi=hard, the Cortex-M4F) or without (soft float, libgcc's helpers):
// bench/arm_counts.sh counts each render_float() between the frame markers as it counts the core's.
// With `compare` on the command line each frame is also rendered by the core (uncounted, into a
// second frame) and the line ends with " same E of C": of the C pixels that either frame covers
// (depth written; in wire, not the background), E have the same colour in both.
#include <cstdint>

#include <fxr/fxr.hpp>

#include "baked_twin_bodies.hpp"
#include "float_target.hpp"
#include "frame_report.hpp"
#include "semihosting.hpp"

namespace {

using namespace fxr;

constexpr int kWidth = 240;
constexpr int kHeight = 240;
constexpr std::size_t kPixels = std::size_t{kWidth} * kHeight;

// In RAM (.bss): the twin's frame and depth, the core's for `compare`, and per-vertex scratch.
std::uint16_t twin_pixels[kPixels];
std::uint16_t twin_depth[kPixels];
std::uint16_t core_pixels[kPixels];
std::uint16_t core_depth_q16[kPixels];
bench::FloatScreenVertex twin_screen[baremetal::kMaxTwinVertices];
float twin_intensity[baremetal::kMaxTwinVertices];
ScreenVertex core_screen[baremetal::kMaxTwinVertices];
std::uint16_t core_intensity_q8[baremetal::kMaxTwinVertices];
std::uint32_t core_drawn_faces[drawn_face_words(baremetal::kMaxTwinTriangles)];

constexpr Palette kSurface = make_palette(kBenchSurface);
constexpr std::uint16_t kBackground = pack_rgb565(kBenchBackground);

Texture core_bilinear_textures[8];  // the core body's textures sampled bilinear, for the "bilinear" frames

// The core's frame of the same scene into core_pixels, and " same E of C" against the twin's.
bool compare_with_core(const Body& baked, const baremetal::FrameMode& mode) {
    Body body = baked;
    if (mode.bilinear && !baremetal::with_bilinear_textures(baked, core_bilinear_textures, body)) {
        baremetal::write0(": the core body has more than 8 textures\n");
        return false;
    }
    Rgb565Target target{core_pixels, core_depth_q16, kWidth, kHeight, &kSurface, kEveryRow, kBackground};
    target.clear();
    const std::size_t vertices = body.positions.size();
    RenderStats stats{};
    if (render(body, baremetal::bench_scene_of(mode),
               {{core_screen, vertices},
                {core_intensity_q8, vertices},
                {core_drawn_faces, drawn_face_words(body.triangles.size())}},
               target, stats) != Status::ok) {
        baremetal::write0(": the core cannot render it\n");
        return false;
    }
    std::uint32_t covered = 0, same = 0;
    for (std::size_t i = 0; i < kPixels; ++i) {
        const bool wire = mode.shade == ShadeMode::wire;
        const bool twin_covers = wire ? twin_pixels[i] != kBackground : twin_depth[i] != bench::kFloatDepthFar;
        const bool core_covers = wire ? core_pixels[i] != kBackground : core_depth_q16[i] != kDepthFar;
        if (twin_covers || core_covers) {
            ++covered;
            same += twin_pixels[i] == core_pixels[i] ? 1u : 0u;
        }
    }
    char same_text[11], covered_text[11];
    baremetal::decimal(same, same_text);
    baremetal::decimal(covered, covered_text);
    baremetal::write0(" same ");
    baremetal::write0(same_text);
    baremetal::write0(" of ");
    baremetal::write0(covered_text);
    return true;
}

bool render_and_report(const baremetal::BakedTwinBody& baked, const baremetal::FrameMode& mode, bool compare) {
    bench::FloatBody body = *baked.twin;
    body.texture.bilinear = body.texture.bilinear || mode.bilinear;
    bench::FloatRgb565Target target{twin_pixels, twin_depth, kWidth, kHeight, &kSurface};
    target.clear(kBackground);
    const std::size_t vertices = body.positions.size();
    RenderStats stats{};
    fxr_frame_begin();
    const Status status = bench::render_float(body, baremetal::bench_scene_of(mode),
                                              {{twin_screen, vertices}, {twin_intensity, vertices}}, target, stats);
    fxr_frame_end();

    if (status != Status::ok) {
        baremetal::write_frame_name(baked.name, mode, status_text(status));
        return false;
    }
    baremetal::write_frame_name(baked.name, mode, nullptr);
    baremetal::write_hash_and_drawn(twin_pixels, kPixels, stats.drawn);
    if (compare && !compare_with_core(*baked.core, mode)) return false;
    baremetal::write0("\n");
    return true;
}

}  // namespace

int main() {
    const char* names[std::size(baremetal::kBakedTwinBodies)];
    for (std::size_t i = 0; i < std::size(names); ++i) names[i] = baremetal::kBakedTwinBodies[i].name;
    baremetal::FrameSelection selection;
    if (!selection.read(names, std::size(names))) return 1;
    bool ok = true;
    for (const baremetal::BakedTwinBody& baked : baremetal::kBakedTwinBodies) {
        for (const baremetal::FrameMode& mode : baremetal::kModes) {
            if (mode.shade == ShadeMode::phong) continue;  // the twin has no Phong
            if (selection.wants(baked.name, mode, !baked.twin->uvs.empty()))
                ok = render_and_report(baked, mode, selection.compare()) && ok;
        }
    }
    return ok ? 0 : 1;
}
