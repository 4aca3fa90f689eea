#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fictel/robot/model_error.h>
#include <fictel/robot/mujoco_arm_joints.h>
#include <fictel/robot/panda_limits.h>

namespace fictel::robot {

MjModelPtr loadMjModel(const std::string& mjcf_path) {
  char error[1000] = "";
  MjModelPtr model(mj_loadXML(mjcf_path.c_str(), nullptr, error, sizeof(error)));
  if (!model) {
    throw ModelError("cannot load MuJoCo model '" + mjcf_path + "': " + error);
  }
  return model;
}

MjModelPtr copyMjModel(const mjModel& model) {
  MjModelPtr copy(mj_copyModel(nullptr, &model));
  if (!copy) throw ModelError("cannot copy MuJoCo model");
  return copy;
}

MjDataPtr makeMjData(const mjModel& model) {
  MjDataPtr data(mj_makeData(&model));
  if (!data) throw ModelError("cannot allocate MuJoCo data");
  return data;
}

MujocoArmJoints MujocoArmJoints::resolve(const mjModel& model, std::string_view prefix) {
  MujocoArmJoints arm;
  for (int i = 0; i < kArmDof; ++i) {
    const std::string name = std::string(prefix) + "joint" + std::to_string(i + 1);
    const int jid = mj_name2id(&model, mjOBJ_JOINT, name.c_str());
    if (jid < 0) throw ModelError("MuJoCo model has no joint '" + name + "'");
    if (model.jnt_type[jid] != mjJNT_HINGE) {
      throw ModelError("joint '" + name + "' is not a hinge");
    }
    if (!model.jnt_limited[jid]) {
      throw ModelError("joint '" + name + "' has no range (limited=false)");
    }
    arm.joint_id[i] = jid;
    arm.qpos_adr[i] = model.jnt_qposadr[jid];
    arm.dof_adr[i] = model.jnt_dofadr[jid];

    arm.actuator_id[i] = -1;
    for (int a = 0; a < model.nu; ++a) {
      if (model.actuator_trntype[a] == mjTRN_JOINT && model.actuator_trnid[2 * a] == jid) {
        arm.actuator_id[i] = a;
        break;
      }
    }
    const int aid = arm.actuator_id[i];
    if (aid < 0) throw ModelError("joint '" + name + "' has no actuator");
    // A torque motor: force = gear[0] · ctrl, no activation dynamics, no bias.
    if (model.actuator_dyntype[aid] != mjDYN_NONE || model.actuator_gaintype[aid] != mjGAIN_FIXED ||
        model.actuator_biastype[aid] != mjBIAS_NONE ||
        model.actuator_gainprm[aid * mjNGAIN] != 1.0) {
      throw ModelError("actuator of joint '" + name + "' is not a <motor>");
    }
    if (!model.actuator_ctrllimited[aid]) {
      throw ModelError("motor of joint '" + name + "' has no ctrlrange");
    }
    arm.gear[i] = model.actuator_gear[aid * 6];
    if (arm.gear[i] == 0.0) throw ModelError("motor of joint '" + name + "' has gear 0");
  }
  return arm;
}

JointLimits readJointLimits(const mjModel& model, const MujocoArmJoints& joints) {
  JointLimits lim;
  for (int i = 0; i < kArmDof; ++i) {
    const int jid = joints.joint_id[i];
    lim.q_min[i] = model.jnt_range[2 * jid];
    lim.q_max[i] = model.jnt_range[2 * jid + 1];
    const int aid = joints.actuator_id[i];
    const double lo = std::abs(model.actuator_ctrlrange[2 * aid]);
    const double hi = std::abs(model.actuator_ctrlrange[2 * aid + 1]);
    lim.tau_max[i] = std::abs(joints.gear[i]) * std::min(lo, hi);
  }
  lim.qd_max = panda::kQdMax;
  lim.qdd_max = panda::kQddMax;
  lim.tau_rate_max = panda::kTauRateMax;
  return lim;
}

}  // namespace fictel::robot
