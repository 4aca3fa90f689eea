#include <fictel/replica/arm_controller.h>

namespace fictel::replica {

std::string ArmControllerParams::validate() const {
  if (auto err = ic.validate("interaction"); !err.empty()) return err;
  if (auto err = ma.validate("motion_adaptation"); !err.empty()) return err;
  if (ma.control_site != ic.control_site) {
    return "motion_adaptation.control_site must be the IC's control site '" + ic.control_site + "'";
  }
  if (ma.flange_site != ic.flange_site) {
    return "motion_adaptation.flange_site must be the IC's flange site '" + ic.flange_site + "'";
  }
  if (ma.dt != ic.dt) return "motion_adaptation.dt must equal interaction.dt";
  return {};
}

ArmController::ArmController(const robot::ArmModel& model)
    : model_(model), ma_data_(model.makeData()), ic_data_(model.makeData()) {}

Status ArmController::configure(const ArmControllerParams& params) {
  if (auto err = params.validate(); !err.empty()) return Status::invalid(err);
  configured_ = false;  // both are validated: neither configure below can fail
  reset_ = false;
  if (Status s = ic_.configure(params.ic, model_); !s.ok()) return s;
  if (Status s = ma_.configure(params.ma, model_.limits(), model_); !s.ok()) return s;
  params_ = params;
  configured_ = true;
  return {};
}

Status ArmController::reset(const robot::ArmState& state, const InteractionSwitches& switches) {
  reset_ = false;
  if (!configured_)
    return Status::invalid("arm_controller: reset() before a successful configure()");
  if (!state.q.allFinite() || !state.qd.allFinite()) {
    return Status::invalid("arm_controller: reset() with a non-finite measured q or qd");
  }
  model_.compute(state.q, state.qd, ic_data_);
  if (Status s = ic_.reset(state, ic_data_, switches); !s.ok()) return s;
  if (params_.ma_enabled) {
    if (Status s = ma_.reset(model_, ma_data_, state.q); !s.ok()) return s;
  }
  start_q_ = state.q;
  start_pose_ = ic_data_.sitePose(ic_.controlSite());
  reset_ = true;
  return {};
}

const JointVec& ArmController::update(const robot::ArmState& state, const ArmCommand& command,
                                      ArmControllerOutput& out) {
  if (!reset_) {
    out.tau.setZero();
    return out.tau;
  }
  InteractionInput& in = out.ic_input;
  in.switches = command.switches;
  in.wrench_extra = command.wrench_extra;

  if (params_.ma_enabled) {
    // The declared payload weighs on the motors whether or not the IC compensates it now.
    out.ma = ma_.update(model_, ma_data_, command.x_d, &params_.ic.load);
    in.x_d = out.ma.x_adapted;
    in.twist_d = params_.feed_forward_twist ? out.ma.twist_adapted : Vec6::Zero();
    in.q_ref = out.ma.q_adapted;
  } else {
    in.x_d = command.x_d;
    in.twist_d = command.twist_d;
    in.q_ref = start_q_;
  }
  return track(state, out);
}

const JointVec& ArmController::updateAdapted(const robot::ArmState& state, const Adapted& adapted,
                                             const ArmCommand& command, ArmControllerOutput& out) {
  if (!reset_) {
    out.tau.setZero();
    return out.tau;
  }
  InteractionInput& in = out.ic_input;
  in.switches = command.switches;
  in.wrench_extra = command.wrench_extra + adapted.wrench;
  in.x_d = adapted.x;
  in.twist_d = params_.feed_forward_twist ? adapted.twist : Vec6::Zero();
  in.q_ref = adapted.q;
  return track(state, out);
}

Status ArmController::resumeAdaptation(const JointVec& q_adapted) {
  if (!reset_) return Status::invalid("arm_controller: resumeAdaptation() before a reset()");
  if (!params_.ma_enabled) return {};
  const JointVec posture = ma_.posture();
  if (Status s = ma_.reset(model_, ma_data_, q_adapted); !s.ok()) return s;
  ma_.setPosture(posture);
  return {};
}

void ArmController::measure(const robot::ArmState& state) {
  model_.compute(state.q, state.qd, ic_data_);
}

const JointVec& ArmController::track(const robot::ArmState& state, ArmControllerOutput& out) {
  if (ic_data_.q() != state.q || ic_data_.qd() != state.qd) measure(state);
  ic_.update(state, ic_data_, out.ic_input, out.ic);
  out.tau = out.ic.tau;
  return out.tau;
}

}  // namespace fictel::replica
