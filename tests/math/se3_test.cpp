#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <fictel/math/se3.h>

namespace fictel::math {
namespace {

Quat randomQuat(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Quat(n(rng), n(rng), n(rng), n(rng)).normalized();
}

TEST(Se3, LogExpRoundTrip) {
  std::mt19937 rng(7);
  for (int i = 0; i < 1000; ++i) {
    const Quat q = randomQuat(rng);
    const Vec3 w = quatLog(q);
    EXPECT_LE(w.norm(), M_PI + 1e-12);
    const Quat back = quatExp(w);
    EXPECT_NEAR(std::abs(back.dot(q)), 1.0, 1e-12);  // same rotation (q ≡ −q)
  }
}

TEST(Se3, LogMatchesAngleAxis) {
  const Vec3 axis = Vec3(1, 2, -0.5).normalized();
  for (double angle : {0.0, 1e-9, 0.3, 1.5, 3.0}) {
    const Vec3 w = quatLog(Quat(Eigen::AngleAxisd(angle, axis)));
    EXPECT_NEAR((w - angle * axis).norm(), 0.0, 1e-12) << angle;
  }
}

TEST(Se3, PoseErrorIsZeroAtTargetAndIntegratesBack) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Pose a{Vec3(u(rng), u(rng), u(rng)), randomQuat(rng)};
    const Pose b{Vec3(u(rng), u(rng), u(rng)), randomQuat(rng)};
    EXPECT_NEAR(poseError(a, a).norm(), 0.0, 1e-12);
    // Moving b along its error for unit time lands on a.
    const Pose c = integrateTwist(b, poseError(a, b), 1.0);
    EXPECT_NEAR(poseError(a, c).norm(), 0.0, 1e-9);
  }
}

TEST(Se3, ClampNormKeepsDirection) {
  const Vec3 v(3, 4, 0);
  EXPECT_NEAR(clampNorm(v, 1.0).norm(), 1.0, 1e-15);
  EXPECT_NEAR(clampNorm(v, 1.0).dot(v.normalized()), 1.0, 1e-15);
  EXPECT_EQ(clampNorm(v, 10.0), v);
}

TEST(Se3, InverseComposesToIdentity) {
  std::mt19937 rng(5);
  const Pose a{Vec3(0.1, -0.2, 0.3), randomQuat(rng)};
  const Pose id = a * a.inverse();
  EXPECT_NEAR(id.p.norm(), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(id.q.w()), 1.0, 1e-15);
}

}  // namespace
}  // namespace fictel::math
