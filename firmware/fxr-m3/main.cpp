// The Cortex-M program of the core: renders one frame of every baked body (baked_bodies.hpp, from
// `fxr bake`) in each shading mode with the core's render() into an RGB565 frame and a depth buffer
// in RAM, and prints over semihosting one line per frame:
//   BODY MODE fnv1a64 HASH drawn N
// with the same hash as the host's tests (fxr::frame_hash, include/fxr/frame_hash.hpp). The scene is the
// host's reference scene, `fxr render --preset bench` (fxr::bench_scene); tests/cross/cross_run.sh
// asserts that every hash equals the host's. The command line (frame_report.hpp) picks some
// bodies and modes; bench/arm_counts.sh counts each render() between the frame markers.
#include <cstdint>

#include <fxr/fxr.hpp>

#include "baked_bodies.hpp"
#include "frame_report.hpp"
#include "semihosting.hpp"

namespace {

using namespace fxr;

constexpr int kWidth = 240;
constexpr int kHeight = 240;
constexpr std::size_t kPixels = std::size_t{kWidth} * kHeight;

// In RAM (.bss): 115 KB of RGB565, 115 KB of Q0.16 depth, and per-vertex scratch.
std::uint16_t frame_pixels[kPixels];
std::uint16_t depth_q16[kPixels];
ScreenVertex screen_vertices[baremetal::kMaxBakedVertices];
std::uint16_t vertex_intensities_q8[baremetal::kMaxBakedVertices];  // the bench scene lights each body on one channel
std::uint32_t drawn_faces[drawn_face_words(baremetal::kMaxBakedTriangles)];

// The bench scene (fxr::bench_scene, `fxr render --preset bench`): white on grey 40.
constexpr Palette kSurface = make_palette(kBenchSurface);

Texture bilinear_textures[8];  // a body's textures sampled bilinear, for the "bilinear" frames

bool render_and_report(const baremetal::BakedBody& baked, const baremetal::FrameMode& mode) {
    Body body = *baked.body;
    if (mode.bilinear && !baremetal::with_bilinear_textures(*baked.body, bilinear_textures, body)) {
        baremetal::write_frame_name(baked.name, mode, "more than 8 textures");
        return false;
    }
    Rgb565Target target{frame_pixels, depth_q16, kWidth, kHeight, &kSurface, kEveryRow, pack_rgb565(kBenchBackground)};
    target.clear();
    const FrameScratch scratch{{screen_vertices, body.positions.size()},
                               {vertex_intensities_q8, body.positions.size()},
                               {drawn_faces, drawn_face_words(body.triangles.size())}};
    RenderStats stats{};
    fxr_frame_begin();
    const Status status = render(body, baremetal::bench_scene_of(mode), scratch, target, stats);
    fxr_frame_end();

    if (status != Status::ok) {
        baremetal::write_frame_name(baked.name, mode, status_text(status));
        return false;
    }
    baremetal::write_frame_name(baked.name, mode, nullptr);
    baremetal::write_hash_and_drawn(frame_pixels, kPixels, stats.drawn);
    baremetal::write0("\n");
    return true;
}

}  // namespace

int main() {
    const char* names[std::size(baremetal::kBakedBodies)];
    for (std::size_t i = 0; i < std::size(names); ++i) names[i] = baremetal::kBakedBodies[i].name;
    baremetal::FrameSelection selection;
    if (!selection.read(names, std::size(names))) return 1;
    bool ok = true;
    for (const baremetal::BakedBody& baked : baremetal::kBakedBodies) {
        for (const baremetal::FrameMode& mode : baremetal::kModes) {
            if (selection.wants(baked.name, mode, has_surface(*baked.body))) ok = render_and_report(baked, mode) && ok;
        }
    }
    return ok ? 0 : 1;
}
