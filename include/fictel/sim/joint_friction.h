// Joint friction of the Panda: the sigmoid model identified by Gaz et al. (RA-L 2019),
//   τ_f(q̇) = φ1 / (1 + exp(−φ2 (q̇ + φ3))) − φ1 / (1 + exp(−φ2 φ3))      [Nm]
// The second term removes the offset so that τ_f(0) = 0; τ_f rises monotonically with q̇, so the
// applied friction −τ_f(q̇) always opposes the motion and saturates at about φ1 (Coulomb-like).
#pragma once

#include <string>

#include <fictel/math/types.h>

namespace fictel::sim {

struct SigmoidFriction {
  JointVec phi1 = JointVec::Zero();  ///< [Nm] saturation level
  JointVec phi2 = JointVec::Zero();  ///< [s/rad] steepness
  JointVec phi3 = JointVec::Zero();  ///< [rad/s] velocity offset

  /// τ_f(q̇) [Nm] for every joint (the torque friction takes from the motor, sign of q̇).
  JointVec torque(const JointVec& qd) const;

  /// Empty when usable, otherwise names the bad field ("phi2[3] must be finite and >= 0").
  std::string validate() const;

  /// Gaz et al. (RA-L 2019) values, REFERENCE.md §5.
  static SigmoidFriction pandaGaz();
};

}  // namespace fictel::sim
