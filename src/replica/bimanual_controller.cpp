#include <cmath>

#include <fictel/replica/bimanual_controller.h>

namespace fictel::replica {

std::string BimanualControllerParams::validate() const {
  if (auto e = arm.validate(); !e.empty()) return e;
  if (!arm.ma_enabled) {
    return "motion_adaptation.enabled must be true for two arms (coordination hands over "
           "between the arms' MAs and the two-arm MA)";
  }
  BimanualParams c = coordination;
  c.arm = arm.ma;
  // Named by their YAML keys: the gains' `bimanual.coordination`, the scenario's `grasp.contact`.
  if (auto e = c.validate("bimanual.coordination", "grasp.contact"); !e.empty()) return e;
  if (auto e = relative.validate(); !e.empty()) return e;
  if (!(wrench_ramp_s >= 0.0) || !std::isfinite(wrench_ramp_s)) {
    return "bimanual.wrench_ramp_s must be finite and >= 0";
  }
  return {};
}

BimanualController::BimanualController(const robot::ArmModel& left, const robot::ArmModel& right)
    : arm_{{ArmController(left), ArmController(right)}},
      ma_data_{{left.makeData(), right.makeData()}} {
  pair_.model = {&left, &right};
  pair_.data = {&ma_data_[0], &ma_data_[1]};
}

Status BimanualController::configure(const BimanualControllerParams& params) {
  configured_ = reset_ = coordinated_ = false;
  if (auto e = params.validate(); !e.empty()) return Status::invalid(e);
  BimanualParams coordination = params.coordination;
  coordination.arm = params.arm.ma;
  for (int h = 0; h < 2; ++h) {
    if (Status s = arm_[h].configure(params.arm); !s.ok()) return s;
    control_site_[h] = arm_[h].model().siteId(params.arm.ic.control_site);
  }
  if (Status s = ma_.configure(coordination, pair_); !s.ok()) return s;
  ma_.setPayload(params.arm.ic.load);
  if (Status s = relative_.configure(params.relative, params.arm.ic.dt); !s.ok()) return s;
  wrench_fade_.configure(params.wrench_ramp_s, params.arm.ic.dt);
  params_ = params;
  params_.coordination = coordination;
  configured_ = true;
  return {};
}

Status BimanualController::reset(const std::array<robot::ArmState, 2>& states,
                                 const InteractionSwitches& switches) {
  reset_ = coordinated_ = false;
  if (!configured_) return Status::invalid("bimanual: reset() before a successful configure()");
  for (int h = 0; h < 2; ++h) {
    if (Status s = arm_[h].reset(states[h], switches); !s.ok()) return s;
  }
  const math::Pose grasp = arm_[0].startPose().inverse() * arm_[1].startPose();
  if (Status s = relative_.reset(grasp, false); !s.ok()) return s;
  wrench_fade_.reset(false);
  last_wrench_ = {Vec6::Zero(), Vec6::Zero()};
  engage_failures_ = 0;
  reset_ = true;
  return {};
}

void BimanualController::startCoordination(const BimanualCommand& command,
                                           BimanualControllerOutput& out) {
  // From where the arms' own MAs are, so the IC targets do not move at the switch.
  const JointVec& q_left = arm_[0].ma().output().q_adapted;
  const JointVec& q_right = arm_[1].ma().output().q_adapted;
  // The object's frame is where the operator's target is now: coordination starts in place.
  if (!ma_.engage(pair_, q_left, q_right, command.object, command.object_d).ok()) {
    ++engage_failures_;
    return;
  }
  for (int h = 0; h < 2; ++h) ma_.setPosture(h, arm_[h].ma().posture());
  coordinated_ = true;
  out.coordination = ma_.output();
}

void BimanualController::stopCoordination() {
  // Each arm's MA continues from where the two-arm MA left it. Should a restart be refused (it
  // cannot be for a state the MA itself produced), that arm's MA holds its previous state.
  for (int h = 0; h < 2; ++h) (void)arm_[h].resumeAdaptation(ma_.output().arm[h].q_adapted);
  coordinated_ = false;
}

void BimanualController::relativeWrenches(const std::array<robot::ArmState, 2>& states, bool on,
                                          BimanualControllerOutput& out) {
  std::array<math::Pose, 2> x;
  std::array<Vec6, 2> twist;
  for (int h = 0; h < 2; ++h) {
    arm_[h].measure(states[h]);  // the IC reuses this evaluation
    const robot::ArmData& d = arm_[h].icData();
    x[h] = d.sitePose(control_site_[h]);
    d.siteJacobian(control_site_[h], jac_[h]);
    twist[h] = jac_[h] * states[h].qd;
  }
  out.relative = relative_.update(x[0], twist[0], x[1], twist[1], on);
}

void BimanualController::update(const std::array<robot::ArmState, 2>& states,
                                const BimanualCommand& command, BimanualControllerOutput& out) {
  if (!reset_) {
    for (auto& a : out.arm) a.tau.setZero();
    return;
  }
  if (command.coordination && !coordinated_) startCoordination(command, out);
  if (!command.coordination && coordinated_) stopCoordination();

  // The relative term only costs a model evaluation while it is on or fading.
  const bool relative_active = command.relative_cartesian || relative_.output().weight > 0.0;
  relative_.setClosing(command.grasp_closing);
  if (relative_active) {
    relativeWrenches(states, command.relative_cartesian, out);
  } else {
    out.relative = RelativeCartesianOutput{};
  }

  wrench_fade_.request(coordinated_);
  out.wrench_weight = wrench_fade_.update();
  if (coordinated_) {
    out.coordination = ma_.update(pair_, command.object_d, command.grasp_closing);
    for (int h = 0; h < 2; ++h) last_wrench_[h] = out.coordination.arm[h].wrench;
  }
  for (int h = 0; h < 2; ++h) {
    ArmCommand cmd = command.arm[h];
    cmd.wrench_extra += h == 0 ? out.relative.wrench_left : out.relative.wrench_right;
    if (coordinated_) {
      const BimanualArmOutput& a = out.coordination.arm[h];
      ArmController::Adapted adapted{a.x_adapted, a.twist_adapted, a.q_adapted,
                                     out.wrench_weight * a.wrench};
      arm_[h].updateAdapted(states[h], adapted, cmd, out.arm[h]);
    } else {
      cmd.wrench_extra += out.wrench_weight * last_wrench_[h];  // fading out after a release
      arm_[h].update(states[h], cmd, out.arm[h]);
    }
  }
  out.coordinated = coordinated_;
  out.engage_failures = engage_failures_;
}

}  // namespace fictel::replica
