// The interaction controller (IC) of one arm: a superimposition of passive terms,
//   τ = Jᵀ·h_NLPD(x_d ⊖ x) + w_load·τ_load + w_post·Nᵀτ_posture + w_dyn·(C − ½Ṁ)q̇
//       + τ_speed_guard(q̇) + τ_limit_guard(q, q̇)
// The dynamics term keeps only the workless (gyroscopic) part of the Coriolis/centrifugal
// torque: Ṁ − 2C is skew-symmetric, so q̇ᵀ(C − ½Ṁ)q̇ = 0 and the term never adds energy, where
// the full C(q,q̇)q̇ feed-forward delivers ½q̇ᵀṀq̇ (measured in ic_passivity_audit_test.cpp). Ṁ is
// the change of M over the last control period.
// then saturated and rate-limited. The NLPD (FIC spring + damping) and the two guards (passive
// barriers before the robot's velocity and position reflexes) are always on; every other term can
// be switched online and is ramped in or out so that switching never makes τ jump.
#pragma once

#include <string>

#include <fictel/fic/nlpd.h>
#include <fictel/fic/term_switch.h>
#include <fictel/math/se3.h>
#include <fictel/math/status.h>
#include <fictel/replica/joint_limit_guard.h>
#include <fictel/replica/joint_speed_guard.h>
#include <fictel/replica/load_compensation.h>
#include <fictel/replica/postural_pd.h>
#include <fictel/replica/torque_shaper.h>
#include <fictel/robot/arm_model.h>

namespace fictel::replica {

struct InteractionParams {
  fic::NlpdParams nlpd;
  LoadParams load;
  PosturalParams posture;
  TorqueShaperParams shaper;
  JointSpeedGuardParams speed_guard;
  JointLimitGuardParams limit_guard;
  double switch_ramp_s = 0.5;          ///< [s] time for a term to switch fully on or off
  double dt = 1e-3;                    ///< [s] control period
  std::string control_site = "ee";     ///< frame the Cartesian controller acts on
  std::string flange_site = "flange";  ///< frame the payload is declared in
  /// Empty when valid; otherwise a message naming the first bad field.
  std::string validate(const std::string& prefix = "interaction") const;
};

/// The online switches of the IC, carried by every command from the master.
struct InteractionSwitches {
  bool load_compensation = true;
  bool postural = true;
  bool dynamics_compensation = true;
};

/// The IC's parameters, section by section (math/param_table.h). The period, the robot's
/// limits (q, q̇, τ) in the guards and the gravity are set by code from the model.
template <class P, class V>
requires params::Describes<P, InteractionParams>
void describeParams(P& p, V& v) {
  v(p.control_site, {"control_site", "", {}, "the frame the Cartesian controller acts on (TCP)"});
  v(p.flange_site, {"flange_site", "", {}, "the frame payloads are declared in"});
  v(p.switch_ramp_s,
    {"switch_ramp_s", "s", params::kNonNegative, "a term switched online ramps over this time"});
  params::describeSection(v, "nlpd", p.nlpd);
  params::describeSection(v, "load_compensation", p.load);
  params::describeSection(v, "postural", p.posture);
  params::describeSection(v, "torque", p.shaper);
  params::describeSection(v, "speed_guard", p.speed_guard);
  params::describeSection(v, "limit_guard", p.limit_guard);
}

/// The switches' state at start-up (each term's `enabled` in its section of `interaction`).
template <class P, class V>
requires params::Describes<P, InteractionSwitches>
void describeParams(P& p, V& v) {
  v(p.load_compensation, {"load_compensation.enabled", "", {}, "load compensation on at start"});
  v(p.postural, {"postural.enabled", "", {}, "the postural PD on at start"});
  v(p.dynamics_compensation,
    {"dynamics_compensation.enabled", "", {}, "the Coriolis feed-forward on at start"});
}

struct InteractionInput {
  math::Pose x_d;                     ///< desired pose of the control site, world
  Vec6 twist_d = Vec6::Zero();        ///< desired twist [m/s, rad/s], world
  JointVec q_ref = JointVec::Zero();  ///< postural reference [rad] (from MA, or the start pose)
  Vec6 wrench_extra = Vec6::Zero();   ///< further task wrench at the control site (e.g. bimanual)
  InteractionSwitches switches;
};

struct InteractionOutput {
  JointVec tau = JointVec::Zero();  ///< the command to send [Nm] (excluding arm gravity)
  JointVec tau_nlpd = JointVec::Zero(), tau_load = JointVec::Zero();
  JointVec tau_posture = JointVec::Zero(), tau_dynamics = JointVec::Zero();
  JointVec tau_guard = JointVec::Zero();  ///< both guards
  Vec6 wrench_nlpd = Vec6::Zero();        ///< NLPD wrench at the control site [N, Nm]
  Vec6 pose_error = Vec6::Zero();         ///< x_d ⊖ x [m, rad]
  math::Pose x;                           ///< measured pose of the control site
  Vec6 twist = Vec6::Zero();              ///< measured twist of the control site
  double w_load = 0.0, w_posture = 0.0, w_dynamics = 0.0;  ///< current term weights
  TorqueShaperStatus shaper;
  bool input_rejected = false;  ///< non-finite input: the previous target was kept
  bool active = false;          ///< false before a successful reset(): τ = 0
};

class InteractionController {
 public:
  /// Validates the parameters and resolves the sites in `model` (docs/contract.md): on failure
  /// nothing is applied and the message names the field ("interaction.…").
  Status configure(const InteractionParams& params, const robot::ArmModel& model);
  /// Starts from the measured state: target = current pose, posture reference = q, τ = 0 (no
  /// jump at activation). `data` is the configured model computed at `state`. Refuses a
  /// non-finite q or q̇, or a missing configure; update() then keeps commanding zero torque.
  Status reset(const robot::ArmState& state, const robot::ArmData& data,
               const InteractionSwitches& switches);
  /// One 1 kHz cycle. `data` is the configured model computed at `state`. No allocation, no throw.
  void update(const robot::ArmState& state, const robot::ArmData& data,
              const InteractionInput& input, InteractionOutput& out);

  const InteractionParams& params() const { return params_; }
  int controlSite() const { return control_site_; }
  const fic::Nlpd& nlpd() const { return nlpd_; }

 private:
  InteractionParams params_;
  int control_site_ = -1;
  int flange_site_ = -1;
  fic::Nlpd nlpd_;
  TorqueShaper shaper_;
  fic::TermSwitch load_, posture_, dynamics_;
  math::Pose last_x_d_;
  Vec6 last_twist_d_ = Vec6::Zero();
  JointVec last_q_ref_ = JointVec::Zero();
  Jacobian jac_ = Jacobian::Zero();
  Jacobian jac_flange_ = Jacobian::Zero();
  JointMat mass_prev_ = JointMat::Zero();  // M at the previous update (for Ṁ)
  bool has_mass_prev_ = false;
  bool configured_ = false, reset_ = false;
};

}  // namespace fictel::replica
