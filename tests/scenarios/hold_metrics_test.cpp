// Hold verdicts on synthetic series: a steady press passes, a hammering or chattering one does not,
// and windows that the run cuts short are reported as such.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/scenarios/hold_metrics.h>

namespace fictel::scenarios {
namespace {

struct Series {
  std::vector<double> t, f, felt, kh_he, speed;
  HoldSeries view() const { return {t, f, felt, kh_he, speed}; }
};

// 20 s at 1 kHz; force(t) for the contact force; felt = K_H·h_e = 0.5·force.
template <class F>
Series make(F force, double duration = 20.0) {
  Series s;
  for (int k = 0; k * 1e-3 <= duration; ++k) {
    const double t = k * 1e-3;
    s.t.push_back(t);
    s.f.push_back(force(t));
    s.felt.push_back(0.5 * force(t));
    s.kh_he.push_back(0.5 * force(t));
    s.speed.push_back(0.0);
  }
  return s;
}

const std::vector<StillInterval> kHold{{2.0, 14.0}};  // operator still from 2 s to 14 s

TEST(HoldMetrics, StillIntervalsComeFromRepeatedKeyframePoses) {
  const std::vector<double> t{0.0, 0.3, 1.0, 4.0, 14.0, 15.0, 25.0};
  const std::vector<double> x(7, 0.0), y{0, 0, 0, 0.1, 0.1, 0.2, 0.2}, z(7, 0.0);
  const auto iv = stillIntervals(t, x, y, z, 1.5);
  ASSERT_EQ(iv.size(), 2u);  // 0–1 s is too short; 4–14 s and 15–25 s are holds
  EXPECT_DOUBLE_EQ(iv[0].start_s, 4.0);
  EXPECT_DOUBLE_EQ(iv[0].end_s, 14.0);
  EXPECT_DOUBLE_EQ(iv[1].start_s, 15.0);
  EXPECT_DOUBLE_EQ(iv[1].end_s, 25.0);
}

TEST(HoldMetrics, ASteadyPressIsCalm) {
  const Series s = make([](double t) { return 8.0 + 0.1 * std::sin(2.0 * t); });
  const HoldReport r = evaluateHolds(s.view(), kHold, 0.1, {});
  ASSERT_EQ(r.holds, 1);
  EXPECT_EQ(r.bounces_during_hold, 0);
  EXPECT_DOUBLE_EQ(r.min_within_band, 1.0);
  EXPECT_LT(r.oscillation_index, 0.01);
  EXPECT_LT(r.steady_force_error_rel, 1e-12);
  EXPECT_TRUE(r.calm({}));
  // The window starts once settled: delay + settle + a round trip.
  EXPECT_NEAR(r.windows[0].replica_start_s, 2.0 + 0.1 + 1.0 + 0.2, 1e-12);
  EXPECT_NEAR(r.windows[0].replica_end_s, 14.1, 1e-12);
}

TEST(HoldMetrics, HammeringIsCountedAsBounces) {
  // Impacts of 180 N every 0.6 s with the tool off the surface in between (the case).
  const Series s = make([](double t) {
    const double phase = std::fmod(t, 0.6);
    return phase < 0.05 ? 180.0 : (phase < 0.3 ? 15.0 : 0.0);
  });
  const HoldReport r = evaluateHolds(s.view(), kHold, 0.1, {});
  ASSERT_EQ(r.holds, 1);
  EXPECT_GT(r.bounces_during_hold, 10);
  EXPECT_LT(r.min_within_band, 0.9);
  EXPECT_GT(r.oscillation_index, 0.5);
  EXPECT_FALSE(r.calm({}));
}

TEST(HoldMetrics, ChatterWithoutLiftOffIsAnOscillation) {
  // 8 N ± 4 N at 5 Hz: never leaves the surface, but a surgeon feels it.
  const Series s = make([](double t) { return 8.0 + 4.0 * std::sin(2.0 * M_PI * 5.0 * t); });
  const HoldReport r = evaluateHolds(s.view(), kHold, 0.1, {});
  EXPECT_EQ(r.bounces_during_hold, 0);
  EXPECT_GT(r.oscillation_index, 0.3);
  EXPECT_FALSE(r.calm({}));
}

TEST(HoldMetrics, TheFeltErrorIsMeasuredWhileBothSidesAreStill) {
  Series s = make([](double) { return 10.0; });
  for (std::size_t i = 0; i < s.t.size(); ++i) s.felt[i] = s.t[i] < 14.0 ? 4.0 : 0.0;  // 20 % low
  const HoldReport r = evaluateHolds(s.view(), kHold, 0.5, {});
  ASSERT_EQ(r.holds, 1);
  EXPECT_NEAR(r.steady_force_error_rel, 0.2, 1e-3);  // the master's release after 14 s is ignored
}

TEST(HoldMetrics, AFreeSpaceStillWindowIsNoHoldButItsMotionCounts) {
  Series s = make([](double) { return 0.0; });
  for (double& v : s.speed) v = 0.02;  // the tool keeps moving
  const HoldReport r = evaluateHolds(s.view(), kHold, 0.1, {});
  EXPECT_EQ(r.holds, 0);
  EXPECT_NEAR(r.still_speed_rms_m_s, 0.02, 1e-12);
  EXPECT_FALSE(r.calm({}));
}

TEST(HoldMetrics, AWindowCutByTheEndOfTheRunIsTooShortAndAShortIntervalIsSkipped) {
  const Series s = make([](double) { return 8.0; }, 4.0);  // the run ends 2 s into the hold
  const HoldReport r = evaluateHolds(s.view(), kHold, 1.0, {});
  EXPECT_EQ(r.skipped_too_short, 1);
  EXPECT_EQ(r.holds, 0);
  // An interval too short for its delay by itself (e.g. the engage gesture) is not judged.
  const HoldReport r2 =
      evaluateHolds(make([](double) { return 8.0; }).view(), {{0.0, 1.5}}, 0.5, {});
  EXPECT_EQ(r2.skipped_too_short, 0);
  EXPECT_TRUE(r2.windows.empty());
}

// The sampler keeps only the windows' samples (bounded by the script, not the run) and reports
// exactly what the whole series gives, for a run that ends after, inside or before the windows.
TEST(HoldMetrics, TheSamplerKeepsOnlyTheWindowsAndReportsTheSameAsTheWholeSeries) {
  const std::vector<StillInterval> still{{2.0, 6.0}, {7.0, 12.0}, {13.0, 14.0}};
  const Series s = make([](double t) { return 5.0 + 2.0 * std::sin(7.0 * t) + (t > 9 ? 20 : 0); });
  const HoldCriteria c;
  for (const double delay : {0.0, 0.25}) {
    for (const double end : {20.0, 11.0, 3.0}) {
      HoldSampler sampler(still, delay, c, 20.0, 1e-3);
      const std::size_t capacity = sampler.capacity();
      std::size_t n = 0;
      for (; n < s.t.size() && s.t[n] <= end; ++n) {
        sampler.add(s.t[n], s.f[n], s.felt[n], s.kh_he[n], s.speed[n]);
      }
      const Series cut{{s.t.begin(), s.t.begin() + static_cast<std::ptrdiff_t>(n)},
                       {s.f.begin(), s.f.begin() + static_cast<std::ptrdiff_t>(n)},
                       {s.felt.begin(), s.felt.begin() + static_cast<std::ptrdiff_t>(n)},
                       {s.kh_he.begin(), s.kh_he.begin() + static_cast<std::ptrdiff_t>(n)},
                       {s.speed.begin(), s.speed.begin() + static_cast<std::ptrdiff_t>(n)}};
      const HoldReport whole = evaluateHolds(cut.view(), still, delay, c);
      const HoldReport sampled = sampler.report(s.t[n - 1]);
      nlohmann::json a, b;
      whole.writeTo(a);
      sampled.writeTo(b);
      EXPECT_EQ(a, b) << "delay " << delay << ", end " << end;
      EXPECT_EQ(sampler.capacity(), capacity) << "no reallocation";
      std::size_t in_windows = 0;
      for (std::size_t k = 0; k < n; ++k) {
        for (const StillInterval& iv : still) {
          const StillInterval w = holdWindow(iv, delay, c);
          in_windows += s.t[k] >= w.start_s && s.t[k] <= w.end_s;
        }
      }
      EXPECT_EQ(sampler.samples(), in_windows) << "only the windows are kept";
      EXPECT_LT(sampler.samples(), n);
    }
  }
}

}  // namespace
}  // namespace fictel::scenarios
