// Metrics every run reports: tracking error, torque rate, limit violations and the controller's
// cost per cycle. Accumulated once per cycle without allocation (cost samples are reserved).
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include <fictel/robot/arm_state.h>

namespace fictel::scenarios {

class RunMetrics {
 public:
  RunMetrics(const robot::JointLimits& limits, double dt, std::size_t expected_cycles);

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
  std::vector<double> cost_us_;
};

}  // namespace fictel::scenarios
