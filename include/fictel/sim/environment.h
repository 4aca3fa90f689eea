// Something in the world that pushes on the robot by its own law (a patient's braced forearm, a
// tissue model): the plant calls it once per step, at the step's fresh kinematics, before the
// forces are applied. MuJoCo's own contacts need none of this; an environment is for what
// MuJoCo's contact model does not capture.
#pragma once

#include <fictel/math/types.h>

struct mjvScene_;  // MuJoCo's mjvScene

namespace fictel::sim {

class ArmPlant;

class Environment {
 public:
  virtual ~Environment() = default;
  /// Sets this step's forces (ArmPlant::setExternalWrench, or qfrc_applied on the environment's
  /// own coordinates) from the plant's state: positions and velocities of the step's start, the
  /// kinematics already computed. Never allocates, never throws.
  virtual void apply(ArmPlant& plant) = 0;
  /// The force it applied to arm `arm`'s tool in this step [N], world frame (ground truth:
  /// ArmPlant::contactForce adds it).
  virtual Vec3 forceOnArm(int arm) const = 0;
  /// What it draws beyond the scene's bodies (e.g. marks it made), added to a rendered scene's
  /// geoms while room is left. Rendering only: off the control path.
  virtual void decorate(mjvScene_& /*scene*/) const {}
};

}  // namespace fictel::sim
