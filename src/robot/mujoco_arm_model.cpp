#include <cstring>
#include <limits>
#include <memory>

#include <fictel/robot/mujoco_arm_model.h>

#include "mujoco_arm_workspace.h"

namespace fictel::robot {

namespace {
// True when `body` is `root` or one of its descendants.
bool inSubtree(const mjModel& m, int body, int root) {
  while (body != root && body > 0) body = m.body_parentid[body];
  return body == root;
}

MujocoArmModel::JointRelation jointRelation(const mjModel& m, const MujocoArmJoints& joints) {
  MujocoArmModel::JointRelation relation{};
  for (int k = 0; k < kArmDof; ++k) {
    const int jk = joints.joint_id[k], bk = m.jnt_bodyid[jk];
    for (int j = 0; j < kArmDof; ++j) {
      const int jj = joints.joint_id[j], bj = m.jnt_bodyid[jj];
      std::uint8_t rel = 0;
      if (bj == bk) {
        rel = jj <= jk ? 1 : 2;  // joints of one body act in order: the first is inboard
      } else if (inSubtree(m, bk, bj)) {
        rel = 1;
      } else if (inSubtree(m, bj, bk)) {
        rel = 2;
      }
      relation[k][j] = rel;
    }
  }
  return relation;
}
}  // namespace

MujocoArmModel::MujocoArmModel(const std::string& mjcf_path, std::string_view joint_prefix)
    : MujocoArmModel(loadMjModel(mjcf_path), joint_prefix) {}

MujocoArmModel::MujocoArmModel(const mjModel& model, std::string_view joint_prefix)
    : MujocoArmModel(copyMjModel(model), joint_prefix) {}

MujocoArmModel::MujocoArmModel(MjModelPtr model, std::string_view joint_prefix)
    : model_(std::move(model)),
      prefix_(joint_prefix),
      joints_(MujocoArmJoints::resolve(*model_, joint_prefix)),
      limits_(readJointLimits(*model_, joints_)),
      relation_(jointRelation(*model_, joints_)) {}

ArmData MujocoArmModel::makeData() const {
  // Coordinates that are not the arm's stay at qpos0 / rest forever (mj_makeData set them).
  ArmData data(this, std::make_unique<MujocoArmWorkspace>(*model_, joints_, relation_));
  compute(JointVec::Zero(), JointVec::Zero(), data);
  return data;
}

void MujocoArmModel::compute(const JointVec& q, const JointVec& qd, ArmData& data) const noexcept {
  ArmData::Terms& terms = data.terms();
  if (data.owner() != this) {  // another model's workspace: not ours to cast, let alone fill
    const double nan = std::numeric_limits<double>::quiet_NaN();
    terms.q.setConstant(nan);
    terms.qd.setConstant(nan);
    terms.mass.setConstant(nan);
    terms.bias.setConstant(nan);
    terms.gravity.setConstant(nan);
    return;
  }
  static_cast<MujocoArmWorkspace&>(data.workspace()).compute(q, qd, terms);
}

int MujocoArmModel::siteId(std::string_view name) const {
  char buf[256];
  if (prefix_.size() + name.size() >= sizeof(buf)) return -1;
  if (!prefix_.empty()) {
    std::memcpy(buf, prefix_.data(), prefix_.size());
    std::memcpy(buf + prefix_.size(), name.data(), name.size());
    buf[prefix_.size() + name.size()] = '\0';
    if (const int id = mj_name2id(model_.get(), mjOBJ_SITE, buf); id >= 0) return id;
  }
  std::memcpy(buf, name.data(), name.size());
  buf[name.size()] = '\0';
  return mj_name2id(model_.get(), mjOBJ_SITE, buf);
}

}  // namespace fictel::robot
