#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include <fictel/replica/motion_adaptation_terms.h>

namespace fictel::replica {

Vec6 clampedPoseError(const MotionAdaptationParams& p, const math::Pose& target,
                      const math::Pose& x_a, math::Pose& reference, Vec6& error) {
  error = math::poseError(target, x_a);
  const Vec3 dp = math::clampNorm(error.head<3>(), p.reference_radius_position);
  const Vec3 dr = math::clampNorm(error.tail<3>(), p.reference_radius_rotation);
  reference.p = x_a.p + dp;
  reference.q = (math::quatExp(dr) * x_a.q).normalized();
  Vec6 e;
  e.head<3>() = math::clampNorm(dp, p.position_clamp);
  e.tail<3>() = math::clampNorm(dr, p.rotation_clamp);
  return e;
}

void armCost(const MotionAdaptationParams& p, const Jacobian& jac, const Vec6& e,
             const JointVec& q_a, const JointVec& q_posture, const StaticTorque& st, JointMat& h,
             JointVec& g) {
  // Primary: the pose task, weighted, and the step regularisation.
  Vec6 sqrt_w;
  sqrt_w.head<3>().setConstant(std::sqrt(p.position_weight));
  sqrt_w.tail<3>().setConstant(std::sqrt(p.rotation_weight));
  const Jacobian jw = sqrt_w.asDiagonal() * jac;
  h = jw.transpose() * jw;
  h.diagonal().array() += p.step_weight;
  g = -(jw.transpose() * sqrt_w.asDiagonal() * e);

  // Secondary: posture and static torque, seen through the projector N (identity, or the damped
  // null space of the weighted task: N = I − J_wᵀ(J_w J_wᵀ + μI)⁻¹J_w, which passes the task's
  // near-singular directions, σ_w² ≲ μ, so the posture still holds the arm away from them).
  JointMat n = JointMat::Identity();
  if (p.null_space_damping > 0.0) {
    Mat6 a = jw * jw.transpose();
    a.diagonal().array() += p.null_space_damping;
    n -= jw.transpose() * Eigen::LLT<Mat6>(a).solve(jw);
  }
  JointVec e_posture;
  for (int i = 0; i < kArmDof; ++i) {
    e_posture[i] = std::clamp(q_posture[i] - q_a[i], -p.posture_clamp, p.posture_clamp);
  }
  const JointMat tn = st.dtau * n;  // torque change through the secondary motions
  h += p.posture_weight * (n.transpose() * n) + p.torque_weight * (tn.transpose() * tn);
  g += -p.posture_weight * (n.transpose() * (n * e_posture)) +
       p.torque_weight * (tn.transpose() * st.tau);
}

void jointStepBounds(const MotionAdaptationParams& p, const robot::JointLimits& limits,
                     const JointVec& step_max, const JointVec& q_a, JointStepBounds& out) {
  out.lower_from_limit = out.upper_from_limit = 0;
  for (int i = 0; i < kArmDof; ++i) {
    const double v = step_max[i];
    const double q = q_a[i];
    double lo = p.joint_limit_fraction * (limits.q_min[i] + p.joint_limit_margin - q);
    double hi = p.joint_limit_fraction * (limits.q_max[i] - p.joint_limit_margin - q);
    if (q >= limits.q_min[i] && q <= limits.q_max[i]) {
      // Inside the margin band (e.g. reset there): never deeper, free to come back. Δq = 0 then
      // always meets the bounds, and the relaxed torque rows, so the QP is feasible.
      lo = std::min(lo, 0.0);
      hi = std::max(hi, 0.0);
    }
    const auto bit = static_cast<std::uint8_t>(1u << i);
    if (lo > -v) out.lower_from_limit |= bit;
    if (hi < v) out.upper_from_limit |= bit;
    out.lb[i] = std::max(-v, lo);
    out.ub[i] = std::min(v, hi);
  }
}

double toolSpeedScale(const Jacobian& jac, const JointVec& dq, double dt, double max_speed,
                      double max_angular_speed) {
  double s = 1.0;
  if (!(max_speed > 0.0) && !(max_angular_speed > 0.0)) return s;
  const auto bound = [&](double step, double limit) {
    // step·s ≤ limit·dt; an unbounded axis (0) or a step already within it leaves s.
    if (limit > 0.0 && step * s > limit * dt) s = limit * dt / step;
  };
  const Vec6 dx = jac * dq;
  bound(dx.head<3>().norm(), max_speed);
  bound(dx.tail<3>().norm(), max_angular_speed);
  return s;
}

void updateTorqueAllowance(const JointVec& tau_limit, const JointVec& tau, bool set,
                           JointVec& allowance) {
  for (int i = 0; i < kArmDof; ++i) {
    const double over = std::max(tau_limit[i], std::abs(tau[i]));
    allowance[i] = set ? std::min(allowance[i], over) : over;
  }
}

}  // namespace fictel::replica
