// What a teleoperation run is judged by, accumulated cycle by cycle from the log row (so every
// figure is one a reader can recompute from log.csv) in memory fixed before the run starts:
// the energy's first and last windows, the holds of the operator script (hold_metrics.h), the
// contact episodes and peaks from the simulator's true contact force, tracking against the delayed
// and the undelayed command, and force tracking against the replica's h_e as the link delays it.
// verdict() turns them into the run's verdict and its reasons.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <fictel/scenarios/hold_metrics.h>
#include <fictel/scenarios/run_metrics.h>
#include <fictel/scenarios/teleop_log_row.h>

namespace fictel::scenarios {

// Peak-to-peak of a signal over [t0, t1], accumulated as the rows come.
struct PeakToPeak {
  double t0 = 0.0, t1 = 0.0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  void add(double t, double v) {
    if (t < t0 || t > t1) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  double value() const { return hi >= lo ? hi - lo : 0.0; }
};

// The last samples of (time, value), enough to cover a window before the end that is only known
// when the run stops (fixed memory: the window's length over the timestep).
class TailBuffer {
 public:
  TailBuffer(double window_s, double dt);
  void add(double t, double v);
  double peakToPeak(double t0, double t1) const;

 private:
  std::vector<double> t_, v_;
  std::size_t head_ = 0, count_ = 0;
};

struct TeleopRunSpec {
  double dt = 1e-3;
  double duration_s = 0.0;
  double delay_s = 0.0;                ///< nominal one-way link delay
  double last_keyframe_s = 0.0;        ///< the operator is at rest from here on
  std::vector<StillInterval> still{};  ///< the script's still intervals (operator time)
  double device_force_limit_n = 0.0;   ///< the handle never renders more
  double f_max_n = 0.0;                ///< the replica's FIC force ceiling
  HoldCriteria criteria{};
};

class TeleopMetrics {
 public:
  static constexpr double kEnergyWindow_s = 3.0;
  static constexpr double kContactOn_N = 2.0, kContactOff_N = 1.0, kContactRelease_s = 0.05;

  explicit TeleopMetrics(TeleopRunSpec spec);

  /// One cycle: its log row, the error of h_e against the true contact force [N] (vector norm)
  /// and whether the plant has faulted by now.
  void add(const TeleopLogRow& row, double h_e_error_n, bool faulted);

  struct Verdict {
    std::string verdict;  ///< stable | unstable | too short | no teleoperation | interrupted
    std::vector<std::string> reasons;
    bool stable() const { return verdict == "stable"; }
  };
  /// How the run ended.
  struct End {
    bool faulted = false;         ///< the plant latched a fault
    bool interrupted = false;     ///< stopped by a signal: no verdict
    int simulator_overflows = 0;  ///< steps whose contacts did not fit the simulator's buffers
  };
  /// The verdict of the cycles added so far.
  Verdict verdict(const RunMetrics& run, const End& end) const;
  /// The run's figures and verdict into the summary (keys in docs/teleop.md).
  void writeTo(nlohmann::json& s, const RunMetrics& run, const End& end) const;

  std::size_t cycles() const { return cycles_; }
  double engageTime() const { return engage_time_; }

 private:
  double endTime() const { return static_cast<double>(cycles_) * spec_.dt; }
  HoldReport holds() const { return hold_samples_.report(cycles_ > 0 ? t_last_ : 0.0); }
  bool energyWindowValid() const;
  double energyFirst() const;
  double energyLast() const;
  double peakLimit() const;

  TeleopRunSpec spec_;
  PeakToPeak energy_first_unengaged_, energy_first_;
  TailBuffer energy_tail_;
  HoldSampler hold_samples_;
  ContactHysteresis episodes_;
  // |h_e| of the last delay_s of cycles: what the master could have at best (the link's delay).
  std::vector<double> h_e_delayed_;
  std::size_t h_e_head_ = 0;
  std::size_t cycles_ = 0;
  double t_last_ = 0.0;
  double engage_time_ = -1.0, first_contact_s_ = -1.0, fault_s_ = -1.0;
  double max_contact_ = 0.0, peak_after_impact_ = 0.0, max_dev_force_ = 0.0, sum_dev_f2_ = 0.0;
  double sum_err2_ = 0.0, sum_err2_undelayed_ = 0.0, sum_force_err2_ = 0.0, sum_force_ref2_ = 0.0;
  long engaged_cycles_ = 0, followed_cycles_ = 0;
  double h_e_err2_contact_ = 0.0, h_e_err2_free_ = 0.0;
  long h_e_contact_cycles_ = 0, h_e_free_cycles_ = 0;
  int contact_episodes_ = 0;
};

}  // namespace fictel::scenarios
