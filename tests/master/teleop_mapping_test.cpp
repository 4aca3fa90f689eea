#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <fictel/master/teleop_mapping.h>

#include "master_test_support.h"

namespace fictel::master {
namespace {

using link::TeleopMode;
constexpr double kDt = 1e-3;

TeleopMapping makeMapping(const TeleopMappingParams& p, const math::Pose& x_d0,
                          link::ArmMask driven = 0x01) {
  TeleopMapping m;
  EXPECT_TRUE(m.configure(p).ok());
  std::array<math::Pose, link::kMaxArms> poses;
  poses.fill(x_d0);
  EXPECT_TRUE(m.reset(poses, driven).ok());
  return m;
}

TEST(TeleopMapping, ConfigureNamesTheBadField) {
  TeleopMapping m;
  TeleopMappingParams p;
  p.translation_scale = 0.0;
  EXPECT_EQ(m.configure(p).message(), "mapping.translation_scale (0) must be positive");
  p = {};
  p.deadband_linear_m = -0.1;
  EXPECT_EQ(m.configure(p, "master.mapping").message(),
            "master.mapping.deadband_linear_m (-0.1) must be >= 0");
  p = {};
  p.q_W_D = Quat(2.0, 0.0, 0.0, 0.0);
  EXPECT_NE(m.configure(p).message().find("mapping.q_W_D"), std::string::npos);
  p = {};
  p.max_speed_angular = std::numeric_limits<double>::infinity();
  EXPECT_EQ(m.configure(p).message(), "mapping.max_speed_angular (inf) must be finite");
}

// Position mode: x_d − x_d(0) = s·R_WD·(p_M − p_M(0)) and the handle's rotation since the
// re-index, seen in W, applied to x_d(0) — checked against rotation matrices.
TEST(TeleopMapping, PositionModeReproducesTheHandleDisplacementWithTheScale) {
  std::mt19937_64 rng(21);
  for (int trial = 0; trial < 200; ++trial) {
    TeleopMappingParams p;
    p.translation_scale = std::uniform_real_distribution<double>(0.1, 3.0)(rng);
    p.q_W_D = test::randomRotation(rng);
    const math::Pose x_d0 = test::randomPose(rng, 0.6, 3.0);
    TeleopMapping m = makeMapping(p, x_d0);
    const math::Pose h0 = test::randomPose(rng, 0.07, 1.0);
    m.engage(h0);
    EXPECT_EQ(m.desired(0).p, x_d0.p);  // engaging alone moves nothing
    const math::Pose h1 = test::randomPose(rng, 0.07, 1.0);
    const Vec6 twist =
        (Vec6() << test::randomVector(rng, 0.3), test::randomVector(rng, 2.0)).finished();
    ASSERT_TRUE(m.update(h1, twist));
    const Mat3 R = p.q_W_D.toRotationMatrix();
    const Vec3 expected_p = x_d0.p + p.translation_scale * R * (h1.p - h0.p);
    const Mat3 expected_R =
        R * h1.rotation() * h0.rotation().transpose() * R.transpose() * x_d0.rotation();
    EXPECT_LT((m.desired(0).p - expected_p).norm(), 1e-12);
    EXPECT_LT((m.desired(0).rotation() - expected_R).norm(), 1e-9);
    EXPECT_LT((m.desiredTwist().head<3>() - p.translation_scale * R * twist.head<3>()).norm(),
              1e-12);
    EXPECT_LT((m.desiredTwist().tail<3>() - R * twist.tail<3>()).norm(), 1e-12);
  }
}

TEST(TeleopMapping, RotationOffKeepsTheOrientation) {
  std::mt19937_64 rng(22);
  TeleopMappingParams p;
  p.rotation_enabled = false;
  const math::Pose x_d0 = test::randomPose(rng, 0.5, 2.0);
  TeleopMapping m = makeMapping(p, x_d0);
  m.engage(math::Pose{});
  for (int k = 0; k < 50; ++k) {
    m.update(test::randomPose(rng, 0.07, 1.0), Vec6::Ones());
    EXPECT_EQ(m.desired(0).q.coeffs(), x_d0.q.coeffs());
    EXPECT_EQ(m.desiredTwist().tail<3>(), Vec3::Zero());
  }
  m.setMode(TeleopMode::kVelocity, math::Pose{});
  for (int k = 0; k < 50; ++k) {
    m.update({Vec3::Zero(), test::randomRotation(rng, 1.0)}, Vec6::Zero());
    EXPECT_LT(test::angleBetween(m.desired(0).q, x_d0.q), 1e-12);
  }
}

// The clutch: hold, move the handle anywhere, re-engage → x_d continues from where it was held;
// the following displacement is again relative to the new grasp.
TEST(TeleopMapping, ReindexingAfterTheClutchDoesNotMoveTheTarget) {
  std::mt19937_64 rng(23);
  for (int trial = 0; trial < 100; ++trial) {
    TeleopMappingParams p;
    p.translation_scale = 0.2;
    p.q_W_D = test::randomRotation(rng);
    TeleopMapping m = makeMapping(p, test::randomPose(rng, 0.5, 2.0));
    math::Pose h = test::randomPose(rng, 0.05, 0.5);
    m.engage(h);
    h = test::randomPose(rng, 0.07, 0.8);
    m.update(h, Vec6::Zero());
    m.hold();
    const math::Pose held = m.desired(0);
    for (int k = 0; k < 20; ++k) {  // clutched: the handle wanders
      h = test::randomPose(rng, 0.07, 1.0);
      m.update(h, Vec6::Ones());
      EXPECT_EQ(m.desired(0).p, held.p);
      EXPECT_EQ(m.desiredTwist(), Vec6::Zero());
    }
    m.engage(h);  // clutch released at h
    m.update(h, Vec6::Zero());
    EXPECT_LT((m.desired(0).p - held.p).norm(), 1e-15);
    EXPECT_LT(test::angleBetween(m.desired(0).q, held.q), 1e-12);
    const Vec3 step(0.01, 0.0, -0.02);
    m.update({h.p + step, h.q}, Vec6::Zero());
    EXPECT_LT((m.desired(0).p - held.p - 0.2 * p.q_W_D.toRotationMatrix() * step).norm(), 1e-12);
  }
}

// Velocity mode: after N ticks at a still handle, x_d moved by N·Δt·g·R_WD·dead(p_M).
TEST(TeleopMapping, VelocityModeIntegratesTheRateBeyondTheDeadband) {
  std::mt19937_64 rng(24);
  for (int trial = 0; trial < 100; ++trial) {
    TeleopMappingParams p;
    p.q_W_D = test::randomRotation(rng);
    p.velocity_gain_linear = std::uniform_real_distribution<double>(0.5, 4.0)(rng);
    p.velocity_gain_angular = std::uniform_real_distribution<double>(0.5, 3.0)(rng);
    p.max_speed_linear = 10.0;
    p.max_speed_angular = 10.0;
    const math::Pose x_d0 = test::randomPose(rng, 0.5, 2.0);
    TeleopMapping m = makeMapping(p, x_d0);
    m.setMode(TeleopMode::kVelocity, math::Pose{});
    m.engage(math::Pose{});
    const Vec3 d = test::randomUnit(rng) * std::uniform_real_distribution<double>(0.006, 0.05)(rng);
    const Vec3 phi = test::randomUnit(rng) * std::uniform_real_distribution<double>(0.06, 0.6)(rng);
    const math::Pose h{d, math::quatExp(phi)};
    const int n = 300;
    for (int k = 0; k < n; ++k) m.update(h, Vec6::Zero());
    const Mat3 R = p.q_W_D.toRotationMatrix();
    const Vec3 rate =
        p.velocity_gain_linear * (d.norm() - p.deadband_linear_m) * (R * d.normalized());
    EXPECT_LT((m.desired(0).p - x_d0.p - n * kDt * rate).norm(), 1e-12);
    const Vec3 w =
        p.velocity_gain_angular * (phi.norm() - p.deadband_angular_rad) * (R * phi.normalized());
    const Quat expected = math::quatExp(n * kDt * w) * x_d0.q;  // constant ω: exact
    EXPECT_LT(test::angleBetween(m.desired(0).q, expected), 1e-9);
    EXPECT_LT((m.desiredTwist().head<3>() - rate).norm(), 1e-12);
  }
}

TEST(TeleopMapping, VelocityModeHonoursTheDeadbandAndTheSpeedCaps) {
  std::mt19937_64 rng(25);
  TeleopMappingParams p;
  const math::Pose x_d0 = test::randomPose(rng, 0.5, 2.0);
  TeleopMapping m = makeMapping(p, x_d0);
  m.setMode(TeleopMode::kVelocity, math::Pose{});
  m.engage(math::Pose{});
  for (int k = 0; k < 500; ++k) {  // inside both deadbands: nothing moves
    const math::Pose h{test::randomVector(rng, 0.999 * p.deadband_linear_m),
                       math::quatExp(test::randomVector(rng, 0.999 * p.deadband_angular_rad))};
    m.update(h, Vec6::Zero());
  }
  EXPECT_EQ(m.desired(0).p, x_d0.p);
  EXPECT_LT(test::angleBetween(m.desired(0).q, x_d0.q), 1e-15);
  // Far out: the rate is capped.
  const math::Pose far{Vec3(0.5, 0.0, 0.0), math::quatExp(Vec3(0.0, 2.5, 0.0))};
  const Vec6 rate = m.velocityRate(far);
  EXPECT_NEAR(rate.head<3>().norm(), p.max_speed_linear, 1e-12);
  EXPECT_NEAR(rate.tail<3>().norm(), p.max_speed_angular, 1e-12);
  // The rate is continuous at the deadband edge.
  const Vec3 u = test::randomUnit(rng);
  EXPECT_LT(m.velocityRate({(p.deadband_linear_m + 1e-9) * u, Quat::Identity()}).norm(), 1e-8);
}

// Switching modes online at random instants, with the handle anywhere, never makes x_d jump: the
// per-tick change stays within what one tick of either mode can produce.
TEST(TeleopMapping, SwitchingModeOnlineDoesNotMoveTheTarget) {
  std::mt19937_64 rng(26);
  TeleopMappingParams p;
  p.translation_scale = 0.5;
  TeleopMapping m = makeMapping(p, test::randomPose(rng, 0.5, 2.0));
  math::Pose h = test::randomPose(rng, 0.03, 0.3);
  m.engage(h);
  std::uniform_int_distribution<int> coin(0, 49);
  int switches = 0;
  for (int k = 0; k < 5000; ++k) {
    math::Pose h_next = h;
    h_next.p = 0.04 * Vec3(std::sin(k * kDt * 2.0), std::cos(k * kDt * 1.3), 0.5);
    h_next.q = math::quatExp(Vec3(0.3 * std::sin(k * kDt), 0.2, 0.1));
    const math::Pose before = m.desired(0);
    if (coin(rng) == 0) {
      m.setMode(m.mode() == TeleopMode::kPosition ? TeleopMode::kVelocity : TeleopMode::kPosition,
                h_next);
      ++switches;
      EXPECT_EQ(m.desired(0).p, before.p);
    }
    m.update(h_next, Vec6::Zero());
    const double max_step_lin =
        std::max(p.translation_scale * (h_next.p - h.p).norm(), p.max_speed_linear * kDt);
    const double max_step_ang =
        std::max(test::angleBetween(h_next.q, h.q), p.max_speed_angular * kDt);
    EXPECT_LE((m.desired(0).p - before.p).norm(), max_step_lin + 1e-12) << "tick " << k;
    EXPECT_LE(test::angleBetween(m.desired(0).q, before.q), max_step_ang + 1e-9) << "tick " << k;
    h = h_next;
  }
  EXPECT_GT(switches, 50);
}

TEST(TeleopMapping, OneDeviceDrivesSeveralArmsWithTheSameDisplacement) {
  std::mt19937_64 rng(27);
  TeleopMappingParams p;
  TeleopMapping m;
  ASSERT_TRUE(m.configure(p).ok());
  std::array<math::Pose, link::kMaxArms> x0{test::randomPose(rng, 0.5, 2.0),
                                            test::randomPose(rng, 0.5, 2.0)};
  EXPECT_TRUE(m.reset(x0, link::kAllArms).ok());
  m.engage(math::Pose{});
  const math::Pose h = test::randomPose(rng, 0.05, 0.5);
  m.update(h, Vec6::Zero());
  for (int i = 0; i < link::kMaxArms; ++i) {
    const auto k = static_cast<std::size_t>(i);
    EXPECT_LT((m.desired(i).p - x0[k].p - h.p).norm(), 1e-12);
    EXPECT_LT(test::angleBetween(m.desired(i).q * x0[k].q.conjugate(), h.q), 1e-9);
  }
  // An arm that is not driven never moves.
  EXPECT_TRUE(m.reset(x0, 0x01).ok());
  m.engage(math::Pose{});
  m.update(h, Vec6::Zero());
  EXPECT_EQ(m.desired(1).p, x0[1].p);
}

TEST(TeleopMapping, AlignmentErrorComparesTheMappedHandleWithTheTarget) {
  std::mt19937_64 rng(28);
  for (int trial = 0; trial < 50; ++trial) {
    TeleopMappingParams p;
    p.q_W_D = test::randomRotation(rng);
    p.q_handle_ee = test::randomRotation(rng);
    const math::Pose x_d0 = test::randomPose(rng, 0.5, 3.0);
    TeleopMapping m = makeMapping(p, x_d0);
    // The handle orientation that lines up exactly: R_WD·R_M·R_he = R_d.
    const Quat aligned = p.q_W_D.conjugate() * x_d0.q * p.q_handle_ee.conjugate();
    EXPECT_LT(m.alignmentError({Vec3::Zero(), aligned}, 0), 1e-9);
    const double off = std::uniform_real_distribution<double>(0.01, 1.0)(rng);
    const Quat tilted = math::quatExp(off * test::randomUnit(rng)) * aligned;
    EXPECT_NEAR(m.alignmentError({Vec3::Zero(), tilted}, 0), off, 1e-9);
    // The helper computes the offset that makes a given handle orientation aligned.
    const Quat rest = test::randomRotation(rng, 0.5);
    TeleopMappingParams q = p;
    q.q_handle_ee = alignedHandleOffset(p.q_W_D, x_d0.q, rest);
    TeleopMapping n = makeMapping(q, x_d0);
    EXPECT_LT(n.alignmentError({Vec3::Zero(), rest}, 0), 1e-9);
  }
}

TEST(TeleopMapping, NonFiniteHandleLeavesTheTarget) {
  TeleopMapping m = makeMapping({}, math::Pose{});
  m.engage(math::Pose{});
  math::Pose bad;
  bad.p.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(m.update(bad, Vec6::Zero()));
  EXPECT_TRUE(m.desired(0).p.allFinite());
  EXPECT_EQ(m.desiredTwist(), Vec6::Zero());
  EXPECT_TRUE(std::isnan(m.alignmentError(bad, 0)));
}

}  // namespace
}  // namespace fictel::master
