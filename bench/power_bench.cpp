// Time per call of fxr::power_q30 (the specular power of (6.8)/(6.9)) for a few shininess values,
// over 1,024 values of R.V evenly spread over [0.9, 1) (the highlight, where the running power does
// not underflow and every multiplication is made), and std::pow in float on the same values for
// scale. Counter calls/s. Run: build/release/bench/fxr_power_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include "light/power.hpp"

namespace {

std::vector<std::int64_t> highlight_x_q30() {
    constexpr int kCount = 1024;
    std::vector<std::int64_t> xs;
    const std::int64_t low = fxr::kOneQ30 - fxr::kOneQ30 / 10;
    for (int i = 0; i < kCount; ++i) xs.push_back(low + (fxr::kOneQ30 - low) * i / kCount);
    return xs;
}

void set_rate(benchmark::State& state, std::size_t calls) {
    state.counters["calls/s"] =
        benchmark::Counter(static_cast<double>(calls), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_power_q30(benchmark::State& state) {
    const std::vector<std::int64_t> xs = highlight_x_q30();
    const int n = static_cast<int>(state.range(0));
    for (auto _ : state) {
        for (const std::int64_t x : xs) benchmark::DoNotOptimize(fxr::detail::power_q30(x, n));
    }
    set_rate(state, xs.size());
}

void BM_std_pow_float(benchmark::State& state) {
    std::vector<float> xs;
    for (const std::int64_t x : highlight_x_q30())
        xs.push_back(static_cast<float>(x) / static_cast<float>(fxr::kOneQ30));
    const float n = static_cast<float>(state.range(0));
    for (auto _ : state) {
        for (const float x : xs) benchmark::DoNotOptimize(std::pow(x, n));
    }
    set_rate(state, xs.size());
}

BENCHMARK(BM_power_q30)->Arg(1)->Arg(8)->Arg(32)->Arg(128)->Arg(1023)->Arg(1024);
BENCHMARK(BM_std_pow_float)->Arg(8)->Arg(128)->Arg(1024);

}  // namespace

BENCHMARK_MAIN();
