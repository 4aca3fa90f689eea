// Postural joint-space PD acting only in the null space of the Cartesian task, so it shapes the
// arm's redundant (elbow) motion without disturbing the end-effector.
#pragma once

#include <string>

#include <fictel/math/param_table.h>
#include <fictel/math/types.h>

namespace fictel::replica {

struct PosturalParams {
  JointVec stiffness = JointVec::Constant(10.0);  ///< [Nm/rad]
  JointVec damping = JointVec::Constant(1.0);     ///< [Nms/rad]
  /// Regularises (J M⁻¹ Jᵀ)⁻¹ near singularities, relative to its mean diagonal. Kept tiny: the
  /// regularisation lets a fraction λ/σ_min of the postural torque leak into the task space.
  double singular_damping = 1e-6;
  std::string validate(const std::string& prefix) const;
};

/// τ = Nᵀ·(K(q_ref − q) − D N q̇) with the dynamically consistent projector
/// N = I − J̄ J, J̄ = M⁻¹Jᵀ(J M⁻¹ Jᵀ)⁻¹. The damping's power −(Nq̇)ᵀD(Nq̇) ≤ 0: it only
/// dissipates. The projected spring exchanges ẋᵀJ̄ᵀK(q_ref − q) with the task (a bounded exchange:
/// tests/integration/ic_passivity_audit_test.cpp measures it). Allocation-free.
JointVec posturalTorque(const PosturalParams& params, const JointVec& q, const JointVec& qd,
                        const JointVec& q_ref, const Jacobian& jac, const JointMat& mass);

/// The postural PD's parameters (math/param_table.h).
template <class P, class V>
requires params::Describes<P, PosturalParams>
void describeParams(P& p, V& v) {
  v(p.stiffness, {"stiffness", "Nm/rad", params::kNonNegative, "joint-space spring per joint"});
  v(p.damping, {"damping", "Nms/rad", params::kNonNegative, "its damper, in the null space"});
}

}  // namespace fictel::replica
