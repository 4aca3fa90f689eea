#include <gtest/gtest.h>

#include <fictel/scenarios/trajectory.h>

namespace fictel::scenarios {
namespace {

TEST(MinJerk, ProfileEndsAtRest) {
  EXPECT_DOUBLE_EQ(minJerk(0.0), 0.0);
  EXPECT_DOUBLE_EQ(minJerk(1.0), 1.0);
  EXPECT_DOUBLE_EQ(minJerkRate(0.0), 0.0);
  EXPECT_DOUBLE_EQ(minJerkRate(1.0), 0.0);
  for (double t = 0.0; t < 1.0; t += 0.01) EXPECT_LE(minJerk(t), minJerk(t + 0.01));
}

TEST(MinJerkTrajectory, TwistIsTheDerivativeOfThePose) {
  const math::Pose a{Vec3(0.3, 0.0, 0.5), Quat::Identity()};
  const math::Pose b{Vec3(0.4, 0.1, 0.45), Quat(Eigen::AngleAxisd(0.5, Vec3(0, 0.6, 0.8)))};
  const MinJerkTrajectory traj({{1.0, a}, {3.0, b}});
  const double h = 1e-6;
  for (double t = 0.9; t < 3.2; t += 0.05) {
    math::Pose p0, p1, pm;
    Vec6 v0, v1, vm;
    traj.sample(t - h, p0, v0);
    traj.sample(t + h, p1, v1);
    traj.sample(t, pm, vm);
    const Vec6 fd = math::poseError(p1, p0) / (2 * h);
    EXPECT_NEAR((fd - vm).norm(), 0.0, 1e-6) << "t=" << t;
  }
  math::Pose end;
  Vec6 v;
  traj.sample(5.0, end, v);
  EXPECT_NEAR(math::poseError(b, end).norm(), 0.0, 1e-12);
  EXPECT_EQ(v, Vec6::Zero());
}

TEST(MinJerkTrajectory, RejectsNonIncreasingTimes) {
  EXPECT_THROW(MinJerkTrajectory({{1.0, {}}, {1.0, {}}}), std::invalid_argument);
  EXPECT_THROW(MinJerkTrajectory({}), std::invalid_argument);
}

}  // namespace
}  // namespace fictel::scenarios
