// Dynamics of MujocoArmModel cross-checked against independent computations: MuJoCo's inverse
// dynamics on separate data, and link-by-link mechanics from the published Gaz et al. tables.
#include <cstdio>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <fictel/math/se3.h>
#include <fictel/robot/mujoco_arm_model.h>

#include "panda_dh.h"

namespace fictel::robot {
namespace {

using testing::dhFrame;
using testing::pandaModelPath;
using testing::randomConfiguration;
using testing::randomVelocity;

constexpr double kG = 9.81;  // [m/s²], the model's gravity

// Gaz et al. (RA-L 2019), REFERENCE.md §5: mass, COM in the link frame, inertia about the COM.
struct LinkInertia {
  double m;
  Vec3 c;
  double ixx, iyy, izz, ixy, ixz, iyz;
  Mat3 inertia() const {
    Mat3 i;
    i << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
    return i;
  }
};
const std::array<LinkInertia, 7> kGaz{{
    {4.970684,
     {3.875e-3, 2.081e-3, -0.04762},
     0.70337,
     0.70661,
     9.117e-3,
     -1.39e-4,
     6.772e-3,
     1.9169e-2},
    {0.646926,
     {-3.141e-3, -2.872e-2, 3.495e-3},
     7.962e-3,
     2.811e-2,
     2.5995e-2,
     -3.925e-3,
     1.0254e-2,
     7.04e-4},
    {3.228604,
     {2.7518e-2, 3.9252e-2, -6.6502e-2},
     3.7242e-2,
     3.6155e-2,
     1.083e-2,
     -4.761e-3,
     -1.1396e-2,
     -1.2805e-2},
    {3.587895,
     {-5.317e-2, 1.04419e-1, 2.7454e-2},
     2.5853e-2,
     1.9552e-2,
     2.8323e-2,
     7.796e-3,
     -1.332e-3,
     8.641e-3},
    {1.225946,
     {-1.1953e-2, 4.1065e-2, -3.8437e-2},
     3.5549e-2,
     2.9474e-2,
     8.627e-3,
     -2.117e-3,
     -4.037e-3,
     2.29e-4},
    {1.666555,
     {6.0149e-2, -1.4117e-2, -1.0517e-2},
     1.964e-3,
     4.354e-3,
     5.433e-3,
     1.09e-4,
     -1.158e-3,
     3.41e-4},
    {0.735522,
     {1.0517e-2, -4.252e-3, 6.1597e-2},
     1.2516e-2,
     1.0027e-2,
     4.815e-3,
     -4.28e-4,
     -1.196e-3,
     -7.41e-4},
}};
// Franka hand (franka_ros): 0.73 kg, COM 0.03 m along the flange z, mounted at Rot_z(−π/4).
const LinkInertia kHand{0.73, {0.0, 0.0, 0.03}, 0.001, 0.0025, 0.0017, 0.0, 0.0, 0.0};

// World frames of the 7 links and of the hand, from the DH table alone.
std::array<Eigen::Isometry3d, 8> bodyFrames(const JointVec& q) {
  std::array<Eigen::Isometry3d, 8> t;
  for (int i = 0; i < kArmDof; ++i) t[i] = dhFrame(q, i + 1);
  t[7] = dhFrame(q, 8) * Eigen::AngleAxisd(-M_PI / 4, Vec3::UnitZ());
  return t;
}
const LinkInertia& bodyInertia(int b) {
  return b < kArmDof ? kGaz[b] : kHand;
}

double potentialEnergyFromTables(const JointVec& q) {
  const auto frames = bodyFrames(q);
  double v = 0.0;
  for (int b = 0; b < 8; ++b) v += bodyInertia(b).m * kG * (frames[b] * bodyInertia(b).c).z();
  return v;
}

// Link kinetic energy ½ Σ (m |v_c|² + ωᵀ I ω), velocities by central differences of the DH frames.
double linkKineticEnergyFromTables(const JointVec& q, const JointVec& qd) {
  const double h = 1e-5;
  const auto fp = bodyFrames(q + h * qd);
  const auto fm = bodyFrames(q - h * qd);
  const auto f0 = bodyFrames(q);
  double t = 0.0;
  for (int b = 0; b < 8; ++b) {
    const LinkInertia& li = bodyInertia(b);
    const Vec3 v = (fp[b] * li.c - fm[b] * li.c) / (2 * h);
    const Vec3 w =
        math::quatLog(Quat(fp[b].rotation()) * Quat(fm[b].rotation()).conjugate()) / (2 * h);
    const Mat3 iw = f0[b].rotation() * li.inertia() * f0[b].rotation().transpose();
    t += 0.5 * (li.m * v.squaredNorm() + w.dot(iw * w));
  }
  return t;
}

JointVec armature(const MujocoArmModel& model) {
  JointVec a;
  for (int i = 0; i < kArmDof; ++i) a[i] = model.model().dof_armature[model.joints().dof_adr[i]];
  return a;
}

TEST(MujocoDynamics, TotalMassIsGazLinksPlusHand) {
  MujocoArmModel model(pandaModelPath());
  double expected = kHand.m;
  for (const auto& l : kGaz) expected += l.m;
  const int link1 = mj_name2id(&model.model(), mjOBJ_BODY, "link1");
  ASSERT_GE(link1, 0);
  EXPECT_NEAR(model.model().body_subtreemass[link1], expected, 1e-12);
  EXPECT_NEAR(expected, 16.792132, 1e-9);
}

TEST(MujocoDynamics, MassMatrixIsSymmetricPositiveDefinite) {
  MujocoArmModel model(pandaModelPath());
  ArmData data = model.makeData();
  const JointVec arm = armature(model);
  std::mt19937 rng(21);
  double min_eig = 1e9;
  for (int n = 0; n < 200; ++n) {
    model.compute(randomConfiguration(rng, 0.0), JointVec::Zero(), data);
    const JointMat& m = data.massMatrix();
    EXPECT_LE((m - m.transpose()).cwiseAbs().maxCoeff(), 1e-15);
    // Even without the rotor inertia, the link inertia alone must be positive definite.
    const JointMat links = m - JointMat(arm.asDiagonal());
    const Eigen::SelfAdjointEigenSolver<JointMat> eig(links);
    min_eig = std::min(min_eig, eig.eigenvalues().minCoeff());
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
    EXPECT_EQ(Eigen::LLT<JointMat>(m).info(), Eigen::Success);
  }
  std::printf("[measured] smallest eigenvalue of M − armature over 200 q: %.4g kg m^2\n", min_eig);
}

TEST(MujocoDynamics, KineticEnergyMatchesGazTablesLinkByLink) {
  // ½ q̇ᵀ M q̇ = link kinetic energy (from the DH table and Gaz inertias) + rotor energy. Catches a
  // wrong inertia order in fullinertia, a wrong COM or a frame that is not the DH frame.
  MujocoArmModel model(pandaModelPath());
  ArmData data = model.makeData();
  const JointVec arm = armature(model);
  std::mt19937 rng(22);
  double max_rel = 0.0;
  for (int n = 0; n < 100; ++n) {
    const JointVec q = randomConfiguration(rng);
    const JointVec qd = randomVelocity(rng);
    model.compute(q, qd, data);
    const double from_m = 0.5 * qd.dot(data.massMatrix() * qd);
    const double expected =
        linkKineticEnergyFromTables(q, qd) + 0.5 * qd.dot(arm.asDiagonal() * qd);
    max_rel = std::max(max_rel, std::abs(from_m - expected) / expected);
  }
  std::printf("[measured] 1/2 qd'M qd vs Gaz-table link energy: max relative error %.3g\n",
              max_rel);
  // MuJoCo 2.2.2 compiles fullinertia into principal axes with an iterative eigensolver that
  // keeps ~5e-7 kg·m² (link 1's Iyz: 0.019169457 for 0.019169); a transcription error (wrong
  // order, sign or frame) shows up at the 1e-2 level.
  EXPECT_LE(max_rel, 1e-6);
}

TEST(MujocoDynamics, MassMatrixColumnsEqualRneWithUnitAcceleration) {
  // Pinocchio-style cross-check: CRBA (mj_crb) against RNEA with q̈ = e_i, minus the bias.
  // mj_rne covers the links only; the rotor inertia adds armature_i to the diagonal.
  MujocoArmModel model(pandaModelPath());
  ArmData data = model.makeData();
  const JointVec arm = armature(model);
  const mjModel& m = model.model();
  MjDataPtr d = makeMjData(m);
  std::mt19937 rng(23);
  std::vector<mjtNum> zero_acc(m.nv), unit_acc(m.nv);
  double max_err = 0.0;
  for (int n = 0; n < 100; ++n) {
    const JointVec q = randomConfiguration(rng);
    const JointVec qd = randomVelocity(rng);
    model.compute(q, qd, data);
    for (int i = 0; i < kArmDof; ++i) {
      d->qpos[model.joints().qpos_adr[i]] = q[i];
      d->qvel[model.joints().dof_adr[i]] = qd[i];
    }
    mj_kinematics(&m, d.get());
    mj_comPos(&m, d.get());
    mj_comVel(&m, d.get());
    mju_zero(d->qacc, m.nv);
    mj_rne(&m, d.get(), 1, zero_acc.data());
    for (int j = 0; j < kArmDof; ++j) {
      mju_zero(d->qacc, m.nv);
      d->qacc[model.joints().dof_adr[j]] = 1.0;
      mj_rne(&m, d.get(), 1, unit_acc.data());
      for (int i = 0; i < kArmDof; ++i) {
        const int r = model.joints().dof_adr[i];
        const double col = unit_acc[r] - zero_acc[r] + (i == j ? arm[i] : 0.0);
        max_err = std::max(max_err, std::abs(col - data.massMatrix()(i, j)));
      }
    }
  }
  std::printf("[measured] M e_i vs RNE(e_i) - RNE(0) + armature: max error %.3g\n", max_err);
  EXPECT_LE(max_err, 1e-12);
}

TEST(MujocoDynamics, BiasEqualsInverseDynamicsAtZeroAcceleration) {
  MujocoArmModel model(pandaModelPath());
  ArmData data = model.makeData();
  // mj_inverse also reports contact and limit forces; this check is about the rigid body only.
  MjModelPtr m = copyMjModel(model.model());
  m->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_LIMIT;
  MjDataPtr d = makeMjData(*m);
  std::mt19937 rng(24);
  double max_err = 0.0;
  for (int n = 0; n < 100; ++n) {
    const JointVec q = randomConfiguration(rng);
    const JointVec qd = randomVelocity(rng);
    model.compute(q, qd, data);
    for (int i = 0; i < kArmDof; ++i) {
      d->qpos[model.joints().qpos_adr[i]] = q[i];
      d->qvel[model.joints().dof_adr[i]] = qd[i];
    }
    mju_zero(d->qacc, m->nv);
    mj_inverse(m.get(), d.get());
    for (int i = 0; i < kArmDof; ++i) {
      max_err =
          std::max(max_err, std::abs(d->qfrc_inverse[model.joints().dof_adr[i]] - data.bias()[i]));
    }
  }
  std::printf("[measured] bias vs mj_inverse(qacc = 0): max error %.3g Nm\n", max_err);
  EXPECT_LE(max_err, 1e-10);
}

TEST(MujocoDynamics, GravityIsBiasAtRestAndVelocityTermIsQuadratic) {
  MujocoArmModel model(pandaModelPath());
  ArmData data = model.makeData();
  std::mt19937 rng(25);
  for (int n = 0; n < 100; ++n) {
    const JointVec q = randomConfiguration(rng);
    const JointVec qd = randomVelocity(rng, 0.5);
    model.compute(q, JointVec::Zero(), data);
    const JointVec bias_at_rest = data.bias();
    model.compute(q, qd, data);
    const JointVec g = data.gravity();
    const JointVec c1 = data.bias() - g;
    EXPECT_LE((g - bias_at_rest).cwiseAbs().maxCoeff(), 1e-12);
    model.compute(q, 2.0 * qd, data);
    EXPECT_LE((data.gravity() - g).cwiseAbs().maxCoeff(), 1e-12);
    // C(q, q̇)q̇ is homogeneous of degree two in q̇.
    EXPECT_LE((data.bias() - g - 4.0 * c1).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + c1.norm()));
  }
}

TEST(MujocoDynamics, GravityIsTheGradientOfPotentialEnergy) {
  // V(q) = Σ m_b g z_com_b from the DH table and Gaz COMs; g(q) = ∂V/∂q by central differences.
  MujocoArmModel model(pandaModelPath());
  ArmData data = model.makeData();
  std::mt19937 rng(26);
  const double h = 1e-6;
  double max_err = 0.0;
  for (int n = 0; n < 100; ++n) {
    const JointVec q = randomConfiguration(rng);
    model.compute(q, JointVec::Zero(), data);
    for (int j = 0; j < kArmDof; ++j) {
      JointVec qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      const double dv = (potentialEnergyFromTables(qp) - potentialEnergyFromTables(qm)) / (2 * h);
      max_err = std::max(max_err, std::abs(dv - data.gravity()[j]));
    }
  }
  std::printf("[measured] gravity vs dV/dq (Gaz tables, FD): max error %.3g Nm\n", max_err);
  EXPECT_LE(max_err, 1e-6);
}

TEST(MujocoDynamics, GravityEqualsStaticMomentsOfTheOutboardLinks) {
  // Newton–Euler at rest: g_j = −z_j · Σ_{b ≥ j} (c_b − o_j) × m_b g⃗, exact (no differencing).
  MujocoArmModel model(pandaModelPath());
  ArmData data = model.makeData();
  const Vec3 g_vec(0.0, 0.0, -kG);
  std::mt19937 rng(27);
  double max_err = 0.0;
  for (int n = 0; n < 100; ++n) {
    const JointVec q = randomConfiguration(rng);
    model.compute(q, JointVec::Zero(), data);
    const auto frames = bodyFrames(q);
    for (int j = 0; j < kArmDof; ++j) {
      const Vec3 o = frames[j].translation();
      const Vec3 z = frames[j].rotation().col(2);
      Vec3 moment = Vec3::Zero();
      for (int b = j; b < 8; ++b) {
        const Vec3 c = frames[b] * bodyInertia(b).c;
        moment += (c - o).cross(bodyInertia(b).m * g_vec);
      }
      max_err = std::max(max_err, std::abs(-z.dot(moment) - data.gravity()[j]));
    }
  }
  std::printf("[measured] gravity vs static moments (Gaz tables): max error %.3g Nm\n", max_err);
  EXPECT_LE(max_err, 1e-10);
}

}  // namespace
}  // namespace fictel::robot
