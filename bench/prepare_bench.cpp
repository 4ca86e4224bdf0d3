// Google Benchmark of the host's body preparation against a well-known OBJ loader, tinyobjloader
// (Debian's libtinyobjloader-dev), on the same text in memory, in one run:
//   fxr/prepare          LoadedBody::load: the quick scans, the parse (exact decimals), the weld,
//                        the winding analysis and repair, the face and vertex normals, the shared
//                        edges: the body fxr renders
//   tinyobjloader/parse  tinyobj::LoadObj from the same bytes (no copy: a streambuf over them),
//                        triangulated: positions and indices as floats and ints, nothing derived
// and each one's peak memory in a child process of its own (fork, wait4's ru_maxrss, less the
// resident size the child started with: the text both read is in both).
//
// The body: a UV sphere of 1,000 x 1,000 (1,998,000 triangles, 999,002 vertices, 79 MB of text,
// the 2 M-triangle sphere), or the OBJ file FXR_PREPARE_MODEL names.
//
//   build/release/bench/fxr_prepare_bench [--benchmark_repetitions=3]
#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <sstream>
#include <string>
#include <vector>

#include <tiny_obj_loader.h>

#include "loaded_body.hpp"
#include "uv_sphere.hpp"

namespace {

std::string g_text;

// A read-only stream over memory, so that tinyobjloader reads the text where it lies.
class MemoryBuffer : public std::streambuf {
public:
    explicit MemoryBuffer(const std::string& text) {
        char* begin = const_cast<char*>(text.data());  // only read: get area
        setg(begin, begin, begin + text.size());
    }
};

std::size_t fxr_prepare() {
    fxr::host::LoadedBody body;
    if (auto r = body.load(g_text, "bench"); !r) {
        std::fprintf(stderr, "fxr_prepare_bench: %s\n", r.error().c_str());
        std::exit(1);
    }
    return body.body().triangles.size();
}

std::size_t tinyobj_parse() {
    MemoryBuffer buffer(g_text);
    std::istream in(&buffer);
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, nullptr, true)) {
        std::fprintf(stderr, "fxr_prepare_bench: tinyobjloader: %s\n", err.c_str());
        std::exit(1);
    }
    std::size_t triangles = 0;
    for (const tinyobj::shape_t& shape : shapes) triangles += shape.mesh.num_face_vertices.size();
    return triangles;
}

// Resident kilobytes now (/proc/self/statm's second field, in pages).
long resident_kb() {
    std::ifstream statm("/proc/self/statm");
    long size = 0, resident = 0;
    statm >> size >> resident;
    return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

// The peak resident kilobytes `load` adds, run once in a child process: its ru_maxrss less the
// resident size it started with (the parent's, the text included). -1 when the child failed.
template <typename Load>
long peak_added_kb(Load load) {
    const long before = resident_kb();
    const pid_t child = fork();
    if (child == 0) {
        benchmark::DoNotOptimize(load());
        _exit(0);
    }
    int status = 0;
    rusage usage{};
    if (child < 0 || wait4(child, &status, 0, &usage) != child || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        return -1;
    return usage.ru_maxrss - before;
}

template <typename Load>
void run(benchmark::State& state, Load load) {
    std::size_t triangles = 0;
    for (auto _ : state) triangles = load();
    state.counters["triangles"] = static_cast<double>(triangles);
    state.counters["text_MB"] = static_cast<double>(g_text.size()) / 1e6;
    state.counters["peak_MB"] = static_cast<double>(peak_added_kb(load)) / 1024.0;
}

void fxr_benchmark(benchmark::State& state) { run(state, fxr_prepare); }
void tinyobj_benchmark(benchmark::State& state) { run(state, tinyobj_parse); }

// One iteration of each, so that the ratio comes from the same moments of a shared machine.
void side_by_side(benchmark::State& state) {
    double fxr_seconds = 0, tinyobj_seconds = 0;
    for (auto _ : state) {
        timespec a{}, b{}, c{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &a);
        benchmark::DoNotOptimize(fxr_prepare());
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &b);
        benchmark::DoNotOptimize(tinyobj_parse());
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c);
        const auto seconds = [](const timespec& from, const timespec& to) {
            return static_cast<double>(to.tv_sec - from.tv_sec) + static_cast<double>(to.tv_nsec - from.tv_nsec) * 1e-9;
        };
        fxr_seconds += seconds(a, b);
        tinyobj_seconds += seconds(b, c);
    }
    const auto n = static_cast<double>(state.iterations());
    state.counters["fxr_ms"] = fxr_seconds / n * 1e3;
    state.counters["tinyobj_ms"] = tinyobj_seconds / n * 1e3;
    state.counters["fxr/tinyobj"] = fxr_seconds / tinyobj_seconds;
}

}  // namespace

int main(int argc, char** argv) {
    if (const char* path = std::getenv("FXR_PREPARE_MODEL")) {
        std::ifstream file(path, std::ios::binary);
        std::ostringstream text;
        text << file.rdbuf();
        if (!file) {
            std::fprintf(stderr, "fxr_prepare_bench: cannot read %s\n", path);
            return 1;
        }
        g_text = std::move(text).str();
    } else {
        g_text = fxr::bench::uv_sphere_obj(1000, 1000);
    }
    benchmark::RegisterBenchmark("fxr/prepare", fxr_benchmark)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
    benchmark::RegisterBenchmark("tinyobjloader/parse", tinyobj_benchmark)
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime();
    benchmark::RegisterBenchmark("side_by_side", side_by_side)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
