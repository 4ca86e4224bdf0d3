// The ratio summary of the bench (bench/ratio_reporter.hpp) on hand-made runs: the counters of the
// side-by-side benchmarks, medians preferred over single repetitions, rows in the given order.
#include <gtest/gtest.h>

#include <sstream>

#include "ratio_reporter.hpp"

namespace fxr::bench {
namespace {

using BenchRun = benchmark::BenchmarkReporter::Run;

BenchRun side_by_side_run(const std::string& case_name, double core_us, double twin_us, double glm_us) {
    BenchRun r;
    r.run_name.function_name = case_name + "/" + kSideBySide;
    r.iterations = 10;
    r.repetitions = 1;
    r.counters[kCoreUs] = core_us;
    r.counters[kTwinUs] = twin_us;
    r.counters[kGlmUs] = glm_us;
    r.counters[kCoreOverTwin] = core_us / twin_us;
    r.counters[kCoreOverGlm] = core_us / glm_us;
    return r;
}

TEST(RatioReporter, SideBySideFiguresInCaseOrder) {
    RatioReporter reporter({"teddy/240x240/flat", "cow/320x240/wire"});
    std::ostringstream console, errors;
    reporter.SetOutputStream(&console);
    reporter.SetErrorStream(&errors);
    // With repetitions only the median counts; runs of one renderer alone are no ratio.
    BenchRun repeated = side_by_side_run("cow/320x240/wire", 1000, 1000, 1000);
    repeated.repetitions = 3;
    BenchRun median = side_by_side_run("cow/320x240/wire", 3000, 2000, 6000);
    median.run_type = BenchRun::RT_Aggregate;
    median.aggregate_name = "median";
    median.repetitions = 3;
    BenchRun alone = side_by_side_run("cow/320x240/wire", 1, 1, 1);
    alone.run_name.function_name = "cow/320x240/wire/core";
    reporter.ReportRuns({repeated, median, alone});
    reporter.ReportRuns({side_by_side_run("bunny/240x240/wire", 50, 100, 400)});
    reporter.ReportRuns({side_by_side_run("teddy/240x240/flat", 200, 100, 800)});

    std::ostringstream summary;
    reporter.print_summary(summary);
    const std::string text = summary.str();
    const std::size_t teddy = text.find("| teddy/240x240/flat | 200.0 | 100.0 | 800.0 | 2.00 | 0.25 |");
    const std::size_t cow = text.find("| cow/320x240/wire | 3000.0 | 2000.0 | 6000.0 | 1.50 | 0.50 |");
    const std::size_t bunny = text.find("| bunny/240x240/wire | 50.0 | 100.0 | 400.0 | 0.50 | 0.12 |");
    ASSERT_NE(teddy, std::string::npos) << text;
    ASSERT_NE(cow, std::string::npos) << text;
    ASSERT_NE(bunny, std::string::npos) << text;
    EXPECT_LT(teddy, cow);
    EXPECT_LT(cow, bunny);  // not in the order: after it
    EXPECT_EQ(text.find("| 1.0 |"), std::string::npos) << text;
}

}  // namespace
}  // namespace fxr::bench
