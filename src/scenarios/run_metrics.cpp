#include <algorithm>
#include <cmath>

#include <fictel/scenarios/run_metrics.h>

namespace fictel::scenarios {

RunMetrics::RunMetrics(const robot::JointLimits& limits, double dt, std::size_t expected_cycles)
    : limits_(limits), dt_(dt) {
  cost_us_.reserve(expected_cycles);
}

void RunMetrics::addCycle(const robot::ArmState& state, const JointVec& tau, double position_error,
                          double cycle_us) {
  sum_sq_ += position_error * position_error;
  bool violated = false;
  for (int i = 0; i < kArmDof; ++i) {
    const double rate = std::abs(tau[i] - last_tau_[i]) / dt_;
    max_tau_rate_ = std::max(max_tau_rate_, rate);
    max_speed_ratio_ = std::max(max_speed_ratio_, std::abs(state.qd[i]) / limits_.qd_max[i]);
    max_torque_ratio_ = std::max(max_torque_ratio_, std::abs(tau[i]) / limits_.tau_max[i]);
    violated = violated || state.q[i] < limits_.q_min[i] || state.q[i] > limits_.q_max[i] ||
               std::abs(state.qd[i]) > limits_.qd_max[i] || std::abs(tau[i]) > limits_.tau_max[i] ||
               rate > limits_.tau_rate_max;
  }
  if (violated) ++violations_;
  last_tau_ = tau;
  ++cycles_;
  if (cost_us_.size() < cost_us_.capacity()) cost_us_.push_back(cycle_us);
}

double RunMetrics::trackingRms() const {
  return cycles_ ? std::sqrt(sum_sq_ / static_cast<double>(cycles_)) : 0.0;
}

void RunMetrics::writeTo(nlohmann::json& summary) const {
  summary["tracking_rms_m"] = trackingRms();
  summary["max_torque_rate_nm_s"] = max_tau_rate_;
  summary["limit_violations"] = violations_;
  summary["max_joint_speed_ratio"] = max_speed_ratio_;
  summary["max_torque_ratio"] = max_torque_ratio_;
  auto percentiles = [&](const std::vector<double>& samples, const std::string& prefix) {
    if (samples.empty()) return;
    std::vector<double> s = samples;
    std::sort(s.begin(), s.end());
    auto at = [&](double f) {
      return s[std::min(s.size() - 1, static_cast<std::size_t>(f * static_cast<double>(s.size())))];
    };
    summary[prefix + "_median_us"] = at(0.5);
    summary[prefix + "_p99_us"] = at(0.99);
    summary[prefix + "_max_us"] = s.back();
  };
  percentiles(cost_us_, "controller");
}

}  // namespace fictel::scenarios
