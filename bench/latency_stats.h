// Per-call latency statistics for benchmarks: Google Benchmark reports means; a 1 kHz controller
// is judged by its tail, so every benchmark here times each call and reports median, p99 and max.
#pragma once

#include <chrono>
#include <vector>

#include <benchmark/benchmark.h>

namespace fictel::bench {

class LatencyStats {
 public:
  explicit LatencyStats(std::size_t reserve = 1 << 20) { samples_us_.reserve(reserve); }

  void add(double us) { samples_us_.push_back(us); }
  /// Writes median_us, p99_us and max_us as counters of the benchmark state.
  void report(benchmark::State& state);

 private:
  std::vector<double> samples_us_;
};

/// Times one call of `fn` in microseconds with the steady clock.
template <typename Fn>
double timeUs(Fn&& fn) {
  const auto t0 = std::chrono::steady_clock::now();
  fn();
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::micro>(t1 - t0).count();
}

}  // namespace fictel::bench
