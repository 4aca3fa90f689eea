// ArmModel backed by MuJoCo: kinematics and rigid-body dynamics of one Panda. The model owns a
// private mjModel (never the plant's); each ArmData it makes owns an mjData evaluated on it.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include <fictel/robot/arm_model.h>
#include <fictel/robot/model_error.h>
#include <fictel/robot/mujoco_arm_joints.h>

namespace fictel::robot {

/// The model may hold more than the arm (a second arm, free objects): the arm's joints are found by
/// name (`<prefix>joint1..7`) and every other coordinate stays at its qpos0 with zero velocity.
/// Quantities are for the arm's seven DoF only: M is the 7×7 block of the full mass matrix
/// (including the joints' armature), bias and gravity are the arm's rows of C(q,q̇)q̇ + g(q).
///
/// ∂g/∂q (ArmData::gravityJacobian) is analytic, from the subtree masses and COMs and the joint
/// anchors and axes: with f_k = −M_k·g⃗ the force that holds the subtree of joint k (mass M_k,
/// COM c_k) and r_k = c_k − p_k, g_k = z_k·(r_k × f_k), and turning joint j rotates everything
/// outboard of it about z_j:
///   j inboard of (or at) k:  ∂g_k/∂q_j = −z_k·(r_k × (z_j × f_k))
///   j outboard of k:         ∂g_k/∂q_j =  z_k·((z_j × r_j) × f_j)
class MujocoArmModel final : public ArmModel {
 public:
  /// How joint j moves joint k's subtree: 1 = j is inboard of (or at) k, 2 = j is outboard of k,
  /// 0 = different branches. Indexed [k][j].
  using JointRelation = std::array<std::array<std::uint8_t, kArmDof>, kArmDof>;

  /// Loads the MJCF at `mjcf_path`. Throws robot::ModelError when the file does not load or the
  /// arm's joints/motors are missing or malformed.
  explicit MujocoArmModel(const std::string& mjcf_path, std::string_view joint_prefix = {});
  /// Copies `model` (the caller keeps ownership of its own). Throws like the other constructor.
  explicit MujocoArmModel(const mjModel& model, std::string_view joint_prefix = {});
  MujocoArmModel(const MujocoArmModel&) = delete;
  MujocoArmModel& operator=(const MujocoArmModel&) = delete;
  ~MujocoArmModel() override = default;

  /// Throws robot::ModelError when MuJoCo cannot allocate the mjData.
  ArmData makeData() const override;
  void compute(const JointVec& q, const JointVec& qd, ArmData& data) const noexcept override;

  /// The arm's own site first (`<prefix>name`, e.g. "left_ee" for "ee"), else a site of that
  /// exact name: controllers name their frames as in the one-arm model, whichever arm they drive.
  int siteId(std::string_view name) const override;
  const JointLimits& limits() const override { return limits_; }

  /// The private model (for inspection: masses, names, …).
  const mjModel& model() const { return *model_; }
  const MujocoArmJoints& joints() const { return joints_; }

 private:
  MujocoArmModel(MjModelPtr model, std::string_view joint_prefix);

  MjModelPtr model_;
  std::string prefix_;
  MujocoArmJoints joints_;
  JointLimits limits_;
  JointRelation relation_{};
};

}  // namespace fictel::robot
