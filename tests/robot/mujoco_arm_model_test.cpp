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
  ArmData bare_data = bare.makeData();
  MujocoArmModel in_scene(scene, "left_");
  ArmData in_scene_data = in_scene.makeData();
  ASSERT_EQ(in_scene.model().nv, 13);
  EXPECT_EQ(in_scene.joints().qpos_adr[0], 7);  // after the box's 7 free-joint coordinates
  EXPECT_EQ(in_scene.joints().dof_adr[0], 6);
  EXPECT_EQ(in_scene.limits().q_min, bare.limits().q_min);
  EXPECT_EQ(in_scene.limits().tau_max, bare.limits().tau_max);
  std::mt19937 rng(31);
  for (int n = 0; n < 20; ++n) {
    const JointVec q = randomConfiguration(rng), qd = randomVelocity(rng);
    bare.compute(q, qd, bare_data);
    in_scene.compute(q, qd, in_scene_data);
    EXPECT_LE((bare_data.massMatrix() - in_scene_data.massMatrix()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE((bare_data.bias() - in_scene_data.bias()).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LE((bare_data.gravity() - in_scene_data.gravity()).cwiseAbs().maxCoeff(), 1e-10);
    Jacobian ja, jb;
    bare_data.siteJacobian(bare.siteId("ee"), ja);
    in_scene_data.siteJacobian(in_scene.siteId("ee"), jb);
    EXPECT_LE((ja - jb).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE(
        (bare_data.sitePose(bare.siteId("ee")).p - in_scene_data.sitePose(in_scene.siteId("ee")).p)
            .norm(),
        1e-12);
  }
}

TEST(MujocoArmModel, CopiedModelIsIndependentOfTheOriginal) {
  MjModelPtr original = loadMjModel(pandaModelPath());
  MujocoArmModel model(*original);
  ArmData data = model.makeData();
  MujocoArmModel reference(pandaModelPath());
  ArmData reference_data = reference.makeData();
  original->body_mass[2] *= 10.0;  // must not leak into the copy
  original.reset();
  const JointVec q = panda::kHome;
  model.compute(q, JointVec::Zero(), data);
  reference.compute(q, JointVec::Zero(), reference_data);
  EXPECT_EQ(data.gravity(), reference_data.gravity());
  EXPECT_EQ(data.massMatrix(), reference_data.massMatrix());
}

TEST(MujocoArmModel, RepeatedUpdatesAreBitwiseDeterministic) {
  MujocoArmModel model(pandaModelPath());
  ArmData data = model.makeData();
  std::mt19937 rng(32);
  const JointVec q = randomConfiguration(rng), qd = randomVelocity(rng);
  model.compute(q, qd, data);
  const JointMat m = data.massMatrix();
  const JointVec b = data.bias(), g = data.gravity();
  model.compute(randomConfiguration(rng), randomVelocity(rng), data);
  model.compute(q, qd, data);
  EXPECT_EQ(data.massMatrix(), m);
  EXPECT_EQ(data.bias(), b);
  EXPECT_EQ(data.gravity(), g);
}

TEST(MujocoArmModel, FreshDataIsComputedAtZero) {
  const MujocoArmModel model(pandaModelPath());
  const ArmData fresh = model.makeData();
  ArmData data = model.makeData();
  model.compute(JointVec::Zero(), JointVec::Zero(), data);
  EXPECT_EQ(fresh.q(), JointVec::Zero());
  EXPECT_EQ(fresh.massMatrix(), data.massMatrix());
  EXPECT_EQ(fresh.gravity(), data.gravity());
  EXPECT_EQ(fresh.sitePose(model.siteId("ee")).p, data.sitePose(model.siteId("ee")).p);
}

// One model, several evaluation points: computing one ArmData leaves the others as they were.
TEST(MujocoArmModel, DataOfOneModelAreIndependent) {
  const MujocoArmModel model(pandaModelPath());
  ArmData a = model.makeData(), b = model.makeData();
  std::mt19937 rng(34);
  const JointVec qa = randomConfiguration(rng), qda = randomVelocity(rng);
  model.compute(qa, qda, a);
  const JointMat m = a.massMatrix();
  const JointVec bias = a.bias();
  const math::Pose ee = a.sitePose(model.siteId("ee"));
  Jacobian ja, jb;
  a.siteJacobian(model.siteId("ee"), ja);
  model.compute(randomConfiguration(rng), randomVelocity(rng), b);
  EXPECT_EQ(a.q(), qa);
  EXPECT_EQ(a.qd(), qda);
  EXPECT_EQ(a.massMatrix(), m);
  EXPECT_EQ(a.bias(), bias);
  EXPECT_EQ(a.sitePose(model.siteId("ee")).p, ee.p);
  a.siteJacobian(model.siteId("ee"), jb);
  EXPECT_EQ(ja, jb);
  EXPECT_NE(b.massMatrix(), m);
}

// The pose and Jacobian of the last sites asked for are kept until the next compute(): asked
// again, at a new q, or for three sites in turn, each answer is what fresh data says.
TEST(MujocoArmModel, SiteQueriesAfterEachComputeAreThoseOfThatEvaluation) {
  const MujocoArmModel model(pandaModelPath());
  ArmData data = model.makeData();
  const int sites[3] = {model.siteId("ee"), model.siteId("flange"), model.siteId("ee")};
  ASSERT_GE(sites[0], 0);
  ASSERT_GE(sites[1], 0);
  std::mt19937 rng(35);
  for (int k = 0; k < 20; ++k) {
    const JointVec q = randomConfiguration(rng), qd = randomVelocity(rng);
    model.compute(q, qd, data);
    ArmData fresh = model.makeData();
    model.compute(q, qd, fresh);
    for (int repeat = 0; repeat < 2; ++repeat) {
      for (int site : sites) {
        Jacobian j, j_fresh;
        data.siteJacobian(site, j);
        fresh.siteJacobian(site, j_fresh);
        EXPECT_EQ(j, j_fresh) << k;
        EXPECT_EQ(data.sitePose(site).p, fresh.sitePose(site).p) << k;
        EXPECT_EQ(data.sitePose(site).q.coeffs(), fresh.sitePose(site).q.coeffs()) << k;
      }
    }
  }
}

// Another model's data would be another mjModel's workspace: compute() refuses it (all NaN, which
// every consumer's finiteness check rejects) rather than writing through it.
TEST(MujocoArmModel, ComputeRefusesAnotherModelsData) {
  const MujocoArmModel model(pandaModelPath()), other(pandaModelPath());
  ArmData data = other.makeData();
  model.compute(panda::kHome, JointVec::Zero(), data);
  EXPECT_TRUE(data.q().array().isNaN().all());
  EXPECT_TRUE(data.massMatrix().array().isNaN().all());
  EXPECT_TRUE(data.bias().array().isNaN().all());
  EXPECT_TRUE(data.gravity().array().isNaN().all());
  other.compute(panda::kHome, JointVec::Zero(), data);
  EXPECT_TRUE(data.gravity().allFinite());
}

TEST(MujocoArmModel, CyclicCallsDoNotAllocate) {
  MujocoArmModel model(pandaModelPath());
  ArmData data = model.makeData();
  const int ee = model.siteId("ee");
  std::mt19937 rng(33);
  const JointVec q = randomConfiguration(rng), qd = randomVelocity(rng);
  Jacobian jac;
  double sink = 0.0;
  fictel::testing::AllocationGuard guard;
  for (int n = 0; n < 100; ++n) {
    model.compute(q, qd, data);
    data.siteJacobian(ee, jac);
    sink += data.sitePose(ee).p.x() + data.massMatrix()(0, 0) + data.bias()[0] + jac(0, 0) +
            data.gravity()[1] + static_cast<double>(model.siteId("flange"));
  }
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace fictel::robot
