// Motion adaptation of two arms holding one object (coordinated mode): every tick one QP over both
// arms' joint steps and both hands' wrench steps (REFERENCE.md §3, SEIKO's bimanual form; Rouxel
// et al., TMECH 2022), then q_a ← q_a + Δq and w_a ← w_a + Δw for each hand h ∈ {L, R}.
//
//   x = [Δq_L (7); Δq_R (7); Δw_L (6); Δw_R (6)]      w_h: the wrench hand h applies to the
//                                                       object, [f; m] world frame, at its TCP
//   min  Σ_h cost_h(Δq_h)                              the one-arm MA's pose task towards
//                                                       T_h* = T_obj* · T_obj,h, step, posture
//                                                       and static torque (motion_adaptation.h)
//        + Σ_h ½w_Δw‖Δw_h‖² + ½w_sq‖w_h + Δw_h − [f_sq·n_h; 0]‖²    wrench change, and the
//                                                       squeeze f_sq along the approach axis n_h
//   s.t. Σ_h G_h (w_h + Δw_h) = [−m·g⃗; 0]                object equilibrium about its CoM c,
//                                                       G_h = [I 0; [p_h − c]× I]       (6 rows)
//        J_R Δq_R − A·J_L Δq_L = clamp(T_R* ⊖ T_R)     closure: the right hand keeps its pose
//                                                       in the left hand's frame, T_R* = T_L·T_LR,
//                                                       A = [I −[p_R* − p_L]×; 0 I]     (6 rows)
//        |τ_h| ≤ allowance,  τ_h = τ₀,h + T_h Δq_h + J_hᵀ Δw_h      static motor torque with
//                                                       τ₀ = g + J_hᵀw_h, T = ∂τ₀/∂q   (14 rows)
//        per hand, in its contact frame (z = the approach axis, into the object):
//        f_min ≤ f_z ≤ f_max, |f_x|, |f_y| ≤ μ f_z, |m_x| ≤ cop_y f_z, |m_y| ≤ cop_x f_z,
//        |m_z| ≤ μ_t f_z                                (11 rows each)
//        the one-arm joint step bounds, |Δw| ≤ dt·ẇ_max            (26 bounds)
//
// 26 variables, 12 equalities, 36 rows and 26 two-sided bounds. The contact rows, like the torque
// rows, are relaxed to "do not get worse" when the planned wrench already violates them (at the
// grasp, before the squeeze has built up), so Δ = 0 meets every inequality and the squeeze term
// pulls the wrenches into their cones. The object's frame (the one its target names) and its CoM
// (about which it is in equilibrium) are set at engage() and carried rigidly by the left hand (the
// grasp is assumed not to slip: the cones are what keep it so). The ∂(J_hᵀ w_h)/∂q term of T_h is
// exact for the force (pointForceTorqueJacobian) and the moment (momentTorqueJacobian). G and the
// closure rows are taken where the tick starts (one SQP iteration per tick): after it, the moments
// are off by (the hands' motion relative to the CoM in the tick) × force, which the next tick's
// equality removes; it never accumulates.
#pragma once

#include <array>
#include <string>

#include <Eigen/QR>

#include <fictel/math/param_table.h>
#include <fictel/math/se3.h>
#include <fictel/math/status.h>
#include <fictel/qp/dense_qp_solver.h>
#include <fictel/replica/load_compensation.h>
#include <fictel/replica/motion_adaptation.h>
#include <fictel/replica/motion_adaptation_terms.h>
#include <fictel/robot/arm_model.h>

namespace fictel::replica {

/// A hand's plane contact with the object, and the squeeze it aims for: properties of the object
/// and the hands that hold it (a scenario's, not a gain).
struct GraspContactParams {
  double squeeze_force = 1.0;      ///< [N] the normal force each hand aims for
  double friction = 0.4;           ///< μ: |f_x|, |f_y| ≤ μ f_z (friction pyramid)
  double torsion_friction = 0.01;  ///< [m] |m_z| ≤ this · f_z
  double cop_x = 0.05;             ///< [m] centre of pressure within ±cop_x along the contact x
  double cop_y = 0.05;             ///< [m] and ±cop_y along y
  double min_normal_force = 0.0;   ///< [N] f_z ≥ this (≥ 0: a hand only pushes)
  double max_normal_force = 0.0;   ///< [N] f_z ≤ this (a fragile object's limit); 0: none
};

struct BimanualParams {
  MotionAdaptationParams arm;  ///< each arm's weights, clamps, limits and sites (the one-arm MA's)
  GraspContactParams contact;
  double squeeze_force = 1.0;             ///< [N] the normal force each hand aims for
  double squeeze_weight = 10.0;           ///< [1/N²] on ‖w_h − [f_sq·n_h; 0]‖²
  double wrench_change_weight = 10.0;     ///< ‖Δw‖² [1/N², 1/(Nm)²]
  double wrench_rate_force = 100.0;       ///< [N/s] |Δf| ≤ dt·this, per axis
  double wrench_rate_moment = 10.0;       ///< [Nm/s] |Δm| ≤ dt·this, per axis
  double closure_clamp_position = 0.002;  ///< [m] largest closure error one QP corrects
  double closure_clamp_rotation = 0.01;   ///< [rad]
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);   ///< [m/s²] world
  /// The closure's null space in closed form while the right arm is away from its singularity
  /// (the fast path); false: always the orthonormal basis, the fallback (not a config key; the
  /// same optimum, for comparison).
  bool closed_form_basis = true;

  /// Empty when valid; otherwise a message naming the first bad field: the weights under
  /// `prefix`, the contact under `contact_prefix` (default `prefix`.contact).
  std::string validate(const std::string& prefix = "bimanual",
                       const std::string& contact_prefix = "") const;
};

/// Sections `grasp.contact` (a scenario's) and `bimanual.coordination` (the gains) (math/
/// param_table.h); the arms' part is the one-arm MA's section.
template <class P, class V>
requires params::Describes<P, GraspContactParams>
void describeParams(P& p, V& v) {
  using params::kNonNegative;
  using params::kPositive;
  v(p.squeeze_force, {"squeeze_force", "N", kNonNegative, "the normal force each hand aims for"});
  v(p.friction, {"friction", "", kPositive, "μ of the friction pyramid"});
  v(p.torsion_friction, {"torsion_friction", "m", kNonNegative, "|m_z| ≤ this · f_z"});
  v(p.cop_x, {"cop_x", "m", kNonNegative, "the centre of pressure stays within ±cop_x"});
  v(p.cop_y, {"cop_y", "m", kNonNegative, "and ±cop_y"});
  v(p.min_normal_force, {"min_normal_force", "N", kNonNegative, "f_z ≥ this"});
  v(p.max_normal_force,
    {"max_normal_force", "N", kNonNegative, "f_z ≤ this (a fragile object); 0: none"});
}
template <class P, class V>
requires params::Describes<P, BimanualParams>
void describeParams(P& p, V& v) {
  using params::kNonNegative;
  using params::kPositive;
  v(p.squeeze_weight,
    {"squeeze_weight", "1/N²", kNonNegative, "the planned wrenches towards the squeeze alone"});
  v(p.wrench_change_weight,
    {"wrench_change_weight", "1/N²", kPositive, "‖Δw‖²: the planned wrenches change smoothly"});
  v(p.wrench_rate_force, {"wrench_rate_force", "N/s", kPositive, "|Δf| ≤ dt·this, per axis"});
  v(p.wrench_rate_moment, {"wrench_rate_moment", "Nm/s", kPositive, "|Δm| ≤ dt·this"});
  v(p.closure_clamp_position,
    {"closure_clamp_position", "m", kPositive, "the largest closure error one QP corrects"});
  v(p.closure_clamp_rotation, {"closure_clamp_rotation", "rad", kPositive, "the same, rotation"});
}

/// The object held: its mass and where its CoM is when coordination starts.
struct GraspedObject {
  double mass = 0.0;        ///< [kg] ≥ 0
  Vec3 com = Vec3::Zero();  ///< [m] world, at engage()
};

/// One arm's part of the output (the one-arm MA's fields, and its hand's planned wrench).
struct BimanualArmOutput {
  JointVec q_adapted = JointVec::Zero();   ///< [rad]
  JointVec qd_adapted = JointVec::Zero();  ///< [rad/s]
  math::Pose x_adapted;                    ///< control site, world
  Vec6 twist_adapted = Vec6::Zero();       ///< [m/s, rad/s]
  math::Pose x_target;                     ///< T_obj* · T_obj,h
  Vec6 wrench = Vec6::Zero();              ///< w_h: [N, Nm] on the object, world, at the TCP
  JointVec tau_static = JointVec::Zero();  ///< [Nm] g + J_hᵀ w_h, linearised at q_a
  MotionAdaptationActiveSet active;        ///< joint limit, speed and torque bits
  std::uint16_t contact_active = 0;        ///< bit r: the hand's contact row r on its bound
};

struct BimanualOutput {
  std::array<BimanualArmOutput, 2> arm;  ///< [0] left, [1] right
  math::Pose object_pose;                ///< the object's frame, T_L · T_L,obj, after the tick
  Vec3 object_com = Vec3::Zero();        ///< [m] its CoM (world), carried by the left hand
  /// Closure error T_R* ⊖ T_R after the tick [m, rad]: how far the hands are from their grasp.
  Vec6 closure_error = Vec6::Zero();
  /// Σ G_h w_h − [−m·g⃗; 0] after the tick [N, Nm], with G at the new poses.
  Vec6 equilibrium_residual = Vec6::Zero();
  MotionAdaptationStatus status = MotionAdaptationStatus::not_reset;
  qp::SolveStatus qp_status = qp::SolveStatus::invalid_input;
  int qp_iterations = 0;
  long failures = 0;
  bool target_rejected = false;
};

/// The two arms' models and the MA's own evaluation points ([0] left, [1] right). Not owned.
struct ArmPair {
  std::array<const robot::ArmModel*, 2> model{};
  std::array<robot::ArmData*, 2> data{};
};

class BimanualMotionAdaptation {
 public:
  static constexpr int kVars = 2 * kArmDof + 12;
  static constexpr int kEq = 12;
  static constexpr int kContactRows = 11;
  static constexpr int kRows = 2 * kArmDof + 2 * kContactRows;
  /// The QP solved: the equalities eliminated (reduce()), 8 + 6 free directions, the rows and
  /// the bounds as rows. In the closed-form basis (the right arm away from its singularity) the
  /// left arm's Δq and Δw are reduced variables themselves, so their 13 bounds stay bounds and
  /// only the right arm's are rows (kClosedFormRows); in the orthonormal basis all 26 are rows.
  static constexpr int kNullQ = 2 * kArmDof - 6;
  static constexpr int kReducedVars = kNullQ + 6;
  static constexpr int kReducedRows = kRows + kVars;
  static constexpr int kClosedFormRows = kRows + kArmDof + 6;

  /// Validates, resolves both arms' sites, sizes the QP (docs/contract.md). Then needs engage().
  Status configure(const BimanualParams& params, const ArmPair& arms);
  /// Starts coordination at the given joint states: the grasp is the hands' relative pose now;
  /// the object's target is the pose of `frame`, carried rigidly by the hands from now on (pass
  /// the operator's present target, and coordination starts without a jump). The initial
  /// wrenches are the least-norm pair that holds the object in equilibrium. Refuses non-finite
  /// input, a negative mass, or a missing configure (and then stays not engaged).
  Status engage(const ArmPair& arms, const JointVec& q_left, const JointVec& q_right,
                const GraspedObject& object, const math::Pose& frame);
  /// The same with the object's frame at its CoM, world-aligned.
  Status engage(const ArmPair& arms, const JointVec& q_left, const JointVec& q_right,
                const GraspedObject& object) {
    return engage(arms, q_left, q_right, object, {object.com, Quat::Identity()});
  }
  /// One tick towards the object target (its CoM frame, world), the grasp closed by `closing`
  /// [m] (replica/grasp_closing.h; non-finite: the last one kept). No allocation, no throw.
  const BimanualOutput& update(const ArmPair& arms, const math::Pose& object_target,
                               double closing = 0.0);

  /// Changes arm h's posture reference (finite values only; others are ignored).
  void setPosture(int h, const JointVec& q_posture);
  /// The tool payload each hand carries besides the object (the IC's declared load): it weighs
  /// on the motors whether or not the IC compensates it, so the torque rows include it, as the
  /// one-arm MA's do. Applies from the next evaluation; none until set.
  void setPayload(const LoadParams& payload) { payload_ = payload; }

  const BimanualOutput& output() const { return out_; }
  const BimanualParams& params() const { return params_; }
  bool engaged() const { return engaged_; }
  /// The grasp: the right hand's pose in the left hand's frame, as closed now.
  const math::Pose& grasp() const { return grasp_lr_; }
  /// How far the grasp is closed [m] (replica/grasp_closing.h).
  double closing() const { return closing_; }
  /// The full QP of the last update() (26 variables; for tests and diagnostics).
  const qp::QpProblem& problem() const { return problem_; }
  /// The QP actually solved: problem() with its equalities eliminated, in the basis of the last
  /// update() (closedFormBasis()).
  const qp::QpProblem& reducedProblem() const { return closed_form_ ? reduced_closed_ : reduced_; }
  /// The last update() used the closed-form null-space basis (else the orthonormal one).
  bool closedFormBasis() const { return closed_form_; }
  /// The full step x of the last successful update() (before the exact clamp to the bounds).
  const Eigen::VectorXd& step() const { return x_; }
  const qp::DenseQpSolver& solver() const { return closed_form_ ? solver_closed_ : solver_; }

 private:
  struct Arm {
    robot::JointLimits limits;
    int control_site = -1, flange_site = -1;
    JointVec q_a = JointVec::Zero(), q_posture = JointVec::Zero();
    JointVec step_max = JointVec::Zero(), tau_limit = JointVec::Zero();
    JointVec tau_allowance = JointVec::Zero();
    math::Pose x_a, x_ref;
    math::Pose object_in_hand;  // T_h⁻¹·T_obj at engage() (the object's frame)
    Vec6 w_a = Vec6::Zero();
    Jacobian jac = Jacobian::Zero(), jac_flange = Jacobian::Zero();
    StaticTorque st;  // τ₀ = g + J_hᵀ w_a and its derivative
    JointStepBounds bounds;
    Vec6 target_error = Vec6::Zero();
  };

  void evaluate(const ArmPair& arms, int h);
  void buildProblem(const math::Pose& object_target);
  void buildContactRows(int h, int row);
  bool reduce();            // false: the closure rows are rank deficient
  bool closureBasis();      // Z_q, x_q0 of the closure rows, closed_form_; false: rank deficient
  void reduceClosedForm();  // reduced_closed_ from Z_q = [I 0; ·], Z_w = [I; ·]
  // Side of the bound of full variable v (Δq or Δw) in the last solve: −1 upper, 0, +1 lower.
  int boundSide(int v) const;
  math::Pose objectPose() const;
  Vec3 objectCom() const;
  Vec6 closureError() const;
  Vec6 equilibriumResidual() const;
  void failTick();
  void close(double closing);

  BimanualParams params_;
  bool configured_ = false, engaged_ = false, allowance_set_ = false;
  std::array<Arm, 2> arm_;
  double mass_ = 0.0;
  LoadParams payload_;
  Vec3 com_in_left_ = Vec3::Zero();  // the CoM in the left hand's frame
  math::Pose grasp_lr_;              // T_L⁻¹·T_R at engage(), closed by closing_
  // At engage(): the grasp, the object's frame in each hand and the CoM in the left, unclosed.
  math::Pose grasp_lr0_;
  std::array<math::Pose, 2> object_in_hand0_;
  Vec3 com_in_left0_ = Vec3::Zero();
  double closing_ = 0.0;
  math::Pose last_target_;

  // One solver per basis (their problems differ in shape); each keeps its own warm start.
  qp::DenseQpSolver solver_, solver_closed_;
  qp::QpProblem problem_, reduced_, reduced_closed_;
  bool closed_form_ = false;
  qp::SolveReport report_;
  Eigen::VectorXd x_, y_;
  Eigen::HouseholderQR<Eigen::Matrix<double, 2 * kArmDof, 6>> qr_;
  Eigen::Matrix<double, 2 * kArmDof, kNullQ> zq_;
  Eigen::Matrix<double, 12, 6> zw_;
  Mat3 shear_ = Mat3::Zero();  // S_L − S_R of the equilibrium rows (Z_w's one non-trivial block)
  Eigen::Matrix<double, 2 * kArmDof, 1> xq0_;
  Eigen::Matrix<double, 12, 1> w0_;
  Eigen::Matrix<double, kRows, 1> cx0_;
  // The contact rows over a hand's local wrench [f; m] (fixed by the params; configure()).
  Eigen::Matrix<double, kContactRows, 6> contact_local_;
  BimanualOutput out_;
};

/// ∂τ/∂q of τ = Jᵀ·w for a constant world wrench w = [f; m] applied at a site of the last link
/// (J its Jacobian): the force's part as pointForceTorqueJacobian(J, f), plus the moment's,
/// ∂τ_k/∂q_j = m·(z_j × z_k) for j < k (else 0). Exact, allocation-free.
JointMat wrenchTorqueJacobian(const Jacobian& jac, const Vec6& wrench);

}  // namespace fictel::replica
