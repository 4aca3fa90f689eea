// The safety envelope in the motion adaptation, on the MuJoCo Panda: bad envelopes are refused by
// name; whatever the operator asks (targets far outside the box, through a forbidden sphere, NaN
// now and then), the adapted tool position never leaves the allowed set by more than the step's
// second-order excess; a target outside ends at the closest allowed point (the box face, the
// sphere's surface) and one inside is reached as without an envelope; a pose reset outside is
// never moved further out and comes back in; the 1 kHz update still allocates nothing.
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include <fictel/replica/motion_adaptation.h>
#include <fictel/replica/motion_adaptation_terms.h>

#include "alloc_counter.h"
#include "motion_adaptation_test_support.h"

namespace fictel::replica {
namespace {

// Below this the adapted pose counts as inside: the linearised rows leave an O(Δq²) excess per
// step (|Δq_i| ≤ 2.4 mrad at 1 kHz: ½|Δq|²·|∂²p/∂q²| ≈ 16 µm; 11 µm measured), pulled back the
// next tick.
constexpr double kExcess_m = 2e-5;

struct Rig {
  robot::MujocoArmModel model{test::pandaPath()};
  robot::ArmData data = model.makeData();
  MotionAdaptation ma;
  explicit Rig(const WorkspaceEnvelope& env, const JointVec& q0 = robot::panda::kHome) {
    MotionAdaptationParams p;
    p.envelope = env;
    EXPECT_TRUE(ma.configure(p, model.limits(), model));
    EXPECT_TRUE(ma.reset(model, data, q0));
  }
  const Vec3& p() const { return ma.output().x_adapted.p; }
  // Runs `ticks` towards the target, returning the smallest clearance met.
  double drive(const math::Pose& target, int ticks, const WorkspaceEnvelope& env) {
    double worst = std::numeric_limits<double>::infinity();
    for (int k = 0; k < ticks; ++k) {
      const MotionAdaptationOutput& o = ma.update(model, data, target);
      EXPECT_EQ(o.status, MotionAdaptationStatus::ok) << k;
      worst = std::min(worst, env.clearance(o.x_adapted.p));
    }
    return worst;
  }
};

math::Pose homePose() {
  robot::MujocoArmModel m(test::pandaPath());
  robot::ArmData d = m.makeData();
  m.compute(robot::panda::kHome, JointVec::Zero(), d);
  return d.sitePose(m.siteId("ee"));
}

// A box 10 cm around the home tool position and a sphere beside it.
WorkspaceEnvelope envelopeAround(const Vec3& home) {
  WorkspaceEnvelope env;
  env.box = true;
  env.box_min = home - Vec3(0.1, 0.1, 0.1);
  env.box_max = home + Vec3(0.1, 0.1, 0.1);
  env.forbidden.push_back({home + Vec3(0.0, 0.06, -0.02), 0.03});
  return env;
}

WorkspaceEnvelope boxOnly(WorkspaceEnvelope env) {
  env.forbidden.clear();
  return env;
}

TEST(WorkspaceEnvelope, BadEnvelopesAreRefusedByName) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  WorkspaceEnvelope env;
  EXPECT_EQ(env.validate("safety"), "");
  env.box = true;  // min = max = 0
  EXPECT_NE(env.validate("safety").find("safety.workspace.min[0] must be below"),
            std::string::npos);
  env.box_max = Vec3(1, 1, 1);
  env.box_min = Vec3(0, nan, 0);
  EXPECT_NE(env.validate("safety").find("safety.workspace.min[1]"), std::string::npos);
  env.box_min.setZero();
  env.forbidden.push_back({Vec3(0.5, 0, 0.5), 0.0});
  EXPECT_NE(env.validate("safety").find("safety.forbidden_spheres[0] radius"), std::string::npos);
  env.forbidden[0].radius = 0.1;
  EXPECT_EQ(env.validate("safety"), "");
  env.forbidden.resize(WorkspaceEnvelope::kMaxForbidden + 1, env.forbidden[0]);
  EXPECT_NE(env.validate("safety").find("at most 8"), std::string::npos);
  MotionAdaptationParams p;
  p.envelope = env;
  EXPECT_NE(p.validate().find("motion_adaptation.envelope.forbidden_spheres"), std::string::npos);
}

TEST(WorkspaceEnvelope, ClearanceIsSignedDistanceToTheAllowedSet) {
  WorkspaceEnvelope env;
  EXPECT_EQ(env.clearance(Vec3(9, 9, 9)), std::numeric_limits<double>::infinity());
  env.box = true;
  env.box_min = Vec3(0, 0, 0);
  env.box_max = Vec3(1, 2, 3);
  EXPECT_DOUBLE_EQ(env.clearance(Vec3(0.5, 1, 1)), 0.5);
  EXPECT_DOUBLE_EQ(env.clearance(Vec3(1.2, 1, 1)), -0.2);
  env.forbidden.push_back({Vec3(0.5, 1, 1), 0.25});
  EXPECT_DOUBLE_EQ(env.clearance(Vec3(0.5, 1, 1)), -0.25);
  EXPECT_DOUBLE_EQ(env.clearance(Vec3(0.5, 1.4, 1)), std::min(0.5, 0.4 - 0.25));
}

TEST(WorkspaceEnvelope, NoTargetTakesTheAdaptedToolOutOfTheAllowedSet) {
  const math::Pose home = homePose();
  const WorkspaceEnvelope env = envelopeAround(home.p);
  Rig rig(env);
  std::mt19937 rng(5);
  double worst = std::numeric_limits<double>::infinity(), worst_box = worst, max_step = 0.0;
  int box_bound = 0, sphere_bound = 0;
  for (int trial = 0; trial < 40; ++trial) {
    // Targets up to 40 cm away (mostly outside the box), some through the sphere.
    math::Pose target = test::randomNearbyPose(rng, home, 0.4, 0.3);
    if (trial % 4 == 0) target.p = env.forbidden[0].center + 0.02 * test::randomUnit(rng);
    for (int k = 0; k < 400; ++k) {
      math::Pose t = target;
      if (k % 97 == 13) t.p.x() = std::numeric_limits<double>::quiet_NaN();  // rejected, held
      const Vec3 before = rig.p();
      const MotionAdaptationOutput& o = rig.ma.update(rig.model, rig.data, t);
      ASSERT_EQ(o.status, MotionAdaptationStatus::ok);
      worst = std::min(worst, env.clearance(o.x_adapted.p));
      worst_box = std::min(worst_box, boxOnly(env).clearance(o.x_adapted.p));
      max_step = std::max(max_step, (o.x_adapted.p - before).norm());
      box_bound += (o.active.envelope & 0x7) != 0;
      sphere_bound += (o.active.envelope & 0x8) != 0;
    }
  }
  // The box's faces are flat: only the Jacobian's change within a step is left over. A sphere's
  // row is its tangent plane: a step s along it ends s²/2r inside, pulled back the next tick.
  EXPECT_GE(worst_box, -kExcess_m);
  const double r = env.forbidden[0].radius;
  EXPECT_GE(worst, -(max_step * max_step / (2.0 * r) + kExcess_m)) << "max step " << max_step;
  std::printf(
      "worst clearance %.3g m (box %.3g m), largest step %.3g m, box rows bound on %d "
      "ticks, the sphere's on %d\n",
      worst, worst_box, max_step, box_bound, sphere_bound);
  EXPECT_GT(box_bound, 100);  // the rows did bind: the property was exercised
  EXPECT_GT(sphere_bound, 100);
}

TEST(WorkspaceEnvelope, ATargetOutsideEndsAtTheClosestAllowedPoint) {
  const math::Pose home = homePose();
  const WorkspaceEnvelope env = envelopeAround(home.p);
  {  // 5 cm beyond the box's +x face, orientation kept: the face, at the target's y and z
    Rig rig(env);
    math::Pose target = home;
    target.p += Vec3(0.15, 0.02, 0.03);
    EXPECT_GE(rig.drive(target, 3000, env), -kExcess_m);
    EXPECT_NEAR(rig.p().x(), env.box_max.x(), 1e-4);
    EXPECT_NEAR(rig.p().y(), target.p.y(), 1e-3);
    EXPECT_NEAR(rig.p().z(), target.p.z(), 1e-3);
  }
  {  // at the sphere's centre, approached from the home side: stops on its surface
    Rig rig(env);
    math::Pose target = home;
    target.p = env.forbidden[0].center;
    EXPECT_GE(rig.drive(target, 3000, env), -kExcess_m);
    EXPECT_NEAR((rig.p() - env.forbidden[0].center).norm(), env.forbidden[0].radius, 1e-3);
  }
  {  // inside and clear of the sphere: reached as if there were no envelope
    Rig rig(env);
    math::Pose target = home;
    target.p += Vec3(0.05, -0.05, 0.05);
    rig.drive(target, 3000, env);
    EXPECT_LT((rig.p() - target.p).norm(), 1e-4);
    EXPECT_EQ(rig.ma.output().active.envelope, 0);
  }
}

TEST(WorkspaceEnvelope, APoseResetOutsideIsNeverMovedFurtherOutAndComesBack) {
  const math::Pose home = homePose();
  WorkspaceEnvelope env;  // a box whose +x face lies 3 cm behind the home tool
  env.box = true;
  env.box_min = home.p - Vec3(0.3, 0.3, 0.3);
  env.box_max = home.p + Vec3(-0.03, 0.3, 0.3);
  Rig rig(env);
  math::Pose away = home;
  away.p.x() += 0.1;  // asked further out: held where it is
  double x = rig.p().x();
  for (int k = 0; k < 500; ++k) {
    rig.ma.update(rig.model, rig.data, away);
    ASSERT_LE(rig.p().x(), x + kExcess_m) << k;
    x = std::min(x, rig.p().x());
  }
  math::Pose back = home;
  back.p.x() -= 0.06;  // asked inside: comes in and stays
  rig.drive(back, 3000, env);
  EXPECT_LT((rig.p() - back.p).norm(), 1e-4);
}

// Angle [rad] between two orientations.
double angleBetween(const Quat& a, const Quat& b) {
  return 2.0 * std::acos(std::min(1.0, std::abs(a.dot(b))));
}

TEST(WorkspaceEnvelope, TheToolSpeedScaleIsTheLargestWithinBothBounds) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  const double dt = 1e-3, v = 0.1, w = 0.5;
  int scaled = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    Jacobian jac;
    JointVec dq;
    for (int i = 0; i < 6 * kArmDof; ++i) jac.data()[i] = n(rng);
    for (int i = 0; i < kArmDof; ++i) dq[i] = 4e-5 * n(rng);
    const double s = toolSpeedScale(jac, dq, dt, v, w);
    const Vec6 dx = jac * (s * dq);
    ASSERT_GT(s, 0.0);
    ASSERT_LE(s, 1.0);
    EXPECT_LE(dx.head<3>().norm(), v * dt * (1.0 + 1e-12));
    EXPECT_LE(dx.tail<3>().norm(), w * dt * (1.0 + 1e-12));
    if (s < 1.0) {  // the largest: one of the bounds is met with equality
      ++scaled;
      EXPECT_NEAR(std::max(dx.head<3>().norm() / v, dx.tail<3>().norm() / w), dt, 1e-15);
    }
    EXPECT_EQ(toolSpeedScale(jac, dq, dt, 0.0, 0.0), 1.0);  // no bound
  }
  EXPECT_GT(scaled, 100);
  EXPECT_LT(scaled, 900);
}

// A clinician's tool speed bound holds whatever the target (far jumps, across the forbidden
// sphere, whose surface the pose would otherwise race around at the joints' speed), and the
// targets are still reached, later.
TEST(WorkspaceEnvelope, TheAdaptedToolNeverMovesFasterThanTheSpeedBound) {
  const math::Pose home = homePose();
  WorkspaceEnvelope env = envelopeAround(home.p);
  const double dt = MotionAdaptationParams{}.dt;
  // The fastest the same targets move the tool without a bound.
  const auto fastest = [&](const WorkspaceEnvelope& e, int& bound_ticks, double& miss) {
    Rig rig(e);
    std::mt19937 rng(11);
    double v_max = 0.0, w_max = 0.0;
    bound_ticks = 0;
    miss = 0.0;
    for (int trial = 0; trial < 12; ++trial) {
      math::Pose target = test::randomNearbyPose(rng, home, 0.15, 0.5);
      if (trial % 3 == 0) {  // straight across the sphere, to its far side
        const ForbiddenSphere& s = e.forbidden[0];
        target.p = s.center + (s.center - rig.p()).normalized() * (s.radius + 0.01);
      }
      for (int k = 0; k < 4000; ++k) {
        const math::Pose before = rig.ma.output().x_adapted;
        const MotionAdaptationOutput& o = rig.ma.update(rig.model, rig.data, target);
        EXPECT_EQ(o.status, MotionAdaptationStatus::ok);
        v_max = std::max(v_max, (o.x_adapted.p - before.p).norm() / dt);
        w_max = std::max(w_max, angleBetween(o.x_adapted.q, before.q) / dt);
        bound_ticks += o.active.tool_speed;
      }
      if (trial % 3 != 0 && e.clearance(target.p) > 0.0) {
        miss = std::max(miss, math::poseError(target, rig.ma.output().x_adapted).norm());
      }
    }
    return std::make_pair(v_max, w_max);
  };
  int bound_ticks = 0;
  double miss = 0.0;
  const auto [v_free, w_free] = fastest(env, bound_ticks, miss);
  EXPECT_EQ(bound_ticks, 0);
  env.max_speed = 0.1;
  env.max_angular_speed = 0.5;
  ASSERT_EQ(env.validate("safety"), "");
  const auto [v, w] = fastest(env, bound_ticks, miss);
  std::printf(
      "tool speed %.3f m/s, %.3f rad/s without the bound; %.6f m/s, %.6f rad/s with it "
      "(bound on %d ticks); the farthest reachable target missed by %.2g\n",
      v_free, w_free, v, w, bound_ticks, miss);
  EXPECT_GT(v_free, 3.0 * env.max_speed);  // the same targets, unbounded: much faster
  EXPECT_GT(w_free, 1.5 * env.max_angular_speed);
  // The bound is on the linearised step; the pose itself moves by it up to second order (the
  // Jacobian's change over a step of ~0.1 mrad: 0.05 % measured).
  EXPECT_LE(v, env.max_speed * 1.002);
  EXPECT_LE(w, env.max_angular_speed * 1.002);
  EXPECT_GT(bound_ticks, 1000);
  EXPECT_LT(miss, 1e-3);  // 4 s is enough to get there at the bounded speed
}

TEST(WorkspaceEnvelope, ABadToolSpeedBoundIsRefusedByName) {
  WorkspaceEnvelope env;
  env.max_speed = -0.1;
  EXPECT_NE(env.validate("safety").find("safety.max_tool_speed_m_s"), std::string::npos);
  env.max_speed = std::numeric_limits<double>::infinity();
  EXPECT_NE(env.validate("safety").find("safety.max_tool_speed_m_s"), std::string::npos);
  env.max_speed = 0.25;
  env.max_angular_speed = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(env.validate("safety").find("safety.max_tool_angular_speed_rad_s"), std::string::npos);
  env.max_angular_speed = 0.0;
  EXPECT_EQ(env.validate("safety"), "");
}

TEST(WorkspaceEnvelope, TheUpdateWithAnEnvelopeAllocatesNothing) {
  const math::Pose home = homePose();
  WorkspaceEnvelope env = envelopeAround(home.p);
  env.max_speed = 0.1;  // the speed bound's step scaling too
  Rig rig(env);
  std::mt19937 rng(9);
  fictel::testing::AllocationGuard guard;
  for (int k = 0; k < 2000; ++k) {
    rig.ma.update(rig.model, rig.data, test::randomNearbyPose(rng, home, 0.3, 0.2));
  }
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace fictel::replica
