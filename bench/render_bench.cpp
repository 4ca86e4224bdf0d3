// Time per frame (clear + render) of the integer core, the float twin and the GLM reference on the
// reference scene (fxr render --preset bench), for each body of kBenchModels, each mode and both
// sizes, and at the end the core's ratio to each opponent from the same run (ratio_reporter.hpp).
// Per case: CASE/core, CASE/twin and CASE/glm time one renderer each, with counters tri/s = the
// body's triangles per second and px/s = covered pixels per second (the pixels of the body in the
// core's frame of the case, BenchFrame::covered_pixels, the same figure for all three renderers so
// that their px/s compare as their times do); CASE/side_by_side renders one frame with each in
// every iteration and times each by the thread's CPU clock, so that the ratios see the same load.
// Run: build/release/bench/fxr_bench [--benchmark_repetitions=3 --benchmark_report_aggregates_only=true
//      --benchmark_enable_random_interleaving=true]   (bench/README.md)
#include <benchmark/benchmark.h>

#include <cstdio>
#include <ctime>
#include <deque>
#include <iostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "bench_frame.hpp"
#include "ratio_reporter.hpp"

namespace {

using fxr::bench::BenchBody;
using fxr::bench::BenchFrame;

enum class Renderer { core, twin, glm };

struct Case {
    const BenchBody* body;
    fxr::ShadeMode mode;
    fxr::bench::FrameSize size;
};

void set_counters(benchmark::State& state, const BenchBody& body, std::size_t covered) {
    using benchmark::Counter;
    state.counters["tri/s"] = Counter(static_cast<double>(body.triangles()), Counter::kIsIterationInvariantRate);
    state.counters["px/s"] = Counter(static_cast<double>(covered), Counter::kIsIterationInvariantRate);
    state.counters["covered"] = static_cast<double>(covered);
}

void render_frames(benchmark::State& state, Case c, Renderer renderer) {
    BenchFrame frame(*c.body, fxr::bench::bench_options(c.mode, c.size));
    fxr::RenderStats stats{};
    frame.clear();
    if (frame.render_core(stats) != fxr::Status::ok) {
        state.SkipWithError("the core cannot render the case");
        return;
    }
    const std::size_t covered = frame.covered_pixels();
    fxr::host::ReferenceFrame reference;
    for (auto _ : state) {
        fxr::Status status = fxr::Status::ok;
        if (renderer == Renderer::glm) {
            status = frame.render_glm(reference);
            benchmark::DoNotOptimize(reference.rgb565.data());
        } else {
            frame.clear();
            status = renderer == Renderer::core ? frame.render_core(stats) : frame.render_twin(stats);
            benchmark::DoNotOptimize(frame.colour().data());
        }
        benchmark::ClobberMemory();
        if (status != fxr::Status::ok) {
            state.SkipWithError("render failed");
            return;
        }
    }
    set_counters(state, *c.body, covered);
}

double thread_cpu_seconds() {
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

void side_by_side(benchmark::State& state, Case c) {
    BenchFrame frame(*c.body, fxr::bench::bench_options(c.mode, c.size));
    fxr::host::ReferenceFrame reference;
    fxr::RenderStats stats{};
    double core = 0, twin = 0, glm = 0;  // CPU seconds of each renderer over the iterations
    for (auto _ : state) {
        const double start = thread_cpu_seconds();
        frame.clear();
        fxr::Status status = frame.render_core(stats);
        benchmark::DoNotOptimize(frame.colour().data());
        benchmark::ClobberMemory();
        const double core_end = thread_cpu_seconds();
        frame.clear();
        if (status == fxr::Status::ok && c.mode != fxr::ShadeMode::phong) status = frame.render_twin(stats);
        benchmark::DoNotOptimize(frame.colour().data());
        benchmark::ClobberMemory();
        const double twin_end = thread_cpu_seconds();
        if (status == fxr::Status::ok) status = frame.render_glm(reference);
        benchmark::DoNotOptimize(reference.rgb565.data());
        benchmark::ClobberMemory();
        const double glm_end = thread_cpu_seconds();
        if (status != fxr::Status::ok) {
            state.SkipWithError("render failed");
            return;
        }
        core += core_end - start;
        twin += c.mode == fxr::ShadeMode::phong ? 0 : twin_end - core_end;
        glm += glm_end - twin_end;
    }
    const double frames = static_cast<double>(state.iterations());
    state.counters[fxr::bench::kCoreUs] = core / frames * 1e6;
    state.counters[fxr::bench::kTwinUs] = twin / frames * 1e6;
    state.counters[fxr::bench::kGlmUs] = glm / frames * 1e6;
    state.counters[fxr::bench::kCoreOverTwin] = twin > 0 ? core / twin : 0;
    state.counters[fxr::bench::kCoreOverGlm] = glm > 0 ? core / glm : 0;
}

// Strip rendering's time overhead: every iteration renders the frame whole and in bands of 16 rows
// through fxr render's own path (host::render_frame: the same allocations both ways), each timed by
// the thread's CPU clock; counter bands/whole is the ratio (the bound: 1.25).
void strip_overhead(benchmark::State& state, Case c) {
    fxr::host::RenderOptions options = fxr::bench::bench_options(c.mode, c.size);
    fxr::host::Frame frame;
    double whole = 0, bands = 0;
    for (auto _ : state) {
        const double start = thread_cpu_seconds();
        options.band_rows = 0;
        const bool whole_ok = fxr::host::render_frame(c.body->core, options, frame).has_value();
        benchmark::DoNotOptimize(frame.pixels.data());
        const double middle = thread_cpu_seconds();
        options.band_rows = 16;
        const bool bands_ok = fxr::host::render_frame(c.body->core, options, frame).has_value();
        benchmark::DoNotOptimize(frame.pixels.data());
        const double end = thread_cpu_seconds();
        if (!whole_ok || !bands_ok) {
            state.SkipWithError("render failed");
            return;
        }
        whole += middle - start;
        bands += end - middle;
    }
    state.counters["bands/whole"] = whole > 0 ? bands / whole : 0;
}

// Registers every case; returns their names in order.
std::vector<std::string> register_all(const std::deque<BenchBody>& bodies) {
    std::vector<std::string> cases;
    const std::pair<const char*, fxr::ShadeMode> modes[] = {{"wire", fxr::ShadeMode::wire},
                                                            {"flat", fxr::ShadeMode::flat},
                                                            {"gouraud", fxr::ShadeMode::gouraud},
                                                            {"phong", fxr::ShadeMode::phong}};
    const std::pair<const char*, Renderer> renderers[] = {
        {"core", Renderer::core}, {"twin", Renderer::twin}, {"glm", Renderer::glm}};
    for (const BenchBody& body : bodies) {
        for (const fxr::bench::FrameSize size : fxr::bench::kBenchSizes) {
            for (const auto& [mode_name, mode] : modes) {
                const std::string name = body.name + "/" + std::to_string(size.width) + "x" +
                                         std::to_string(size.height) + "/" + mode_name;
                for (const auto& [renderer_name, renderer] : renderers) {
                    if (renderer == Renderer::twin && mode == fxr::ShadeMode::phong) continue;  // the twin has none
                    benchmark::RegisterBenchmark((name + "/" + renderer_name).c_str(), render_frames,
                                                 Case{&body, mode, size}, renderer)
                        ->Unit(benchmark::kMicrosecond);
                }
                benchmark::RegisterBenchmark((name + "/" + fxr::bench::kSideBySide).c_str(), side_by_side,
                                             Case{&body, mode, size})
                    ->Unit(benchmark::kMicrosecond);
                benchmark::RegisterBenchmark((name + "/strip16").c_str(), strip_overhead, Case{&body, mode, size})
                    ->Unit(benchmark::kMicrosecond);
                cases.push_back(name);
            }
        }
    }
    return cases;
}

}  // namespace

int main(int argc, char** argv) {
    std::deque<BenchBody> bodies;
    for (const std::string_view model : fxr::bench::kBenchModels) {
        if (auto r = fxr::bench::load_bench_body(model, FXR_MODELS, bodies.emplace_back()); !r) {
            std::fprintf(stderr, "fxr_bench: %s\n", r.error().c_str());
            return 1;
        }
    }
    std::vector<std::string> cases = register_all(bodies);

    // A short run by default (the whole table in about a minute); --benchmark_min_time overrides.
    std::vector<char*> args(argv, argv + argc);
    std::string default_min_time = "--benchmark_min_time=0.1";
    bool min_time_given = false;
    for (int i = 1; i < argc; ++i) min_time_given |= std::string_view(argv[i]).starts_with("--benchmark_min_time");
    if (!min_time_given) args.insert(args.begin() + 1, default_min_time.data());
    int count = static_cast<int>(args.size());
    benchmark::Initialize(&count, args.data());
    if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 2;

    fxr::bench::RatioReporter reporter(std::move(cases));
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.print_summary(std::cout);
    benchmark::Shutdown();
    return 0;
}
