#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include <fictel/math/tolerances.h>
#include <fictel/replica/bimanual_motion_adaptation.h>
#include <fictel/replica/grasp_closing.h>

namespace fictel::replica {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kLeft = 0, kRight = 1;
// [1/N²] the pull of a violated contact row back into its cone: 1e5 × the wrench terms'.
constexpr double kConeRecoveryWeight = 1e6;
constexpr double kConeRecoveryMargin = 1e-3;  // [N or Nm] how far inside it aims

int dqIndex(int h) {
  return kArmDof * h;
}
int wIndex(int h) {
  return 2 * kArmDof + 6 * h;
}

// The grasp matrix of a hand at p for an object CoM at c: its wrench at p seen at c.
Mat6 graspMatrix(const Vec3& p, const Vec3& c) {
  Mat6 g = Mat6::Identity();
  g.bottomLeftCorner<3, 3>() = math::skew(p - c);
  return g;
}

Eigen::Matrix<double, BimanualMotionAdaptation::kContactRows, 6> contactRowsLocal(
    const GraspContactParams& cp) {
  // Over the hand's local wrench [f; m] (z the approach axis): the normal force, four friction
  // pyramid faces, four CoP edges of the pad, two torsion bounds.
  const double mu = cp.friction;
  Eigen::Matrix<double, BimanualMotionAdaptation::kContactRows, 6> a;
  a << 0, 0, 1, 0, 0, 0,                    //
      1, 0, -mu, 0, 0, 0,                   //
      -1, 0, -mu, 0, 0, 0,                  //
      0, 1, -mu, 0, 0, 0,                   //
      0, -1, -mu, 0, 0, 0,                  //
      0, 0, -cp.cop_y, 1, 0, 0,             //
      0, 0, -cp.cop_y, -1, 0, 0,            //
      0, 0, -cp.cop_x, 0, 1, 0,             //
      0, 0, -cp.cop_x, 0, -1, 0,            //
      0, 0, -cp.torsion_friction, 0, 0, 1,  //
      0, 0, -cp.torsion_friction, 0, 0, -1;
  return a;
}

// M·P for P = [I 0; D I] acting on a hand's wrench change [Δf; Δm]: [M_f + M_m·D | M_m].
template <typename Derived>
Eigen::Matrix<double, Derived::RowsAtCompileTime, 6> timesShear(const Eigen::MatrixBase<Derived>& m,
                                                                const Mat3& d) {
  Eigen::Matrix<double, Derived::RowsAtCompileTime, 6> out;
  out.template leftCols<3>() = m.template leftCols<3>();
  out.template leftCols<3>().noalias() += m.template rightCols<3>().lazyProduct(d);
  out.template rightCols<3>() = m.template rightCols<3>();
  return out;
}

// Pᵀ·v = [v_f + Dᵀ·v_m; v_m].
Vec6 shearTransposedTimes(const Mat3& d, const Vec6& v) {
  Vec6 out = v;
  out.head<3>().noalias() += d.transpose() * v.tail<3>();
  return out;
}

}  // namespace

JointMat wrenchTorqueJacobian(const Jacobian& jac, const Vec6& wrench) {
  // With v_j, z_j the linear and angular columns: the force's part f·(z_min(j,k) × v_max(j,k))
  // (pointForceTorqueJacobian) and the moment's m·(z_j × z_k) for j < k, both as triple products
  // (f × z_j)·v_k and (m × z_j)·z_k: 14 cross products, then a 3-term dot product per entry.
  const Vec3 f = wrench.head<3>(), m = wrench.tail<3>();
  Eigen::Matrix<double, 3, kArmDof> fz, mz;
  for (int j = 0; j < kArmDof; ++j) {
    const Vec3 z_j = jac.block<3, 1>(3, j);
    fz.col(j) = f.cross(z_j);
    mz.col(j) = m.cross(z_j);
  }
  JointMat d;
  for (int k = 0; k < kArmDof; ++k) {
    const Vec3 v_k = jac.block<3, 1>(0, k), z_k = jac.block<3, 1>(3, k);
    for (int j = 0; j < k; ++j) {
      const double by_force = fz.col(j).dot(v_k);
      d(j, k) = by_force;
      d(k, j) = by_force + mz.col(j).dot(z_k);
    }
    d(k, k) = fz.col(k).dot(v_k);
  }
  return d;
}

std::string BimanualParams::validate(const std::string& prefix,
                                     const std::string& contact_prefix) const {
  const std::string cp = contact_prefix.empty() ? prefix + ".contact" : contact_prefix;
  if (auto e = arm.validate(prefix + ".arm"); !e.empty()) return e;
  if (auto e = params::checkDeclared(contact, cp); !e.empty()) return e;
  if (auto e = params::checkDeclared(*this, prefix); !e.empty()) return e;
  if (contact.max_normal_force > 0.0 && contact.max_normal_force < contact.min_normal_force) {
    return cp + ".max_normal_force must be 0 (none) or at least min_normal_force";
  }
  if (!gravity.allFinite()) return prefix + ".gravity must be finite";
  return {};
}

Status BimanualMotionAdaptation::configure(const BimanualParams& params, const ArmPair& arms) {
  if (auto e = params.validate(); !e.empty()) return Status::invalid(e);
  static constexpr const char* kSide[2] = {"left", "right"};
  std::array<Arm, 2> arm;
  for (int h = 0; h < 2; ++h) {
    const std::string who = std::string("bimanual.") + kSide[h];
    if (arms.model[h] == nullptr) return Status::invalid(who + ": no arm model");
    const robot::ArmModel& model = *arms.model[h];
    arm[h].limits = model.limits();
    if (auto e = validateMotionAdaptationLimits(arm[h].limits, params.arm.joint_limit_margin,
                                                who + ".limits");
        !e.empty()) {
      return Status::invalid(e);
    }
    arm[h].control_site = model.siteId(params.arm.control_site);
    arm[h].flange_site = model.siteId(params.arm.flange_site);
    if (arm[h].control_site < 0 || arm[h].flange_site < 0) {
      return Status::invalid(
          who + ": the model has no site '" +
          (arm[h].control_site < 0 ? params.arm.control_site : params.arm.flange_site) + "'");
    }
    arm[h].step_max = params.arm.dt * params.arm.velocity_factor * arm[h].limits.qd_max;
    arm[h].tau_limit = params.arm.torque_factor * arm[h].limits.tau_max;
  }
  qp::Settings settings;
  settings.warm_start = true;  // consecutive ticks differ little
  settings.compute_kkt_residuals = false;
  if (Status s = solver_.configure(kReducedVars, 0, kReducedRows, settings); !s.ok()) return s;
  if (Status s = solver_closed_.configure(kReducedVars, 0, kClosedFormRows, settings); !s.ok()) {
    return s;
  }
  problem_.resize(kVars, kEq, kRows);
  reduced_.resize(kReducedVars, 0, kReducedRows);
  reduced_closed_.resize(kReducedVars, 0, kClosedFormRows);
  x_ = Eigen::VectorXd::Zero(kVars);
  y_ = Eigen::VectorXd::Zero(kReducedVars);
  params_ = params;
  arm_ = arm;
  contact_local_ = contactRowsLocal(params.contact);
  configured_ = true;
  engaged_ = false;
  out_ = BimanualOutput{};
  return {};
}

Status BimanualMotionAdaptation::engage(const ArmPair& arms, const JointVec& q_left,
                                        const JointVec& q_right, const GraspedObject& object,
                                        const math::Pose& frame) {
  engaged_ = false;
  out_.status = MotionAdaptationStatus::not_reset;
  if (!configured_) return Status::invalid("bimanual: engage() before a successful configure()");
  if (!q_left.allFinite() || !q_right.allFinite()) {
    return Status::invalid("bimanual: engage() with a non-finite measured q");
  }
  if (!(object.mass >= 0.0) || !std::isfinite(object.mass)) {
    return Status::invalid("bimanual.object.mass must be finite and >= 0");
  }
  if (!object.com.allFinite()) return Status::invalid("bimanual.object.com must be finite");
  if (!math::isFinite(frame) || frame.q.norm() < math::kDegenerateQuaternionNorm) {
    return Status::invalid("bimanual: the object's frame must be a finite pose");
  }
  const std::array<const JointVec*, 2> q{&q_left, &q_right};
  const math::Pose object_pose{frame.p, frame.q.normalized()};
  for (int h = 0; h < 2; ++h) {
    Arm& a = arm_[h];
    a.q_a = *q[h];
    arms.model[h]->compute(a.q_a, JointVec::Zero(), *arms.data[h]);
    a.x_a = a.x_ref = arms.data[h]->sitePose(a.control_site);
    a.q_posture = params_.arm.posture_from_reset ? a.q_a : params_.arm.q_posture;
    a.object_in_hand = a.x_a.inverse() * object_pose;
    a.target_error.setZero();
  }
  grasp_lr_ = grasp_lr0_ = arm_[kLeft].x_a.inverse() * arm_[kRight].x_a;
  com_in_left_ = com_in_left0_ = arm_[kLeft].x_a.inverse().q * (object.com - arm_[kLeft].x_a.p);
  for (int h = 0; h < 2; ++h) object_in_hand0_[h] = arm_[h].object_in_hand;
  closing_ = 0.0;
  mass_ = object.mass;
  last_target_ = object_pose;

  // The least-norm wrench pair that holds the object: w = Gᵀ(GGᵀ)⁻¹W (G = [G_L G_R] has full
  // row rank, each G_h being invertible). The squeeze then builds up through the cost.
  Eigen::Matrix<double, 6, 12> g;
  for (int h = 0; h < 2; ++h) g.middleCols<6>(6 * h) = graspMatrix(arm_[h].x_a.p, object.com);
  Vec6 weight;
  weight << -mass_ * params_.gravity, Vec3::Zero();
  const Eigen::Matrix<double, 12, 1> w = g.transpose() * (g * g.transpose()).llt().solve(weight);
  for (int h = 0; h < 2; ++h) arm_[h].w_a = w.segment<6>(6 * h);

  allowance_set_ = false;
  solver_.resetWarmStart();
  solver_closed_.resetWarmStart();
  out_ = BimanualOutput{};
  for (int h = 0; h < 2; ++h) {
    BimanualArmOutput& o = out_.arm[h];
    o.q_adapted = arm_[h].q_a;
    o.x_adapted = o.x_target = arm_[h].x_a;
    o.wrench = arm_[h].w_a;
    evaluate(arms, h);
    o.tau_static = arm_[h].st.tau;
  }
  out_.object_pose = objectPose();
  out_.object_com = objectCom();
  out_.closure_error = closureError();
  out_.equilibrium_residual = equilibriumResidual();
  out_.status = MotionAdaptationStatus::ok;
  engaged_ = true;
  return {};
}

void BimanualMotionAdaptation::setPosture(int h, const JointVec& q_posture) {
  if ((h == kLeft || h == kRight) && q_posture.allFinite()) arm_[h].q_posture = q_posture;
}

void BimanualMotionAdaptation::evaluate(const ArmPair& arms, int h) {
  // The MA's data sits at q_a (left there by engage() or the previous update()) unless someone
  // computed it elsewhere since.
  Arm& a = arm_[h];
  robot::ArmData& data = *arms.data[h];
  if (data.q() != a.q_a) arms.model[h]->compute(a.q_a, JointVec::Zero(), data);
  data.siteJacobian(a.control_site, a.jac);
  computeStaticTorque(data, a.flange_site, &payload_, a.jac_flange, a.st);
  a.st.tau.noalias() += a.jac.transpose() * a.w_a;
  a.st.dtau += wrenchTorqueJacobian(a.jac, a.w_a);
}

math::Pose BimanualMotionAdaptation::objectPose() const {
  return arm_[kLeft].x_a * arm_[kLeft].object_in_hand;
}

Vec3 BimanualMotionAdaptation::objectCom() const {
  return arm_[kLeft].x_a.p + arm_[kLeft].x_a.q * com_in_left_;
}

Vec6 BimanualMotionAdaptation::closureError() const {
  return math::poseError(arm_[kLeft].x_a * grasp_lr_, arm_[kRight].x_a);
}

Vec6 BimanualMotionAdaptation::equilibriumResidual() const {
  const Vec3 c = objectCom();
  Vec6 r;
  r << mass_ * params_.gravity, Vec3::Zero();
  for (int h = 0; h < 2; ++h) r.noalias() += graspMatrix(arm_[h].x_a.p, c) * arm_[h].w_a;
  return r;
}

void BimanualMotionAdaptation::close(double closing) {
  if (!std::isfinite(closing) || closing == closing_) return;
  closing_ = closing;
  if (closing == 0.0) {  // open again: exactly the grasp taken
    grasp_lr_ = grasp_lr0_;
    for (int h = 0; h < 2; ++h) arm_[h].object_in_hand = object_in_hand0_[h];
    com_in_left_ = com_in_left0_;
  } else {
    grasp_lr_ = closedGrasp(grasp_lr0_, closing);
    math::Pose in_left = object_in_hand0_[kLeft];
    in_left.p = closedInLeft(in_left.p, grasp_lr0_, closing);
    arm_[kLeft].object_in_hand = in_left;
    arm_[kRight].object_in_hand = grasp_lr_.inverse() * in_left;
    com_in_left_ = closedInLeft(com_in_left0_, grasp_lr0_, closing);
  }
  out_.closure_error = closureError();  // kept current: buildProblem() starts from it
}

const BimanualOutput& BimanualMotionAdaptation::update(const ArmPair& arms,
                                                       const math::Pose& object_target,
                                                       double closing) {
  if (!engaged_) {
    out_.status = MotionAdaptationStatus::not_reset;
    return out_;
  }
  close(closing);
  out_.target_rejected =
      !math::isFinite(object_target) || object_target.q.norm() < math::kDegenerateQuaternionNorm;
  if (!out_.target_rejected) last_target_ = {object_target.p, object_target.q.normalized()};
  for (int h = 0; h < 2; ++h) evaluate(arms, h);
  buildProblem(last_target_);

  const bool was_closed_form = closed_form_;
  if (reduce()) {
    // A basis change makes the other solver's remembered active set a stale one.
    qp::DenseQpSolver& solver = closed_form_ ? solver_closed_ : solver_;
    if (closed_form_ != was_closed_form) solver.resetWarmStart();
    out_.qp_status = solver.solve(reducedProblem(), y_, report_);
  } else {
    out_.qp_status = qp::SolveStatus::invalid_input;
  }
  out_.qp_iterations = report_.iterations;
  if (out_.qp_status == qp::SolveStatus::optimal) {
    x_.head<2 * kArmDof>() = xq0_ + zq_ * y_.head<kNullQ>();
    x_.tail<12>() = w0_ + zw_ * y_.tail<6>();
  }
  if (out_.qp_status != qp::SolveStatus::optimal || !x_.allFinite()) {
    failTick();
    return out_;
  }
  // The tools' speed bound shortens both arms' steps by one factor, so that the hands keep moving
  // as one grasp (the closure correction slows by the same factor; workspace_envelope.h).
  std::array<JointVec, 2> steps;
  double scale = 1.0;
  for (int h = 0; h < 2; ++h) {
    for (int i = 0; i < kArmDof; ++i) {
      const int v = dqIndex(h) + i;
      steps[h][i] = std::clamp(x_[v], problem_.lb[v], problem_.ub[v]);  // exact bounds
    }
    scale = std::min(
        scale, toolSpeedScale(arm_[h].jac, steps[h], params_.arm.dt, params_.arm.envelope.max_speed,
                              params_.arm.envelope.max_angular_speed));
  }
  for (int h = 0; h < 2; ++h) {
    Arm& a = arm_[h];
    BimanualArmOutput& o = out_.arm[h];
    const JointVec dq = scale * steps[h];
    o.active = {};
    o.active.tool_speed = scale < 1.0;
    for (int i = 0; i < kArmDof; ++i) {
      const int v = dqIndex(h) + i;
      const auto bit = static_cast<std::uint8_t>(1u << i);
      const int side = boundSide(v);
      const bool from_limit = (side > 0 && (a.bounds.lower_from_limit & bit)) ||
                              (side < 0 && (a.bounds.upper_from_limit & bit));
      if (side != 0) (from_limit ? o.active.joint_limit : o.active.velocity) |= bit;
      if (solver().rowSide(dqIndex(h) + i) != 0) o.active.torque |= bit;
    }
    o.contact_active = 0;
    for (int r = 0; r < kContactRows; ++r) {
      if (solver().rowSide(2 * kArmDof + kContactRows * h + r) != 0) {
        o.contact_active |= static_cast<std::uint16_t>(1u << r);
      }
    }
    Vec6 dw;
    for (int i = 0; i < 6; ++i) {
      const int v = wIndex(h) + i;
      dw[i] = std::clamp(x_[v], problem_.lb[v], problem_.ub[v]);
    }
    o.tau_static = a.st.tau + a.st.dtau * dq + a.jac.transpose() * dw;
    a.q_a += dq;
    a.w_a += dw;
    const JointVec qd = dq / params_.arm.dt;
    arms.model[h]->compute(a.q_a, qd, *arms.data[h]);
    a.x_a = arms.data[h]->sitePose(a.control_site);
    o.q_adapted = a.q_a;
    o.qd_adapted = qd;
    o.x_adapted = a.x_a;
    o.twist_adapted = a.jac * qd;
    o.wrench = a.w_a;
  }
  out_.object_pose = objectPose();
  out_.object_com = objectCom();
  out_.closure_error = closureError();
  out_.equilibrium_residual = equilibriumResidual();
  out_.status = MotionAdaptationStatus::ok;
  return out_;
}

void BimanualMotionAdaptation::buildProblem(const math::Pose& object_target) {
  const BimanualParams& p = params_;
  // The zero blocks of H, A and C never change (resize() zeroed them at configure); every other
  // block is written below.
  const Vec3 c = objectCom();

  // Object equilibrium: Σ G_h Δw_h = W − Σ G_h w_h, with G where the tick starts. The moments'
  // change as the hands move in the tick is left to the next tick: coupling Δq into these rows
  // lets a rate-limited Δw be made up by turning the hands, which walks the object off its target.
  const Arm& left = arm_[kLeft];
  const Arm& right = arm_[kRight];
  Vec6 eq_rhs;
  eq_rhs << -mass_ * p.gravity, Vec3::Zero();
  for (int h = 0; h < 2; ++h) {
    const Mat6 g = graspMatrix(arm_[h].x_a.p, c);
    problem_.A.block<6, 6>(0, wIndex(h)) = g;
    eq_rhs.noalias() -= g * arm_[h].w_a;
  }
  problem_.b.head<6>() = eq_rhs;

  // Closure: the right hand moves as a point rigidly attached to the left hand would.
  // out_.closure_error is the closure's error at these x_a and this grasp (engage(), close() and
  // the end of each update() keep it so).
  const math::Pose right_goal = left.x_a * grasp_lr_;
  const Vec6& e_rel = out_.closure_error;
  Jacobian carried = left.jac;
  carried.topRows<3>().noalias() -=
      math::skew(right_goal.p - left.x_a.p) * left.jac.bottomRows<3>();
  problem_.A.block<6, kArmDof>(6, dqIndex(kLeft)) = -carried;
  problem_.A.block<6, kArmDof>(6, dqIndex(kRight)) = right.jac;
  problem_.b.segment<3>(6) = math::clampNorm(Vec3(e_rel.head<3>()), p.closure_clamp_position);
  problem_.b.segment<3>(9) = math::clampNorm(Vec3(e_rel.tail<3>()), p.closure_clamp_rotation);

  for (int h = 0; h < 2; ++h) {
    Arm& a = arm_[h];
    const int q0 = dqIndex(h), w0 = wIndex(h);
    // The arm's cost towards its hand's place on the object target.
    const math::Pose hand_target = object_target * a.object_in_hand.inverse();
    out_.arm[h].x_target = hand_target;
    const Vec6 e = clampedPoseError(p.arm, hand_target, a.x_a, a.x_ref, a.target_error);
    JointMat hq;
    JointVec gq;
    armCost(p.arm, a.jac, e, a.q_a, a.q_posture, a.st, hq, gq);
    problem_.H.block<kArmDof, kArmDof>(q0, q0) = hq;
    problem_.g.segment<kArmDof>(q0) = gq;

    // Wrench change, and the wrench towards the squeeze alone (f_sq along the approach axis n,
    // no tangential force, no moment): of the wrenches that hold the object, the least beyond
    // the squeeze, so internal forces within the cones do not drift.
    const Vec3 n = a.x_a.q * Vec3::UnitZ();
    Vec6 w_goal;
    w_goal << p.contact.squeeze_force * n, Vec3::Zero();
    problem_.H.block<6, 6>(w0, w0) = (p.wrench_change_weight + p.squeeze_weight) * Mat6::Identity();
    problem_.g.segment<6>(w0) = p.squeeze_weight * (a.w_a - w_goal);

    // Static motor torque rows over (Δq_h, Δw_h).
    const int r0 = kArmDof * h;
    problem_.C.block<kArmDof, kArmDof>(r0, q0) = a.st.dtau;
    problem_.C.block<kArmDof, 6>(r0, w0) = a.jac.transpose();
    updateTorqueAllowance(a.tau_limit, a.st.tau, allowance_set_, a.tau_allowance);
    for (int i = 0; i < kArmDof; ++i) {
      problem_.l[r0 + i] = -a.tau_allowance[i] - a.st.tau[i];
      problem_.u[r0 + i] = a.tau_allowance[i] - a.st.tau[i];
    }
    buildContactRows(h, 2 * kArmDof + kContactRows * h);

    jointStepBounds(p.arm, a.limits, a.step_max, a.q_a, a.bounds);
    problem_.lb.segment<kArmDof>(q0) = a.bounds.lb;
    problem_.ub.segment<kArmDof>(q0) = a.bounds.ub;
    const double df = p.arm.dt * p.wrench_rate_force, dm = p.arm.dt * p.wrench_rate_moment;
    problem_.lb.segment<3>(w0).setConstant(-df);
    problem_.ub.segment<3>(w0).setConstant(df);
    problem_.lb.segment<3>(w0 + 3).setConstant(-dm);
    problem_.ub.segment<3>(w0 + 3).setConstant(dm);
  }
  allowance_set_ = true;
}

bool BimanualMotionAdaptation::closureBasis() {
  // The closure rows A_L·Δq_L + A_R·Δq_R = b_c (A_R = J_R, 6 × 7). While the right arm is well
  // away from a singularity, Δq_L stays free and the right arm makes up for it:
  //   Δq_R = J_R⁺(b_c − A_L·Δq_L) + n_R·s,   J_R⁺ = J_Rᵀ(J_R J_Rᵀ)⁻¹, n_R spanning J_R's null
  //   space,
  // so Z_q = [I 0; −J_R⁺A_L n_R], x_q0 = [0; J_R⁺b_c] — a 6 × 6 Cholesky where a QR of the
  // 14 × 6 rows costs three times as much. Any basis of the null space gives the same optimum.
  // Near the right arm's singularity: the orthonormal basis from that QR.
  using Mat67 = Eigen::Matrix<double, 6, kArmDof>;
  const Mat67 a_l = problem_.A.block<6, kArmDof>(6, dqIndex(kLeft));
  const Mat67 a_r = problem_.A.block<6, kArmDof>(6, dqIndex(kRight));
  const Vec6 b_c = problem_.b.segment<6>(6);
  const Eigen::LLT<Mat6> llt(a_r.lazyProduct(a_r.transpose()));
  const Vec6 l_diag = llt.matrixLLT().diagonal();
  if (params_.closed_form_basis && llt.info() == Eigen::Success &&
      l_diag.minCoeff() > 1e-3 * l_diag.maxCoeff()) {
    // With J_R J_Rᵀ = LLᵀ and M = L⁻¹J_R (orthonormal rows): J_R⁺ = Mᵀ L⁻¹, so J_R⁺A_L =
    // Mᵀ(L⁻¹A_L), J_R⁺b_c = Mᵀ(L⁻¹b_c) and the null-space projector is I − MᵀM. One forward
    // substitution for the three right-hand sides, column by column of their transpose
    // (contiguous), and products small enough for Eigen's coefficient-wise kernels (its GEMM path
    // costs more here).
    constexpr int kRhs = 2 * kArmDof + 1;
    Eigen::Matrix<double, kRhs, 6> xt;  // [J_R | A_L | b_c]ᵀ, then (L⁻¹[J_R | A_L | b_c])ᵀ
    xt.topRows<kArmDof>() = a_r.transpose();
    xt.middleRows<kArmDof>(kArmDof) = a_l.transpose();
    xt.row(2 * kArmDof) = b_c.transpose();
    const Mat6& l = llt.matrixLLT();
    for (int j = 0; j < 6; ++j) {
      for (int k = 0; k < j; ++k) xt.col(j) -= l(j, k) * xt.col(k);
      xt.col(j) *= 1.0 / l(j, j);
    }
    const auto mt = xt.topRows<kArmDof>();  // Mᵀ
    // The projector onto J_R's null space, P = I − MᵀM, has rank 1 (P = n·nᵀ): of its columns
    // the longest, the one with the largest P_kk = 1 − ‖row k of Mᵀ‖², is the only one formed.
    int k = 0;
    mt.rowwise().squaredNorm().minCoeff(&k);
    JointVec null_dir = -mt.lazyProduct(mt.row(k).transpose());
    null_dir[k] += 1.0;
    zq_.setZero();
    zq_.topLeftCorner<kArmDof, kArmDof>().setIdentity();
    zq_.bottomLeftCorner<kArmDof, kArmDof>().noalias() =
        -mt.lazyProduct(xt.middleRows<kArmDof>(kArmDof).transpose());
    zq_.bottomRightCorner<kArmDof, 1>() = null_dir.normalized();
    xq0_.head<kArmDof>().setZero();
    xq0_.tail<kArmDof>().noalias() = mt.lazyProduct(xt.row(2 * kArmDof).transpose());
    closed_form_ = true;
    return true;
  }
  closed_form_ = false;
  const Eigen::Matrix<double, 2 * kArmDof, 6> act =
      problem_.A.block<6, 2 * kArmDof>(6, 0).transpose();
  qr_.compute(act);
  const auto r = qr_.matrixQR().topLeftCorner<6, 6>();
  const double r_max = r.diagonal().cwiseAbs().maxCoeff();
  if (!(r.diagonal().cwiseAbs().minCoeff() > 1e-9 * r_max)) return false;
  // Z_q = Q·[0; I] and x_q0 = Q·[R⁻ᵀb; 0]: the reflectors applied to what is needed, not Q formed.
  zq_.setZero();
  zq_.bottomRows<kNullQ>().setIdentity();
  zq_.applyOnTheLeft(qr_.householderQ());
  xq0_.setZero();
  xq0_.head<6>() = r.transpose().triangularView<Eigen::Lower>().solve(b_c);
  xq0_.applyOnTheLeft(qr_.householderQ());
  return true;
}

bool BimanualMotionAdaptation::reduce() {
  // x = x₀ + Z·y with A·x₀ = b and A·Z = 0, A block diagonal: the closure rows act on Δq only,
  // the equilibrium rows on Δw only. Δq: Z_q the null space of the closure rows from a QR of
  // their transpose, x_q0 their least-norm solution. Δw: with G_h = [I 0; S_h I] (S_h = [p_h −
  // c]×), G_R⁻¹G_L = [I 0; S_L − S_R I], so Z_w = [I; −G_R⁻¹G_L] and w₀ = [0; G_R⁻¹ b_w].
  if (!closureBasis()) return false;  // singular closure

  const Mat3 s_l = problem_.A.block<3, 3>(3, wIndex(kLeft));
  const Mat3 s_r = problem_.A.block<3, 3>(3, wIndex(kRight));
  zw_.setZero();
  zw_.topRows<6>().setIdentity();
  zw_.bottomRows<6>().diagonal().setConstant(-1.0);
  shear_ = s_l - s_r;
  zw_.block<3, 3>(9, 0) = -shear_;
  const Vec6 bw = problem_.b.head<6>();
  w0_.setZero();
  w0_.segment<3>(6) = bw.head<3>();
  w0_.segment<3>(9) = bw.tail<3>() - s_r * bw.head<3>();
  if (closed_form_) {
    reduceClosedForm();
    return true;
  }

  // The reduced QP: H_r = ZᵀHZ (H is block diagonal between Δq and Δw), g_r = Zᵀ(g + Hx₀), the
  // rows C·Z with their sides moved by C·x₀, and the bounds as rows Z·y ∈ [lb − x₀, ub − x₀].
  // Blockwise: H is block diagonal (each arm's Δq, then Δw); arm h's torque rows touch only
  // (Δq_h, Δw_h) and its contact rows only Δw_h; Z_w's top block is I. The zero blocks of H_r and
  // of C·Z stay as resize() left them.
  constexpr int kQ = 2 * kArmDof, kW = 6, kC = kContactRows;
  const auto zl = zq_.topRows<kArmDof>();
  const auto zr = zq_.bottomRows<kArmDof>();
  const auto zw_r = zw_.bottomRows<kW>();
  const auto h_l = problem_.H.block<kArmDof, kArmDof>(0, 0);
  const auto h_r = problem_.H.block<kArmDof, kArmDof>(kArmDof, kArmDof);
  const auto hw = problem_.H.block<12, 12>(kQ, kQ);
  reduced_.H.block<kNullQ, kNullQ>(0, 0) = zl.transpose().lazyProduct(h_l.lazyProduct(zl)) +
                                           zr.transpose().lazyProduct(h_r.lazyProduct(zr));
  reduced_.H.block<kW, kW>(kNullQ, kNullQ) = zw_.transpose().lazyProduct(hw.lazyProduct(zw_));
  reduced_.g.head<kNullQ>() = zq_.transpose().lazyProduct(problem_.g.segment<kQ>(0)) +
                              zl.transpose().lazyProduct(h_l.lazyProduct(xq0_.head<kArmDof>())) +
                              zr.transpose().lazyProduct(h_r.lazyProduct(xq0_.tail<kArmDof>()));
  reduced_.g.tail<kW>() =
      zw_.transpose().lazyProduct(problem_.g.segment<12>(kQ) + hw.lazyProduct(w0_));
  // Torque rows: [T_h·Z_h | J_hᵀ·Z_w,h]; contact rows: [0 | c_h·Z_w,h].
  const auto tl = problem_.C.block<kArmDof, kArmDof>(0, 0);
  const auto tr = problem_.C.block<kArmDof, kArmDof>(kArmDof, kArmDof);
  const auto jl = problem_.C.block<kArmDof, kW>(0, kQ);
  const auto jr = problem_.C.block<kArmDof, kW>(kArmDof, kQ + kW);
  const auto cl = problem_.C.block<kC, kW>(kQ, kQ);
  const auto cr = problem_.C.block<kC, kW>(kQ + kC, kQ + kW);
  reduced_.C.block<kArmDof, kNullQ>(0, 0) = tl.lazyProduct(zl);
  reduced_.C.block<kArmDof, kNullQ>(kArmDof, 0) = tr.lazyProduct(zr);
  reduced_.C.block<kArmDof, kW>(0, kNullQ) = jl;
  reduced_.C.block<kArmDof, kW>(kArmDof, kNullQ) = jr.lazyProduct(zw_r);
  reduced_.C.block<kC, kW>(kQ, kNullQ) = cl;
  reduced_.C.block<kC, kW>(kQ + kC, kNullQ) = cr.lazyProduct(zw_r);
  // C·x₀ the same way (w₀ has no left part).
  const auto w0_r = w0_.tail<kW>();
  cx0_.head<kArmDof>() = tl.lazyProduct(xq0_.head<kArmDof>());
  cx0_.segment<kArmDof>(kArmDof) = tr.lazyProduct(xq0_.tail<kArmDof>()) + jr.lazyProduct(w0_r);
  cx0_.segment<kC>(kQ).setZero();
  cx0_.tail<kC>() = cr.lazyProduct(w0_r);
  reduced_.l.head<kRows>() = problem_.l - cx0_;
  reduced_.u.head<kRows>() = problem_.u - cx0_;
  reduced_.C.block<2 * kArmDof, kNullQ>(kRows, 0) = zq_;
  reduced_.C.block<12, 6>(kRows + 2 * kArmDof, kNullQ) = zw_;
  reduced_.l.segment<2 * kArmDof>(kRows) = problem_.lb.head<2 * kArmDof>() - xq0_;
  reduced_.u.segment<2 * kArmDof>(kRows) = problem_.ub.head<2 * kArmDof>() - xq0_;
  reduced_.l.tail<12>() = problem_.lb.tail<12>() - w0_;
  reduced_.u.tail<12>() = problem_.ub.tail<12>() - w0_;
  return true;
}

void BimanualMotionAdaptation::reduceClosedForm() {
  // Z_q = [I 0; Z_R] and x_q0 = [0; x_R], Z_w = [I; Z_w,R] and w₀ = [0; w_R]: the left arm's Δq
  // and Δw are y's first 7 and last 6 entries, so their bounds are y's bounds and every product
  // with the identity blocks is a copy. H is block diagonal per arm (Δq_L, Δq_R, Δw_L, Δw_R);
  // the right arm's bounds stay rows, Z_R·y ∈ [lb − x_R, ub − x_R]. The zero blocks (the null
  // direction's column in the left rows, Δq and Δw apart) stay as resize() left them.
  constexpr int kQ = 2 * kArmDof, kW = 6, kC = kContactRows;
  qp::QpProblem& r = reduced_closed_;
  const auto zr = zq_.bottomRows<kArmDof>();
  const auto xr = xq0_.tail<kArmDof>();
  const auto w0_r = w0_.tail<kW>();
  const auto h_l = problem_.H.block<kArmDof, kArmDof>(0, 0);
  const auto h_r = problem_.H.block<kArmDof, kArmDof>(kArmDof, kArmDof);
  const auto hw_l = problem_.H.block<kW, kW>(wIndex(kLeft), wIndex(kLeft));
  const Mat6 hw_r = problem_.H.block<kW, kW>(wIndex(kRight), wIndex(kRight));
  auto hq = r.H.block<kNullQ, kNullQ>(0, 0);
  hq.noalias() = zr.transpose().lazyProduct(h_r.lazyProduct(zr));
  hq.topLeftCorner<kArmDof, kArmDof>() += h_l;
  // Z_w,R = −P with P = [I 0; D I] (D = S_L − S_R): Z_w,Rᵀ·H_w,R·Z_w,R = Pᵀ·H_w,R·P, and every
  // product with P is a 3 × 3 one (a sixth of the general 6 × 6 product's multiplications).
  const Mat6 hp = timesShear(hw_r, shear_);
  r.H.block<kW, kW>(kNullQ, kNullQ).noalias() = hw_l + timesShear(hp.transpose(), shear_);
  r.g.head<kNullQ>().noalias() =
      zr.transpose().lazyProduct(problem_.g.segment<kArmDof>(kArmDof) + h_r.lazyProduct(xr));
  r.g.head<kArmDof>() += problem_.g.head<kArmDof>();
  const Vec6 gw_r = problem_.g.segment<kW>(wIndex(kRight)) + hw_r * w0_r;
  r.g.tail<kW>() = problem_.g.segment<kW>(wIndex(kLeft)) - shearTransposedTimes(shear_, gw_r);
  // Torque rows [T_h·Z_h | J_hᵀ·Z_w,h], contact rows [0 | c_h·Z_w,h], then the right arm's
  // bound rows.
  const auto tr = problem_.C.block<kArmDof, kArmDof>(kArmDof, kArmDof);
  const auto jr = problem_.C.block<kArmDof, kW>(kArmDof, kQ + kW);
  const auto cr = problem_.C.block<kC, kW>(kQ + kC, kQ + kW);
  r.C.block<kArmDof, kArmDof>(0, 0) = problem_.C.block<kArmDof, kArmDof>(0, 0);
  r.C.block<kArmDof, kW>(0, kNullQ) = problem_.C.block<kArmDof, kW>(0, kQ);
  r.C.block<kArmDof, kNullQ>(kArmDof, 0).noalias() = tr.lazyProduct(zr);
  r.C.block<kArmDof, kW>(kArmDof, kNullQ) = -timesShear(jr, shear_);
  r.C.block<kC, kW>(kQ, kNullQ) = problem_.C.block<kC, kW>(kQ, kQ);
  r.C.block<kC, kW>(kQ + kC, kNullQ) = -timesShear(cr, shear_);
  r.C.block<kArmDof, kNullQ>(kRows, 0) = zr;
  r.C.block<kW, kW>(kRows + kArmDof, kNullQ) = zw_.bottomRows<kW>();
  // The sides moved by C·x₀, which only the right arm's rows see.
  r.l.head<kRows>() = problem_.l;
  r.u.head<kRows>() = problem_.u;
  Eigen::Matrix<double, kArmDof, 1> cx_torque = tr.lazyProduct(xr);
  cx_torque.noalias() += jr.lazyProduct(w0_r);
  r.l.segment<kArmDof>(kArmDof) -= cx_torque;
  r.u.segment<kArmDof>(kArmDof) -= cx_torque;
  const Eigen::Matrix<double, kC, 1> cx_contact = cr.lazyProduct(w0_r);
  r.l.segment<kC>(kQ + kC) -= cx_contact;
  r.u.segment<kC>(kQ + kC) -= cx_contact;
  r.l.segment<kArmDof>(kRows) = problem_.lb.segment<kArmDof>(kArmDof) - xr;
  r.u.segment<kArmDof>(kRows) = problem_.ub.segment<kArmDof>(kArmDof) - xr;
  r.l.tail<kW>() = problem_.lb.segment<kW>(wIndex(kRight)) - w0_r;
  r.u.tail<kW>() = problem_.ub.segment<kW>(wIndex(kRight)) - w0_r;
  r.lb.head<kArmDof>() = problem_.lb.head<kArmDof>();
  r.ub.head<kArmDof>() = problem_.ub.head<kArmDof>();
  r.lb.tail<kW>() = problem_.lb.segment<kW>(wIndex(kLeft));
  r.ub.tail<kW>() = problem_.ub.segment<kW>(wIndex(kLeft));
}

int BimanualMotionAdaptation::boundSide(int v) const {
  if (!closed_form_) return solver_.rowSide(kRows + v);  // every bound a row
  if (v < kArmDof) return solver_closed_.boundSide(v);   // Δq_L: y's own
  if (v < 2 * kArmDof) return solver_closed_.rowSide(kRows + v - kArmDof);
  if (v < wIndex(kRight)) return solver_closed_.boundSide(kNullQ + v - wIndex(kLeft));
  return solver_closed_.rowSide(kRows + kArmDof + v - wIndex(kRight));
}

void BimanualMotionAdaptation::buildContactRows(int h, int row) {
  // Each row is a·(local wrench) with the local wrench [Rᵀf; Rᵀm]: over the world wrench that is
  // a·diag(Rᵀ, Rᵀ). Row 0 bounds the normal force; the others are of the form a·w ≤ 0 and become
  // a·Δw ≤ max(−a·w_a, 0): never worse.
  const Arm& a = arm_[h];
  const GraspContactParams& cp = params_.contact;
  const Mat3 rt = a.x_a.q.toRotationMatrix().transpose();
  Eigen::Matrix<double, kContactRows, 6> c;
  c.leftCols<3>().noalias() = contact_local_.leftCols<3>() * rt;
  c.rightCols<3>().noalias() = contact_local_.rightCols<3>() * rt;
  problem_.C.block<kContactRows, 6>(row, wIndex(h)) = c;
  const Eigen::Matrix<double, kContactRows, 1> v = c * a.w_a;
  problem_.l[row] = std::min(cp.min_normal_force - v[0], 0.0);
  problem_.u[row] = cp.max_normal_force > 0.0 ? std::max(cp.max_normal_force - v[0], 0.0) : kInf;
  for (int k = 1; k < kContactRows; ++k) {
    problem_.l[row + k] = -kInf;
    problem_.u[row + k] = std::max(-v[k], 0.0);
    // A violated row (v > 0: the least-norm wrenches of engage(), before any squeeze) is also
    // pulled back by a cost that outweighs every other wrench term, at the rate bounds' pace, to
    // a point just inside, so that the hard row takes over once it is reached.
    if (v[k] > 0.0) {
      const Vec6 ck = c.row(k).transpose();
      problem_.H.block<6, 6>(wIndex(h), wIndex(h)).noalias() +=
          kConeRecoveryWeight * (ck * ck.transpose());
      problem_.g.segment<6>(wIndex(h)).noalias() +=
          kConeRecoveryWeight * (v[k] + kConeRecoveryMargin) * ck;
    }
  }
}

void BimanualMotionAdaptation::failTick() {
  // Keep the last feasible state (the IC holds it); accept the present static torque as the
  // allowance so that "do not get worse" is feasible next tick, as the one-arm MA does.
  solver_.resetWarmStart();
  solver_closed_.resetWarmStart();
  ++out_.failures;
  out_.status = MotionAdaptationStatus::qp_failed;
  for (int h = 0; h < 2; ++h) {
    Arm& a = arm_[h];
    if (a.st.tau.allFinite()) a.tau_allowance = a.tau_allowance.cwiseMax(a.st.tau.cwiseAbs());
    BimanualArmOutput& o = out_.arm[h];
    o.active = {};
    o.contact_active = 0;
    o.q_adapted = a.q_a;
    o.qd_adapted.setZero();
    o.x_adapted = a.x_a;
    o.twist_adapted.setZero();
    o.wrench = a.w_a;
    o.tau_static = a.st.tau;
  }
}

}  // namespace fictel::replica
