// A passive barrier against the robot's joint-velocity reflex: joint damping that is zero at normal
// speeds and grows to the joint's torque limit as |q̇| approaches q̇_max. It only ever opposes the
// motion (τ_i·q̇_i ≤ 0), so adding it to the superimposition cannot cost stability; it exists
// because a large target step can make the FIC accelerate a light wrist faster than the robot
// accepts, and the robot would stop with a reflex.
#pragma once

#include <string>

#include <fictel/math/param_table.h>
#include <fictel/math/types.h>

namespace fictel::replica {

struct JointSpeedGuardParams {
  double onset_ratio = 0.4;                     ///< |q̇|/q̇_max where the barrier starts
  double full_ratio = 0.85;                     ///< |q̇|/q̇_max where it reaches the full torque
  JointVec qd_max = JointVec::Constant(2.175);  ///< [rad/s]
  JointVec tau_max = JointVec::Constant(12.0);  ///< [Nm] barrier torque at full_ratio
  std::string validate(const std::string& prefix) const;
};

/// τ_i = −τ_max,i · s²·sign(q̇_i), s = clamp((|q̇_i|/q̇_max,i − onset)/(full − onset), 0, 1).
JointVec jointSpeedGuardTorque(const JointSpeedGuardParams& params, const JointVec& qd);

/// The speed guard's parameters (math/param_table.h); q̇_max and τ_max are the robot's.
template <class P, class V>
requires params::Describes<P, JointSpeedGuardParams>
void describeParams(P& p, V& v) {
  v(p.onset_ratio, {"onset_ratio", "", params::kOpenUnitInterval,
                    "|q̇|/q̇_max where the damping starts (< full_ratio)"});
  v(p.full_ratio,
    {"full_ratio", "", params::kFraction, "|q̇|/q̇_max where it reaches the joint's torque limit"});
}

}  // namespace fictel::replica
