// h_e from the joint torques under realistic conditions (issue 8, Sensing): the scenarios' plant
// (masses and CoMs of the controller's model off by up to ±10 %, τ_J with noise and an offset per
// joint, q̇ noise), the momentum observer tared at rest at the start, known pushes through the
// tool's ee site (MuJoCo xfrc_applied). At rest within 1 N, in 0.5 m/s motion within 3 N; the
// bandwidth and noise are measured and printed (docs/wrench_sensing.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/scenarios/replica_rig.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/trajectory.h>

namespace fictel::scenarios {
namespace {

constexpr double kDt = 1e-3;

// free-space: panda.xml, the realistic plant and sensors of every teleoperation scenario, h_e from
// the observer.
ReplicaRig makeRig(std::vector<std::string> overrides = {}) {
  overrides.push_back("plant.sensors.wrench_source=observer");
  return ReplicaRig(loadScenarioConfig("free-space", overrides));
}

void run(ReplicaRig& rig, const replica::ArmCommand& cmd, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / kDt));
  for (int k = 0; k < n; ++k) ASSERT_TRUE(rig.step(cmd)) << rig.plant().fault().message();
}

// Pushes `f` through the ee site and returns the largest |h_e − f| over the last `window` s of
// `seconds` (the arm has yielded and come to rest by then).
double pushAndMeasure(ReplicaRig& rig, const Vec3& f, double seconds, double window) {
  const int site = rig.plant().siteId("ee");
  Vec6 w = Vec6::Zero();
  w.head<3>() = f;
  EXPECT_TRUE(rig.plant().setExternalWrench(site, w));
  const replica::ArmCommand cmd = rig.holdCommand();
  const int n = static_cast<int>(std::lround(seconds / kDt));
  const int from = n - static_cast<int>(std::lround(window / kDt));
  double worst = 0.0;
  for (int k = 0; k < n; ++k) {
    EXPECT_TRUE(rig.step(cmd));
    if (k >= from) worst = std::max(worst, (rig.wrench().head<3>() - f).norm());
  }
  return worst;
}

TEST(WrenchSensing, EitherSourceCanBeChosenAndAnUnknownOneIsNamed) {
  // The observer is every scenario's default (the paper's Panda had no F/T); the F/T is one key
  // away (docs/wrench_sensing.md).
  for (const char* scenario : {"reach", "free-space", "contact", "contact-hold"}) {
    ReplicaRig deflt(loadScenarioConfig(scenario, {}));
    EXPECT_EQ(deflt.wrenchSource(), WrenchSource::kObserver) << scenario;
  }
  ReplicaRig rig = makeRig();
  EXPECT_EQ(rig.wrenchSource(), WrenchSource::kObserver);
  EXPECT_EQ(&rig.wrench(), &rig.wrenchEstimator().wrench());
  ReplicaRig ft(loadScenarioConfig("free-space", {"plant.sensors.wrench_source=ft"}));
  EXPECT_EQ(ft.wrenchSource(), WrenchSource::kFlangeFt);
  ft.step(ft.holdCommand());
  EXPECT_EQ(ft.wrench(), ft.state().wrench_flange);
  try {
    ReplicaRig strain(loadScenarioConfig("free-space", {"plant.sensors.wrench_source=strain"}));
    FAIL() << "an unknown source was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("plant.sensors.wrench_source"), std::string::npos);
  }
}

TEST(WrenchSensing, AtRestTheEstimateIsWithin1NOfKnownPushes) {
  ReplicaRig rig = makeRig();
  ASSERT_GT(rig.plant().model().opt.timestep, 0.0);
  run(rig, rig.holdCommand(), 0.5);  // the start tare (0.2 s) is done
  ASSERT_FALSE(rig.wrenchEstimator().taring());
  // What the tare removed: the model mismatch's gravity error and the τ_J offsets at this pose.
  const JointVec offset = rig.wrenchEstimator().observer().tareOffset();
  std::printf("[measured] tare offset (joints 1-7) %s Nm\n",
              ::testing::PrintToString(offset.transpose()).c_str());
  // Free, at rest: only noise and the model error of the tare pose, which the tare removed.
  const double free_error = pushAndMeasure(rig, Vec3::Zero(), 1.0, 0.5);
  std::printf("[measured] at rest, free, after the tare: max |h_e| %.3f N over 0.5 s\n",
              free_error);
  EXPECT_LT(free_error, 1.0);
  double worst = free_error;
  const std::vector<Vec3> dirs{Vec3::UnitX(),
                               -Vec3::UnitX(),
                               Vec3::UnitY(),
                               -Vec3::UnitY(),
                               Vec3::UnitZ(),
                               -Vec3::UnitZ(),
                               Vec3(1.0, 1.0, -1.0).normalized()};
  for (const Vec3& dir : dirs) {
    for (const double magnitude : {5.0, 15.0, 30.0}) {
      const Vec3 f = magnitude * dir;
      const double e = pushAndMeasure(rig, f, 2.0, 0.5);
      std::printf("[measured] at rest, push (%6.1f, %6.1f, %6.1f) N: max |h_e - f| %.3f N\n", f.x(),
                  f.y(), f.z(), e);
      EXPECT_LT(e, 1.0) << "push " << f.transpose();
      worst = std::max(worst, e);
      pushAndMeasure(rig, Vec3::Zero(), 1.0, 0.0);  // release, back to the start pose
    }
  }
  std::printf("[measured] at rest: worst |h_e - f| over all pushes %.3f N\n", worst);
}

// Moves of the tool along y, x and z, out and back, at a commanded peak speed of 0.54 m/s
// (minimum jerk: distance D in 3.5·D s peaks at 1.875/3.5 m/s), with `f` pushing through the ee
// site all along. Returns the largest |h_e − f| from the first move on; `peak_speed` the
// measured peak tool speed.
double moveAndMeasure(ReplicaRig& rig, const Vec3& f, double& peak_speed) {
  const math::Pose start = rig.startPose();
  std::vector<Waypoint> wps{{0.0, start}};
  double t = 0.5;
  for (const Vec3& d :
       {Vec3(0.0, 0.25, 0.0), Vec3(0.0, -0.25, 0.0), Vec3(0.15, 0.0, 0.0), Vec3(0.0, 0.0, -0.2)}) {
    for (const double sign : {1.0, -1.0}) {
      math::Pose p = start;
      if (sign > 0.0) p.p += d;
      t += 3.5 * d.norm();
      wps.push_back({t, p});
      t += 0.3;
      wps.push_back({t, p});
    }
  }
  const MinJerkTrajectory traj(std::move(wps));
  const int site = rig.plant().siteId("ee");
  Vec6 w = Vec6::Zero();
  w.head<3>() = f;
  replica::ArmCommand cmd = rig.holdCommand();
  EXPECT_TRUE(rig.plant().setExternalWrench(site, w));
  const double t0 = rig.state().time;
  Vec3 p_prev = rig.output().ic.x.p;
  double worst = 0.0;
  peak_speed = 0.0;
  while (rig.state().time - t0 < traj.endTime() + 0.5) {
    const double tr = rig.state().time - t0;
    traj.sample(tr, cmd.x_d, cmd.twist_d);
    EXPECT_TRUE(rig.step(cmd)) << rig.plant().fault().message();
    const Vec3 p = rig.output().ic.x.p;
    peak_speed = std::max(peak_speed, (p - p_prev).norm() / kDt);
    p_prev = p;
    if (tr > 0.5) worst = std::max(worst, (rig.wrench().head<3>() - f).norm());
  }
  return worst;
}

TEST(WrenchSensing, InHalfAMetrePerSecondMotionTheEstimateIsWithin3N) {
  const std::vector<Vec3> pushes{Vec3::Zero(), Vec3(0.0, 0.0, -10.0), Vec3(8.0, -6.0, 0.0)};
  for (const Vec3& f : pushes) {
    ReplicaRig rig = makeRig();
    run(rig, rig.holdCommand(), 0.5);  // tared at rest
    // The push comes on before the motion, and the estimate settles at rest first.
    pushAndMeasure(rig, f, 1.0, 0.0);
    double speed = 0.0;
    const double e = moveAndMeasure(rig, f, speed);
    std::printf(
        "[measured] 0.5 m/s moves (peak tool speed %.2f m/s), push (%.0f, %.0f, %.0f) N: "
        "max |h_e - f| %.3f N\n",
        speed, f.x(), f.y(), f.z(), e);
    EXPECT_GE(speed, 0.45);
    EXPECT_LT(e, 3.0) << "push " << f.transpose();
  }
}

TEST(WrenchSensing, BandwidthAndNoiseAreWhatTheGainSays) {
  ReplicaRig rig = makeRig();
  run(rig, rig.holdCommand(), 1.0);
  // Noise at rest, free: σ of each force axis over 2 s.
  const int n = 2000;
  Vec3 sum = Vec3::Zero(), sum2 = Vec3::Zero();
  for (int k = 0; k < n; ++k) {
    ASSERT_TRUE(rig.step(rig.holdCommand()));
    const Vec3 h = rig.wrench().head<3>();
    sum += h;
    sum2 += h.cwiseProduct(h);
  }
  const Vec3 mean = sum / n;
  const Vec3 sigma = (sum2 / n - mean.cwiseProduct(mean)).cwiseMax(0.0).cwiseSqrt();
  std::printf(
      "[measured] noise at rest: sigma (%.3f, %.3f, %.3f) N, mean (%.3f, %.3f, %.3f) N, "
      "moment %.3f Nm\n",
      sigma.x(), sigma.y(), sigma.z(), mean.x(), mean.y(), mean.z(), rig.wrench().tail<3>().norm());
  EXPECT_LT(sigma.maxCoeff(), 0.15);

  // Bandwidth: the gain from a sinusoidal 10 N push to the estimate (lock-in over whole periods
  // after one period of transient), at frequencies around the expected −3 dB point.
  const replica::MomentumObserverParams& op = rig.wrenchEstimator().params().observer;
  const double a2 = op.gain * op.gain, b2 = op.filter_gain * op.filter_gain;
  // |K_O K_F / ((jω + K_O)(jω + K_F))|² = ½.
  const double f3_expected =
      std::sqrt(0.5 * (-(a2 + b2) + std::sqrt((a2 + b2) * (a2 + b2) + 4.0 * a2 * b2))) /
      (2.0 * M_PI);
  const int site = rig.plant().siteId("ee");
  const double amplitude = 10.0;
  double f_prev = 0.0, g_prev = 1.0, f3 = -1.0;
  for (const double f_hz : {1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0, 12.0}) {
    const int period = static_cast<int>(std::lround(1.0 / (f_hz * kDt)));
    double in_phase = 0.0, quadrature = 0.0;
    const int periods = 4;
    for (int k = 0; k < (periods + 1) * period; ++k) {
      const double phase = 2.0 * M_PI * f_hz * k * kDt;
      Vec6 w = Vec6::Zero();
      w.z() = amplitude * std::sin(phase);
      ASSERT_TRUE(rig.plant().setExternalWrench(site, w));
      ASSERT_TRUE(rig.step(rig.holdCommand()));
      if (k >= period) {  // the estimate of the push applied in this step
        in_phase += rig.wrench().z() * std::sin(phase);
        quadrature += rig.wrench().z() * std::cos(phase);
      }
    }
    const double gain = 2.0 * std::hypot(in_phase, quadrature) / (periods * period) / amplitude;
    std::printf("[measured] %5.1f Hz: gain %.3f\n", f_hz, gain);
    if (f3 < 0.0 && gain < std::sqrt(0.5)) {
      f3 = f_prev + (f_hz - f_prev) * (g_prev - std::sqrt(0.5)) / (g_prev - gain);
    }
    f_prev = f_hz;
    g_prev = gain;
  }
  std::printf("[measured] bandwidth (-3 dB) %.2f Hz (K_O %.0f, K_F %.0f 1/s: %.2f Hz)\n", f3,
              op.gain, op.filter_gain, f3_expected);
  ASSERT_GT(f3, 0.0);
  EXPECT_NEAR(f3, f3_expected, 0.2 * f3_expected);
}

}  // namespace
}  // namespace fictel::scenarios
