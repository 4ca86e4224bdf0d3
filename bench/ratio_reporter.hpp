// The console report of the bench plus, at the end, the ratios of one run: for each case, the
// core's CPU time per frame against the float twin's and the GLM reference's, from the case's
// side-by-side benchmark (render_bench.cpp), whose every iteration renders one frame with each.
#pragma once

#include <benchmark/benchmark.h>

#include <iosfwd>
#include <string>
#include <vector>

namespace fxr::bench {

// The counters of a side-by-side benchmark: CPU microseconds per frame of each renderer, and
// the core's time over each opponent's.
inline constexpr const char* kCoreUs = "core_us";
inline constexpr const char* kTwinUs = "twin_us";
inline constexpr const char* kGlmUs = "glm_us";
inline constexpr const char* kCoreOverTwin = "core/twin";
inline constexpr const char* kCoreOverGlm = "core/glm";
inline constexpr const char* kSideBySide = "side_by_side";  // the last part of such a benchmark's name

class RatioReporter : public benchmark::ConsoleReporter {
public:
    // `case_order`: the cases (benchmark names without "/side_by_side") in the order the summary
    // lists them; cases not in it follow in the order they were reported.
    explicit RatioReporter(std::vector<std::string> case_order = {})
        : benchmark::ConsoleReporter(OO_Tabular), case_order_(std::move(case_order)) {}

    // Keeps the counters of each CASE/side_by_side run: its median over repetitions, or its one
    // run's without repetitions.
    void ReportRuns(const std::vector<Run>& runs) override;

    // One markdown row per case: core, twin and GLM microseconds per frame, core / twin and
    // core / GLM (below 1: the core is the faster).
    void print_summary(std::ostream& out) const;

private:
    struct CaseFigures {
        std::string name;
        double core_us, twin_us, glm_us, core_over_twin, core_over_glm;
    };
    std::vector<std::string> case_order_;
    std::vector<CaseFigures> cases_;
};

}  // namespace fxr::bench
