// Metrics every run reports: tracking error, torque rate, limit violations and the controller's
// cost per cycle. Accumulated once per cycle without allocation, in memory that does not grow with
// the run: the cost percentiles come from a fixed histogram of 0.01 µs bins up to 1 ms (exact
// within 0.005 µs; a percentile beyond 1 ms reports the largest sample).
#pragma once

#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include <fictel/robot/arm_state.h>

namespace fictel::scenarios {

class RunMetrics {
 public:
  RunMetrics(const robot::JointLimits& limits, double dt);

  /// tau: the command sent this cycle; state: the state it was computed from; position_error [m]
  /// to the operator's command; cycle_us: the controller's cost, timed by the caller.
  void addCycle(const robot::ArmState& state, const JointVec& tau, double position_error,
                double cycle_us);

  double trackingRms() const;
  double maxTorqueRate() const { return max_tau_rate_; }
  int limitViolations() const { return violations_; }
  double maxJointSpeedRatio() const { return max_speed_ratio_; }  ///< max |q̇_i|/q̇_max,i
  double maxTorqueRatio() const { return max_torque_ratio_; }     ///< max |τ_i|/τ_max,i
  /// Adds tracking_rms_m, max_torque_rate_nm_s, limit_violations, controller and MA cost figures.
  void writeTo(nlohmann::json& summary) const;

 private:
  robot::JointLimits limits_;
  double dt_;
  JointVec last_tau_ = JointVec::Zero();
  double sum_sq_ = 0.0, max_tau_rate_ = 0.0, max_speed_ratio_ = 0.0, max_torque_ratio_ = 0.0;
  long cycles_ = 0;
  int violations_ = 0;
  static constexpr double kCostBin_us = 0.01;
  static constexpr std::size_t kCostBins = 100000;  // up to 1000 µs
  std::vector<std::uint32_t> cost_hist_;
  std::size_t cost_samples_ = 0, cost_over_ = 0;
  double cost_max_ = 0.0;
};

}  // namespace fictel::scenarios
