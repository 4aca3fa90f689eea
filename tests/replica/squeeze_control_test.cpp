// The grasp's squeeze loop: on a compliant object it converges to the asked squeeze at k_c/D with
// no steady error, never moves the hands faster or farther than its bounds, releases to the grasp
// as taken, ignores what it cannot trust; and the grasp closing it drives keeps the object where
// it is.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <fictel/replica/grasp_closing.h>
#include <fictel/replica/squeeze_control.h>

#include "alloc_counter.h"

namespace fictel::replica {
namespace {

constexpr double kDt = 1e-3;

SqueezeControl configured(const SqueezeControlParams& p = {}) {
  SqueezeControl s;
  EXPECT_TRUE(s.configure(p, kDt).ok());
  return s;
}

TEST(SqueezeControl, ClosesTheGraspUntilTheSqueezeIsTheAskedOneAtItsPole) {
  SqueezeControl s = configured();
  // A compliant grasp: 0.4 N already at the grasp taken, 300 N/m per metre of closing.
  const double k = 300.0, f0 = 0.4, asked = 1.0;
  double f = f0;
  double t63 = -1.0;
  for (int i = 0; i < 5000; ++i) {
    const double d = s.update(true, asked, f).closing;
    f = f0 + k * d;
    if (t63 < 0.0 && f - f0 >= 0.632 * (asked - f0)) t63 = (i + 1) * kDt;
  }
  EXPECT_NEAR(f, asked, 1e-6);  // no steady error (it integrates)
  // First order at k/D: 63 % at D/k (the first 60 ms run at the rate bound, 0.6 N / D being
  // 6 mm/s, which costs a few milliseconds).
  EXPECT_NEAR(t63, SqueezeControlParams{}.damping_ns_m / k, 0.05);
}

TEST(SqueezeControl, NeverFasterOrFartherThanItsBoundsAndNeverAsksBeyondItsCeiling) {
  SqueezeControlParams p;
  p.max_force_n = 1.5;
  SqueezeControl s = configured(p);
  double last = 0.0;
  for (int i = 0; i < 10000; ++i) {  // nothing is felt however far it closes
    const SqueezeControlOutput& o = s.update(true, 5.0, 0.0);
    EXPECT_LE(std::abs(o.closing - last), p.max_rate_m_s * kDt + 1e-15);
    EXPECT_LE(std::abs(o.closing), p.max_closing_m);
    EXPECT_NEAR(o.error, 1.5, 1e-12);  // 5 N asked, clipped to the ceiling
    last = o.closing;
  }
  EXPECT_NEAR(last, p.max_closing_m, 1e-12);
  EXPECT_TRUE(s.output().saturated);
  // Squeezed too hard: it opens.
  for (int i = 0; i < 100; ++i) s.update(true, 1.0, 3.0);
  EXPECT_LT(s.output().closing, p.max_closing_m);
}

TEST(SqueezeControl, OffOrBlindItReturnsToTheGraspAsTaken) {
  SqueezeControl s = configured();
  for (int i = 0; i < 1000; ++i) s.update(true, 1.0, 0.5);
  const double closed = s.output().closing;
  ASSERT_GT(closed, 0.003);
  // A sensor that reads NaN is not trusted: the loop lets go, as when switched off.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.update(true, 1.0, nan);
  EXPECT_FALSE(s.output().active);
  EXPECT_LT(s.output().closing, closed);
  EXPECT_LE(closed - s.output().closing, SqueezeControlParams{}.max_rate_m_s * kDt + 1e-15);
  for (int i = 0; i < 5000; ++i) s.update(false, 1.0, 0.5);
  EXPECT_EQ(s.output().closing, 0.0);  // exactly
  EXPECT_TRUE(std::isfinite(s.update(true, nan, 0.5).closing));
}

TEST(SqueezeControl, UpdateAllocatesNothingAndBadParamsAreNamed) {
  SqueezeControl s = configured();
  std::size_t allocations = 0;
  {
    const fictel::testing::AllocationGuard guard;
    for (int i = 0; i < 100; ++i) s.update(i % 2 == 0, 1.0, 0.5);
    allocations = guard.count();
  }
  EXPECT_EQ(allocations, 0u);
  SqueezeControlParams bad;
  bad.damping_ns_m = 0.0;
  SqueezeControl t;
  const Status st = t.configure(bad, kDt);
  EXPECT_FALSE(st.ok());
  EXPECT_NE(st.message().find("squeeze_control.damping_ns_m"), std::string::npos) << st.message();
}

TEST(GraspClosing, TheHandsComeCloserAlongTheirLineAndTheObjectStaysPut) {
  // Two hands facing each other 7 cm apart, turned; an object point between them, off the line.
  const math::Pose left{Vec3(0.5, 0.035, 0.4),
                        Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()))};
  const math::Pose right{Vec3(0.52, -0.035, 0.41), Quat(Eigen::AngleAxisd(-1.2, Vec3::UnitX()))};
  const math::Pose grasp = left.inverse() * right;
  const Vec3 object = 0.5 * (left.p + right.p) + Vec3(0.0, 0.0, 0.002);
  const Vec3 in_left = left.inverse().q * (object - left.p);
  for (double d : {0.004, -0.01, 0.0}) {
    const math::Pose closed = closedGrasp(grasp, d);
    EXPECT_NEAR(closed.p.norm(), grasp.p.norm() - d, 1e-12);
    EXPECT_NEAR(closed.p.normalized().dot(grasp.p.normalized()), 1.0, 1e-12);
    EXPECT_TRUE(closed.q.isApprox(grasp.q));
    // The left hand moves d/2 towards the right one: the object, carried in its frame as closed,
    // is where it was.
    const Vec3 u = (right.p - left.p).normalized();
    const math::Pose left_after{left.p + 0.5 * d * u, left.q};
    const Vec3 world = left_after.p + left_after.q * closedInLeft(in_left, grasp, d);
    EXPECT_NEAR((world - object).norm(), 0.0, 1e-12) << d;
    // And the right hand ends d/2 towards the left.
    EXPECT_NEAR(((left_after * closed).p - (right.p - 0.5 * d * u)).norm(), 0.0, 1e-12);
  }
  // Never through each other.
  EXPECT_NEAR(closedGrasp(grasp, 1.0).p.norm(), 1e-3, 1e-12);
}

}  // namespace
}  // namespace fictel::replica
