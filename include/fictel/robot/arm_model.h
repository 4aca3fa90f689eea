// Kinematic and dynamic model of one 7-DoF arm, the only view of the robot that the controllers
// (replica/, master/) have. A MuJoCo-backed implementation lives in robot/mujoco_arm_model.h; a
// real-robot backend (e.g. libfranka's model library) can implement the same interface.
#pragma once

#include <string_view>

#include <fictel/math/se3.h>
#include <fictel/robot/arm_state.h>

namespace fictel::robot {

/// Usage: call `update(q, qd)` once per cycle, then read any quantity; all are evaluated at that
/// state. Site ids are resolved once at configure time with `siteId()`. After construction, no call
/// allocates or throws.
class ArmModel {
 public:
  virtual ~ArmModel() = default;

  /// Evaluates kinematics and dynamics at (q [rad], qd [rad/s]).
  virtual void update(const JointVec& q, const JointVec& qd) = 0;

  /// Id of a named site (frame) of the model, or -1 when the model has none of that name.
  virtual int siteId(std::string_view name) const = 0;
  /// World pose of a site at the last `update()`.
  virtual math::Pose sitePose(int site) const = 0;
  /// 6×7 world-frame Jacobian of a site: rows [linear; angular].
  virtual void siteJacobian(int site, Jacobian& jac) const = 0;

  /// Joint-space mass matrix M(q) [kg·m²], symmetric positive definite.
  virtual const JointMat& massMatrix() const = 0;
  /// Bias torques C(q, q̇)·q̇ + g(q) [Nm].
  virtual const JointVec& bias() const = 0;
  /// Gravity torques g(q) [Nm] (the bias at zero velocity).
  virtual const JointVec& gravity() const = 0;
  /// ∂g/∂q [Nm/rad] at the last `update()`: row k is the gradient of g_k. Symmetric (g is the
  /// gradient of the potential energy). Allocation-free.
  virtual void gravityJacobian(JointMat& dg_dq) const = 0;

  virtual const JointLimits& limits() const = 0;
};

}  // namespace fictel::robot
