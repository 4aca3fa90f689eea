#include "bench_runner.h"

#include <cstdio>
#include <regex>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

namespace fictel::bench {
namespace {

// Collects the counters each benchmark reports instead of printing Google Benchmark's own table.
class CollectingReporter : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred) {
        std::fprintf(stderr, "benchmark %s failed: %s\n", run.benchmark_name().c_str(),
                     run.error_message.c_str());
        continue;
      }
      BenchRow row;
      row.name = run.benchmark_name();
      auto get = [&](const char* key, double fallback) {
        auto it = run.counters.find(key);
        return it == run.counters.end() ? fallback : static_cast<double>(it->second);
      };
      const double mean_us =
          run.GetAdjustedRealTime() * (run.time_unit == benchmark::kNanosecond    ? 1e-3
                                       : run.time_unit == benchmark::kMicrosecond ? 1.0
                                       : run.time_unit == benchmark::kMillisecond ? 1e3
                                                                                  : 1e6);
      row.median_us = get("median_us", mean_us);
      row.p99_us = get("p99_us", mean_us);
      row.max_us = get("max_us", mean_us);
      rows.push_back(row);
    }
  }
  std::vector<BenchRow> rows;
};

}  // namespace

std::vector<BenchRow> runBenchmarks(const std::string& filter, double min_time_s) {
  // Google Benchmark reports a bad regex on stderr and runs nothing, successfully: check it here.
  try {
    const std::regex check(filter, std::regex::extended);
  } catch (const std::regex_error& e) {
    throw BenchFilterError("bench group '" + filter + "' is not a regular expression: " + e.what());
  }
  std::string min_time = "--benchmark_min_time=" + std::to_string(min_time_s);
  std::string filt = "--benchmark_filter=" + (filter.empty() ? std::string(".") : filter);
  std::vector<std::string> args = {"fictel-bench", min_time, filt};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  int argc = static_cast<int>(argv.size());
  benchmark::Initialize(&argc, argv.data());
  CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  if (reporter.rows.empty()) {
    throw BenchFilterError("no benchmark name matches '" + filter +
                           "' (run `fictel bench` without a group to see them all)");
  }
  return reporter.rows;
}

std::string formatTable(const std::vector<BenchRow>& rows) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-28s %12s %12s %12s\n", "name", "median_us", "p99_us",
                "max_us");
  out += line;
  for (const BenchRow& r : rows) {
    std::snprintf(line, sizeof line, "%-28s %12.3f %12.3f %12.3f\n", r.name.c_str(), r.median_us,
                  r.p99_us, r.max_us);
    out += line;
  }
  return out;
}

std::string formatJson(const std::vector<BenchRow>& rows) {
  nlohmann::json j;
  j["benchmarks"] = nlohmann::json::array();
  for (const BenchRow& r : rows) {
    j["benchmarks"].push_back(
        {{"name", r.name}, {"median_us", r.median_us}, {"p99_us", r.p99_us}, {"max_us", r.max_us}});
  }
  return j.dump(2) + "\n";
}

}  // namespace fictel::bench
