// A 1 kHz loop on the wall clock (steady): each cycle starts at start + k·period, sleeping until
// then; a cycle that starts late is counted, and the next one keeps the schedule (no skipped
// ticks: the simulated plant and device advance one period per cycle). Start lateness (period
// jitter) and the cycles' work are kept in fixed histograms: no allocation in the loop.
#pragma once

#include <array>
#include <cstdint>

#include <nlohmann/json_fwd.hpp>

#include <fictel/net/dds_channel.h>

namespace fictel::scenarios {

class RealtimeLoop {
 public:
  RealtimeLoop(const net::NodeClock& clock, double period_s);

  /// Sleeps until cycle k's start and returns it [s, node clock]; the first call starts the
  /// schedule at the current time.
  double waitNext();
  /// Ends the cycle begun by waitNext(): its work time and whether it overran its period.
  void endCycle();

  std::uint64_t cycles() const { return cycles_; }
  /// Cycles whose work ended after the next cycle's scheduled start.
  std::uint64_t deadlineMisses() const { return misses_; }
  /// Start lateness [s]: the p-quantile (0 < p ≤ 1) and the maximum.
  double latenessQuantile(double p) const;
  double maxLateness() const { return max_lateness_s_; }
  /// Work per cycle [s]: the p-quantile and the maximum.
  double workQuantile(double p) const;
  double maxWork() const { return max_work_s_; }
  /// {cycles, deadline_misses, period_jitter_us {p50, p99, max}, cycle_work_us {...}}.
  void writeTo(nlohmann::json& s) const;

 private:
  static constexpr std::size_t kBins = 2000;  // 10 µs each: up to 20 ms
  static constexpr double kBin_s = 10e-6;
  static double quantile(const std::array<std::uint64_t, kBins>& h, std::uint64_t n, double p);

  net::NodeClock clock_;
  double period_s_;
  double start_s_ = 0.0, cycle_start_s_ = 0.0;
  std::uint64_t k_ = 0, cycles_ = 0, misses_ = 0;
  double max_lateness_s_ = 0.0, max_work_s_ = 0.0;
  std::array<std::uint64_t, kBins> lateness_{}, work_{};
};

}  // namespace fictel::scenarios
