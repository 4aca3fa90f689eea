#include <cmath>
#include <string>

#include <fictel/robot/mujoco_arm_mount.h>

namespace fictel::robot {
namespace {

// The base body of the arm (the root of joint 1's tree), which must hang from the world.
int armBase(const mjModel& m, const MujocoArmJoints& joints, const std::string& who) {
  const int base = m.body_rootid[m.jnt_bodyid[joints.joint_id[0]]];
  if (m.body_parentid[base] != 0) throw ModelError(who + ": the arm's base is not a world body");
  return base;
}

bool near(const mjtNum* a, const mjtNum* b, int n) {
  for (int i = 0; i < n; ++i) {
    if (!(std::abs(a[i] - b[i]) <= 1e-12 * (1.0 + std::abs(a[i])))) return false;
  }
  return true;
}

}  // namespace

MjModelPtr armModelAsMounted(const std::string& one_arm_mjcf, const mjModel& scene,
                             std::string_view prefix) {
  MjModelPtr arm = loadMjModel(one_arm_mjcf);
  const std::string who = "arm '" + std::string(prefix) + "' of the scene";
  const MujocoArmJoints scene_joints = MujocoArmJoints::resolve(scene, prefix);
  const MujocoArmJoints arm_joints = MujocoArmJoints::resolve(*arm, "");
  const int s0 = armBase(scene, scene_joints, who);
  const int a0 = armBase(*arm, arm_joints, one_arm_mjcf);
  // Bodies are numbered depth first: a subtree is the run of bodies with its root id.
  int count = 0;
  for (int b = a0; b < arm->nbody && arm->body_rootid[b] == a0; ++b, ++count) {
    const int s = s0 + count;
    const char* name = mj_id2name(arm.get(), mjOBJ_BODY, b);
    const std::string body = who + ", body '" + std::string(prefix) + (name ? name : "?") + "'";
    if (s >= scene.nbody || scene.body_rootid[s] != s0) {
      throw ModelError(body + ": the scene's arm has fewer bodies than " + one_arm_mjcf);
    }
    if (!near(arm->body_mass + b, scene.body_mass + s, 1) ||
        !near(arm->body_inertia + 3 * b, scene.body_inertia + 3 * s, 3) ||
        !near(arm->body_ipos + 3 * b, scene.body_ipos + 3 * s, 3) ||
        !near(arm->body_iquat + 4 * b, scene.body_iquat + 4 * s, 4)) {
      throw ModelError(body + ": its mass or inertia differs from " + one_arm_mjcf);
    }
    if (b != a0 && (!near(arm->body_pos + 3 * b, scene.body_pos + 3 * s, 3) ||
                    !near(arm->body_quat + 4 * b, scene.body_quat + 4 * s, 4))) {
      throw ModelError(body + ": its frame differs from " + one_arm_mjcf);
    }
  }
  if (s0 + count < scene.nbody && scene.body_rootid[s0 + count] == s0) {
    throw ModelError(who + ": the scene's arm has more bodies than " + one_arm_mjcf);
  }
  for (int i = 0; i < kArmDof; ++i) {
    if (!near(arm->dof_armature + arm_joints.dof_adr[i],
              scene.dof_armature + scene_joints.dof_adr[i], 1)) {
      throw ModelError(who + ": joint " + std::to_string(i + 1) + "'s armature differs from " +
                       one_arm_mjcf);
    }
  }
  if (!near(arm->opt.gravity, scene.opt.gravity, 3)) {
    throw ModelError(who + ": the scene's gravity differs from " + one_arm_mjcf + "'s");
  }
  for (int k = 0; k < 3; ++k) arm->body_pos[3 * a0 + k] = scene.body_pos[3 * s0 + k];
  for (int k = 0; k < 4; ++k) arm->body_quat[4 * a0 + k] = scene.body_quat[4 * s0 + k];
  return arm;
}

}  // namespace fictel::robot
