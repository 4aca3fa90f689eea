// A controller's model of one arm of a multi-arm scene. A model of the whole scene would evaluate
// every arm and object each time one arm's kinematics is needed (twice the cost with two arms);
// a real backend's model (libfranka's) knows its own arm only. So each arm gets the one-arm
// model (models/panda.xml, same tool) moved onto that arm's base in the scene, after checking that
// the scene's arm is that same arm: body for body the same masses, inertias and frames.
#pragma once

#include <string>
#include <string_view>

#include <fictel/robot/mujoco_arm_joints.h>

namespace fictel::robot {

/// The one-arm model at `one_arm_mjcf` with its base body placed where the base of the arm
/// `prefix` is in `scene`. Throws robot::ModelError naming the first difference (a body, its
/// field) when the scene's arm (with its tool) is not the one-arm model's, or when either base
/// is not a child of the world.
MjModelPtr armModelAsMounted(const std::string& one_arm_mjcf, const mjModel& scene,
                             std::string_view prefix);

}  // namespace fictel::robot
