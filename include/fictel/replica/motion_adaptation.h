// Motion adaptation (MA) of one arm: every tick, turns the desired Cartesian pose into the closest
// feasible next joint state, which the interaction controller then tracks. SEIKO-style
// retargeting (Rouxel et al., TMECH 2022; REFERENCE.md §3): one SQP iteration per tick, i.e. one
// dense QP in Δq (7 variables) built at the MA's own configuration q_a, then q_a ← q_a + Δq.
//
//   min  ½ w_p‖J_p Δq − e_p‖² + ½ w_r‖J_r Δq − e_r‖² + ½ w_step‖Δq‖²
//        + ½ w_post‖N(Δq − e_post)‖² + ½ w_τ‖τ₀ + T N Δq‖²
//   s.t. lb ≤ Δq ≤ ub                                   (joint limits and joint speed)
//        −τ_lim ≤ τ₀ + T Δq ≤ τ_lim                     (static torque, linearised)
//        the safety envelope's rows (replica/workspace_envelope.h): a box, forbidden spheres
//
// with J = [J_p; J_r] the control site's Jacobian at q_a, e_p = clampNorm(p_ref − p, c_p),
// e_r = clampNorm(log(R_ref Rᵀ), c_r), (p_ref, R_ref) the target re-projected into a sphere
// around the adapted pose (anti-wind-up), e_post = clamp(q_posture − q_a, ±c_post), and the
// static equilibrium τ(q_a + Δq) ≈ τ₀ + T·Δq, τ₀ = g(q_a) + τ_payload(q_a), T = ∂τ₀/∂q (exact:
// ArmData::gravityJacobian() and pointForceTorqueJacobian()). τ_lim = torque_factor·τ_max
// applies to the *motor* torque, which on the Panda includes the gravity the firmware adds.
// N = I − J_wᵀ(J_w J_wᵀ + μI)⁻¹J_w (J_w the weighted task Jacobian) confines the secondary
// posture and torque terms to the task's null space plus its near-singular directions. Without
// it (μ = 0, SEIKO's plain weighted sum) they bias the adapted pose: with the default weights a
// 11 cm, 29° target is missed by 4 mm and 60 mrad, since the clamped pose pull saturates.
// Bounds, per joint: |Δq| ≤ dt·q̇_max·velocity_factor and, with q_lo/q_hi the limits moved
// joint_limit_margin inside, fraction·(q_lo − q_a) ≤ Δq ≤ fraction·(q_hi − q_a), so q_a only
// approaches a limit geometrically. A q_a inside the margin band (a reset there) may not go
// deeper but is free to come back. When τ₀ is already beyond τ_lim (a reset at, or a payload
// declared at, a heavy pose), the bound becomes that torque, "do not get worse", and it shrinks
// back to τ_lim as the overload is worked off. So for any q_a within [q_min, q_max], Δq = 0 is
// feasible (up to the last step's O(Δq²) linearisation excess, which the rows pull back) and
// the QP has a solution; a q_a outside [q_min, q_max] makes the bounds inconsistent and the QP
// fails (the MA never plans from a state the robot cannot be in). The envelope's tool speed bound
// then shortens the QP's step (workspace_envelope.h), which keeps every row since Δq = 0 is
// feasible.
//
// The ArmData passed in is dedicated to the MA: it is computed at q_a, never at the measured q
// (the IC has its own). reset() and every successful update() leave it at the new q_a, which is
// what the next update() reads, so one model evaluation serves each tick.
#pragma once

#include <array>
#include <cstdint>

#include <fictel/math/se3.h>
#include <fictel/math/status.h>
#include <fictel/qp/dense_qp_solver.h>
#include <fictel/replica/load_compensation.h>
#include <fictel/replica/motion_adaptation_params.h>
#include <fictel/replica/motion_adaptation_static_torque.h>
#include <fictel/robot/arm_model.h>

namespace fictel::replica {

enum class MotionAdaptationStatus : std::uint8_t {
  ok,         ///< the QP was solved and q_a moved by its Δq
  qp_failed,  ///< no QP solution: q_a kept (the last feasible state), failure counted
  not_reset,  ///< update() before a successful reset(): nothing was done
};

const char* toString(MotionAdaptationStatus status);

/// Which hard constraints bind at the QP solution; bit i is joint i.
struct MotionAdaptationActiveSet {
  std::uint8_t joint_limit = 0;  ///< Δq on its joint-limit bound
  std::uint8_t velocity = 0;     ///< Δq on its speed bound
  std::uint8_t torque = 0;       ///< static torque on its limit
  /// Envelope rows on their bound: bits 0–2 the box's x, y, z faces, bit 3 + k sphere k.
  std::uint16_t envelope = 0;
  bool tool_speed = false;  ///< the step was shortened to the envelope's tool speed bound
  bool any() const { return (joint_limit | velocity | torque) != 0 || envelope != 0 || tool_speed; }
};

struct MotionAdaptationOutput {
  JointVec q_adapted = JointVec::Zero();   ///< [rad] adapted state q_a after this tick
  JointVec qd_adapted = JointVec::Zero();  ///< [rad/s] Δq/dt (0 when the QP failed)
  math::Pose x_adapted;                    ///< FK of q_adapted at the control site, world
  /// [m/s, rad/s] J(q_a)·qd_adapted with J taken where the step started: the feed-forward twist.
  Vec6 twist_adapted = Vec6::Zero();
  math::Pose x_reference;                  ///< target re-projected around the pre-step pose
  Vec6 target_error = Vec6::Zero();        ///< target ⊖ pre-step adapted pose [m, rad]
  JointVec tau_static = JointVec::Zero();  ///< [Nm] τ₀ + T·Δq: linearised static torque at q_a
  MotionAdaptationStatus status = MotionAdaptationStatus::not_reset;
  qp::SolveStatus qp_status = qp::SolveStatus::invalid_input;
  int qp_iterations = 0;
  MotionAdaptationActiveSet active;
  long failures = 0;             ///< QP failures since reset()
  bool target_rejected = false;  ///< non-finite target: the last valid one was used
};

class MotionAdaptation {
 public:
  /// Validates params and limits, resolves the sites in `model`, sizes the QP workspace
  /// (docs/contract.md): on failure nothing is applied and the message names the field. The MA
  /// then needs a reset().
  Status configure(const MotionAdaptationParams& params, const robot::JointLimits& limits,
                   const robot::ArmModel& model);
  /// Starts the adapted state at the measured q (computes `model` there into `data`, the MA's own
  /// evaluation point). Refuses (and stays not reset) a non-finite q or a missing configure.
  Status reset(const robot::ArmModel& model, robot::ArmData& data, const JointVec& q_measured);
  /// One tick towards `x_target` (control site, world). `payload` (may be null) is the declared
  /// payload whose weight the motors must hold. `data` is left at q_a for the next tick (it is
  /// recomputed there when found elsewhere). No allocation, no throw.
  const MotionAdaptationOutput& update(const robot::ArmModel& model, robot::ArmData& data,
                                       const math::Pose& x_target,
                                       const LoadParams* payload = nullptr);

  /// Changes the posture reference (finite values only; others are ignored).
  void setPosture(const JointVec& q_posture);

  const MotionAdaptationOutput& output() const { return out_; }
  const JointVec& posture() const { return q_posture_; }
  const MotionAdaptationParams& params() const { return params_; }
  const robot::JointLimits& limits() const { return limits_; }
  int controlSite() const { return control_site_; }
  int flangeSite() const { return flange_site_; }
  /// The QP of the last update() (for tests and diagnostics).
  const qp::QpProblem& problem() const { return problem_; }

 private:
  void buildProblem(const math::Pose& x_a, const math::Pose& target);
  void buildEnvelopeRows(const Vec3& p);
  math::Pose heldOutsideSpheres(const math::Pose& x_a, const math::Pose& target);
  void failTick();

  MotionAdaptationParams params_;
  robot::JointLimits limits_;
  bool configured_ = false, reset_ = false;
  int control_site_ = -1, flange_site_ = -1;

  JointVec q_a_ = JointVec::Zero();
  JointVec q_posture_ = JointVec::Zero();
  math::Pose x_a_;                             // FK(q_a) at the control site
  math::Pose last_target_;                     // last finite target
  JointVec step_max_ = JointVec::Zero();       // dt·q̇_max·velocity_factor [rad]
  JointVec tau_limit_ = JointVec::Zero();      // τ_max·torque_factor [Nm]
  JointVec tau_allowance_ = JointVec::Zero();  // current bound on |τ_static| [Nm], ≥ tau_limit_
  bool allowance_set_ = false;
  // Per forbidden sphere: the target is inside it, held on the tangent plane of this normal.
  std::array<bool, WorkspaceEnvelope::kMaxForbidden> sphere_hold_{};
  std::array<Vec3, WorkspaceEnvelope::kMaxForbidden> sphere_normal_{};

  Jacobian jac_ = Jacobian::Zero();
  Jacobian jac_flange_ = Jacobian::Zero();
  StaticTorque static_;
  std::uint8_t lower_from_limit_ = 0, upper_from_limit_ = 0;  // bound set by a joint limit

  qp::DenseQpSolver solver_;
  qp::QpProblem problem_;
  qp::SolveReport report_;
  Eigen::VectorXd dq_;
  MotionAdaptationOutput out_;
};

}  // namespace fictel::replica
