// Inverse kinematics by the motion adaptation itself: the MA, with no arm attached, stepped from a
// start configuration towards a pose until its adapted state gets there. The answer keeps every
// limit the MA keeps and is a configuration the MA reaches from there — the start state of a
// scenario or a test whose tool must be at a given pose (two hands facing across an object).
#pragma once

#include <array>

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

/// Two arms whose control sites face each other across `center` (world) along y, `half_width`
/// out on either side: arm 0 (left) at +y approaching along −y, arm 1 (right) at −y along +y,
/// each site's orientation that of `q_start`'s turned a quarter turn about x. Solved for each arm
/// from `q_start` by solvePoseByAdaptation; the message says which arm was not reached.
Status solveFacingHands(const MotionAdaptationParams& params,
                        const std::array<const robot::ArmModel*, 2>& models,
                        const JointVec& q_start, const Vec3& center, double half_width,
                        std::array<JointVec, 2>& q, const PoseSolveTolerance& tol = {});

/// Each arm's control site at its own target (world), solved for each arm from `q_start` by
/// solvePoseByAdaptation; the message says which arm was not reached.
Status solveArmPoses(const MotionAdaptationParams& params,
                     const std::array<const robot::ArmModel*, 2>& models, const JointVec& q_start,
                     const std::array<math::Pose, 2>& targets, std::array<JointVec, 2>& q,
                     const PoseSolveTolerance& tol = {});

/// The orientation of the control site at `q_start` (e.g. the Panda's home: the tool pointing
/// down) turned by `yaw` [rad] about the world's z axis.
Quat siteOrientationTurned(const MotionAdaptationParams& params, const robot::ArmModel& model,
                           const JointVec& q_start, double yaw);

}  // namespace fictel::replica
