// Runs the registered benchmarks and returns one row per benchmark with its latency figures.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace fictel::bench {

struct BenchRow {
  std::string name;
  double median_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
};

/// A `filter` that is no regular expression, or matches no benchmark (a usage error: exit 2).
class BenchFilterError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Runs every benchmark whose name matches `filter` (a POSIX extended regex, as Google Benchmark
/// reads it; empty = all). Throws BenchFilterError before running anything for a bad regex, and
/// when no benchmark matches.
std::vector<BenchRow> runBenchmarks(const std::string& filter, double min_time_s);

/// A fixed-width table: name, median µs, p99 µs, max µs.
std::string formatTable(const std::vector<BenchRow>& rows);
/// {"benchmarks": [{"name", "median_us", "p99_us", "max_us"}]}
std::string formatJson(const std::vector<BenchRow>& rows);

}  // namespace fictel::bench
