#include <algorithm>
#include <cmath>

#include <fictel/scenarios/run_metrics.h>

namespace fictel::scenarios {

RunMetrics::RunMetrics(const robot::JointLimits& limits, double dt)
    : limits_(limits), dt_(dt), cost_hist_(kCostBins, 0) {}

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
  if (!(cycle_us >= 0.0)) return;  // NaN or negative: not a timing
  const double bin = std::floor(cycle_us / kCostBin_us);
  if (bin < static_cast<double>(kCostBins)) {
    ++cost_hist_[static_cast<std::size_t>(bin)];
  } else {
    ++cost_over_;
  }
  ++cost_samples_;
  cost_max_ = std::max(cost_max_, cycle_us);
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
  if (cost_samples_ == 0) return;
  // The sample of rank floor(f·n) in sorted order, as a sort of every sample would give, to the
  // centre of its bin.
  const auto at = [&](double f) {
    const std::size_t rank = std::min(
        cost_samples_ - 1, static_cast<std::size_t>(f * static_cast<double>(cost_samples_)));
    std::size_t seen = 0;
    for (std::size_t b = 0; b < kCostBins; ++b) {
      seen += cost_hist_[b];
      if (seen > rank) {
        return std::min(cost_max_, (static_cast<double>(b) + 0.5) * kCostBin_us);
      }
    }
    return cost_max_;
  };
  summary["controller_median_us"] = at(0.5);
  summary["controller_p99_us"] = at(0.99);
  summary["controller_max_us"] = cost_max_;
}

}  // namespace fictel::scenarios
