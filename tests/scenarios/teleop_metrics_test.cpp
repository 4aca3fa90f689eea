// The teleop log row and the run metrics on synthetic cycles: one column list for the header and
// the rows, force tracking against h_e as the link delays it, and verdicts that a reader of the
// log would give.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include <fictel/link/messages.h>
#include <fictel/robot/panda_limits.h>
#include <fictel/scenarios/teleop_log_row.h>
#include <fictel/scenarios/teleop_metrics.h>

namespace fictel::scenarios {
namespace {

robot::JointLimits pandaLimits() {
  namespace p = robot::panda;
  return {p::kQMin, p::kQMax, p::kQdMax, p::kQddMax, p::kTauMax, p::kTauRateMax};
}

TEST(TeleopLogRow, HeaderAndRowsComeFromOneListOfUniqueColumns) {
  const std::vector<std::string> cols = TeleopLogRow::columns();
  EXPECT_EQ(cols.size(), 13u + 3u * kArmDof + 6u + 20u + 4u + 4u);
  EXPECT_EQ(std::set<std::string>(cols.begin(), cols.end()).size(), cols.size());
  EXPECT_EQ(cols.front(), "time");
  EXPECT_EQ(cols[13], "q1");
  EXPECT_EQ(cols.back(), "k_eff");
  TeleopLogRow row;
  row.time = 0.25;
  row.q[6] = 1.5;
  int n = 0, at_q7 = -1;
  row.visit([&](const char* stem, int index, double v) {
    if (std::string(stem) == "q" && index == 7) {
      at_q7 = n;
      EXPECT_EQ(v, 1.5);
    }
    ++n;
  });
  EXPECT_EQ(static_cast<std::size_t>(n), cols.size());
  EXPECT_EQ(cols[static_cast<std::size_t>(at_q7)], "q7");
}

TEST(TeleopLogRow, EveryColumnIsDocumented) {
  std::ifstream in(std::string(FICTEL_SOURCE_DIR) + "/docs/teleop_log.md");
  ASSERT_TRUE(in) << "docs/teleop_log.md";
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  TeleopLogRow{}.visit([&](const char* stem, int index, double) {
    // Joint columns are documented as a range: `q1`…`q7`.
    const std::string name = index == 0 ? std::string(stem) : stem + std::string("1");
    EXPECT_NE(doc.find('`' + name + '`'), std::string::npos) << name;
    if (index > 0) {
      EXPECT_NE(doc.find('`' + (stem + std::to_string(kArmDof)) + '`'), doc.npos) << stem;
    }
  });
}

// The run the metrics are told of: `seconds` long, a 20 N device, Fmax 50 N.
TeleopRunSpec specOf(double seconds, double delay_s = 0.0) {
  TeleopRunSpec spec;
  spec.duration_s = seconds;
  spec.delay_s = delay_s;
  spec.device_force_limit_n = 20.0;
  spec.f_max_n = 50.0;
  return spec;
}

// Cycle k of a run engaged from the start, the replica following its commands.
TeleopLogRow engagedRow(long k) {
  TeleopLogRow r;
  r.time = static_cast<double>(k) * 1e-3;
  r.op_state = static_cast<double>(link::OperatorState::kEnabled);
  r.gate = 1.0;
  return r;
}

// A run of `seconds` at 1 kHz, engaged from the start, the tool resting with h_e = 10 N and K_H
// 0.5; felt(t, k) gives the device force at cycle k.
template <typename Felt>
nlohmann::json run(double delay_s, double seconds, Felt felt) {
  TeleopMetrics m(specOf(seconds, delay_s));
  RunMetrics run(pandaLimits(), 1e-3);
  const auto cycles = static_cast<long>(std::lround(seconds / 1e-3));
  for (long k = 0; k < cycles; ++k) {
    TeleopLogRow r = engagedRow(k);
    r.contact_force_n = 10.0;
    r.h_e_norm = 10.0;
    r.k_h = 0.5;
    r.kh_h_e_n = 5.0;
    r.device_force_n = felt(k);
    m.add(r, 0.0, false);
  }
  nlohmann::json s;
  m.writeTo(s, run, {});
  return s;
}

TEST(TeleopMetrics, ForceTrackingIsAgainstHeAsTheLinkDelaysIt) {
  const double delay = 0.2;
  const long d = 200;  // cycles
  // A master that renders K_H·h_e exactly one delay late tracks perfectly.
  const nlohmann::json ideal = run(delay, 4.0, [&](long k) { return k >= d ? 5.0 : 0.0; });
  EXPECT_NEAR(ideal["force_tracking_rms_n"].get<double>(), 0.0, 1e-12);
  // One that renders it before it could have arrived is wrong for that first delay: 5 N over
  // 0.2 s of 4 s, RMS 5·√(0.2/4).
  const nlohmann::json early = run(delay, 4.0, [](long) { return 5.0; });
  EXPECT_NEAR(early["force_tracking_rms_n"].get<double>(), 5.0 * std::sqrt(0.2 / 4.0), 1e-9);
  // One that renders 20 % less throughout: 1 N off once the feedback is there.
  const nlohmann::json weak = run(0.0, 4.0, [](long) { return 4.0; });
  EXPECT_NEAR(weak["force_tracking_rms_n"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(weak["force_tracking_rel"].get<double>(), 0.2, 1e-9);  // of the 5 N to render
  EXPECT_NEAR(ideal["force_tracking_rel"].get<double>(), 0.0, 1e-12);
}

TEST(TeleopMetrics, AShortRunIsTooShortNotStable) {
  const nlohmann::json s = run(0.1, 2.0, [](long) { return 5.0; });
  EXPECT_EQ(s["verdict"], "too short");  // the last energy window is not after the operator rests
  EXPECT_FALSE(s["stable"].get<bool>());
}

TEST(TeleopMetrics, ARenderedForceAboveTheDeviceLimitIsNotStable) {
  const nlohmann::json s = run(0.0, 8.0, [](long k) { return k == 4000 ? 25.0 : 5.0; });
  EXPECT_EQ(s["verdict"], "unstable");
  const auto reasons = s["unstable_reasons"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(reasons.begin(), reasons.end(), "device force limit"), reasons.end());
}

TEST(TeleopMetrics, ASimulatorThatDroppedContactsIsNeverTrusted) {
  TeleopMetrics m(specOf(8.0));
  RunMetrics run(pandaLimits(), 1e-3);
  for (long k = 0; k < 8000; ++k) m.add(engagedRow(k), 0.0, false);
  EXPECT_EQ(m.verdict(run, {}).verdict, "stable");
  const TeleopMetrics::Verdict v = m.verdict(run, {.simulator_overflows = 3});
  EXPECT_EQ(v.verdict, "unstable");
  EXPECT_EQ(v.reasons, std::vector<std::string>{"simulator contact buffers full"});
}

TEST(TeleopMetrics, ContactEpisodesCountMakeAndBreakWithHysteresis) {
  TeleopMetrics m(specOf(3.0));
  RunMetrics run(pandaLimits(), 1e-3);
  for (int k = 0; k < 3000; ++k) {
    TeleopLogRow r;
    r.time = k * 1e-3;
    // Pressed for 0.5 s every second, with a 3 ms rebound inside each press that is no break.
    const int in_s = k % 1000;
    r.contact_force_n = (in_s < 500 && !(in_s >= 100 && in_s < 103)) ? 10.0 : 0.0;
    m.add(r, 0.0, false);
  }
  nlohmann::json s;
  m.writeTo(s, run, {});
  EXPECT_EQ(s["contact_episodes"].get<int>(), 3);
  EXPECT_EQ(s["verdict"], "no teleoperation");  // no cycle followed a command
}

}  // namespace
}  // namespace fictel::scenarios
