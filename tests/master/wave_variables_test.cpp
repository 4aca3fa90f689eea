// Wave variables, both halves of the transform: the power each side exchanges with its port is
// ½u² − ½v² of its waves (so a channel that plays no more wave energy than was sent is passive
// for any delay), and the master renders zero force in free space at steady speed.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <fictel/master/virtual_feedback.h>
#include <fictel/replica/wave_command.h>

#include "master_test_support.h"

namespace fictel {
namespace {

constexpr double kDt = 1e-3;

TEST(WaveVariables, ReplicaPowerIsTheWaveEnergyDifference) {
  replica::WaveCommand wave;
  ASSERT_TRUE(wave.configure({.wave_impedance = 25.0}, kDt).ok());
  EXPECT_NE(
      replica::WaveCommandParams{.wave_impedance = 0.0}.validate().find("wave.wave_impedance"),
      std::string::npos);
  wave.reset(Vec3(0.4, 0.0, 0.3), Vec3(0.5, -0.2, 0.1));
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 integral = Vec3::Zero(), f = Vec3::Zero();
  for (int k = 1; k <= 5000; ++k) {
    integral += 0.3 * Vec3(n(rng), n(rng), n(rng)) * kDt;
    f = 0.99 * f + 0.2 * Vec3(n(rng), n(rng), n(rng));
    const Vec3 x = wave.update(true, k * kDt, integral, f + Vec3(0.5, -0.2, 0.1));
    ASSERT_TRUE(x.allFinite());
    // ∫ẋ_sd·F_s = ∫½u² − ∫½v², tick by tick (the tare removed the constant part of F_s).
    ASSERT_NEAR(wave.deliveredEnergy(), wave.waveEnergyIn() - wave.waveEnergyOut(), 1e-9);
  }
  EXPECT_GT(wave.waveEnergyIn(), 0.0);
}

TEST(WaveVariables, MasterPowerIsTheWaveEnergyDifferenceAndFreeMotionFeelsNothing) {
  master::VirtualFeedbackParams p;
  p.method = master::FeedbackMethod::kWave;
  p.wave_impedance = 30.0;
  p.h_e_filter_s = 0.0;
  p.haptic_ramp_s = 0.0;
  p.centring_ramp_s = 0.0;
  p.boundary_enabled = false;
  p.k_h.from_grasp = false;
  p.k_h.fixed = 1.0;
  master::VirtualFeedback cm;
  ASSERT_TRUE(cm.configure(p, master::kSigma7Limits, Mat3::Identity(), 1.0).ok());
  master::VirtualFeedbackInput in;
  in.teleoperating = true;
  in.has_feedback = true;
  in.grasp = 1.0;
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 x(0.4, 0.0, 0.3), v = Vec3::Zero(), remote = Vec3::Zero(), last_u = Vec3::Zero();
  master::VirtualFeedbackOutput out;
  double power_in = 0.0;  // ∫ ẋ_m·F_m, F_m = −(rendered force)
  Vec3 prev_x = x;
  for (int k = 0; k < 3000; ++k) {
    v = 0.99 * v + 0.002 * Vec3(n(rng), n(rng), n(rng));
    x += v * kDt;
    remote += 0.2 * Vec3(n(rng), n(rng), n(rng)) * kDt;  // an arbitrary returning wave
    in.command_p_W = x;
    in.wave_fresh = true;
    in.wave_send_time_s = k * kDt;
    in.wave_integral_W = remote;
    cm.update(in, out);
    if (k > 0) power_in += (x - prev_x).dot(-out.haptic_D.head<3>());  // ẋ·dt·F_m
    prev_x = x;
    const double wave_balance = cm.waveEnergyOut() - cm.waveEnergyIn();
    ASSERT_NEAR(power_in, wave_balance, 1e-9) << k;
    last_u = out.wave_integral_W;
  }
  // Free space at zero delay: the returning wave is the forward wave; at steady speed the handle
  // feels nothing on average (a lossless one-tick reflection alternates around zero: the wave
  // reflection the method is known for, with nothing on the far side to absorb it).
  master::VirtualFeedback free;
  ASSERT_TRUE(free.configure(p, master::kSigma7Limits, Mat3::Identity(), 1.0).ok());
  Vec3 xs(0.4, 0.0, 0.3);
  const Vec3 speed(0.05, -0.02, 0.01);
  Vec3 previous = Vec3::Zero();
  in.wave_send_time_s = 0.0;
  in.wave_integral_W.setZero();
  for (int k = 0; k < 2000; ++k) {
    xs += speed * kDt;
    in.command_p_W = xs;
    previous = out.haptic_D.head<3>();
    free.update(in, out);
    in.wave_send_time_s = (k + 1) * kDt;
    in.wave_integral_W = out.wave_integral_W;  // reflected unchanged (F_s = 0)
  }
  EXPECT_LT((0.5 * (out.haptic_D.head<3>() + previous)).norm(), 1e-6);
}

}  // namespace
}  // namespace fictel
