// models/two_pandas.xml: each arm of it is the one-arm Panda moved to its base, and a model of
// one arm names its frames as the one-arm model does.
#include <gtest/gtest.h>

#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/robot/mujoco_arm_mount.h>
#include <fictel/robot/panda_limits.h>

namespace fictel::robot {
namespace {

constexpr const char* kPanda = FICTEL_SOURCE_DIR "/models/panda.xml";
constexpr const char* kTwoPandas = FICTEL_SOURCE_DIR "/models/two_pandas.xml";

TEST(TwoArmModel, EachArmIsTheOneArmPandaOnItsBase) {
  MujocoArmModel one(kPanda);
  ArmData d1 = one.makeData();
  const JointVec q = panda::kHome + 0.2 * JointVec::Ones();
  one.compute(q, 0.1 * JointVec::Ones(), d1);
  const math::Pose ee = d1.sitePose(one.siteId("ee"));
  for (const auto& [prefix, base_y] : {std::pair{"left_", 0.35}, std::pair{"right_", -0.35}}) {
    MujocoArmModel arm(kTwoPandas, prefix);
    ArmData d = arm.makeData();
    arm.compute(q, 0.1 * JointVec::Ones(), d);
    const int site = arm.siteId("ee");
    ASSERT_GE(site, 0) << prefix;
    EXPECT_EQ(site, mj_name2id(&arm.model(), mjOBJ_SITE, (std::string(prefix) + "ee").c_str()));
    const math::Pose x = d.sitePose(site);
    EXPECT_NEAR((x.p - ee.p - Vec3(0.0, base_y, 0.0)).norm(), 0.0, 1e-12) << prefix;
    EXPECT_NEAR(x.q.angularDistance(ee.q), 0.0, 1e-12) << prefix;
    // Same dynamics: the base's translation changes neither M, the bias nor g.
    EXPECT_LT((d.massMatrix() - d1.massMatrix()).norm(), 1e-10) << prefix;
    EXPECT_LT((d.bias() - d1.bias()).norm(), 1e-10) << prefix;
    EXPECT_EQ(arm.limits().tau_max, one.limits().tau_max);
  }
}

TEST(TwoArmModel, AWorldSiteIsFoundWithoutThePrefix) {
  MujocoArmModel one(kPanda);
  EXPECT_EQ(one.siteId("ee"), mj_name2id(&one.model(), mjOBJ_SITE, "ee"));
  EXPECT_EQ(one.siteId("no_such_site"), -1);
  MujocoArmModel left(kTwoPandas, "left_");
  EXPECT_EQ(left.siteId("right_ee"), mj_name2id(&left.model(), mjOBJ_SITE, "right_ee"));
}

TEST(ArmModelAsMounted, EvaluatesAsTheScenesArmDoes) {
  const MjModelPtr scene = loadMjModel(kTwoPandas);
  const JointVec q = panda::kHome + 0.3 * JointVec::Ones();
  const JointVec qd = 0.2 * JointVec::Ones();
  for (const char* prefix : {"left_", "right_"}) {
    MujocoArmModel in_scene(*scene, prefix);
    MujocoArmModel alone(*armModelAsMounted(kPanda, *scene, prefix));
    ArmData a = in_scene.makeData(), b = alone.makeData();
    in_scene.compute(q, qd, a);
    alone.compute(q, qd, b);
    const math::Pose xa = a.sitePose(in_scene.siteId("ee")), xb = b.sitePose(alone.siteId("ee"));
    EXPECT_LT((xa.p - xb.p).norm(), 1e-12) << prefix;
    EXPECT_LT(xa.q.angularDistance(xb.q), 1e-12) << prefix;
    EXPECT_LT((a.massMatrix() - b.massMatrix()).norm(), 1e-10) << prefix;
    EXPECT_LT((a.bias() - b.bias()).norm(), 1e-10) << prefix;
    Jacobian ja, jb;
    a.siteJacobian(in_scene.siteId("ee"), ja);
    b.siteJacobian(alone.siteId("ee"), jb);
    EXPECT_LT((ja - jb).norm(), 1e-12) << prefix;
  }
}

TEST(ArmModelAsMounted, RefusesASceneWhoseArmIsAnother) {
  MjModelPtr scene = loadMjModel(kTwoPandas);
  const int tool = mj_name2id(scene.get(), mjOBJ_BODY, "right_tool");
  ASSERT_GE(tool, 0);
  scene->body_mass[tool] += 0.5;  // another tool on the right arm
  EXPECT_NO_THROW(armModelAsMounted(kPanda, *scene, "left_"));
  try {
    armModelAsMounted(kPanda, *scene, "right_");
    FAIL() << "accepted a different tool";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("body 'right_tool'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fictel::robot
