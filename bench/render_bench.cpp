// Time per frame of the integer core: clear colour and depth, then render, at 240x240, for a few
// bodies in each mode. Run: build/release/bench/fxr_bench --benchmark_repetitions=30
// --benchmark_report_aggregates_only=true   (the median line is the figure to quote)
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "file_io.hpp"
#include "render_command.hpp"
#include "target.hpp"

namespace {

using fxr::host::LoadedBody;

const LoadedBody& body_of(const std::string& name) {
    static std::vector<std::pair<std::string, LoadedBody>> cache;
    for (const auto& [key, body] : cache) {
        if (key == name) return body;
    }
    std::string text, error;
    LoadedBody body;
    if (!fxr::host::read_file(std::string(FXR_MODELS) + "/" + name, text, error) || !body.load(text, name, error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        std::exit(1);
    }
    cache.emplace_back(name, std::move(body));
    return cache.back().second;
}

void render_frames(benchmark::State& state, const std::string& model, fxr::ShadeMode mode) {
    const LoadedBody& body = body_of(model);
    fxr::host::RenderOptions options;
    options.scene.mode = mode;
    const std::size_t pixels = static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height);
    std::vector<std::uint16_t> colour(pixels), depth(pixels);
    std::vector<fxr::ScreenVertex> screen(body.vertex_count());
    std::vector<std::uint16_t> intensities(body.vertex_count());
    const fxr::Palette palette = fxr::make_palette(options.color);
    fxr::Rgb565Target target{colour, {depth}, options.width, options.height, &palette};
    const std::uint16_t background = fxr::pack_rgb565(options.background);
    fxr::RenderStats stats{};
    for (auto _ : state) {
        target.clear(background);
        if (fxr::render(body.body(), options.scene, {screen, intensities}, target, stats) != fxr::Status::ok) {
            state.SkipWithError("render failed");
            return;
        }
        benchmark::DoNotOptimize(colour.data());
        benchmark::ClobberMemory();
    }
    state.counters["triangles/s"] =
        benchmark::Counter(static_cast<double>(stats.triangles), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["drawn"] = static_cast<double>(stats.drawn);
}

void register_all() {
    const std::pair<const char*, fxr::ShadeMode> modes[] = {
        {"wire", fxr::ShadeMode::wire}, {"flat", fxr::ShadeMode::flat}, {"gouraud", fxr::ShadeMode::gouraud}};
    for (const char* model : {"fer/kocka.obj", "fer/teddy.obj", "real/bunny.obj", "real/cow.obj", "fer/frog.obj"}) {
        for (const auto& [name, mode] : modes) {
            benchmark::RegisterBenchmark((std::string(model) + "/240x240/" + name).c_str(), render_frames,
                                         std::string(model), mode)
                ->Unit(benchmark::kMicrosecond);
        }
    }
}

} // namespace

int main(int argc, char** argv) {
    register_all();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
