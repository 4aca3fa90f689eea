// Kinematics of MujocoArmModel against the closed-form DH product and against finite differences.
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include <fictel/math/se3.h>
#include <fictel/robot/mujoco_arm_model.h>

#include "panda_dh.h"

namespace fictel::robot {
namespace {

using testing::dhFrame;
using testing::pandaModelPath;
using testing::randomConfiguration;

double rotationAngle(const Mat3& a, const Mat3& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

TEST(MujocoKinematics, FlangeMatchesModifiedDhProduct) {
  MujocoArmModel model(pandaModelPath());
  ArmData data = model.makeData();
  const int flange = model.siteId("flange");
  ASSERT_GE(flange, 0);
  std::mt19937 rng(11);
  double max_p = 0.0, max_r = 0.0;
  for (int n = 0; n < 200; ++n) {
    const JointVec q = randomConfiguration(rng, 0.0);
    model.compute(q, JointVec::Zero(), data);
    const math::Pose pose = data.sitePose(flange);
    const Eigen::Isometry3d dh = dhFrame(q, 8);
    max_p = std::max(max_p, (pose.p - dh.translation()).norm());
    max_r = std::max(max_r, rotationAngle(pose.rotation(), dh.rotation()));
  }
  std::printf(
      "[measured] flange FK vs DH over 200 q: max position error %.3g m, rotation %.3g rad\n",
      max_p, max_r);
  EXPECT_LE(max_p, 1e-9);
  EXPECT_LE(max_r, 1e-9);
}

TEST(MujocoKinematics, ZeroConfigurationIsTheKnownUprightPose) {
  // At q = 0 the Panda stands upright: flange at (a7, 0, d1 + d3 + d5 − d_F), z pointing down.
  MujocoArmModel model(pandaModelPath());
  ArmData data = model.makeData();
  model.compute(JointVec::Zero(), JointVec::Zero(), data);
  const math::Pose flange = data.sitePose(model.siteId("flange"));
  EXPECT_NEAR((flange.p - Vec3(0.088, 0.0, 0.333 + 0.316 + 0.384 - 0.107)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((flange.rotation().col(2) - Vec3(0, 0, -1)).norm(), 0.0, 1e-12);
}

TEST(MujocoKinematics, ToolSitesSitAtTheFrankaHandOffsets) {
  // ee = flange · Rot_z(−π/4) · Trans_z(0.1034); ft_sensor = flange frame; tool_mount = flange
  // point in the hand's (−π/4) orientation.
  MujocoArmModel model(pandaModelPath());
  ArmData data = model.makeData();
  const int flange = model.siteId("flange"), ee = model.siteId("ee");
  const int ft = model.siteId("ft_sensor"), mount = model.siteId("tool_mount");
  ASSERT_TRUE(flange >= 0 && ee >= 0 && ft >= 0 && mount >= 0);
  std::mt19937 rng(12);
  for (int n = 0; n < 50; ++n) {
    model.compute(randomConfiguration(rng), JointVec::Zero(), data);
    const math::Pose f = data.sitePose(flange);
    const math::Pose hand{Vec3::Zero(), Quat(Eigen::AngleAxisd(-M_PI / 4, Vec3::UnitZ()))};
    const math::Pose tcp = f * hand * math::Pose{Vec3(0, 0, 0.1034), Quat::Identity()};
    const math::Pose e = data.sitePose(ee);
    EXPECT_NEAR((e.p - tcp.p).norm(), 0.0, 1e-12);
    EXPECT_NEAR(rotationAngle(e.rotation(), tcp.rotation()), 0.0, 1e-9);
    const math::Pose s = data.sitePose(ft);
    EXPECT_NEAR((s.p - f.p).norm(), 0.0, 1e-12);
    EXPECT_NEAR(rotationAngle(s.rotation(), f.rotation()), 0.0, 1e-9);
    const math::Pose m = data.sitePose(mount);
    EXPECT_NEAR((m.p - f.p).norm(), 0.0, 1e-12);
    EXPECT_NEAR(rotationAngle(m.rotation(), (f * hand).rotation()), 0.0, 1e-9);
  }
}

TEST(MujocoKinematics, SiteJacobianMatchesCentralDifferences) {
  MujocoArmModel model(pandaModelPath());
  ArmData data = model.makeData();
  std::mt19937 rng(13);
  const double h = 1e-6;
  double max_lin = 0.0, max_ang = 0.0;
  for (const char* name : {"flange", "ee"}) {
    const int site = model.siteId(name);
    ASSERT_GE(site, 0);
    for (int n = 0; n < 50; ++n) {
      const JointVec q = randomConfiguration(rng);
      model.compute(q, JointVec::Zero(), data);
      Jacobian jac;
      data.siteJacobian(site, jac);
      for (int j = 0; j < kArmDof; ++j) {
        JointVec qp = q, qm = q;
        qp[j] += h;
        qm[j] -= h;
        model.compute(qp, JointVec::Zero(), data);
        const math::Pose pp = data.sitePose(site);
        model.compute(qm, JointVec::Zero(), data);
        const math::Pose pm = data.sitePose(site);
        const Vec3 v = (pp.p - pm.p) / (2 * h);
        // World-frame angular velocity: log(R(q+h)·R(q−h)ᵀ) / 2h.
        const Vec3 w = math::quatLog(pp.q * pm.q.conjugate()) / (2 * h);
        max_lin = std::max(max_lin, (jac.block<3, 1>(0, j) - v).norm());
        max_ang = std::max(max_ang, (jac.block<3, 1>(3, j) - w).norm());
      }
    }
  }
  std::printf("[measured] site Jacobian vs central FD (h=1e-6): max linear %.3g, angular %.3g\n",
              max_lin, max_ang);
  EXPECT_LE(max_lin, 1e-8);
  EXPECT_LE(max_ang, 1e-8);
}

TEST(MujocoKinematics, UnknownSitesAreHarmless) {
  MujocoArmModel model(pandaModelPath());
  ArmData data = model.makeData();
  EXPECT_EQ(model.siteId("no_such_site"), -1);
  EXPECT_EQ(model.siteId(std::string(400, 'x')), -1);
  Jacobian jac = Jacobian::Ones();
  data.siteJacobian(-1, jac);
  EXPECT_EQ(jac, Jacobian::Zero());
  data.siteJacobian(model.model().nsite, jac);
  EXPECT_EQ(jac, Jacobian::Zero());
  EXPECT_EQ(data.sitePose(99).p, Vec3::Zero());
}

TEST(MujocoKinematics, SiteIdTakesNonTerminatedViews) {
  MujocoArmModel model(pandaModelPath());
  const std::string names = "flangeee";
  EXPECT_EQ(model.siteId(std::string_view(names).substr(0, 6)), model.siteId("flange"));
  EXPECT_EQ(model.siteId(std::string_view(names).substr(6, 2)), model.siteId("ee"));
}

}  // namespace
}  // namespace fictel::robot
