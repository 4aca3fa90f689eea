// MuJoCo plumbing shared by the model (robot/) and the plant (sim/): owning handles, loading, and
// the map from one arm's seven joints to their places in a possibly larger MuJoCo model.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>

#include <mujoco/mujoco.h>

#include <fictel/robot/arm_state.h>
#include <fictel/robot/model_error.h>

namespace fictel::robot {

struct MjModelDeleter {
  void operator()(mjModel* m) const noexcept { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const noexcept { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

/// Compiles an MJCF file. Throws robot::ModelError naming the file and MuJoCo's message.
MjModelPtr loadMjModel(const std::string& mjcf_path);
/// Deep copy of a compiled model.
MjModelPtr copyMjModel(const mjModel& model);
/// Fresh data for `model` (at qpos0). Throws robot::ModelError when MuJoCo cannot allocate it.
MjDataPtr makeMjData(const mjModel& model);

/// Where one arm lives in a MuJoCo model: joints `<prefix>joint1` … `<prefix>joint7` (hinges) and
/// the motor actuator that drives each of them.
struct MujocoArmJoints {
  std::array<int, kArmDof> joint_id{};
  std::array<int, kArmDof> qpos_adr{};  ///< index into qpos
  std::array<int, kArmDof> dof_adr{};   ///< index into qvel, qfrc_*, rows/columns of M
  std::array<int, kArmDof> actuator_id{};
  std::array<double, kArmDof> gear{};  ///< joint torque = gear · ctrl

  /// Resolves the arm's joints and motors by name. Throws robot::ModelError naming what is
  /// missing or malformed (not a hinge, not limited, no motor, motor without a ctrlrange).
  static MujocoArmJoints resolve(const mjModel& model, std::string_view prefix);
};

/// Joint limits of a resolved arm: positions from jnt_range, torques from the motors'
/// ctrlrange × |gear| (the smaller side when asymmetric), velocity, acceleration and torque-rate
/// limits from the Panda datasheet (panda_limits.h), which MJCF has no field for.
JointLimits readJointLimits(const mjModel& model, const MujocoArmJoints& joints);

}  // namespace fictel::robot
