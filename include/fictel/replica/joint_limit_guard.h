// A passive barrier against the robot's joint-position reflex. The MA keeps its adapted joints
// inside the limits, but the arm tracks them compliantly and can lag (e.g. a wrist turning fast
// near its aligned axes); past the MA's margin this term pushes the joint back with a stiff
// spring and damps motion toward the limit. The spring depends on q only and the damper only
// removes energy, so the term is passive and superimposes on the IC without costing stability.
#pragma once

#include <string>

#include <fictel/math/param_table.h>
#include <fictel/math/types.h>

namespace fictel::replica {

struct JointLimitGuardParams {
  double zone = 0.05;  ///< [rad] distance to a limit where the barrier starts
  JointVec q_min = JointVec::Constant(-2.8);    ///< [rad]
  JointVec q_max = JointVec::Constant(2.8);     ///< [rad]
  JointVec tau_max = JointVec::Constant(12.0);  ///< [Nm] spring torque at the limit itself
  JointVec damping = JointVec::Constant(5.0);   ///< [Nms/rad] at the limit, toward it only
  std::string validate(const std::string& prefix) const;
};

/// With s = clamp((zone − d)/zone, 0, 1), d the distance to the nearer limit:
/// τ_i = ±τ_max,i·s² (away from the limit) − D_i·s·q̇_i when q̇_i points at the limit.
JointVec jointLimitGuardTorque(const JointLimitGuardParams& params, const JointVec& q,
                               const JointVec& qd);

/// The limit guard's parameters (math/param_table.h); the limits and τ_max are the robot's.
template <class P, class V>
requires params::Describes<P, JointLimitGuardParams>
void describeParams(P& p, V& v) {
  v(p.zone, {"zone", "rad", params::kPositive, "the barrier acts this close to a joint limit"});
  v(p.damping,
    {"damping", "Nms/rad", params::kNonNegative, "its damping at the limit, toward it only"});
}

}  // namespace fictel::replica
