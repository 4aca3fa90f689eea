// Runs the registered benchmarks and returns one row per benchmark with its latency figures.
#pragma once

#include <string>
#include <vector>

namespace fictel::bench {

struct BenchRow {
  std::string name;
  double median_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
};

/// Runs every benchmark whose name matches `filter` (a regex; empty = all).
std::vector<BenchRow> runBenchmarks(const std::string& filter, double min_time_s);

/// A fixed-width table: name, median µs, p99 µs, max µs.
std::string formatTable(const std::vector<BenchRow>& rows);
/// {"benchmarks": [{"name", "median_us", "p99_us", "max_us"}]}
std::string formatJson(const std::vector<BenchRow>& rows);

}  // namespace fictel::bench
