#include <fictel/replica/arm_controller.h>

namespace fictel::replica {

std::string ArmControllerParams::validate() const {
  if (auto err = ic.validate("interaction"); !err.empty()) return err;
  if (auto err = ma.validate("retarget"); !err.empty()) return err;
  if (ma.control_site != ic.control_site) {
    return "retarget.control_site must be the IC's control site '" + ic.control_site + "'";
  }
  if (ma.flange_site != ic.flange_site) {
    return "retarget.flange_site must be the IC's flange site '" + ic.flange_site + "'";
  }
  if (ma.dt != ic.dt) return "retarget.dt must equal interaction.dt";
  return {};
}

ArmController::ArmController(robot::ArmModel& ma_model, robot::ArmModel& ic_model)
    : ma_model_(ma_model), ic_model_(ic_model) {}

Status ArmController::configure(const ArmControllerParams& params) {
  if (&ma_model_ == &ic_model_) {
    return Status::invalid(
        "arm_controller: the MA and the IC need two distinct models (q_a vs measured q)");
  }
  if (auto err = params.validate(); !err.empty()) return Status::invalid(err);
  configured_ = false;  // both are validated: neither configure below can fail
  reset_ = false;
  if (Status s = ic_.configure(params.ic, ic_model_); !s.ok()) return s;
  if (Status s = ma_.configure(params.ma, ma_model_.limits(), ma_model_); !s.ok()) return s;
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
  ic_model_.update(state.q, state.qd);
  if (Status s = ic_.reset(state, ic_model_, switches); !s.ok()) return s;
  if (params_.ma_enabled) {
    if (Status s = ma_.reset(ma_model_, state.q); !s.ok()) return s;
  }
  start_q_ = state.q;
  start_pose_ = ic_model_.sitePose(ic_.controlSite());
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
    out.ma = ma_.update(ma_model_, command.x_d, &params_.ic.load);
    in.x_d = out.ma.x_adapted;
    in.twist_d = params_.feed_forward_twist ? out.ma.twist_adapted : Vec6::Zero();
    in.q_ref = out.ma.q_adapted;
  } else {
    in.x_d = command.x_d;
    in.twist_d = command.twist_d;
    in.q_ref = start_q_;
  }
  ic_model_.update(state.q, state.qd);
  ic_.update(state, ic_model_, in, out.ic);
  out.tau = out.ic.tau;
  return out.tau;
}

}  // namespace fictel::replica
