#include "latency_stats.h"

#include <algorithm>

namespace fictel::bench {

void LatencyStats::report(benchmark::State& state) {
  if (samples_us_.empty()) return;
  std::vector<double> s = samples_us_;
  std::sort(s.begin(), s.end());
  auto at = [&](double f) {
    return s[std::min(s.size() - 1, static_cast<std::size_t>(f * s.size()))];
  };
  state.counters["median_us"] = at(0.5);
  state.counters["p99_us"] = at(0.99);
  state.counters["max_us"] = s.back();
  state.counters["samples"] = static_cast<double>(s.size());
}

}  // namespace fictel::bench
