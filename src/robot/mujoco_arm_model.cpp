#include <algorithm>
#include <cstring>

#include <fictel/robot/mujoco_arm_model.h>

namespace fictel::robot {

namespace {
// True when `body` is `root` or one of its descendants.
bool inSubtree(const mjModel& m, int body, int root) {
  while (body != root && body > 0) body = m.body_parentid[body];
  return body == root;
}
}  // namespace

MujocoArmModel::MujocoArmModel(const std::string& mjcf_path, std::string_view joint_prefix)
    : MujocoArmModel(loadMjModel(mjcf_path), joint_prefix) {}

MujocoArmModel::MujocoArmModel(const mjModel& model, std::string_view joint_prefix)
    : MujocoArmModel(copyMjModel(model), joint_prefix) {}

MujocoArmModel::MujocoArmModel(MjModelPtr model, std::string_view joint_prefix)
    : model_(std::move(model)),
      data_(makeMjData(*model_)),
      joints_(MujocoArmJoints::resolve(*model_, joint_prefix)),
      limits_(readJointLimits(*model_, joints_)) {
  const auto nv = static_cast<std::size_t>(model_->nv);
  full_mass_.assign(nv * nv, 0.0);
  jacp_.assign(3 * nv, 0.0);
  jacr_.assign(3 * nv, 0.0);
  for (int k = 0; k < kArmDof; ++k) {
    const int jk = joints_.joint_id[k], bk = model_->jnt_bodyid[jk];
    for (int j = 0; j < kArmDof; ++j) {
      const int jj = joints_.joint_id[j], bj = model_->jnt_bodyid[jj];
      std::uint8_t rel = 0;
      if (bj == bk) {
        rel = jj <= jk ? 1 : 2;  // joints of one body act in order: the first is inboard
      } else if (inSubtree(*model_, bk, bj)) {
        rel = 1;
      } else if (inSubtree(*model_, bj, bk)) {
        rel = 2;
      }
      relation_[k][j] = rel;
    }
  }
  // Coordinates that are not the arm's stay at qpos0 / rest forever (mj_makeData set them).
  update(JointVec::Zero(), JointVec::Zero());
}

void MujocoArmModel::update(const JointVec& q, const JointVec& qd) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  for (int i = 0; i < kArmDof; ++i) {
    d->qpos[joints_.qpos_adr[i]] = q[i];
    d->qvel[joints_.dof_adr[i]] = 0.0;
  }
  // Position-dependent stages: frames, COM inertias and motion axes, then M (with armature).
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);
  mj_fullM(m, full_mass_.data(), d->qM);

  // Gravity is RNE at zero velocity and acceleration; mj_comVel makes the velocity terms vanish.
  mj_comVel(m, d);
  mj_rne(m, d, 0, d->qfrc_bias);
  for (int i = 0; i < kArmDof; ++i) gravity_[i] = d->qfrc_bias[joints_.dof_adr[i]];

  for (int i = 0; i < kArmDof; ++i) d->qvel[joints_.dof_adr[i]] = qd[i];
  mj_comVel(m, d);
  mj_rne(m, d, 0, d->qfrc_bias);

  const int nv = m->nv;
  for (int i = 0; i < kArmDof; ++i) {
    const int r = joints_.dof_adr[i];
    bias_[i] = d->qfrc_bias[r];
    for (int j = 0; j < kArmDof; ++j) mass_(i, j) = full_mass_[r * nv + joints_.dof_adr[j]];
  }
}

int MujocoArmModel::siteId(std::string_view name) const {
  char buf[256];
  if (name.size() >= sizeof(buf)) return -1;
  std::memcpy(buf, name.data(), name.size());
  buf[name.size()] = '\0';
  return mj_name2id(model_.get(), mjOBJ_SITE, buf);
}

math::Pose MujocoArmModel::sitePose(int site) const {
  if (site < 0 || site >= model_->nsite) return math::Pose::identity();
  const mjData* d = data_.get();
  math::Pose pose;
  pose.p = Eigen::Map<const Vec3>(d->site_xpos + 3 * site);
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->site_xmat + 9 * site);
  pose.q = Quat(Mat3(R)).normalized();
  return pose;
}

void MujocoArmModel::siteJacobian(int site, Jacobian& jac) const {
  if (site < 0 || site >= model_->nsite) {
    jac.setZero();
    return;
  }
  mj_jacSite(model_.get(), data_.get(), jacp_.data(), jacr_.data(), site);
  const int nv = model_->nv;
  for (int j = 0; j < kArmDof; ++j) {
    const int c = joints_.dof_adr[j];
    for (int r = 0; r < 3; ++r) {
      jac(r, j) = jacp_[r * nv + c];
      jac(3 + r, j) = jacr_[r * nv + c];
    }
  }
}

void MujocoArmModel::gravityJacobian(JointMat& dg_dq) const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  dg_dq.setZero();
  if (m->opt.disableflags & mjDSBL_GRAVITY) return;
  const Vec3 gravity(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
  // Per arm joint: axis z, moment arm r = c − p of its subtree COM, holding force f = −M·g⃗.
  std::array<Vec3, kArmDof> z, r, f;
  for (int k = 0; k < kArmDof; ++k) {
    const int jid = joints_.joint_id[k];
    const int body = m->jnt_bodyid[jid];
    z[k] = Eigen::Map<const Vec3>(d->xaxis + 3 * jid);
    r[k] = Eigen::Map<const Vec3>(d->subtree_com + 3 * body) -
           Eigen::Map<const Vec3>(d->xanchor + 3 * jid);
    f[k] = -m->body_subtreemass[body] * gravity;
  }
  for (int k = 0; k < kArmDof; ++k) {
    for (int j = 0; j < kArmDof; ++j) {
      switch (relation_[k][j]) {
        case 1:  // z_k and the whole subtree of k turn about z_j; only f_k stays put
          dg_dq(k, j) = -z[k].dot(r[k].cross(z[j].cross(f[k])));
          break;
        case 2:  // only the subtree of j moves: M_k·c_k changes by M_j·(z_j × r_j)
          dg_dq(k, j) = z[k].dot(z[j].cross(r[j]).cross(f[j]));
          break;
        default:
          break;
      }
    }
  }
}

}  // namespace fictel::robot
