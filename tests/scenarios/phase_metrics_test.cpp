// Phase metrics: peaks and RMS per named phase, and a chatter measure that a force following a
// slow motion does not trip but a limit cycle does.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <fictel/scenarios/phase_metrics.h>

#include "../config/config_error_of.h"

namespace fictel::scenarios {
namespace {

constexpr double kDt = 1e-3;

PhaseMetrics twoPhases() {
  return PhaseMetrics({{"slow", 1.0, 11.0}, {"fast", 12.0, 22.0}}, kDt);
}

TEST(PhaseMetrics, PeaksAndRmsPerPhase) {
  PhaseMetrics m = twoPhases();
  for (int k = 0; k < 23000; ++k) {
    const double t = k * kDt;
    m.add(t, t < 11.5 ? 3.0 : 5.0, t < 11.5 ? 2.5 : 5.5);
  }
  const auto r = m.reports();
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].span.name, "slow");
  EXPECT_DOUBLE_EQ(r[0].peak_force_n, 3.0);
  EXPECT_NEAR(r[0].rms_force_n, 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(r[1].peak_h_e_n, 5.5);
  EXPECT_EQ(r[1].samples, 10000);
  EXPECT_LT(r[0].chatter_rms_n, 1e-9);  // a constant has none
}

TEST(PhaseMetrics, AForceFollowingTheMotionIsNoChatterALimitCycleIs) {
  // 0.2 Hz swings of 30 N (a patient's exercise): chatter under the 1 N floor (the high-pass
  // passes 4 % of 0.2 Hz). The same plus a 5 N oscillation at 1.5 Hz (an admittance hunting):
  // chatter ≈ its RMS through the filter (91 % at 1.5 Hz), over 12 % of the force's RMS: flagged.
  PhaseMetrics m = twoPhases();
  for (int k = 0; k < 23000; ++k) {
    const double t = k * kDt;
    double f = 20.0 + 15.0 * std::sin(2.0 * std::numbers::pi * 0.2 * t);
    if (t >= 11.5) f += 5.0 * std::sin(2.0 * std::numbers::pi * 1.5 * t);
    m.add(t, f, f);
  }
  const auto r = m.reports();
  EXPECT_LT(r[0].chatter_rms_n, 0.5);
  EXPECT_NEAR(r[1].chatter_rms_n, 0.91 * 5.0 / std::numbers::sqrt2, 0.4);
  EXPECT_GT(r[1].chatter_rms_n, PhaseMetrics::kMaxChatterShare * r[1].rms_force_n);
  const auto reasons = m.reasons();
  ASSERT_EQ(reasons.size(), 1u);
  EXPECT_EQ(reasons[0], "force oscillation during fast");
}

TEST(PhaseMetrics, BadPhasesAreNamed) {
  const auto phases = [](const std::string& yaml) {
    return readPhases(config::Config::parse(yaml));
  };
  EXPECT_TRUE(phases("teleop: {duration: 1}").empty());
  EXPECT_NE(config::test::errorOf([&] {
              phases("teleop: {phases: {names: [a, b], spans: [[0, 1]]}}");
            }).find("teleop.phases.spans"),
            std::string::npos);
  EXPECT_NE(config::test::errorOf([&] {
              phases("teleop: {phases: {names: [a, b], spans: [[0, 2], [1, 3]]}}");
            }).find("teleop.phases.spans[1][0]"),
            std::string::npos);
  EXPECT_NE(config::test::errorOf([&] {
              phases("teleop: {phases: {names: [a], spans: [[2, 1]]}}");
            }).find("teleop.phases.spans[0]"),
            std::string::npos);
}

}  // namespace
}  // namespace fictel::scenarios
