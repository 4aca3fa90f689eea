#include "mujoco_arm_workspace.h"

namespace fictel::robot {

MujocoArmWorkspace::MujocoArmWorkspace(const mjModel& model, const MujocoArmJoints& joints,
                                       const MujocoArmModel::JointRelation& relation)
    : m_(model), joints_(joints), relation_(relation), d_(makeMjData(model)) {
  const auto nv = static_cast<std::size_t>(m_.nv);
  full_mass_.assign(nv * nv, 0.0);
  jacp_.assign(3 * nv, 0.0);
  jacr_.assign(3 * nv, 0.0);
}

void MujocoArmWorkspace::compute(const JointVec& q, const JointVec& qd,
                                 ArmData::Terms& terms) noexcept {
  const mjModel* m = &m_;
  mjData* d = d_.get();
  for (SiteCache& c : cache_) c.site = -1;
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
  for (int i = 0; i < kArmDof; ++i) terms.gravity[i] = d->qfrc_bias[joints_.dof_adr[i]];

  for (int i = 0; i < kArmDof; ++i) d->qvel[joints_.dof_adr[i]] = qd[i];
  mj_comVel(m, d);
  mj_rne(m, d, 0, d->qfrc_bias);

  const int nv = m->nv;
  for (int i = 0; i < kArmDof; ++i) {
    const int r = joints_.dof_adr[i];
    terms.bias[i] = d->qfrc_bias[r];
    for (int j = 0; j < kArmDof; ++j) terms.mass(i, j) = full_mass_[r * nv + joints_.dof_adr[j]];
  }
  terms.q = q;
  terms.qd = qd;
}

MujocoArmWorkspace::SiteCache& MujocoArmWorkspace::cacheFor(int site) const noexcept {
  for (SiteCache& c : cache_) {
    if (c.site == site) return c;
  }
  SiteCache& c = cache_[static_cast<std::size_t>(cache_next_)];
  cache_next_ = (cache_next_ + 1) % static_cast<int>(cache_.size());
  c.site = site;
  c.has_pose = c.has_jacobian = false;
  return c;
}

math::Pose MujocoArmWorkspace::sitePose(int site) const noexcept {
  if (site < 0 || site >= m_.nsite) return math::Pose::identity();
  SiteCache& c = cacheFor(site);
  if (!c.has_pose) {
    const mjData* d = d_.get();
    c.pose.p = Eigen::Map<const Vec3>(d->site_xpos + 3 * site);
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->site_xmat + 9 * site);
    c.pose.q = Quat(Mat3(R)).normalized();
    c.has_pose = true;
  }
  return c.pose;
}

void MujocoArmWorkspace::siteJacobian(int site, Jacobian& jac) const noexcept {
  if (site < 0 || site >= m_.nsite) {
    jac.setZero();
    return;
  }
  SiteCache& c = cacheFor(site);
  if (!c.has_jacobian) {
    mj_jacSite(&m_, d_.get(), jacp_.data(), jacr_.data(), site);
    const int nv = m_.nv;
    for (int j = 0; j < kArmDof; ++j) {
      const int col = joints_.dof_adr[j];
      for (int r = 0; r < 3; ++r) {
        c.jacobian(r, j) = jacp_[r * nv + col];
        c.jacobian(3 + r, j) = jacr_[r * nv + col];
      }
    }
    c.has_jacobian = true;
  }
  jac = c.jacobian;
}

void MujocoArmWorkspace::gravityJacobian(JointMat& dg_dq) const noexcept {
  const mjModel* m = &m_;
  const mjData* d = d_.get();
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
