// The static torque the motors must produce to hold the arm still, and its derivative: what the
// MA's torque limit constrains. On the Panda the firmware adds g(q) to every command, so the
// *commanded* torque excludes the arm's weight, but the *motor* torque, the one limited to τ_max,
// includes it: τ_static = g(q) + τ_payload(q).
#pragma once

#include <fictel/replica/load_compensation.h>
#include <fictel/robot/arm_data.h>

namespace fictel::replica {

/// ∂τ/∂q of τ = J_cᵀ·f for a constant force f applied at a point c outboard of every joint
/// (a payload's holding force f = −m·g⃗ at its COM), from the point's Jacobian J_c alone: with z_j
/// the angular and v_j = z_j × (c − p_j) the linear column j,
///   ∂τ_k/∂q_j = f·(z_min(j,k) × v_max(j,k)),
/// exact (not a neglected or finite-difference term) and symmetric.
JointMat pointForceTorqueJacobian(const Jacobian& jac_point, const Vec3& force);

struct StaticTorque {
  JointVec tau = JointVec::Zero();      ///< g(q) + τ_payload(q) [Nm]
  JointMat dtau = JointMat::Zero();     ///< ∂τ/∂q [Nm/rad]
  JointVec payload = JointVec::Zero();  ///< τ_payload(q) alone [Nm]
};

/// Evaluates StaticTorque from `data` (at the state it was computed at). `payload` may be null (no
/// payload); its include_arm flag is irrelevant here (the arm's weight is always part of the motor
/// torque). `jac_flange` is scratch. Allocation-free.
void computeStaticTorque(const robot::ArmData& data, int flange_site, const LoadParams* payload,
                         Jacobian& jac_flange, StaticTorque& out);

}  // namespace fictel::replica
