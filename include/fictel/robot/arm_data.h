// What one arm model evaluated at one state: the per-cycle results (mass matrix, bias, gravity and
// the state they are for) and the backend's workspace that the kinematic queries read. The model
// (robot/arm_model.h) holds the constants and fills an ArmData in `compute()`; consumers that only
// read take `const ArmData&`, so a function's signature says whether it evaluates the model.
#pragma once

#include <memory>
#include <utility>

#include <fictel/math/se3.h>
#include <fictel/robot/arm_state.h>

namespace fictel::robot {

/// Backend state behind one ArmData (frames, Jacobian scratch: the mjData for MuJoCo). Queries read
/// what the last `ArmModel::compute()` left; they are const for the caller but may use private
/// scratch, so one ArmData is not shared across threads. None allocates or throws.
class ArmWorkspace {
 public:
  virtual ~ArmWorkspace() = default;
  /// World pose of a site; identity for an unknown site id.
  virtual math::Pose sitePose(int site) const noexcept = 0;
  /// 6×7 world-frame Jacobian of a site, rows [linear; angular]; zero for an unknown site id.
  virtual void siteJacobian(int site, Jacobian& jac) const noexcept = 0;
  /// ∂g/∂q [Nm/rad]: row k is the gradient of g_k. Symmetric (g is a potential's gradient).
  virtual void gravityJacobian(JointMat& dg_dq) const noexcept = 0;
};

/// Made by `ArmModel::makeData()` (the only allocation) and valid at the state of its last
/// `ArmModel::compute()`; a fresh one is already computed at q = q̇ = 0. Must not outlive its model.
/// Move-only: each evaluation point (the MA's adapted state, the measured state) has its own.
class ArmData {
 public:
  /// Written by the backend's `compute()` only; consumers read them through the accessors.
  struct Terms {
    JointVec q = JointVec::Zero();         ///< [rad] the state this data was computed at
    JointVec qd = JointVec::Zero();        ///< [rad/s]
    JointMat mass = JointMat::Identity();  ///< M(q) [kg·m²], symmetric positive definite
    JointVec bias = JointVec::Zero();      ///< C(q, q̇)·q̇ + g(q) [Nm]
    JointVec gravity = JointVec::Zero();   ///< g(q) [Nm] (the bias at zero velocity)
  };

  /// For backends: `owner` identifies the model that made it (compute() refuses other data).
  ArmData(const void* owner, std::unique_ptr<ArmWorkspace> workspace) noexcept
      : owner_(owner), workspace_(std::move(workspace)) {}

  const JointVec& q() const noexcept { return terms_.q; }
  const JointVec& qd() const noexcept { return terms_.qd; }
  const JointMat& massMatrix() const noexcept { return terms_.mass; }
  const JointVec& bias() const noexcept { return terms_.bias; }
  const JointVec& gravity() const noexcept { return terms_.gravity; }

  math::Pose sitePose(int site) const noexcept { return workspace_->sitePose(site); }
  void siteJacobian(int site, Jacobian& jac) const noexcept { workspace_->siteJacobian(site, jac); }
  void gravityJacobian(JointMat& dg_dq) const noexcept { workspace_->gravityJacobian(dg_dq); }

  /// Backend access (what compute() writes).
  const void* owner() const noexcept { return owner_; }
  Terms& terms() noexcept { return terms_; }
  const Terms& terms() const noexcept { return terms_; }
  ArmWorkspace& workspace() noexcept { return *workspace_; }
  const ArmWorkspace& workspace() const noexcept { return *workspace_; }

 private:
  const void* owner_;
  std::unique_ptr<ArmWorkspace> workspace_;
  Terms terms_;
};

}  // namespace fictel::robot
