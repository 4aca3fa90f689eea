// `fictel sweep delay`: runs a teleoperation scenario over a grid of feedback method × K_H ×
// one-way delay × feedback rate × loss and tabulates the verdicts (stable, bounces, peak force,
// transparency, tracking), like the robustness-to-delay experiments.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fictel::scenarios {

struct DelaySweepSpec {
  std::string scenario = "free-space";
  std::vector<double> delays_s{0.0, 0.05, 0.25, 0.5, 1.0};  ///< one way [s]
  std::vector<double> feedback_hz{1000.0, 10.0};
  std::vector<double> loss{0.0, 0.1};
  /// Fixed K_H values (master.feedback.k_h.fixed); empty: the scenario's (from the grasp).
  std::vector<double> k_h;
  /// Feedback methods (master.feedback.method); empty: the scenario's.
  std::vector<std::string> methods;
  std::vector<std::string> config_files;  ///< written over the scenario in every run
  std::vector<std::string> overrides;     ///< applied to every run before the grid values
  int jobs = 0;                           ///< parallel runs; 0 = one per core
  /// Continue the sweep in out_dir: skip the points already in its sweep.csv (same scenario and
  /// overrides, from sweep_spec.json).
  bool resume = false;
  /// Clear an out_dir that holds another run's or sweep's outputs (else it is refused).
  bool force = false;
  bool run_plots = false;      ///< draw every run's own figure (off: the sweep's figures only)
  bool run_snapshots = false;  ///< write every run's scene snapshots (off: sweeps stay fast)
  /// Every run's log.csv keeps every n-th cycle (10: 100 Hz; 1: all). A full 1 kHz log is ≈ 0.7 MB
  /// per simulated second and most of a point's cost; the metrics see every cycle either way.
  std::size_t run_log_every = 10;
};

/// Runs every grid point into out_dir/<method>_kh<K_H>_d<ms>_f<Hz>_l<%>/ and writes
/// out_dir/sweep.csv (one row per run, appended and flushed as each run finishes, rewritten in grid
/// order at the end), out_dir/sweep_by_delay.csv (one row per delay, one column per metric and
/// combination) and out_dir/sweep.png. Returns {"runs": [...], "all_stable": bool, "plot": ...},
/// or, when stopped by stopRequested(), {"interrupted": true, "points_done", "points"} with the
/// finished points in sweep.csv (a later `resume` runs the others). Throws config::ConfigError for
/// an unknown scenario or a bad value, OutputDirError for a refused out_dir.
nlohmann::json runDelaySweep(const DelaySweepSpec& spec, const std::string& out_dir, bool progress);

}  // namespace fictel::scenarios
