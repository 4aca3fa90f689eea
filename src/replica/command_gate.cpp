#include <algorithm>
#include <cmath>

#include <fictel/link/codec.h>
#include <fictel/link/message_conversions.h>
#include <fictel/math/tolerances.h>
#include <fictel/replica/command_gate.h>

namespace fictel::replica {
namespace {

// What the codec's validate() would accept of one arm's command (link/validation.cpp), checked
// here too: a command handed over in-process, without the codec in between, is held to the same
// rules. Finite everywhere, a unit quaternion, a position within the bound. No allocation.
bool acceptable(const link::ArmCommand& a) {
  for (double v : a.p_W_ee_d) {
    if (!std::isfinite(v) || std::abs(v) > link::kMaxAbsPosition_m) return false;
  }
  double q2 = 0.0;
  for (double v : a.q_W_ee_d) {
    if (!std::isfinite(v)) return false;
    q2 += v * v;
  }
  if (!(std::abs(std::sqrt(q2) - 1.0) <= math::kUnitQuaternionTolerance)) return false;
  for (double v : a.v_W_ee_d) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

// Smooth 0 → 1 ramp (minimum-jerk shape) so the blended target starts and ends with zero rate.
double smooth(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

}  // namespace

std::string CommandGateParams::validate(const std::string& prefix) const {
  if (!std::isfinite(resume_ramp_s) || resume_ramp_s < 0.0) {
    return prefix + ".resume_ramp_s must be finite and >= 0";
  }
  return {};
}

Status CommandGate::configure(const CommandGateParams& params, int arm_index, double dt) {
  if (auto err = params.validate(); !err.empty()) return Status::invalid(err);
  if (arm_index < 0 || arm_index >= link::kMaxArms) {
    return Status::invalid("command_gate.arm_index (" + std::to_string(arm_index) +
                           ") out of range");
  }
  if (!(dt > 0.0)) return Status::invalid("command_gate.dt must be > 0");
  params_ = params;
  arm_ = arm_index;
  dt_ = dt;
  return {};
}

Status CommandGate::reset(const math::Pose& x_measured, const InteractionSwitches& switches) {
  // The hold pose is the arm's measured one: a bad one is refused, never replaced.
  if (!math::isFinite(x_measured) ||
      !(std::abs(x_measured.q.norm() - 1.0) <= math::kUnitQuaternionTolerance)) {
    return Status::invalid("command_gate.reset: the measured pose (arm " + std::to_string(arm_) +
                           ") must be finite with a unit quaternion");
  }
  state_ = GateState::kHolding;
  hold_ = x_measured;
  switches_ = switches;
  blend_ = 0.0;
  stop_latched_ = false;
  stop_acknowledged_ = false;
  stop_counted_ = false;
  return {};
}

void CommandGate::update(const link::Command* cmd, bool fresh, const math::Pose& x_measured,
                         GateOutput& out) {
  HoldReason reason = HoldReason::kNone;
  const link::ArmCommand* arm = cmd ? &cmd->arms[static_cast<std::size_t>(arm_)] : nullptr;
  if (!cmd) {
    reason = HoldReason::kNoCommand;
  } else if (!fresh) {
    reason = HoldReason::kStale;
  } else if (!link::armSelected(cmd->target_arms, arm_)) {
    reason = HoldReason::kNotAddressed;
  } else if (!acceptable(*arm)) {
    reason = HoldReason::kBadCommand;
  } else if (cmd->operator_state != link::OperatorState::kEnabled) {
    reason = HoldReason::kNotEngaged;
  }
  // The stop latches on a fresh Stopped command (or latchStop()) and clears only on a fresh
  // Disabled command after the master has said Stopped: the operator saw the stop and reset it
  // through its state machine. A stale or lost command never clears it; an Enabled one is held.
  const bool fresh_state = cmd && fresh;
  if (fresh_state && cmd->operator_state == link::OperatorState::kStopped) {
    stop_latched_ = true;
    stop_acknowledged_ = true;
  }
  if (stop_latched_ && !stop_counted_) {
    ++stops_;
    stop_counted_ = true;
  }
  if (stop_latched_) {
    if (stop_acknowledged_ && fresh_state &&
        cmd->operator_state == link::OperatorState::kDisabled) {
      stop_latched_ = false;
      stop_acknowledged_ = false;
      stop_counted_ = false;
    } else {
      reason = HoldReason::kStopped;
    }
  }
  // Switches follow any fresh, valid command, even while the operator is not engaged.
  if (arm && fresh && reason != HoldReason::kBadCommand && reason != HoldReason::kNotAddressed) {
    switches_.load_compensation = arm->interaction.load_compensation;
    switches_.postural = arm->interaction.postural_pd;
    switches_.dynamics_compensation = arm->interaction.dynamics_compensation;
  }

  if (reason != HoldReason::kNone) {
    if (state_ == GateState::kFollowing) {
      hold_ = math::isFinite(x_measured) ? x_measured : hold_;
      ++holds_;
    }
    state_ = GateState::kHolding;
    blend_ = 0.0;
    out.x_d = hold_;
    out.twist_d.setZero();
  } else {
    if (state_ == GateState::kHolding) blend_ = 0.0;
    state_ = GateState::kFollowing;
    blend_ =
        params_.resume_ramp_s > 0.0 ? std::min(1.0, blend_ + dt_ / params_.resume_ramp_s) : 1.0;
    const math::Pose target = link::desiredPose(*arm);
    const Vec6 twist = link::toVec6(arm->v_W_ee_d);
    if (blend_ >= 1.0) {
      out.x_d = target;
      out.twist_d = twist;
    } else {
      const double s = smooth(blend_);
      out.x_d.p = hold_.p + s * (target.p - hold_.p);
      out.x_d.q =
          (math::quatExp(s * math::quatLog(target.q * hold_.q.conjugate())) * hold_.q).normalized();
      out.twist_d = s * twist;
    }
  }
  out.switches = switches_;
  out.state = state_;
  out.reason = reason;
  out.blend = blend_;
}

}  // namespace fictel::replica
