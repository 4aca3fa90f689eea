// The singularity margin: the fraction of a step the MA's damped least squares covers in its
// weakest direction, checked against an independent SVD, and its lag along a sweep into a
// singularity of the Panda.
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include <fictel/replica/tracking_margin.h>
#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/robot/panda_limits.h>

namespace fictel::replica {
namespace {

constexpr const char* kModel = FICTEL_SOURCE_DIR "/models/panda.xml";

Jacobian jacobianAt(const robot::MujocoArmModel& model, robot::ArmData& data, const JointVec& q) {
  model.compute(q, JointVec::Zero(), data);
  Jacobian J;
  data.siteJacobian(model.siteId("ee"), J);
  return J;
}

TEST(TrackingMargin, IsTheDampedGainOfTheSmallestWeightedSingularValue) {
  const robot::MujocoArmModel model(kModel);
  robot::ArmData data = model.makeData();
  const MotionAdaptationParams ma;
  std::mt19937 rng(3);
  const robot::JointLimits& lim = model.limits();
  for (int trial = 0; trial < 200; ++trial) {
    JointVec q;
    for (int i = 0; i < kArmDof; ++i) {
      q[i] = std::uniform_real_distribution<double>(lim.q_min[i], lim.q_max[i])(rng);
    }
    const Jacobian J = jacobianAt(model, data, q);
    const TrackingMargin m = trackingMargin(J, ma);
    Eigen::Matrix<double, 6, 1> w;
    w << Vec3::Constant(std::sqrt(ma.position_weight)),
        Vec3::Constant(std::sqrt(ma.rotation_weight));
    const Jacobian Jw = w.asDiagonal() * J;
    const double sigma = Eigen::JacobiSVD<Jacobian>(Jw).singularValues()[5];
    EXPECT_NEAR(m.sigma, sigma, 1e-6 * (1.0 + sigma)) << "trial " << trial;
    EXPECT_NEAR(m.gain, sigma * sigma / (sigma * sigma + ma.step_weight), 1e-9);
    EXPECT_GE(m.gain, 0.0);
    EXPECT_LE(m.gain, 1.0);
    // The direction: a unit twist whose weighted image is the weakest: ‖Jwᵀ·u‖ = σ for u =
    // W^½e/‖·‖.
    EXPECT_NEAR(m.direction.norm(), 1.0, 1e-12);
    const Vec6 u = w.cwiseProduct(m.direction).normalized();
    EXPECT_NEAR((Jw.transpose() * u).norm(), sigma, 1e-6 * (1.0 + sigma)) << "trial " << trial;
  }
}

TEST(TrackingMargin, TheLagGrowsWithoutBoundIntoASingularity) {
  // From the home posture, bending joint 4 open (q4 → −0.47 rad) brings the wrist over the axis of
  // joint 1: the shoulder singularity of this posture family.
  const robot::MujocoArmModel model(kModel);
  robot::ArmData data = model.makeData();
  const MotionAdaptationParams ma;
  const TrackingMargin home = trackingMargin(jacobianAt(model, data, robot::panda::kHome), ma);
  EXPECT_LT(home.lag_s, 0.005) << "an ordinary posture: the MA follows within a few periods";
  EXPECT_FALSE(home.singularityNear());
  EXPECT_NEAR(home.lag_s, -ma.dt / std::log(1.0 - home.gain), 1e-12);
  double previous = 0.0;
  for (double q4 = -2.0; q4 <= -0.5 + 1e-9; q4 += 0.1) {
    JointVec q = robot::panda::kHome;
    q[3] = q4;
    const TrackingMargin m = trackingMargin(jacobianAt(model, data, q), ma);
    EXPECT_GT(m.lag_s, previous) << "q4 = " << q4;
    previous = m.lag_s;
  }
  JointVec q = robot::panda::kHome;
  q[3] = -0.5;
  const TrackingMargin at = trackingMargin(jacobianAt(model, data, q), ma);
  EXPECT_GT(at.lag_s, 0.3);
  EXPECT_TRUE(at.singularityNear());
  EXPECT_LE(at.lag_s, kMaxTrackingLag_s);
  Jacobian bad = Jacobian::Zero();
  bad(2, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(trackingMargin(bad, ma).gain, 0.0);
  EXPECT_TRUE(trackingMargin(bad, ma).singularityNear());
  EXPECT_EQ(trackingMargin(Jacobian::Zero(), ma).lag_s, kMaxTrackingLag_s);
}

}  // namespace
}  // namespace fictel::replica
