// The MuJoCo backend's per-ArmData workspace: one mjData on the model's mjModel and the scratch of
// the queries. Private to robot_mujoco (src/robot/).
#pragma once

#include <array>
#include <vector>

#include <fictel/robot/mujoco_arm_model.h>

namespace fictel::robot {

class MujocoArmWorkspace final : public ArmWorkspace {
 public:
  /// `model`, `joints` and `relation` belong to the MujocoArmModel, which outlives this.
  MujocoArmWorkspace(const mjModel& model, const MujocoArmJoints& joints,
                     const MujocoArmModel::JointRelation& relation);

  math::Pose sitePose(int site) const noexcept override;
  void siteJacobian(int site, Jacobian& jac) const noexcept override;
  void gravityJacobian(JointMat& dg_dq) const noexcept override;

  /// Evaluates at (q, qd) and writes the arm's rows into `terms`.
  void compute(const JointVec& q, const JointVec& qd, ArmData::Terms& terms) noexcept;

 private:
  const mjModel& m_;
  const MujocoArmJoints& joints_;
  const MujocoArmModel::JointRelation& relation_;
  MjDataPtr d_;
  std::vector<mjtNum> full_mass_;     // nv × nv, row-major
  mutable std::vector<mjtNum> jacp_;  // 3 × nv, row-major
  mutable std::vector<mjtNum> jacr_;  // 3 × nv, row-major

  // The last queried sites' pose and Jacobian at the present evaluation (compute() clears them):
  // a cycle asks for the same control and flange sites from several terms (the IC, the two-arm
  // relative controller, the load and static-torque terms), and each answer is a copy after the
  // first.
  struct SiteCache {
    int site = -1;
    bool has_pose = false, has_jacobian = false;
    math::Pose pose;
    Jacobian jacobian;
  };
  SiteCache& cacheFor(int site) const noexcept;
  mutable std::array<SiteCache, 2> cache_{};
  mutable int cache_next_ = 0;
};

}  // namespace fictel::robot
