// A controller's model is never the robot: identified masses and centres of mass are off by some
// percent. perturbArmInertia() edits a copy of the plant's model the way an imperfect
// identification would, so closed-loop tests and sweeps do not flatter the controllers.
#pragma once

#include <cstdint>
#include <string>

#include <mujoco/mujoco.h>

#include <fictel/math/param_table.h>

namespace fictel::robot {

struct InertiaMismatch {
  double mass = 0.0;  ///< each body's mass (and rotational inertia) × (1 + u), u ∈ [−mass, mass]
  double com = 0.0;  ///< each CoM coordinate in its body frame × (1 + u), u ∈ [−com, com]
  std::uint64_t seed = 1;  ///< seeded, so the same settings give the same wrong model

  /// Empty when valid (finite, in [0, 0.5]), else a message naming "<prefix>.<field>".
  std::string validate(const std::string& prefix = "model_mismatch") const;
};

/// Section `plant.model_mismatch` (math/param_table.h).
template <class P, class V>
requires params::Describes<P, InertiaMismatch>
void describeParams(P& p, V& v) {
  const params::Bounds half{0.0, 0.5, false, false};
  v(p.mass, {"mass", "", half, "each body's mass and inertia × (1 + u), |u| ≤ this"});
  v(p.com, {"com", "", half, "each CoM coordinate × (1 + u), |u| ≤ this"});
  v(p.seed, {"seed", "", params::kNonNegative, "the same seed, the same wrong model"});
}

/// Scales mass, inertia and CoM of every body under `root_body` (the arm and what it carries) by
/// independent uniform factors. Returns the largest relative mass change applied.
double perturbArmInertia(mjModel& model, int root_body, const InertiaMismatch& mismatch);

}  // namespace fictel::robot
