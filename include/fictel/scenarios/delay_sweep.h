// `fictel sweep delay`: runs a teleoperation scenario over a grid of one-way delay × feedback
// rate × loss and tabulates stability and tracking, like the robustness-to-delay experiments.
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
  std::vector<std::string> overrides;  ///< applied to every run before the grid values
};

/// Runs every grid point into out_dir/d<ms>_f<Hz>_l<%>/ and writes out_dir/sweep.csv (one row per
/// run), out_dir/sweep_by_delay.csv (one row per delay, one column per metric and combination)
/// and out_dir/sweep.png. Returns {"runs": [...], "all_stable": bool, "plot": ...}. Throws
/// config::ConfigError for an unknown scenario or a bad value.
nlohmann::json runDelaySweep(const DelaySweepSpec& spec, const std::string& out_dir, bool progress);

}  // namespace fictel::scenarios
