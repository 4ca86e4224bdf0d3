// Frames for callgrind: every case (body x size x mode x renderer: core render() or the float
// twin's render_float(), which has no Phong) rendered once uncounted, then once with callgrind collecting, and its
// counts dumped apart under the case's name. Run it under
//     valgrind --tool=callgrind --collect-atstart=no fxr_count_frames [BODY ...]
// (bench/count_instructions.sh does, and reads the dumps). Clearing the frame is not counted.
// Prints one line a case: BODY SIZE MODE RENDERER TRIANGLES VERTICES DRAWN COVERED and the bytes
// the frame needs (frame_ram.hpp): BUFFERS (colour + depth) SCRATCH BODY_STORAGE.
// Bodies: the names of bench_body.hpp; by default kBenchModels and kSlopeSpheres.
#include <valgrind/callgrind.h>

#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "bench_frame.hpp"
#include "frame_ram.hpp"
#include "uv_sphere.hpp"

namespace {

using fxr::bench::BenchBody;
using fxr::bench::BenchFrame;

constexpr std::string_view kModeNames[] = {"wire", "flat", "gouraud", "phong"};

// Renders one case and dumps its count; returns false when a renderer fails.
bool count_case(const BenchBody& body, fxr::bench::FrameSize size, fxr::ShadeMode mode, bool twin) {
    BenchFrame frame(body, fxr::bench::bench_options(mode, size));
    fxr::RenderStats stats{};
    const auto render = [&] { return twin ? frame.render_twin(stats) : frame.render_core(stats); };
    frame.clear();
    if (render() != fxr::Status::ok) return false;  // warm-up: first calls into libraries
    frame.clear();
    CALLGRIND_TOGGLE_COLLECT;
    const fxr::Status status = render();
    CALLGRIND_TOGGLE_COLLECT;
    if (status != fxr::Status::ok) return false;
    const std::string label = body.name + " " + std::to_string(size.width) + "x" + std::to_string(size.height) + " " +
                              std::string(kModeNames[static_cast<int>(mode)]) + (twin ? " twin" : " core");
    CALLGRIND_DUMP_STATS_AT(label.c_str());
    const fxr::bench::FrameRam ram =
        twin ? fxr::bench::twin_frame_ram(body.vertices(), body.triangles(), size.width, size.height)
             : fxr::bench::core_frame_ram(body.vertices(), body.triangles(), size.width, size.height);
    std::printf("%s %zu %zu %u %zu %zu %zu %zu\n", label.c_str(), body.triangles(), body.vertices(), stats.drawn,
                frame.covered_pixels(), ram.colour + ram.depth, ram.scratch, ram.body);
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> names(argv + 1, argv + argc);
    if (names.empty()) {
        for (const std::string_view model : fxr::bench::kBenchModels) names.emplace_back(model);
        for (const fxr::bench::SphereSpec& sphere : fxr::bench::kSlopeSpheres) names.emplace_back(sphere.name);
    }
    std::printf("# BODY SIZE MODE RENDERER TRIANGLES VERTICES DRAWN COVERED BUFFERS SCRATCH BODY_STORAGE\n");
    for (const std::string& name : names) {
        BenchBody body;
        if (auto r = fxr::bench::load_bench_body(name, FXR_MODELS, body); !r) {
            std::fprintf(stderr, "fxr_count_frames: %s\n", r.error().c_str());
            return 1;
        }
        for (const fxr::bench::FrameSize size : fxr::bench::kBenchSizes) {
            for (const fxr::ShadeMode mode :
                 {fxr::ShadeMode::wire, fxr::ShadeMode::flat, fxr::ShadeMode::gouraud, fxr::ShadeMode::phong}) {
                for (const bool twin : {false, true}) {
                    if (twin && mode == fxr::ShadeMode::phong) continue;
                    if (!count_case(body, size, mode, twin)) {
                        std::fprintf(stderr, "fxr_count_frames: %s: cannot render\n", name.c_str());
                        return 1;
                    }
                }
            }
        }
        std::fflush(stdout);
    }
    return 0;
}
