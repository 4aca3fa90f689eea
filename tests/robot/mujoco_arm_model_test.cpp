// Construction, joint mapping, limits and real-time properties of MujocoArmModel.
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/robot/panda_limits.h>

#include "alloc_counter.h"
#include "panda_dh.h"

namespace fictel::robot {
namespace {

using testing::pandaModelPath;
using testing::randomConfiguration;
using testing::randomVelocity;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void replaceAll(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
}

// The Panda with its joints renamed `left_joint*` after a free-floating box, so the arm's
// coordinates are no longer qpos[0..6] / qvel[0..6].
std::string writeSceneWithFreeBoxAndPrefix() {
  std::string xml = readFile(pandaModelPath());
  replaceAll(xml, "name=\"joint", "name=\"left_joint");
  replaceAll(xml, "joint=\"joint", "joint=\"left_joint");
  replaceAll(xml, "<worldbody>",
             "<worldbody>\n<body name=\"box\" pos=\"1 0 0.3\"><freejoint/>"
             "<geom type=\"box\" size=\"0.05 0.05 0.05\"/></body>");
  const std::string path = ::testing::TempDir() + "/fictel_panda_prefixed_scene.xml";
  std::ofstream(path) << xml;
  return path;
}

TEST(MujocoArmModel, LimitsAreThePublishedPandaLimits) {
  MujocoArmModel model(pandaModelPath());
  const JointLimits& lim = model.limits();
  EXPECT_EQ(lim.q_min, panda::kQMin);
  EXPECT_EQ(lim.q_max, panda::kQMax);
  EXPECT_EQ(lim.tau_max, panda::kTauMax);
  EXPECT_EQ(lim.qd_max, panda::kQdMax);
  EXPECT_EQ(lim.qdd_max, panda::kQddMax);
  EXPECT_EQ(lim.tau_rate_max, panda::kTauRateMax);
}

TEST(MujocoArmModel, ModelHasTheRequiredNamesAndSettings) {
  MujocoArmModel model(pandaModelPath());
  const mjModel& m = model.model();
  EXPECT_EQ(m.nq, 7);
  EXPECT_EQ(m.nv, 7);
  EXPECT_EQ(m.nu, 7);
  EXPECT_DOUBLE_EQ(m.opt.timestep, panda::kControlPeriod);
  EXPECT_EQ(m.opt.integrator, mjINT_EULER);
  EXPECT_DOUBLE_EQ(m.opt.gravity[2], -9.81);
  for (const char* site : {"flange", "ee", "ft_sensor", "tool_mount"}) {
    EXPECT_GE(model.siteId(site), 0) << site;
  }
  EXPECT_GE(mj_name2id(&m, mjOBJ_BODY, "tool"), 0);
  EXPECT_GE(mj_name2id(&m, mjOBJ_SENSOR, "ft_force"), 0);
  EXPECT_GE(mj_name2id(&m, mjOBJ_SENSOR, "ft_torque"), 0);
  for (int i = 0; i < m.nv; ++i) {
    EXPECT_EQ(m.dof_damping[i], 0.0);  // friction belongs to the plant
    EXPECT_EQ(m.dof_frictionloss[i], 0.0);
    EXPECT_GT(m.dof_armature[i], 0.0);
  }
  // Room for the contacts of a tool on a surface (a few); scenes with more raise it themselves,
  // and a run whose contacts overflow it says so (ArmPlant::simulatorOverflows, the verdict).
  EXPECT_GE(m.njmax, 300);
  EXPECT_GE(m.nconmax, 75);
}

TEST(MujocoArmModel, BadFileThrowsWithTheFileName) {
  try {
    MujocoArmModel model("/nonexistent/panda.xml");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/panda.xml"), std::string::npos) << e.what();
  }
}

TEST(MujocoArmModel, MissingJointsThrowWithTheJointName) {
  try {
    MujocoArmModel model(pandaModelPath(), "right_");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("right_joint1"), std::string::npos) << e.what();
  }
}

TEST(MujocoArmModel, PrefixedArmInALargerSceneMatchesTheBareArm) {
  const std::string scene = writeSceneWithFreeBoxAndPrefix();
  MujocoArmModel bare(pandaModelPath());
  MujocoArmModel in_scene(scene, "left_");
  ASSERT_EQ(in_scene.model().nv, 13);
  EXPECT_EQ(in_scene.joints().qpos_adr[0], 7);  // after the box's 7 free-joint coordinates
  EXPECT_EQ(in_scene.joints().dof_adr[0], 6);
  EXPECT_EQ(in_scene.limits().q_min, bare.limits().q_min);
  EXPECT_EQ(in_scene.limits().tau_max, bare.limits().tau_max);
  std::mt19937 rng(31);
  for (int n = 0; n < 20; ++n) {
    const JointVec q = randomConfiguration(rng), qd = randomVelocity(rng);
    bare.update(q, qd);
    in_scene.update(q, qd);
    EXPECT_LE((bare.massMatrix() - in_scene.massMatrix()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE((bare.bias() - in_scene.bias()).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LE((bare.gravity() - in_scene.gravity()).cwiseAbs().maxCoeff(), 1e-10);
    Jacobian ja, jb;
    bare.siteJacobian(bare.siteId("ee"), ja);
    in_scene.siteJacobian(in_scene.siteId("ee"), jb);
    EXPECT_LE((ja - jb).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE(
        (bare.sitePose(bare.siteId("ee")).p - in_scene.sitePose(in_scene.siteId("ee")).p).norm(),
        1e-12);
  }
}

TEST(MujocoArmModel, CopiedModelIsIndependentOfTheOriginal) {
  MjModelPtr original = loadMjModel(pandaModelPath());
  MujocoArmModel model(*original);
  MujocoArmModel reference(pandaModelPath());
  original->body_mass[2] *= 10.0;  // must not leak into the copy
  original.reset();
  const JointVec q = panda::kHome;
  model.update(q, JointVec::Zero());
  reference.update(q, JointVec::Zero());
  EXPECT_EQ(model.gravity(), reference.gravity());
  EXPECT_EQ(model.massMatrix(), reference.massMatrix());
}

TEST(MujocoArmModel, RepeatedUpdatesAreBitwiseDeterministic) {
  MujocoArmModel model(pandaModelPath());
  std::mt19937 rng(32);
  const JointVec q = randomConfiguration(rng), qd = randomVelocity(rng);
  model.update(q, qd);
  const JointMat m = model.massMatrix();
  const JointVec b = model.bias(), g = model.gravity();
  model.update(randomConfiguration(rng), randomVelocity(rng));
  model.update(q, qd);
  EXPECT_EQ(model.massMatrix(), m);
  EXPECT_EQ(model.bias(), b);
  EXPECT_EQ(model.gravity(), g);
}

TEST(MujocoArmModel, CyclicCallsDoNotAllocate) {
  MujocoArmModel model(pandaModelPath());
  const int ee = model.siteId("ee");
  std::mt19937 rng(33);
  const JointVec q = randomConfiguration(rng), qd = randomVelocity(rng);
  Jacobian jac;
  double sink = 0.0;
  fictel::testing::AllocationGuard guard;
  for (int n = 0; n < 100; ++n) {
    model.update(q, qd);
    model.siteJacobian(ee, jac);
    sink += model.sitePose(ee).p.x() + model.massMatrix()(0, 0) + model.bias()[0] + jac(0, 0) +
            model.gravity()[1] + static_cast<double>(model.siteId("flange"));
  }
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace fictel::robot
