// solvePoseByAdaptation: a reachable pose is found within its tolerance and the limits; an
// unreachable one is refused with the distance left.
#include <array>

#include <gtest/gtest.h>

#include <fictel/replica/motion_adaptation_ik.h>
#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/robot/panda_limits.h>

namespace fictel::replica {
namespace {

TEST(SolvePoseByAdaptation, FindsAReachablePoseWithinTheLimits) {
  robot::MujocoArmModel model(FICTEL_SOURCE_DIR "/models/panda.xml");
  robot::ArmData data = model.makeData();
  model.compute(robot::panda::kHome, JointVec::Zero(), data);
  math::Pose target = data.sitePose(model.siteId("ee"));
  target.p += Vec3(-0.1, 0.15, -0.1);
  target.q = (Quat(Eigen::AngleAxisd(0.5, Vec3::UnitY())) * target.q).normalized();
  MotionAdaptationParams params;
  JointVec q;
  const Status s = solvePoseByAdaptation(params, model, robot::panda::kHome, target, q);
  ASSERT_TRUE(s.ok()) << s.message();
  model.compute(q, JointVec::Zero(), data);
  const Vec6 e = math::poseError(target, data.sitePose(model.siteId("ee")));
  EXPECT_LE(e.head<3>().norm(), 1e-4);
  EXPECT_LE(e.tail<3>().norm(), 1e-3);
  const robot::JointLimits& lim = model.limits();
  EXPECT_TRUE((q.array() >= lim.q_min.array()).all() && (q.array() <= lim.q_max.array()).all());
}

TEST(SolvePoseByAdaptation, RefusesAnUnreachablePoseSayingHowFar) {
  robot::MujocoArmModel model(FICTEL_SOURCE_DIR "/models/panda.xml");
  math::Pose far{Vec3(2.0, 0.0, 0.5), Quat::Identity()};
  JointVec q = JointVec::Constant(-7.0);
  const Status s = solvePoseByAdaptation({}, model, robot::panda::kHome, far, q, {1e-4, 1e-3, 500});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("not reached in 500 ticks"), std::string::npos) << s.message();
  EXPECT_EQ(q, JointVec::Constant(-7.0));  // untouched
}

TEST(SolveFacingHands, TwoHandsFaceEachOtherAcrossTheCentre) {
  const char* scene = FICTEL_SOURCE_DIR "/models/two_pandas.xml";
  const robot::MujocoArmModel left(scene, "left_"), right(scene, "right_");
  std::array<JointVec, 2> q;
  const Vec3 c(0.5, 0.0, 0.4);
  const Status s = solveFacingHands({}, {&left, &right}, robot::panda::kHome, c, 0.05, q);
  ASSERT_TRUE(s.ok()) << s.message();
  std::array<math::Pose, 2> x;
  for (int h = 0; h < 2; ++h) {
    const robot::MujocoArmModel& m = h == 0 ? left : right;
    robot::ArmData d = m.makeData();
    m.compute(q[h], JointVec::Zero(), d);
    x[h] = d.sitePose(m.siteId("ee"));
  }
  EXPECT_LT((x[0].p - (c + Vec3(0.0, 0.05, 0.0))).norm(), 1e-4);
  EXPECT_LT((x[1].p - (c - Vec3(0.0, 0.05, 0.0))).norm(), 1e-4);
  // Approach axes along −y (left) and +y (right): facing each other.
  EXPECT_GT((x[0].q * Vec3::UnitZ()).dot(-Vec3::UnitY()), 0.999);
  EXPECT_GT((x[1].q * Vec3::UnitZ()).dot(Vec3::UnitY()), 0.999);

  const Status far = solveFacingHands({}, {&left, &right}, robot::panda::kHome, Vec3(1.5, 0.0, 0.4),
                                      0.05, q, {1e-4, 1e-3, 500});
  EXPECT_NE(far.message().find("the left hand"), std::string::npos) << far.message();
}

}  // namespace
}  // namespace fictel::replica
