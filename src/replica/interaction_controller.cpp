#include <cmath>

#include <fictel/replica/interaction_controller.h>

namespace fictel::replica {

std::string InteractionParams::validate(const std::string& prefix) const {
  // Each part's own relations (and its fields set by code), then every declared field.
  if (auto e = nlpd.validate(prefix + ".nlpd"); !e.empty()) return e;
  if (auto e = load.validate(prefix + ".load_compensation"); !e.empty()) return e;
  if (auto e = posture.validate(prefix + ".postural"); !e.empty()) return e;
  if (auto e = shaper.validate(prefix + ".torque"); !e.empty()) return e;
  if (auto e = speed_guard.validate(prefix + ".speed_guard"); !e.empty()) return e;
  if (auto e = limit_guard.validate(prefix + ".limit_guard"); !e.empty()) return e;
  if (auto e = params::checkDeclared(*this, prefix); !e.empty()) return e;
  if (!std::isfinite(dt) || dt <= 0.0) return prefix + ".dt must be finite and > 0";
  return {};
}

Status InteractionController::configure(const InteractionParams& params,
                                        const robot::ArmModel& model) {
  // Every check before anything is applied.
  if (auto err = params.validate(); !err.empty()) return Status::invalid(err);
  const int control = model.siteId(params.control_site);
  if (control < 0) {
    return Status::invalid("interaction.control_site: the model has no site '" +
                           params.control_site + "'");
  }
  const int flange = model.siteId(params.flange_site);
  if (flange < 0) {
    return Status::invalid("interaction.flange_site: the model has no site '" + params.flange_site +
                           "'");
  }
  // Validated above (params.validate covers the NLPD and the shaper): neither configure below can
  // fail now; on a running IC the NLPD changes its springs online, keeping their stored energy.
  if (Status s = nlpd_.configure(params.nlpd, "interaction.nlpd"); !s.ok()) return s;
  control_site_ = control;
  flange_site_ = flange;
  params_ = params;
  if (Status s = shaper_.configure(params.shaper, "interaction.torque"); !s.ok()) return s;
  for (fic::TermSwitch* s : {&load_, &posture_, &dynamics_})
    s->configure(params.switch_ramp_s, params.dt);
  configured_ = true;
  reset_ = false;
  return {};
}

Status InteractionController::reset(const robot::ArmState& state, const robot::ArmData& data,
                                    const InteractionSwitches& switches) {
  reset_ = false;
  if (!configured_) return Status::invalid("interaction: reset() before a successful configure()");
  if (!state.q.allFinite() || !state.qd.allFinite()) {
    return Status::invalid("interaction: reset() with a non-finite measured q or qd");
  }
  nlpd_.reset();
  shaper_.reset(JointVec::Zero());
  has_mass_prev_ = false;
  last_x_d_ = data.sitePose(control_site_);
  last_twist_d_.setZero();
  last_q_ref_ = state.q;
  // Terms that start on are ramped in from zero like any other switch: τ starts at 0.
  load_.reset(false);
  posture_.reset(false);
  dynamics_.reset(false);
  load_.request(switches.load_compensation);
  posture_.request(switches.postural);
  dynamics_.request(switches.dynamics_compensation);
  reset_ = true;
  return {};
}

void InteractionController::update(const robot::ArmState& state, const robot::ArmData& data,
                                   const InteractionInput& input, InteractionOutput& out) {
  out.active = reset_;
  if (!reset_) {  // never configured or reset: command nothing
    out.tau.setZero();
    return;
  }
  // A non-finite target is never tracked: keep the last valid one (the arm holds).
  out.input_rejected = !(math::isFinite(input.x_d) && input.twist_d.allFinite() &&
                         input.q_ref.allFinite() && input.wrench_extra.allFinite());
  if (!out.input_rejected) {
    last_x_d_ = input.x_d;
    last_twist_d_ = input.twist_d;
    last_q_ref_ = input.q_ref;
  }
  load_.request(input.switches.load_compensation);
  posture_.request(input.switches.postural);
  dynamics_.request(input.switches.dynamics_compensation);

  data.siteJacobian(control_site_, jac_);
  out.x = data.sitePose(control_site_);
  out.twist = jac_ * state.qd;
  out.pose_error = math::poseError(last_x_d_, out.x);
  const Vec6 error_rate = last_twist_d_ - out.twist;
  out.wrench_nlpd = nlpd_.update(out.pose_error, error_rate, out.twist);
  Vec6 wrench = out.wrench_nlpd;
  if (!out.input_rejected) wrench += input.wrench_extra;
  out.tau_nlpd = jac_.transpose() * wrench;

  out.w_load = load_.update();
  out.w_posture = posture_.update();
  out.w_dynamics = dynamics_.update();
  if (out.w_load > 0.0) {
    data.siteJacobian(flange_site_, jac_flange_);
    out.tau_load =
        out.w_load * loadCompensationTorque(params_.load, data, flange_site_, jac_flange_);
  } else {
    out.tau_load.setZero();
  }
  out.tau_posture =
      out.w_posture > 0.0
          ? JointVec(out.w_posture * posturalTorque(params_.posture, state.q, state.qd, last_q_ref_,
                                                    jac_, data.massMatrix()))
          : JointVec::Zero();
  // Workless part of C(q,q̇)q̇: (C − ½Ṁ)q̇, with Ṁ from M's change over the period.
  const JointMat& mass = data.massMatrix();
  const JointVec coriolis = data.bias() - data.gravity();
  if (!has_mass_prev_) {
    mass_prev_ = mass;
    has_mass_prev_ = true;
  }
  out.tau_dynamics =
      out.w_dynamics * (coriolis - (0.5 / params_.dt) * ((mass - mass_prev_) * state.qd));
  mass_prev_ = mass;

  out.tau_guard = jointSpeedGuardTorque(params_.speed_guard, state.qd) +
                  jointLimitGuardTorque(params_.limit_guard, state.q, state.qd);

  const JointVec tau_desired =
      out.tau_nlpd + out.tau_load + out.tau_posture + out.tau_dynamics + out.tau_guard;
  out.tau = shaper_.update(tau_desired, out.shaper);
}

}  // namespace fictel::replica
