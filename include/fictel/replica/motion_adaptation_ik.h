// Inverse kinematics by the motion adaptation itself: the MA, with no arm attached, stepped from a
// start configuration towards a pose until its adapted state gets there. The answer keeps every
// limit the MA keeps and is a configuration the MA reaches from there — the start state of a
// scenario or a test whose tool must be at a given pose (two hands facing across an object).
#pragma once

#include <fictel/math/se3.h>
#include <fictel/math/status.h>
#include <fictel/replica/motion_adaptation_params.h>
#include <fictel/robot/arm_model.h>

namespace fictel::replica {

struct PoseSolveTolerance {
  double position = 1e-4;  ///< [m]
  double rotation = 1e-3;  ///< [rad]
  int max_ticks = 10000;   ///< MA ticks (of params.dt each) before giving up
};

/// Writes to `q` the adapted state once its control site is within `tol` of `target` (world).
/// Refuses, naming the distance left, when it is not reached in `tol.max_ticks`. Allocates (one
/// ArmData): configure-time only.
Status solvePoseByAdaptation(const MotionAdaptationParams& params, const robot::ArmModel& model,
                             const JointVec& q_start, const math::Pose& target, JointVec& q,
                             const PoseSolveTolerance& tol = {});

}  // namespace fictel::replica
