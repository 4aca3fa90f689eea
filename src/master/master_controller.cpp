#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <fictel/link/message_conversions.h>
#include <fictel/master/master_controller.h>
#include <fictel/math/param_check.h>
#include <fictel/math/tolerances.h>

namespace fictel::master {
namespace {

bool finiteArray(const double* a, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(a[i])) return false;
  }
  return true;
}

bool unitish(const std::array<double, 4>& q) {
  if (!finiteArray(q.data(), 4)) return false;
  const double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  return std::abs(n2 - 1.0) < 1e-3;
}

int lowestArm(link::ArmMask mask) {
  for (int i = 0; i < link::kMaxArms; ++i) {
    if (link::armSelected(mask, i)) return i;
  }
  return 0;
}

}  // namespace

std::string MasterSwitches::validate(std::string_view prefix) const {
  if (static_cast<std::uint8_t>(mode) >= link::kTeleopModeCount) {
    return params::join(prefix, "mode is not a known teleoperation mode");
  }
  for (int i = 0; i < link::kMaxArms; ++i) {
    const auto& f = force[static_cast<std::size_t>(i)];
    char name[48];
    std::snprintf(name, sizeof name, "force[%d]", i);
    if ((f.axes & ~link::kAllAxes) != 0) {
      return params::join(prefix, name) + ".axes has bits beyond the 6 Cartesian axes";
    }
    if (!finiteArray(f.h_d_W.data(), 6)) {
      return params::join(prefix, name) + ".h_d_W must be finite";
    }
  }
  return {};
}

std::string MasterParams::validate(const HapticDeviceLimits& limits,
                                   std::string_view prefix) const {
  if (auto e = params::checkNonNegative(prefix, "dt", dt, true); !e.empty()) return e;
  if (driven_arms == 0 || (driven_arms & ~link::kAllArms) != 0) {
    return params::fieldMessage(prefix, "driven_arms", driven_arms,
                                "must select at least one arm and only existing arms");
  }
  TeleopMappingParams m = mapping;
  m.dt = dt;
  if (auto e = m.validate(params::join(prefix, "mapping")); !e.empty()) return e;
  VirtualFeedbackParams f = feedback;
  f.dt = dt;
  if (auto e = f.validate(limits, params::join(prefix, "feedback")); !e.empty()) return e;
  if (auto e = operator_states.validate(params::join(prefix, "operator_states")); !e.empty()) {
    return e;
  }
  if (auto e = initial_switches.validate(params::join(prefix, "initial_switches")); !e.empty()) {
    return e;
  }
  if (auto e = params::checkNonNegative(prefix, "history_s", history_s, true); !e.empty()) {
    return e;
  }
  if (history_s / dt > 1e7) {
    return params::fieldMessage(prefix, "history_s", history_s, "is too long (> 1e7 ticks)");
  }
  if ((limit_status_mask & ~link::kKnownArmStatus) != 0) {
    return params::fieldMessage(prefix, "limit_status_mask", limit_status_mask,
                                "has bits that are not link::ArmStatus flags");
  }
  return {};
}

Status MasterController::configure(const MasterParams& params_in) {
  const HapticDeviceLimits limits = device_->limits();
  if (std::string err = params_in.validate(limits); !err.empty()) return Status::fromMessage(err);
  MasterParams p = params_in;
  p.mapping.dt = p.dt;
  p.feedback.dt = p.dt;
  TeleopMapping mapping;
  if (Status s = mapping.configure(p.mapping, "master.mapping"); !s.ok()) return s;
  VirtualFeedback cm;
  if (Status s = cm.configure(p.feedback, limits, mapping.rotationWD(), p.mapping.translation_scale,
                              "master.feedback");
      !s.ok())
    return s;
  OperatorStateMachine states;
  if (Status s = states.configure(p.operator_states, "master.operator_states"); !s.ok()) return s;
  params_ = p;
  mapping_ = mapping;
  cm_ = cm;
  states_ = states;
  primary_arm_ = lowestArm(p.driven_arms);
  selected_ = p.driven_arms;
  pending_select_ = 0;
  history_.configure(static_cast<std::size_t>(std::ceil(p.history_s / p.dt)) + 1);
  configured_ = true;
  return reset(math::Pose{});  // the identity pose: cannot be refused
}

Status MasterController::reset(const std::array<math::Pose, link::kMaxArms>& x_d_W) {
  if (Status s = mapping_.reset(x_d_W, params_.driven_arms); !s.ok()) return s;
  selected_ = params_.driven_arms;
  primary_arm_ = lowestArm(selected_);
  pending_select_ = 0;
  switches_ = params_.initial_switches;
  mapping_.setMode(switches_.mode, math::Pose{});
  states_.reset();
  cm_.reset(switches_.mode);
  history_.clear();
  has_feedback_ = false;
  replica_stop_seen_ = false;
  held_feedback_ = {};
  last_bad_send_time_s_ = -1.0;
  diag_ = {};
  counters_ = {};
  written_ = {};
  fillCommand();
  return {};
}

Status MasterController::reset(const math::Pose& x_d_W) {
  std::array<math::Pose, link::kMaxArms> poses;
  poses.fill(x_d_W);
  return reset(poses);
}

Status MasterController::reseed(const std::array<math::Pose, link::kMaxArms>& x_d_W) {
  if (states_.state() != OperatorState::kDisabled) {
    return Status::invalid("master.reseed: only while the operator state is Disabled");
  }
  const link::TeleopMode mode = mapping_.mode();
  // The mapping refuses a bad pose without changing anything.
  if (Status s = mapping_.reset(x_d_W, params_.driven_arms); !s.ok()) return s;
  mapping_.setMovingArms(selected_, math::Pose{});
  mapping_.setMode(mode, math::Pose{});
  fillCommand();
  return {};
}

bool MasterController::setSwitches(const MasterSwitches& switches) {
  if (!switches.validate().empty()) return false;
  switches_ = switches;
  return true;
}

bool MasterController::selectArms(link::ArmMask arms) {
  if (!configured_ || arms == 0 || (arms & ~params_.driven_arms) != 0) return false;
  pending_select_ = arms;
  return true;
}

bool MasterController::readDevice(HapticDeviceState& s) {
  if (!device_->read(s)) return false;
  if (!std::isfinite(s.time_s) || !math::isFinite(s.pose_D_handle) ||
      !s.twist_D_handle.allFinite() || !std::isfinite(s.grasp)) {
    return false;
  }
  const double qn = s.pose_D_handle.q.norm();
  if (!(std::abs(qn - 1.0) < math::kDeviceQuaternionTolerance)) return false;
  s.pose_D_handle.q.normalize();
  s.grasp = std::clamp(s.grasp, 0.0, 1.0);
  return true;
}

void MasterController::takeFeedback(const link::Feedback* fb, double age_s, double now_s) {
  if (fb == nullptr) return;
  const bool same_as_held = has_feedback_ &&
                            fb->header.sequence == held_feedback_.header.sequence &&
                            fb->header.send_time_s == held_feedback_.header.send_time_s;
  if (same_as_held) return;
  const bool same_as_bad =
      fb->header.sequence == last_bad_sequence_ && fb->header.send_time_s == last_bad_send_time_s_;
  if (same_as_bad) return;

  bool ok = std::isfinite(fb->header.send_time_s) && std::isfinite(age_s) &&
            std::isfinite(fb->last_command_send_time_s);
  for (int i = 0; i < link::kMaxArms && ok; ++i) {
    if (!link::armSelected(params_.driven_arms, i) || !link::armSelected(fb->active_arms, i)) {
      continue;
    }
    const link::ArmFeedback& arm = fb->arms[static_cast<std::size_t>(i)];
    ok = finiteArray(arm.h_e_W.data(), 6) && finiteArray(arm.p_W_ee.data(), 3) &&
         unitish(arm.q_W_ee) && std::isfinite(arm.channel_energy_j) &&
         finiteArray(arm.wave_integral.data(), 3);
  }
  if (!ok) {
    ++counters_.feedback_faults;
    last_bad_sequence_ = fb->header.sequence;
    last_bad_send_time_s_ = fb->header.send_time_s;
    return;
  }
  held_feedback_ = *fb;
  has_feedback_ = true;
  fresh_feedback_ = true;
  feedback_arrival_s_ = now_s - std::max(0.0, age_s);
  ++counters_.feedback_messages;
  computeLag();
}

void MasterController::computeLag() {
  diag_.replica_at_limit = false;
  diag_.lag_p_W.setZero();
  diag_.lag_r_W.setZero();
  diag_.anchor_valid = false;
  const link::Feedback& fb = held_feedback_;
  if ((fb.status & link::kReplicaCommandReceived) == 0) return;
  DesiredPoseHistory::Poses sent;
  if (!history_.lookup(fb.last_command_send_time_s, sent)) {
    ++counters_.lag_lookups_missed;
    return;
  }
  // The command the primary arm was following when it measured: the local contact model's anchor.
  diag_.anchor_valid = true;
  diag_.anchor_p_W = sent[static_cast<std::size_t>(primary_arm_)].p;
  for (int i = 0; i < link::kMaxArms; ++i) {
    if (!link::armSelected(selected_, i) || !link::armSelected(fb.active_arms, i)) continue;
    const auto k = static_cast<std::size_t>(i);
    const link::ArmFeedback& arm = fb.arms[k];
    if (params_.limit_status_mask != 0 && (arm.status & params_.limit_status_mask) == 0) continue;
    const math::Pose measured{link::toVec3(arm.p_W_ee), link::toQuat(arm.q_W_ee).normalized()};
    const Vec6 lag = math::poseError(sent[k], measured);
    diag_.replica_at_limit = true;
    if (lag.head<3>().norm() > diag_.lag_p_W.norm()) diag_.lag_p_W = lag.head<3>();
    if (lag.tail<3>().norm() > diag_.lag_r_W.norm()) diag_.lag_r_W = lag.tail<3>();
  }
}

MasterStatus MasterController::update(const link::Feedback* feedback, double feedback_age_s) {
  if (!configured_) {
    diag_.status = MasterStatus::kNotConfigured;
    return diag_.status;
  }
  ++counters_.ticks;
  HapticDeviceState s;
  if (!readDevice(s)) {
    ++counters_.device_faults;
    written_ = {};
    device_->write(written_);
    OperatorInputs fault_in;
    fault_in.time_s = diag_.device.time_s;
    fault_in.fault = params_.disable_on_device_fault;
    fault_in.alignment_error_rad = std::numeric_limits<double>::quiet_NaN();
    fault_in.buttons = diag_.device.buttons;
    fault_in.grasp = diag_.device.grasp;
    if (params_.disable_on_device_fault) states_.update(fault_in);
    mapping_.hold();
    diag_.feedback = {};
    diag_.status = MasterStatus::kDeviceFault;
    fillCommand();
    return diag_.status;
  }
  diag_.device = s;
  const math::Pose& handle = s.pose_D_handle;

  // Mode first: whether alignment is needed depends on it.
  if (switches_.mode != mapping_.mode()) mapping_.setMode(switches_.mode, handle);
  if (pending_select_ != 0 && pending_select_ != selected_) {
    // Re-indexed where the handle is: no target jumps. C_M's springs and contact model were
    // anchored at the other arm's command and contact: they start again from rest.
    mapping_.setMovingArms(pending_select_, handle);
    selected_ = pending_select_;
    primary_arm_ = lowestArm(selected_);
    cm_.reset(mapping_.mode());
  }
  pending_select_ = 0;
  diag_.alignment_error_rad = mapping_.alignmentError(handle, primary_arm_);
  OperatorInputs in;
  in.time_s = s.time_s;
  in.buttons = s.buttons;
  in.grasp = s.grasp;
  in.alignment_error_rad = diag_.alignment_error_rad;
  in.alignment_needed =
      params_.mapping.rotation_enabled && mapping_.mode() == link::TeleopMode::kPosition;
  // The replica's own stop (a fault there) latches the operator's too, once, as it appears: the
  // operator resets it here, and the replica clears it on the Disabled commands that follow.
  const bool replica_stopped =
      feedback != nullptr && (feedback->status & link::kReplicaStopLatched) != 0;
  if (replica_stopped && !replica_stop_seen_) states_.requestStop();
  replica_stop_seen_ = replica_stopped;
  const OperatorState before = states_.state();
  const OperatorState state = states_.update(in);
  if (before == OperatorState::kStopped && state == OperatorState::kDisabled && has_feedback_) {
    // Reset from a stop: the targets start again where the replica last said its arms are, so
    // engaging again does not drive them back to where they were sent before the stop (into the
    // tissue the operator was pressing). A pose the mapping refuses keeps the held targets.
    std::array<math::Pose, link::kMaxArms> x;
    for (int i = 0; i < link::kMaxArms; ++i) {
      const auto idx = static_cast<std::size_t>(i);
      x[idx] = link::armSelected(params_.driven_arms, i)
                   ? link::measuredPose(held_feedback_.arms[idx])
                   : mapping_.desired(i);
    }
    (void)reseed(x);
  }
  if (states_.enteredEnabled()) {
    mapping_.engage(handle);
  } else if (state != OperatorState::kEnabled) {
    mapping_.hold();
  }
  mapping_.update(handle, s.twist_D_handle);

  DesiredPoseHistory::Poses x_d;
  for (int i = 0; i < link::kMaxArms; ++i) x_d[static_cast<std::size_t>(i)] = mapping_.desired(i);
  history_.push(s.time_s, x_d);

  fresh_feedback_ = false;
  takeFeedback(feedback, feedback_age_s, s.time_s);
  diag_.has_feedback = has_feedback_;
  diag_.feedback_age_s = has_feedback_ ? s.time_s - feedback_arrival_s_ : 0.0;

  VirtualFeedbackInput cm_in;
  cm_in.handle_D = handle;
  cm_in.twist_D = s.twist_D_handle;
  cm_in.grasp = s.grasp;
  cm_in.mode = mapping_.mode();
  cm_in.teleoperating = state == OperatorState::kEnabled;
  cm_in.haptic_feedback = switches_.haptic_feedback;
  cm_in.replica_limit_feedback = switches_.replica_limit_feedback;
  cm_in.has_feedback = has_feedback_;
  cm_in.feedback_age_s = diag_.feedback_age_s;
  if (has_feedback_) {
    Vec6 h_e = Vec6::Zero();
    for (int i = 0; i < link::kMaxArms; ++i) {
      if (link::armSelected(selected_, i) && link::armSelected(held_feedback_.active_arms, i)) {
        h_e += link::toVec6(held_feedback_.arms[static_cast<std::size_t>(i)].h_e_W);
      }
    }
    cm_in.h_e_W = h_e;
    cm_in.replica_at_limit = diag_.replica_at_limit;
    cm_in.lag_p_W = diag_.lag_p_W;
    cm_in.lag_r_W = diag_.lag_r_W;
    cm_in.anchor_valid = diag_.anchor_valid;
    cm_in.anchor_p_W = diag_.anchor_p_W;
    cm_in.measured_p_W =
        link::toVec3(held_feedback_.arms[static_cast<std::size_t>(primary_arm_)].p_W_ee);
    const link::ArmFeedback& primary = held_feedback_.arms[static_cast<std::size_t>(primary_arm_)];
    cm_in.remote_channel_energy_j = primary.channel_energy_j;
    cm_in.wave_fresh = fresh_feedback_;
    cm_in.wave_send_time_s = held_feedback_.header.send_time_s;
    cm_in.wave_integral_W = link::toVec3(primary.wave_integral);
  }
  cm_in.command_p_W = mapping_.desired(primary_arm_).p;
  cm_.update(cm_in, diag_.feedback);
  written_.wrench_D = diag_.feedback.wrench_D;
  written_.gripper_force_N = 0.0;
  device_->write(written_);
  diag_.status = MasterStatus::kOk;
  fillCommand();
  return diag_.status;
}

void MasterController::fillCommand() {
  link::Command& c = command_;
  c.target_arms = params_.driven_arms;
  c.mode = mapping_.mode();
  c.operator_state = states_.state();
  c.k_h = std::clamp(diag_.feedback.k_h, 0.0, 1.0);
  c.relative_cartesian = switches_.relative_cartesian;
  c.multi_arm_coordination = switches_.multi_arm_coordination;
  const bool two_port = params_.feedback.method == FeedbackMethod::kTdpaTwoPort;
  const bool wave = params_.feedback.method == FeedbackMethod::kWave;
  c.channel_passivity = two_port ? link::ChannelPassivity::kTwoPortTdpa
                        : wave   ? link::ChannelPassivity::kWaveVariables
                                 : link::ChannelPassivity::kNone;
  const bool moving = states_.state() == OperatorState::kEnabled;
  const Vec6 twist = moving ? mapping_.desiredTwist() : Vec6::Zero();
  for (int i = 0; i < link::kMaxArms; ++i) {
    const auto k = static_cast<std::size_t>(i);
    link::ArmCommand& arm = c.arms[k];
    link::setDesiredPose(arm, mapping_.desired(i));
    arm.v_W_ee_d = link::toArray(link::armSelected(selected_, i) ? twist : Vec6::Zero());
    arm.force = switches_.force[k];
    arm.interaction = switches_.interaction[k];
    arm.channel_energy_j = two_port && i == primary_arm_ ? cm_.twoPortTdpa().energyIn() : 0.0;
    arm.wave_integral =
        link::toArray(wave && i == primary_arm_ ? cm_.waveIntegral() : Vec3::Zero());
  }
}

}  // namespace fictel::master
