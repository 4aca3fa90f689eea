// The relative Cartesian controller: an internal wrench pair (no net force), the NLPD's power on
// the relative twist (so as passive as the NLPD), relaxed when switched on, safe on bad input.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <fictel/replica/relative_cartesian.h>

namespace fictel::replica {
namespace {

Vec6 randomVec6(std::mt19937& rng, double s) {
  std::normal_distribution<double> n(0.0, s);
  Vec6 v;
  for (auto& x : v) x = n(rng);
  return v;
}

class RelativeCartesianTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(rc_.configure({}, 1e-3).ok());
    left_ = {Vec3(0.5, 0.05, 0.4), Quat(Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX()))};
    right_ = {Vec3(0.5, -0.05, 0.4), Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()))};
    ASSERT_TRUE(rc_.reset(left_.inverse() * right_, true).ok());
  }
  RelativeCartesianController rc_;
  math::Pose left_, right_;
};

TEST_F(RelativeCartesianTest, AnInternalPairWhosePowerIsTheNlpdsOnTheRelativeTwist) {
  std::mt19937 rng(3);
  for (int k = 0; k < 200; ++k) {
    math::Pose r = right_;
    r.p += randomVec6(rng, 0.01).head<3>();
    r.q = (math::quatExp(randomVec6(rng, 0.05).head<3>()) * r.q).normalized();
    const Vec6 tl = randomVec6(rng, 0.1), tr = randomVec6(rng, 0.1);
    const RelativeCartesianOutput& o = rc_.update(left_, tl, r, tr, true);
    // No net force on whatever the hands hold.
    EXPECT_LT((o.wrench_left.head<3>() + o.wrench_right.head<3>()).norm(), 1e-12);
    // Power of the pair = the wrench on the right times the right hand's twist relative to a
    // point carried by the left hand: w_Rᵀν_R + w_Lᵀν_L = w_Rᵀ(ν_R − A ν_L).
    const math::Pose goal = left_ * rc_.grasp();
    const Vec3 d = goal.p - left_.p;
    Vec6 carried = tl;
    carried.head<3>() += tl.tail<3>().cross(d);
    const double power = o.wrench_right.dot(tr) + o.wrench_left.dot(tl);
    EXPECT_NEAR(power, o.wrench_right.dot(tr - carried), 1e-9);
    EXPECT_LE(o.wrench_right.head<3>().norm(),
              RelativeCartesianParams{}.nlpd.linear.max_force + 1e-9);
  }
}

TEST_F(RelativeCartesianTest, PullsTheRightHandBackToItsGrasp) {
  math::Pose r = right_;
  r.p.y() -= 0.005;  // 5 mm apart
  const RelativeCartesianOutput& o = rc_.update(left_, Vec6::Zero(), r, Vec6::Zero(), true);
  EXPECT_NEAR(o.wrench_right[1], 1000.0 * 0.005, 0.5);  // K0 = 1000 N/m in its linear range
  EXPECT_NEAR(o.wrench_left[1], -o.wrench_right[1], 1e-12);
}

TEST_F(RelativeCartesianTest, AClosedGraspIsHeldWhereTheSqueezeLoopAsksAndCountsFromItsReference) {
  // The hands 10 cm apart along y; closing the grasp 2 mm moves the goal 2 mm nearer.
  rc_.setClosing(0.002);
  EXPECT_NEAR(rc_.grasp().p.norm(), (left_.inverse() * right_).p.norm() - 0.002, 1e-12);
  math::Pose r = right_;
  r.p.y() += 0.002;  // the right hand where the closed grasp puts it: no force
  EXPECT_LT(rc_.update(left_, Vec6::Zero(), r, Vec6::Zero(), true).wrench_right.norm(), 1e-9);
  // Switched off and on again, it takes the hands' pose as they are, whatever the closing then.
  for (int k = 0; k < 1000; ++k) rc_.update(left_, Vec6::Zero(), r, Vec6::Zero(), false);
  ASSERT_EQ(rc_.output().weight, 0.0);
  rc_.update(left_, Vec6::Zero(), right_, Vec6::Zero(), true);
  EXPECT_NEAR((rc_.grasp().p - (left_.inverse() * right_).p).norm(), 0.0, 1e-12);
  rc_.setClosing(0.003);  // 1 mm more than at the reference
  EXPECT_NEAR(rc_.grasp().p.norm(), (left_.inverse() * right_).p.norm() - 0.001, 1e-12);
  rc_.setClosing(std::nan(""));  // ignored
  EXPECT_NEAR(rc_.grasp().p.norm(), (left_.inverse() * right_).p.norm() - 0.001, 1e-12);
  // A reset gives the grasp as it is now, whatever the closing was.
  ASSERT_TRUE(rc_.reset(left_.inverse() * right_, true).ok());
  EXPECT_NEAR((rc_.grasp().p - (left_.inverse() * right_).p).norm(), 0.0, 1e-12);
}

TEST_F(RelativeCartesianTest, SwitchedOnFromOffItStartsRelaxedAndRamps) {
  ASSERT_TRUE(rc_.reset(left_.inverse() * right_, false).ok());
  math::Pose r = right_;
  r.p.y() -= 0.01;  // the hands moved while it was off
  const RelativeCartesianOutput& first = rc_.update(left_, Vec6::Zero(), r, Vec6::Zero(), true);
  EXPECT_LT(first.wrench_right.norm(), 1e-12);  // the present pose is the new grasp
  EXPECT_GT(first.weight, 0.0);
  EXPECT_LT(first.weight, 0.01);
  math::Pose r2 = r;
  r2.p.y() -= 0.002;
  double weight = 0.0;
  for (int k = 0; k < 600; ++k)
    weight = rc_.update(left_, Vec6::Zero(), r2, Vec6::Zero(), true).weight;
  EXPECT_EQ(weight, 1.0);
  EXPECT_NEAR(rc_.output().wrench_right[1], 2.0, 0.2);
}

TEST_F(RelativeCartesianTest, BadInputGivesNoWrenchAndBadParamsAreNamed) {
  math::Pose r = right_;
  r.p.x() = std::nan("");
  const RelativeCartesianOutput& o = rc_.update(left_, Vec6::Zero(), r, Vec6::Zero(), true);
  EXPECT_EQ(o.wrench_left, Vec6::Zero());
  EXPECT_EQ(o.wrench_right, Vec6::Zero());
  RelativeCartesianParams bad;
  bad.nlpd.linear.k0 = -1.0;
  const Status s = RelativeCartesianController().configure(bad, 1e-3);
  EXPECT_NE(s.message().find("bimanual.relative.linear.stiffness"), std::string::npos)
      << s.message();
  EXPECT_FALSE(rc_.reset(r, true).ok());
}

}  // namespace
}  // namespace fictel::replica
