// The Cortex-M3 program: renders one frame of every baked body (baked_bodies.hpp, from `fxr bake`)
// in each shading mode with the core's render() into an RGB565 frame and a depth buffer in RAM, and
// prints over semihosting one line per frame:
//   BODY MODE fnv1a64 HASH drawn N
// with the same hash as the host's tests (tests/integration/frame_hash.hpp). The scene is the
// host's reference scene, `fxr render --preset bench` (fxr::bench_scene);
// tests/cross/m3_test.sh asserts that every hash equals the host's.
//
// fxr_frame_begin() and fxr_frame_end() bracket each render() call and nothing else, so that
// count_m3.sh can count the instructions of render() from qemu's execution log.
#include <cstdint>

#include <fxr/fxr.hpp>

#include "baked_bodies.hpp"
#include "frame_hash.hpp"
#include "semihosting.hpp"

extern "C" [[gnu::noinline, gnu::used]] void fxr_frame_begin() { asm volatile(""); }
extern "C" [[gnu::noinline, gnu::used]] void fxr_frame_end() { asm volatile(""); }

namespace {

using namespace fxr;

constexpr int kWidth = 240;
constexpr int kHeight = 240;
constexpr std::size_t kPixels = std::size_t{kWidth} * kHeight;

// In RAM (.bss): 115 KB of RGB565, 115 KB of Q0.16 depth, and per-vertex scratch.
std::uint16_t frame_pixels[kPixels];
std::uint16_t depth_q16[kPixels];
ScreenVertex screen_vertices[baremetal::kMaxBakedVertices];
std::uint16_t vertex_intensities_q8[baremetal::kMaxBakedVertices];
std::uint32_t drawn_faces[drawn_face_words(baremetal::kMaxBakedTriangles)];

// The bench scene (fxr::bench_scene, `fxr render --preset bench`): white on grey 40.
constexpr Palette kSurface = make_palette(kBenchSurface);

constexpr const char* kModeNames[] = {"wire", "flat", "gouraud"};

// Lower-case hexadecimal, 16 digits, into `text` (17 bytes).
void hex64(std::uint64_t value, char* text) {
    for (int i = 15; i >= 0; --i, value >>= 4) text[i] = "0123456789abcdef"[value & 0xF];
    text[16] = '\0';
}

// Decimal into `text` (11 bytes).
void decimal(std::uint32_t value, char* text) {
    char digits[10];
    int n = 0;
    do {
        digits[n++] = static_cast<char>('0' + value % 10);
        value /= 10;
    } while (value != 0);
    for (int i = 0; i < n; ++i) text[i] = digits[n - 1 - i];
    text[n] = '\0';
}

bool render_and_report(const baremetal::BakedBody& baked, ShadeMode mode) {
    const Body& body = *baked.body;
    Rgb565Target target{frame_pixels, depth_q16, kWidth, kHeight, &kSurface, kEveryRow, pack_rgb565(kBenchBackground)};
    target.clear();
    const FrameScratch scratch{{screen_vertices, body.positions.size()},
                               {vertex_intensities_q8, body.positions.size()},
                               {drawn_faces, drawn_face_words(body.triangles.size())}};
    RenderStats stats{};
    fxr_frame_begin();
    const Status status = render(body, bench_scene(mode), scratch, target, stats);
    fxr_frame_end();

    baremetal::write0(baked.name);
    baremetal::write0(" ");
    baremetal::write0(kModeNames[static_cast<int>(mode)]);
    if (status != Status::ok) {
        baremetal::write0(": cannot render: ");
        baremetal::write0(status_text(status));
        baremetal::write0("\n");
        return false;
    }
    char hash[17], drawn[11];
    hex64(test::fnv1a64(frame_pixels), hash);
    decimal(stats.drawn, drawn);
    baremetal::write0(" fnv1a64 ");
    baremetal::write0(hash);
    baremetal::write0(" drawn ");
    baremetal::write0(drawn);
    baremetal::write0("\n");
    return true;
}

} // namespace

int main() {
    bool ok = true;
    for (const baremetal::BakedBody& baked : baremetal::kBakedBodies) {
        for (const ShadeMode mode : {ShadeMode::wire, ShadeMode::flat, ShadeMode::gouraud}) {
            ok = render_and_report(baked, mode) && ok;
        }
    }
    return ok ? 0 : 1;
}
