#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <fictel/master/haptic_device.h>
#include <fictel/math/se3.h>
#include <fictel/sim/haptic_device_sim.h>
#include <fictel/sim/operator_hand.h>
#include <fictel/sim/sim_error.h>

#include "alloc_counter.h"

namespace fictel::sim {
namespace {

constexpr double kDt = 1e-3;

Vec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 v(n(rng), n(rng), n(rng));
  return v.normalized();
}

HapticDeviceSimParams frictionless() {
  HapticDeviceSimParams p;
  p.damping_linear = 0.0;
  p.damping_angular = 0.0;
  return p;
}

void push(HapticDeviceSim& dev, const Vec6& wrench, int ticks, const HandAction& hand = {}) {
  master::HapticDeviceCommand cmd;
  cmd.wrench_D = wrench;
  for (int k = 0; k < ticks; ++k) {
    dev.write(cmd);
    dev.step(hand);
  }
}

TEST(HapticDeviceSim, DefaultsAreSigma7AndValid) {
  HapticDeviceSimParams p;
  EXPECT_EQ(p.validate(), "");
  HapticDeviceSim dev;
  EXPECT_DOUBLE_EQ(dev.limits().workspace_radius_m, 0.075);
  EXPECT_DOUBLE_EQ(dev.limits().max_force_N, 12.0);
  EXPECT_DOUBLE_EQ(dev.limits().max_torque_Nm, 0.2);
  EXPECT_DOUBLE_EQ(dev.limits().max_gripper_force_N, 8.0);
}

TEST(HapticDeviceSim, ConfigureNamesTheBadField) {
  HapticDeviceSim dev;
  HapticDeviceSimParams p;
  p.mass_kg = 0.0;
  EXPECT_EQ(dev.configure(p).message(), "haptic_device.mass_kg (0) must be positive");
  p = {};
  p.stop_damping = -1.0;
  EXPECT_EQ(dev.configure(p).message(), "haptic_device.stop_damping (-1) must be >= 0");
  p = {};
  p.substeps = 0;
  EXPECT_EQ(dev.configure(p).message(), "haptic_device.substeps (0) must be >= 1");
  p = {};
  p.initial_pose_D.p = Vec3(0.1, 0.0, 0.0);
  EXPECT_NE(dev.configure(p).message().find("haptic_device.initial_pose_D.p"), std::string::npos);
  p = {};
  p.limits.max_force_N = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(dev.configure(p).message(), "haptic_device.limits.max_force_N (nan) must be finite");
  EXPECT_THROW(HapticDeviceSim{p}, SimError);
  EXPECT_DOUBLE_EQ(dev.params().mass_kg, 0.2);  // unchanged
}

// Without damping a constant force integrates exactly as F = m·a: v_N = a·N·dt, and the
// semi-implicit Euler position is a·dt²·N(N+1)/2 (→ ½·a·t² as dt → 0).
TEST(HapticDeviceSim, ConstantForceAcceleratesTheHandleAsFEqualsMA) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mag(0.5, 12.0), mass(0.05, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    HapticDeviceSimParams p = frictionless();
    p.mass_kg = mass(rng);
    HapticDeviceSim dev(p);
    const Vec3 f = mag(rng) * randomUnit(rng);
    const Vec3 a = f / p.mass_kg;
    // Stay inside the workspace: ½·|a|·T² < 0.07 m.
    const int n = static_cast<int>(std::floor(std::sqrt(2.0 * 0.07 / a.norm()) / kDt));
    Vec6 w;
    w << f, Vec3::Zero();
    push(dev, w, n);
    const double t = n * kDt;
    EXPECT_LT((dev.twist().head<3>() - a * t).norm(), 1e-12 * a.norm() * t + 1e-15);
    const Vec3 x_discrete = a * (kDt * kDt * n * (n + 1) / 2.0);
    EXPECT_LT((dev.pose().p - x_discrete).norm(), 1e-12);
    EXPECT_LT((dev.pose().p - 0.5 * a * t * t).norm(), a.norm() * kDt * t);  // O(dt)
    EXPECT_NEAR(dev.time(), t, 1e-12);
    EXPECT_EQ(dev.counters().force_saturations, 0u);
  }
}

TEST(HapticDeviceSim, ViscousDampingSettlesAtForceOverDamping) {
  HapticDeviceSimParams p;
  p.damping_linear = 5.0;
  HapticDeviceSim dev(p);
  Vec6 w = Vec6::Zero();
  w(1) = 0.5;
  push(dev, w, 400);  // time constant m/c = 40 ms, ten of them
  EXPECT_NEAR(dev.twist()(1), 0.5 / 5.0, 1e-5);
  EXPECT_LT(dev.pose().p.norm(), 0.075);
}

TEST(HapticDeviceSim, ConstantTorqueAcceleratesTheRotationAsTauEqualsIAlpha) {
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 10; ++trial) {
    HapticDeviceSimParams p = frictionless();
    HapticDeviceSim dev(p);
    const Vec3 axis = randomUnit(rng);
    const double tau = 0.01;
    const int n = 100;
    Vec6 w;
    w << Vec3::Zero(), tau * axis;
    push(dev, w, n);
    const double alpha = tau / p.inertia_kgm2;
    EXPECT_NEAR((dev.twist().tail<3>() - alpha * n * kDt * axis).norm(), 0.0, 1e-12);
    const Vec3 phi = math::quatLog(dev.pose().q);
    EXPECT_NEAR((phi - axis * (alpha * kDt * kDt * n * (n + 1) / 2.0)).norm(), 0.0, 1e-9);
    EXPECT_NEAR(dev.pose().q.norm(), 1.0, 1e-12);
  }
}

// Free rotation at a constant spatial ω (isotropic inertia: no gyroscopic term) is exp(ω·t)·R0.
TEST(HapticDeviceSim, FreeRotationFollowsTheExponentialMapOnSO3) {
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 10; ++trial) {
    HapticDeviceSimParams p = frictionless();
    p.rotation_limit_rad = 3.1;
    HapticDeviceSim dev(p);
    const Quat q0 = math::quatExp(0.5 * randomUnit(rng));
    const Vec3 omega = 0.8 * randomUnit(rng);
    Vec6 twist;
    twist << Vec3::Zero(), omega;
    ASSERT_TRUE(dev.setState({Vec3::Zero(), q0}, twist));
    const int n = 1000;
    push(dev, Vec6::Zero(), n);
    const Quat expected = math::quatExp(omega * (n * kDt)) * q0;
    EXPECT_LT(math::quatLog(expected * dev.pose().q.conjugate()).norm(), 1e-9);
    EXPECT_NEAR(dev.pose().q.norm(), 1.0, 1e-12);
  }
}

TEST(HapticDeviceSim, CommandIsSaturatedToTheLimitsAndCounted) {
  HapticDeviceSim dev;
  master::HapticDeviceCommand cmd;
  cmd.wrench_D << 20.0, 0.0, 0.0, 0.0, 0.0, 0.5;
  cmd.gripper_force_N = -10.0;
  dev.write(cmd);
  EXPECT_NEAR(dev.renderedWrench().head<3>().norm(), 12.0, 1e-12);
  EXPECT_NEAR(dev.renderedWrench()(0), 12.0, 1e-12);  // direction kept
  EXPECT_NEAR(dev.renderedWrench().tail<3>().norm(), 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(dev.renderedGripperForce(), -8.0);
  EXPECT_EQ(dev.counters().force_saturations, 1u);
  EXPECT_EQ(dev.counters().torque_saturations, 1u);
  EXPECT_EQ(dev.counters().gripper_saturations, 1u);
  cmd.wrench_D << 6.0, 6.0, 6.0, 0.1, 0.1, 0.1;  // |f| = 10.4 N, |τ| = 0.17 N·m: inside
  cmd.gripper_force_N = 2.0;
  dev.write(cmd);
  EXPECT_TRUE(dev.renderedWrench().isApprox(cmd.wrench_D));
  EXPECT_EQ(dev.counters().force_saturations, 1u);
  EXPECT_EQ(dev.counters().torque_saturations, 1u);
  cmd.wrench_D(2) = std::numeric_limits<double>::quiet_NaN();
  dev.write(cmd);
  EXPECT_EQ(dev.renderedWrench(), Vec6::Zero());
  EXPECT_EQ(dev.counters().command_faults, 1u);
  EXPECT_EQ(dev.counters().writes, 3u);
}

// The mechanical stop holds the handle inside the sphere although the operator pulls outward
// (toward a pose 0.2 m out) and the device pushes outward at full force. At rest the stop
// balances both: k_s·(r − R) = K_hand·(0.2 − r) + F, an independent closed form for r.
TEST(HapticDeviceSim, WorkspaceStopHoldsTheHandleWhenTheOperatorPullsOutward) {
  std::mt19937_64 rng(14);
  double worst = 0.0, worst_rest = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    HapticDeviceSim dev;
    OperatorHand hand;
    const Vec3 dir = randomUnit(rng);
    OperatorIntent intent;
    intent.pose_D.p = 0.2 * dir;
    master::HapticDeviceCommand cmd;
    cmd.wrench_D << 15.0 * dir, Vec3::Zero();  // saturated to 12 N
    double r_max = 0.0;
    for (int k = 0; k < 3000; ++k) {
      master::HapticDeviceState s;
      ASSERT_TRUE(dev.read(s));
      dev.write(cmd);
      dev.step(hand.update(intent, s));
      r_max = std::max(r_max, dev.pose().p.norm());
    }
    const double R = 0.075, ks = dev.params().stop_stiffness;
    const double K = hand.params().stiffness_linear, F = 12.0;
    const double r_rest = (ks * R + K * 0.2 + F) / (ks + K);
    EXPECT_NEAR(dev.pose().p.norm(), r_rest, 1e-6);
    EXPECT_LT(r_max, R + 0.006);  // a few millimetres of penetration, overshoot included
    worst = std::max(worst, r_max - R);
    worst_rest = std::max(worst_rest, dev.pose().p.norm() - R);
    EXPECT_GT(dev.counters().workspace_stop_ticks, 2000u);
    EXPECT_GT(dev.counters().force_saturations, 0u);
    // The hand feels the pull it exerts, pointing out.
    EXPECT_GT(hand.feltWrench().head<3>().dot(-dir), 0.0);
  }
  std::printf("[ figures  ] workspace stop: max penetration %.2f mm (impact), %.2f mm at rest\n",
              1e3 * worst, 1e3 * worst_rest);
}

TEST(HapticDeviceSim, RotationStopHoldsTheWristInsideItsCone) {
  std::mt19937_64 rng(15);
  double worst = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    HapticDeviceSim dev;
    OperatorHand hand;
    OperatorIntent intent;
    const Vec3 axis = randomUnit(rng);
    intent.pose_D.q = math::quatExp(2.5 * axis);  // 1.2 N·m at the stop: under the wrist cap
    double angle_max = 0.0;
    for (int k = 0; k < 3000; ++k) {
      master::HapticDeviceState s;
      ASSERT_TRUE(dev.read(s));
      dev.step(hand.update(intent, s));
      angle_max = std::max(angle_max, math::quatLog(dev.pose().q).norm());
    }
    const double lim = dev.params().rotation_limit_rad, k_rs = dev.params().rotation_stop_stiffness;
    const double K_r = hand.params().stiffness_angular;
    const double at_rest = (k_rs * lim + K_r * 2.5) / (k_rs + K_r);  // torque balance
    EXPECT_NEAR(math::quatLog(dev.pose().q).norm(), at_rest, 1e-4);
    EXPECT_LT(angle_max, lim + 0.15);
    worst = std::max(worst, angle_max - lim);
  }
  std::printf("[ figures  ] wrist stop: max overshoot %.3f rad\n", worst);
}

TEST(HapticDeviceSim, GraspFollowsTheFingersAndStaysInItsRange) {
  HapticDeviceSim dev;
  OperatorHand hand;
  OperatorIntent intent;
  intent.grasp = 1.0;
  master::HapticDeviceState s;
  for (int k = 0; k < 1000; ++k) {
    dev.read(s);
    dev.step(hand.update(intent, s));
    ASSERT_GE(dev.grasp(), 0.0);
    ASSERT_LE(dev.grasp(), 1.0);
  }
  EXPECT_GT(dev.grasp(), 0.97);
  // The gripper force pushes the fingers open against a relaxed hand.
  intent.grasp = 0.5;
  master::HapticDeviceCommand cmd;
  cmd.gripper_force_N = 3.0;
  for (int k = 0; k < 2000; ++k) {
    dev.read(s);
    dev.write(cmd);
    dev.step(hand.update(intent, s));
  }
  // Balance: K_g·L·(0.5 − s) = 3 N.
  const double L = hand.params().gripper_travel_m;
  EXPECT_NEAR(dev.grasp(), 0.5 - 3.0 / (hand.params().grasp_stiffness * L), 1e-3);
}

TEST(HapticDeviceSim, TheHandFeelsWhatTheDeviceRendersAtRest) {
  std::mt19937_64 rng(16);
  for (int trial = 0; trial < 10; ++trial) {
    HapticDeviceSim dev;
    OperatorHand hand;
    OperatorIntent intent;
    intent.pose_D.p = 0.03 * randomUnit(rng);
    master::HapticDeviceCommand cmd;
    cmd.wrench_D << 4.0 * randomUnit(rng), 0.05 * randomUnit(rng);
    master::HapticDeviceState s;
    for (int k = 0; k < 3000; ++k) {
      dev.read(s);
      dev.write(cmd);
      dev.step(hand.update(intent, s));
    }
    EXPECT_LT((hand.feltWrench() - cmd.wrench_D).norm(), 1e-6);
    // The rendered force displaces the handle from the intended pose by F/K.
    EXPECT_LT(
        (dev.pose().p - intent.pose_D.p - cmd.wrench_D.head<3>() / hand.params().stiffness_linear)
            .norm(),
        1e-7);
  }
}

TEST(HapticDeviceSim, RunsAreDeterministic) {
  const auto run = [] {
    HapticDeviceSim dev;
    OperatorHand hand;
    KeyframeScript script({{0.0, {}, 0.0, 0},
                           {0.5,
                            {Vec3(0.05, 0.02, -0.01), math::quatExp(Vec3(0.2, 0.1, 0.0))},
                            1.0,
                            master::kButtonEngage},
                           {1.0, {Vec3(0.1, 0.0, 0.0), Quat::Identity()}, 0.3, 0}});
    master::HapticDeviceState s;
    master::HapticDeviceCommand cmd;
    for (int k = 0; k < 1200; ++k) {
      dev.read(s);
      cmd.wrench_D << -50.0 * s.pose_D_handle.p, -0.1 * math::quatLog(s.pose_D_handle.q);
      dev.write(cmd);
      dev.step(hand.update(script.at(s.time_s), s));
    }
    return std::make_pair(dev.pose(), dev.twist());
  };
  const auto a = run(), b = run();
  EXPECT_EQ(a.first.p, b.first.p);
  EXPECT_EQ(a.first.q.coeffs(), b.first.q.coeffs());
  EXPECT_EQ(a.second, b.second);
}

TEST(HapticDeviceSim, NonFiniteInputsAreRefusedAndInjectedReadFaultsShowUp) {
  HapticDeviceSim dev;
  HandAction bad;
  bad.wrench_D(0) = std::numeric_limits<double>::infinity();
  dev.step(bad);
  EXPECT_EQ(dev.counters().hand_faults, 1u);
  EXPECT_TRUE(dev.pose().p.allFinite());
  EXPECT_FALSE(dev.setState({Vec3(std::nan(""), 0, 0), Quat::Identity()}, Vec6::Zero()));
  dev.injectNonFiniteRead(true);
  master::HapticDeviceState s;
  ASSERT_TRUE(dev.read(s));
  EXPECT_FALSE(s.pose_D_handle.p.allFinite());
  dev.injectNonFiniteRead(false);
  dev.read(s);
  EXPECT_TRUE(s.pose_D_handle.p.allFinite());
}

TEST(HapticDeviceSim, StepReadWriteHandAndScriptDoNotAllocate) {
  HapticDeviceSim dev;
  OperatorHand hand;
  KeyframeScript script({{0.0, {}, 0.0, 0}, {1.0, {Vec3(0.2, 0, 0), Quat::Identity()}, 1.0, 3}});
  master::HapticDeviceState s;
  master::HapticDeviceCommand cmd;
  cmd.wrench_D << 20.0, 0, 0, 0, 0, 1.0;
  testing::AllocationGuard guard;
  for (int k = 0; k < 2000; ++k) {
    dev.read(s);
    dev.write(cmd);
    dev.step(hand.update(script.at(s.time_s), s));
  }
  EXPECT_EQ(guard.count(), 0u);
}

TEST(OperatorHand, ConfigureNamesTheBadField) {
  OperatorHand hand;
  OperatorHandParams p;
  p.stiffness_linear = -3.0;
  EXPECT_EQ(hand.configure(p).message(), "operator_hand.stiffness_linear (-3) must be positive");
  p = {};
  p.damping_angular = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(hand.configure(p).message(), "operator_hand.damping_angular (nan) must be finite");
}

TEST(OperatorHand, IsASpringDamperTowardTheIntentCappedAtHumanStrength) {
  std::mt19937_64 rng(17);
  OperatorHand hand;
  const OperatorHandParams& p = hand.params();
  for (int trial = 0; trial < 50; ++trial) {
    OperatorIntent intent;
    intent.pose_D = {0.02 * randomUnit(rng), math::quatExp(0.3 * randomUnit(rng))};
    intent.twist_D << 0.1 * randomUnit(rng), 0.5 * randomUnit(rng);
    master::HapticDeviceState s;
    s.pose_D_handle = {0.02 * randomUnit(rng), math::quatExp(0.3 * randomUnit(rng))};
    s.twist_D_handle << 0.1 * randomUnit(rng), 0.5 * randomUnit(rng);
    const HandAction a = hand.update(intent, s);
    const Vec3 f = p.stiffness_linear * (intent.pose_D.p - s.pose_D_handle.p) +
                   p.damping_linear * (intent.twist_D.head<3>() - s.twist_D_handle.head<3>());
    const Mat3 dR = intent.pose_D.rotation() * s.pose_D_handle.rotation().transpose();
    const Eigen::AngleAxisd aa(dR);
    const Vec3 tau = p.stiffness_angular * aa.angle() * aa.axis() +
                     p.damping_angular * (intent.twist_D.tail<3>() - s.twist_D_handle.tail<3>());
    EXPECT_LT((a.wrench_D.head<3>() - f).norm(), 1e-12);
    EXPECT_LT((a.wrench_D.tail<3>() - tau).norm(), 1e-9);
  }
  OperatorIntent far;
  far.pose_D.p = Vec3(1.0, 0.0, 0.0);
  const HandAction a = hand.update(far, master::HapticDeviceState{});
  EXPECT_NEAR(a.wrench_D.head<3>().norm(), p.max_force_N, 1e-12);
  far.pose_D.p = Vec3(std::nan(""), 0.0, 0.0);
  EXPECT_EQ(hand.update(far, master::HapticDeviceState{}).wrench_D, Vec6::Zero());
  EXPECT_EQ(hand.faultCount(), 1u);
}

TEST(KeyframeScript, InterpolatesPosesGraspAndStepsButtons) {
  const Quat q1 = math::quatExp(Vec3(0.0, 0.0, 0.8));
  KeyframeScript script({{1.0, {Vec3(0, 0, 0), Quat::Identity()}, 0.0, 1},
                         {3.0, {Vec3(0.04, -0.02, 0.0), q1}, 1.0, 2}});
  EXPECT_EQ(script.at(0.0).pose_D.p, Vec3::Zero());  // before the first: held
  EXPECT_EQ(script.at(0.0).buttons, 1u);
  const OperatorIntent mid = script.at(2.0);
  EXPECT_LT((mid.pose_D.p - Vec3(0.02, -0.01, 0.0)).norm(), 1e-15);
  EXPECT_NEAR(math::quatLog(mid.pose_D.q).z(), 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(mid.grasp, 0.5);
  EXPECT_EQ(mid.buttons, 1u);
  EXPECT_EQ(script.at(3.5).buttons, 2u);
  EXPECT_EQ(script.at(3.5).pose_D.p, Vec3(0.04, -0.02, 0.0));
  // The intended twist is the rate of the intended pose (central difference).
  const double h = 1e-6;
  const OperatorIntent a = script.at(2.0 - h), b = script.at(2.0 + h);
  EXPECT_LT(((b.pose_D.p - a.pose_D.p) / (2 * h) - mid.twist_D.head<3>()).norm(), 1e-6);
  EXPECT_LT(
      (math::quatLog(b.pose_D.q * a.pose_D.q.conjugate()) / (2 * h) - mid.twist_D.tail<3>()).norm(),
      1e-6);
  KeyframeScript bad;
  EXPECT_EQ(bad.configure({{1.0, {}, 0.0, 0}, {1.0, {}, 0.0, 0}}).message(),
            "keyframes[1].time_s must be greater than the previous keyframe's");
  EXPECT_EQ(bad.configure({{0.0, {}, 1.5, 0}}).message(), "keyframes[0].grasp must be in [0, 1]");
}

}  // namespace
}  // namespace fictel::sim
