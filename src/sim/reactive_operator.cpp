#include <algorithm>
#include <cmath>
#include <numbers>

#include <fictel/math/param_check.h>
#include <fictel/math/se3.h>
#include <fictel/sim/reactive_operator.h>

namespace fictel::sim {

std::string ReactiveOperatorParams::validate(const std::string& prefix) const {
  if (auto err = params::checkFields(prefix, {{"reaction_time_s", reaction_time_s, false},
                                              {"bandwidth_hz", bandwidth_hz, true},
                                              {"force_gain", force_gain, true},
                                              {"max_offset_m", max_offset_m, true},
                                              {"max_lean_speed_m_s", max_lean_speed_m_s, true},
                                              {"release_s", release_s, true},
                                              {"max_grip", max_grip, true},
                                              {"grip_onset_speed", grip_onset_speed, true},
                                              {"grip_rise_s", grip_rise_s, true},
                                              {"grip_relax_s", grip_relax_s, true}});
      !err.empty()) {
    return err;
  }
  if (reaction_time_s > 1.0) {
    return params::fieldMessage(prefix, "reaction_time_s", reaction_time_s, "must be <= 1 s");
  }
  if (max_grip < 1.0) return params::fieldMessage(prefix, "max_grip", max_grip, "must be >= 1");
  return {};
}

Status ReactiveOperator::configure(const ReactiveOperatorParams& params, double dt) {
  if (std::string err = params.validate(); !err.empty()) return Status::invalid(std::move(err));
  if (!(dt > 0.0 && std::isfinite(dt))) return Status::invalid("operator: dt must be positive");
  params_ = params;
  dt_ = dt;
  // What is read this tick was felt reaction_time_s ago: a buffer of that many ticks (+ now).
  history_.assign(static_cast<std::size_t>(std::lround(params.reaction_time_s / dt)) + 1, Felt{});
  reset();
  return {};
}

void ReactiveOperator::reset() {
  std::fill(history_.begin(), history_.end(), Felt{});
  head_ = 0;
  offset_.setZero();
  error_filtered_ = 0.0;
  grip_ = 1.0;
  perceived_push_ = 0.0;
}

OperatorIntent ReactiveOperator::update(const OperatorIntent& scripted, const ForceGoal& goal,
                                        const Vec3& felt_force_D,
                                        const master::HapticDeviceState& device) {
  OperatorIntent out = scripted;
  const bool finite =
      felt_force_D.allFinite() && device.twist_D_handle.allFinite() &&
      scripted.twist_D.allFinite() && math::isFinite(scripted.pose_D) &&
      (!goal.active || (goal.direction_D.allFinite() && goal.direction_D.norm() > 1e-9 &&
                        std::isfinite(goal.felt_force_N)));
  if (history_.empty() || !finite) {
    if (!finite) ++faults_;
    out.pose_D.p += offset_;
    out.grip = grip_;
    return out;
  }
  // Write now, read the oldest: the ring holds reaction_time_s of what the hand felt.
  Felt& slot = history_[head_];
  slot.force = felt_force_D;
  slot.self_motion = (device.twist_D_handle.head<3>() - scripted.twist_D.head<3>()).norm();
  head_ = (head_ + 1) % history_.size();
  const Felt& felt = history_[head_];

  const Vec3 offset_before = offset_;
  if (goal.active) {
    const Vec3 n = goal.direction_D.normalized();
    perceived_push_ = -n.dot(felt.force);
    const double error = std::max(goal.felt_force_N, 0.0) - perceived_push_;
    const double a = 2.0 * std::numbers::pi * params_.bandwidth_hz * dt_;
    error_filtered_ += std::min(a, 1.0) * (error - error_filtered_);
    // Along n the lean integrates the filtered error; across n it eases off (a new direction).
    const double rate = std::clamp(params_.force_gain * error_filtered_,
                                   -params_.max_lean_speed_m_s, params_.max_lean_speed_m_s);
    const double along = offset_.dot(n) + rate * dt_;
    const Vec3 across = (offset_ - offset_.dot(n) * n) * (1.0 - dt_ / params_.release_s);
    offset_ = math::clampNorm(along * n + across, params_.max_offset_m);
  } else {
    perceived_push_ = 0.0;
    error_filtered_ = 0.0;
    offset_ *= 1.0 - std::min(dt_ / params_.release_s, 1.0);
  }
  const bool moved = felt.self_motion > params_.grip_onset_speed;
  const double tau = moved ? params_.grip_rise_s : params_.grip_relax_s;
  grip_ += std::min(dt_ / tau, 1.0) * ((moved ? params_.max_grip : 1.0) - grip_);

  out.pose_D.p += offset_;
  out.twist_D.head<3>() += (offset_ - offset_before) / dt_;  // the hand's damper follows the lean
  out.grip = grip_;
  return out;
}

}  // namespace fictel::sim
