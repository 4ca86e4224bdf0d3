#include "ratio_reporter.hpp"

#include <algorithm>
#include <cstdio>
#include <ostream>

namespace fxr::bench {
namespace {

std::string fixed(double v, int decimals) {
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
    return text;
}

double counter(const benchmark::BenchmarkReporter::Run& run, const char* name) {
    const auto found = run.counters.find(name);
    return found == run.counters.end() ? 0 : found->second.value;
}

}  // namespace

void RatioReporter::ReportRuns(const std::vector<Run>& runs) {
    benchmark::ConsoleReporter::ReportRuns(runs);
    const std::string suffix = std::string("/") + kSideBySide;
    for (const Run& run : runs) {
        if (run.error_occurred) continue;
        const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
        const bool single = run.run_type == Run::RT_Iteration && run.repetitions <= 1;
        const std::string& name = run.run_name.function_name;
        if ((!median && !single) || !name.ends_with(suffix)) continue;
        cases_.push_back({name.substr(0, name.size() - suffix.size()), counter(run, kCoreUs), counter(run, kTwinUs),
                          counter(run, kGlmUs), counter(run, kCoreOverTwin), counter(run, kCoreOverGlm)});
    }
}

void RatioReporter::print_summary(std::ostream& out) const {
    std::vector<const CaseFigures*> rows;
    for (const std::string& name : case_order_) {
        const auto found =
            std::find_if(cases_.begin(), cases_.end(), [&](const CaseFigures& c) { return c.name == name; });
        if (found != cases_.end()) rows.push_back(&*found);
    }
    for (const CaseFigures& c : cases_) {
        if (std::find(case_order_.begin(), case_order_.end(), c.name) == case_order_.end()) rows.push_back(&c);
    }
    out << "\nSide by side: CPU time per frame (clear + render), microseconds; ratio = core / opponent\n\n"
        << "| case | core | float twin | GLM reference | core / twin | core / GLM |\n"
        << "|---|---|---|---|---|---|\n";
    for (const CaseFigures* c : rows) {
        const bool twin = c->twin_us > 0;  // none for Phong
        out << "| " << c->name << " | " << fixed(c->core_us, 1) << " | " << (twin ? fixed(c->twin_us, 1) : "-") << " | "
            << fixed(c->glm_us, 1) << " | " << (twin ? fixed(c->core_over_twin, 2) : "-") << " | "
            << fixed(c->core_over_glm, 2) << " |\n";
    }
}

}  // namespace fxr::bench
