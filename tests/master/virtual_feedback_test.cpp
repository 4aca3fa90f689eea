#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <fictel/master/haptic_gain.h>
#include <fictel/master/virtual_feedback.h>

#include "master_test_support.h"

namespace fictel::master {
namespace {

using link::TeleopMode;
constexpr double kDt = 1e-3;

VirtualFeedback makeFeedback(const VirtualFeedbackParams& p, const Mat3& R_WD = Mat3::Identity(),
                             double scale = 1.0) {
  VirtualFeedback cm;
  EXPECT_TRUE(cm.configure(p, kSigma7Limits, R_WD, scale).ok());
  return cm;
}

// Parameters under which the feedback terms pass straight through (no filters, no ramps).
VirtualFeedbackParams directParams() {
  VirtualFeedbackParams p;
  p.h_e_filter_s = 0.0;
  p.replica_limit_filter_s = 0.0;
  p.haptic_ramp_s = 0.0;
  p.centring_ramp_s = 0.0;
  return p;
}

VirtualFeedbackInput teleopInput() {
  VirtualFeedbackInput in;
  in.teleoperating = true;
  in.has_feedback = true;
  in.feedback_age_s = 0.0;
  in.grasp = 1.0;
  return in;
}

TEST(VirtualFeedback, ConfigureNamesTheBadField) {
  VirtualFeedback cm;
  VirtualFeedbackParams p;
  p.boundary_onset_m = 0.08;
  EXPECT_EQ(cm.configure(p, kSigma7Limits, Mat3::Identity(), 1.0).message(),
            "virtual_feedback.boundary_onset_m (0.08) must be below the device workspace radius");
  p = {};
  p.torque_scale = 1.5;
  EXPECT_EQ(cm.configure(p, kSigma7Limits, Mat3::Identity(), 1.0, "master.feedback").message(),
            "master.feedback.torque_scale (1.5) must be in [0, 1]");
  p = {};
  p.centring.linear.k0 = -1.0;
  EXPECT_EQ(cm.configure(p, kSigma7Limits, Mat3::Identity(), 1.0).message(),
            "virtual_feedback.centring.linear.stiffness (-1) must be positive");
  p = {};
  p.k_h.grasp_at_full = 0.05;
  EXPECT_EQ(cm.configure(p, kSigma7Limits, Mat3::Identity(), 1.0).message(),
            "virtual_feedback.k_h.grasp_at_full (0.05) must be in (grasp_at_zero, 1]");
  p = {};
  p.fade.timeout_s = 0.0;
  EXPECT_EQ(cm.configure(p, kSigma7Limits, Mat3::Identity(), 1.0).message(),
            "virtual_feedback.fade.timeout_s (0) must be positive");
  EXPECT_NE(cm.configure({}, kSigma7Limits, 2.0 * Mat3::Identity(), 1.0).message().find("R_WD"),
            std::string::npos);
}

TEST(VirtualFeedback, CentringSpringIsLoweredToTheDeviceLimits) {
  VirtualFeedback cm = makeFeedback({});
  EXPECT_DOUBLE_EQ(cm.centring().params().linear.max_force, 12.0);
  EXPECT_DOUBLE_EQ(cm.centring().params().angular.max_force, 0.2);
  EXPECT_DOUBLE_EQ(cm.centring().params().linear.k0, 100.0);  // published
  EXPECT_DOUBLE_EQ(cm.centring().params().damping_linear, 2.5);
}

// Random walks through every input, every mode and state: the total never exceeds the device
// limits and is always finite.
TEST(VirtualFeedback, NeverExceedsTheDeviceLimits) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int saturated = 0;
  for (int trial = 0; trial < 40; ++trial) {
    VirtualFeedbackParams p;
    p.damping_linear = 20.0 * u(rng);
    p.damping_angular = 0.05 * u(rng);
    p.force_scale = u(rng);
    p.torque_scale = u(rng);
    VirtualFeedback cm =
        makeFeedback(p, test::randomRotation(rng).toRotationMatrix(), 0.1 + u(rng));
    VirtualFeedbackInput in = teleopInput();
    math::Pose h{test::randomVector(rng, 0.08), test::randomRotation(rng, 1.2)};
    for (int k = 0; k < 2000; ++k) {
      if (k % 200 == 0) {
        in.mode = u(rng) < 0.5 ? TeleopMode::kPosition : TeleopMode::kVelocity;
        in.teleoperating = u(rng) < 0.7;
        in.replica_at_limit = u(rng) < 0.5;
        in.h_e_W << test::randomVector(rng, 200.0), test::randomVector(rng, 30.0);
        in.lag_p_W = test::randomVector(rng, 0.3);
        in.lag_r_W = test::randomVector(rng, 2.0);
        in.grasp = u(rng);
        in.feedback_age_s = 0.6 * u(rng);
      }
      in.twist_D << test::randomVector(rng, 1.0), test::randomVector(rng, 6.0);
      h = math::integrateTwist(h, in.twist_D, kDt);
      if (h.p.norm() > 0.09) h.p *= 0.09 / h.p.norm();
      in.handle_D = h;
      VirtualFeedbackOutput out;
      cm.update(in, out);
      ASSERT_TRUE(out.wrench_D.allFinite());
      ASSERT_LE(out.wrench_D.head<3>().norm(), 12.0 + 1e-12);
      ASSERT_LE(out.wrench_D.tail<3>().norm(), 0.2 + 1e-12);
      saturated += out.saturated ? 1 : 0;
    }
  }
  EXPECT_GT(saturated, 1000);  // the inputs did push against the limits
}

TEST(VirtualFeedback, ZeroHapticGainRemovesTheReplicaWrench) {
  std::mt19937_64 rng(32);
  VirtualFeedbackParams p = directParams();
  for (int trial = 0; trial < 50; ++trial) {
    VirtualFeedback with = makeFeedback(p, test::randomRotation(rng).toRotationMatrix());
    VirtualFeedback without = with;
    VirtualFeedbackInput in = teleopInput();
    in.grasp = p.k_h.grasp_at_zero * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    in.handle_D = test::randomPose(rng, 0.07, 0.5);
    in.twist_D << test::randomVector(rng, 0.2), test::randomVector(rng, 1.0);
    in.h_e_W << test::randomVector(rng, 30.0), test::randomVector(rng, 5.0);
    VirtualFeedbackInput in0 = in;
    in0.h_e_W.setZero();
    VirtualFeedbackOutput a, b;
    with.update(in, a);
    without.update(in0, b);
    EXPECT_DOUBLE_EQ(a.k_h, 0.0);
    EXPECT_EQ(a.haptic_D, Vec6::Zero());
    EXPECT_EQ(a.wrench_D, b.wrench_D);
    // The K_H switch off does the same at any grasp.
    in.grasp = 1.0;
    in.haptic_feedback = false;
    with.update(in, a);
    EXPECT_EQ(a.haptic_D, Vec6::Zero());
  }
}

TEST(HapticGain, IsMonotoneInTheGraspAndSpansZeroToMax) {
  std::mt19937_64 rng(33);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    HapticGainParams p;
    p.grasp_at_zero = 0.4 * u(rng);
    p.grasp_at_full = p.grasp_at_zero + 1e-3 + (1.0 - p.grasp_at_zero - 1e-3) * u(rng);
    p.exponent = 0.2 + 3.0 * u(rng);
    p.k_h_max = 0.05 + 0.95 * u(rng);
    ASSERT_EQ(p.validate(), "");
    double prev = -1.0;
    for (int i = 0; i <= 1000; ++i) {
      const double k = hapticGain(p, i / 1000.0);
      ASSERT_GE(k, prev);
      ASSERT_GE(k, 0.0);
      ASSERT_LE(k, p.k_h_max);
      prev = k;
    }
    EXPECT_DOUBLE_EQ(hapticGain(p, p.grasp_at_zero), 0.0);
    EXPECT_DOUBLE_EQ(hapticGain(p, p.grasp_at_full), p.k_h_max);
  }
  HapticGainParams fixed;
  fixed.from_grasp = false;
  fixed.fixed = 0.3;
  EXPECT_DOUBLE_EQ(hapticGain(fixed, 0.0), 0.3);
  EXPECT_DOUBLE_EQ(hapticGain(HapticGainParams{}, std::nan("")), 0.0);
}

// h_e (environment on the replica, in W) reaches the handle as K_H·S·R_WDᵀ·h_e: the operator is
// pushed the way the environment pushes the replica. Cross-checked with an axis-angle matrix.
TEST(VirtualFeedback, ReplicaWrenchIsRotatedIntoTheDeviceFrameAndScaled) {
  std::mt19937_64 rng(34);
  for (int trial = 0; trial < 100; ++trial) {
    const Vec3 axis = test::randomUnit(rng);
    const double angle = std::uniform_real_distribution<double>(-3.0, 3.0)(rng);
    const Mat3 R_WD = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    VirtualFeedbackParams p = directParams();
    p.boundary_enabled = false;
    p.force_scale = 0.5;
    VirtualFeedback cm = makeFeedback(p, R_WD);
    VirtualFeedbackInput in = teleopInput();
    in.grasp = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    in.h_e_W << test::randomVector(rng, 10.0), test::randomVector(rng, 8.0);
    VirtualFeedbackOutput out;
    cm.update(in, out);
    const double k_h = hapticGain(p.k_h, in.grasp);
    // R_DW maps W components to D: v_D = R_DW·v_W with R_DW = R_WDᵀ = rotation by −angle.
    const Mat3 R_DW = Eigen::AngleAxisd(-angle, axis).toRotationMatrix();
    EXPECT_LT((out.haptic_D.head<3>() - 0.5 * k_h * R_DW * in.h_e_W.head<3>()).norm(), 1e-12);
    EXPECT_LT((out.haptic_D.tail<3>() - 0.015 * k_h * R_DW * in.h_e_W.tail<3>()).norm(), 1e-12);
    EXPECT_LT((out.wrench_D - out.haptic_D).norm(), 1e-12);  // nothing else at the centre
    // The force in W the handle receives is along h_e's force.
    EXPECT_GE((R_WD * out.wrench_D.head<3>()).dot(in.h_e_W.head<3>()), 0.0);
  }
}

TEST(FeedbackWeight, FadesSmoothlyFromOneToZero) {
  const FeedbackFadeParams p{.timeout_s = 0.2, .fade_s = 0.3};
  double prev = 1.0, max_step = 0.0;
  for (int i = 0; i <= 10000; ++i) {
    const double age = i * 1e-4;
    const double w = feedbackWeight(p, age);
    ASSERT_LE(w, prev + 1e-15);
    max_step = std::max(max_step, prev - w);
    prev = w;
  }
  EXPECT_DOUBLE_EQ(feedbackWeight(p, 0.2), 1.0);
  EXPECT_DOUBLE_EQ(feedbackWeight(p, 0.5), 0.0);
  EXPECT_NEAR(feedbackWeight(p, 0.35), 0.5, 1e-12);
  // Largest slope π/(2F) per second: no step.
  EXPECT_LT(max_step, 1e-4 * std::numbers::pi / (2 * 0.3) * 1.01);
  // C¹: one-sided slopes vanish at both ends.
  EXPECT_LT((1.0 - feedbackWeight(p, 0.2 + 1e-5)) / 1e-5, 1e-3);
  EXPECT_LT(feedbackWeight(p, 0.5 - 1e-5) / 1e-5, 1e-3);
  EXPECT_DOUBLE_EQ(feedbackWeight(p, -1.0), 1.0);
  EXPECT_DOUBLE_EQ(feedbackWeight(p, std::nan("")), 0.0);
}

// A feedback message that stops being refreshed: its force follows w(age) down to zero, with no
// step, instead of being held.
TEST(VirtualFeedback, StaleFeedbackFadesToZero) {
  VirtualFeedbackParams p = directParams();
  p.boundary_enabled = false;
  VirtualFeedback cm = makeFeedback(p);
  VirtualFeedbackInput in = teleopInput();
  in.h_e_W << 8.0, -3.0, 2.0, 0.0, 0.0, 0.0;
  VirtualFeedbackOutput out;
  cm.update(in, out);
  const double full = out.wrench_D.head<3>().norm();
  ASSERT_GT(full, 7.0);
  double prev = full, max_step = 0.0;
  for (int k = 1; k <= 700; ++k) {
    in.feedback_age_s = k * kDt;
    cm.update(in, out);
    const double f = out.wrench_D.head<3>().norm();
    EXPECT_NEAR(f, full * feedbackWeight(p.fade, in.feedback_age_s), 1e-9);
    EXPECT_LE(f, prev + 1e-12);
    max_step = std::max(max_step, prev - f);
    prev = f;
  }
  EXPECT_EQ(out.wrench_D, Vec6::Zero());
  EXPECT_LT(max_step, 0.06);  // ≤ full·π/(2·F)·dt ≈ 0.046 N per tick
}

TEST(VirtualFeedback, CentringSpringActsInVelocityModeOnly) {
  std::mt19937_64 rng(35);
  VirtualFeedbackParams p;  // with its ramp
  VirtualFeedback cm = makeFeedback(p);
  VirtualFeedbackInput in;
  in.handle_D = {Vec3(0.02, -0.01, 0.01), math::quatExp(Vec3(0.0, 0.3, 0.0))};
  VirtualFeedbackOutput out;
  for (int k = 0; k < 300; ++k) cm.update(in, out);
  EXPECT_EQ(out.wrench_D, Vec6::Zero());  // position mode, inside the boundary
  in.mode = TeleopMode::kVelocity;
  double w_prev = 0.0;
  for (int k = 0; k < 300; ++k) {
    cm.update(in, out);
    EXPECT_GE(out.centring_weight, w_prev);
    w_prev = out.centring_weight;
  }
  EXPECT_DOUBLE_EQ(out.centring_weight, 1.0);
  // Pulls toward the centre: K0·|p| at rest in the linear range, torque against the rotation.
  EXPECT_NEAR(out.wrench_D.head<3>().norm(), 100.0 * in.handle_D.p.norm(), 1e-6);
  EXPECT_LT(out.wrench_D.head<3>().dot(in.handle_D.p), 0.0);
  EXPECT_LT(out.wrench_D(4), 0.0);
  in.mode = TeleopMode::kPosition;
  for (int k = 0; k < 300; ++k) cm.update(in, out);
  EXPECT_EQ(out.centring_D, Vec6::Zero());
}

TEST(VirtualFeedback, BoundarySpringPushesBackBeyondTheOnsetOnly) {
  std::mt19937_64 rng(36);
  VirtualFeedbackParams p = directParams();
  for (int trial = 0; trial < 50; ++trial) {
    VirtualFeedback cm = makeFeedback(p);
    const Vec3 dir = test::randomUnit(rng);
    VirtualFeedbackInput in;
    VirtualFeedbackOutput out;
    // Slowly outward from the centre to the stop.
    const double speed = 0.02;
    for (int k = 0; k < 3700; ++k) {
      in.handle_D.p = (speed * k * kDt) * dir;
      const double r = in.handle_D.p.norm();
      in.twist_D << speed * dir, Vec3::Zero();
      cm.update(in, out);
      if (r <= p.boundary_onset_m) {
        ASSERT_EQ(out.boundary_D, Vec6::Zero()) << r;
      } else {
        const double pen = r - p.boundary_onset_m;
        // Discrete-gradient hold over the next tick: the mean force over [pen, pen + v·dt].
        const double expected =
            (p.boundary.storedEnergy(pen + speed * kDt) - p.boundary.storedEnergy(pen)) /
            (speed * kDt);
        ASSERT_NEAR(out.boundary_D.head<3>().dot(-dir), expected, 1e-6) << r;
        ASSERT_LT((out.boundary_D.head<3>() + expected * dir).norm(), 1e-6);
      }
    }
  }
}

TEST(VirtualFeedback, ReplicaAtItsLimitsIsFeltAsResistance) {
  std::mt19937_64 rng(37);
  VirtualFeedbackParams p = directParams();
  p.boundary_enabled = false;
  for (int trial = 0; trial < 50; ++trial) {
    const Mat3 R_WD = test::randomRotation(rng).toRotationMatrix();
    const double scale = std::uniform_real_distribution<double>(0.1, 1.0)(rng);
    VirtualFeedback cm = makeFeedback(p, R_WD, scale);
    VirtualFeedbackInput in = teleopInput();
    in.grasp = 0.0;  // K_H = 0: only the limit term
    in.replica_at_limit = true;
    in.lag_p_W =
        test::randomUnit(rng) * scale * std::uniform_real_distribution<double>(0.0, 0.04)(rng);
    in.lag_r_W = test::randomVector(rng, 0.6);
    VirtualFeedbackOutput out;
    cm.update(in, out);
    const Vec3 lag_D = R_WD.transpose() * in.lag_p_W;
    const double e = std::max(0.0, in.lag_p_W.norm() / scale - p.replica_limit_deadzone_m);
    EXPECT_NEAR(out.replica_limit_D.head<3>().norm(), p.replica_limit_linear.force(e), 1e-9);
    if (e > 0.0) {
      EXPECT_LT(out.replica_limit_D.head<3>().dot(lag_D), 0.0);
    }
    const double er = std::max(0.0, in.lag_r_W.norm() - p.replica_limit_deadzone_rad);
    EXPECT_NEAR(out.replica_limit_D.tail<3>().norm(), p.replica_limit_angular.force(er), 1e-12);
    // Not at the limits, or switched off: nothing.
    in.replica_at_limit = false;
    cm.update(in, out);
    EXPECT_EQ(out.replica_limit_D, Vec6::Zero());
    in.replica_at_limit = true;
    in.replica_limit_feedback = false;
    cm.update(in, out);
    EXPECT_EQ(out.replica_limit_D, Vec6::Zero());
  }
}

TEST(VirtualFeedback, NlpdSourceRendersTheReplicaSpringOnTheMasterReplicaError) {
  // Source nlpd: while the replica senses a contact, the force part of (c) is the reaction its
  // own spring meets, −F_r(x_0 − x)·(x_0 − x)/|x_0 − x|, whatever the sensor's magnitude; with
  // nothing sensed the lag is rendered as h_limit, flagged or not.
  std::mt19937_64 rng(41);
  VirtualFeedbackParams p = directParams();
  p.boundary_enabled = false;
  p.source = FeedbackSource::kReplicaNlpd;
  for (int trial = 0; trial < 100; ++trial) {
    const Mat3 R_WD = test::randomRotation(rng).toRotationMatrix();
    VirtualFeedback cm = makeFeedback(p, R_WD);
    VirtualFeedbackInput in = teleopInput();
    in.grasp = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    const double sensed = std::uniform_real_distribution<double>(2.0, 10.0)(rng);
    in.h_e_W << sensed * test::randomUnit(rng), test::randomVector(rng, 1.0);
    const Vec3 lag = test::randomUnit(rng) * std::uniform_real_distribution<double>(0.0, 0.1)(rng);
    in.anchor_valid = true;
    in.anchor_p_W = test::randomVector(rng, 0.5);
    in.measured_p_W = in.anchor_p_W - lag;
    in.command_p_W = in.anchor_p_W;
    in.replica_at_limit = true;  // would add h_limit with the sensor source
    in.lag_p_W = lag;
    VirtualFeedbackOutput out;
    cm.update(in, out);
    const double k_h = hapticGain(p.k_h, in.grasp);
    const Vec3 expected_W = -p.replica_nlpd.force(lag.norm()) * lag.normalized();
    EXPECT_LT((out.source_force_W - expected_W).norm(), 1e-9);
    EXPECT_LT((out.haptic_D.head<3>() - k_h * R_WD.transpose() * expected_W).norm(), 1e-9);
    EXPECT_LE(out.source_force_W.norm(), p.replica_nlpd.max_force + 1e-12);
    // Moments still come from the sensor.
    EXPECT_LT(
        (out.haptic_D.tail<3>() - p.torque_scale * k_h * R_WD.transpose() * in.h_e_W.tail<3>())
            .norm(),
        1e-12);
    EXPECT_EQ(out.replica_limit_D.head<3>(), Vec3::Zero());
    // Nothing sensed: no contact force, the lag as h_limit (no flag needed).
    in.h_e_W.head<3>() = 0.5 * p.local_model.contact_onset_n * test::randomUnit(rng);
    in.replica_at_limit = false;
    cm.update(in, out);
    EXPECT_EQ(out.source_force_W, Vec3::Zero());
    const double e = std::max(0.0, lag.norm() - p.replica_limit_deadzone_m);
    EXPECT_NEAR(out.replica_limit_D.head<3>().norm(), p.replica_limit_linear.force(e), 1e-9);
    if (e > 0.0) {
      EXPECT_LT((R_WD * out.replica_limit_D.head<3>()).dot(lag), 0.0);
    }
    // Without an echo to pair the pose with, the sensor reading is all there is.
    in.anchor_valid = false;
    in.h_e_W.head<3>() = Vec3(3.0, -1.0, 2.0);
    cm.update(in, out);
    EXPECT_LT((out.source_force_W - in.h_e_W.head<3>()).norm(), 1e-12);
  }
  FeedbackSource s;
  EXPECT_TRUE(parseFeedbackSource("nlpd", s));
  EXPECT_EQ(s, FeedbackSource::kReplicaNlpd);
  EXPECT_TRUE(parseFeedbackSource("sensor", s));
  EXPECT_EQ(s, FeedbackSource::kSensor);
  EXPECT_FALSE(parseFeedbackSource("ft", s));
  EXPECT_STREQ(feedbackSourceName(FeedbackSource::kReplicaNlpd), "nlpd");
  VirtualFeedbackParams bad = p;
  bad.replica_nlpd.max_force = -1.0;
  EXPECT_NE(bad.validate(kSigma7Limits).find("virtual_feedback.replica_nlpd"), std::string::npos);
}

TEST(VirtualFeedback, FeedbackTermsRampInWithTeleoperation) {
  VirtualFeedbackParams p;
  p.h_e_filter_s = 0.0;
  VirtualFeedback cm = makeFeedback(p);
  VirtualFeedbackInput in = teleopInput();
  in.teleoperating = false;
  in.h_e_W << 5.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  VirtualFeedbackOutput out;
  cm.update(in, out);
  EXPECT_EQ(out.haptic_D, Vec6::Zero());  // not teleoperating: not rendered
  in.teleoperating = true;
  double prev = 0.0;
  for (int k = 0; k < 150; ++k) {
    cm.update(in, out);
    EXPECT_GE(out.haptic_D(0), prev);
    EXPECT_LE(out.haptic_D(0) - prev, 5.0 * kDt / p.haptic_ramp_s + 1e-12);
    prev = out.haptic_D(0);
  }
  EXPECT_NEAR(out.haptic_D(0), 5.0, 1e-12);
}

TEST(VirtualFeedback, NonFiniteInputsGiveNoNaNAndAreCounted) {
  VirtualFeedback cm = makeFeedback(directParams());
  VirtualFeedbackInput in = teleopInput();
  in.handle_D.p.x() = std::numeric_limits<double>::quiet_NaN();
  VirtualFeedbackOutput out;
  cm.update(in, out);
  EXPECT_TRUE(out.input_rejected);
  EXPECT_EQ(out.wrench_D, Vec6::Zero());
  EXPECT_EQ(cm.counters().handle_faults, 1u);
  in = teleopInput();
  in.handle_D.p = Vec3(0.07, 0.0, 0.0);
  in.h_e_W(3) = std::numeric_limits<double>::infinity();
  cm.update(in, out);
  EXPECT_TRUE(out.wrench_D.allFinite());
  EXPECT_EQ(out.haptic_D, Vec6::Zero());
  EXPECT_LT(out.wrench_D(0), 0.0);  // the boundary still works
  EXPECT_EQ(cm.counters().feedback_faults, 1u);
  in.h_e_W.setZero();
  in.h_e_W(0) = 1.0;
  cm.update(in, out);  // the filter state was not poisoned
  EXPECT_TRUE(out.haptic_D.allFinite());
  EXPECT_GT(out.haptic_D(0), 0.0);
}

}  // namespace
}  // namespace fictel::master
