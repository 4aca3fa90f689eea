// Feed-forward load compensation: the joint torques that hold a declared payload (tool, probe,
// object) against gravity, and optionally the arm's own weight when the backend does not already
// compensate it (the Panda's firmware does; a bare torque-controlled arm would not).
#pragma once

#include <string>

#include <fictel/math/param_table.h>
#include <fictel/math/se3.h>
#include <fictel/robot/arm_data.h>

namespace fictel::replica {

struct LoadParams {
  double payload_mass = 0.0;                       ///< [kg] declared payload at the flange
  Vec3 payload_com_flange = Vec3(0.0, 0.0, 0.05);  ///< [m] payload COM in the flange frame
  bool include_arm = false;                        ///< add g(q) of the arm itself
  Vec3 gravity_W = Vec3(0.0, 0.0, -9.81);          ///< [m/s²] world gravity
  std::string validate(const std::string& prefix) const;
};

/// τ = J_c(q)ᵀ·(−m·g) for the payload COM c, (+ g(q) when include_arm). Allocation-free.
JointVec loadCompensationTorque(const LoadParams& params, const robot::ArmData& data,
                                int flange_site, const Jacobian& jac_flange);

/// 6×7 Jacobian of a point rigidly attached to a site, offset r_W (world frame) from the site.
Jacobian pointJacobian(const Jacobian& jac_site, const Vec3& r_W);

/// The load compensation's parameters (math/param_table.h); gravity is the model's.
template <class P, class V>
requires params::Describes<P, LoadParams>
void describeParams(P& p, V& v) {
  v(p.include_arm, {"include_arm", "", {}, "add the arm's own g(q) (the Panda firmware has it)"});
  v(p.payload_mass, {"payload_mass", "kg", params::kNonNegative, "the declared payload's mass"});
  v(p.payload_com_flange,
    {"payload_com", "m", params::kAnyFinite, "its centre of mass in the flange frame"});
}

}  // namespace fictel::replica
