// `fictel run rehab`: a braced forearm leads the robot with the FC on, is assisted through the
// teleoperated FIC, is perturbed by a therapist who leans until they feel what they aim at — one
// gain set, realistic sensing, 0.1 s each way. The phases' peaks stand beside the paper's
// (≈ 10, 20, 40 N), and an FC that hunts over the patient's motion is not called stable.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/scenarios/scenario.h>

namespace fictel::scenarios {
namespace {

nlohmann::json rehab(const std::string& tag, const std::vector<std::string>& overrides = {}) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("rehab_" + tag);
  return runScenario("rehab", overrides,
                     {.out_dir = dir.string(), .progress = false, .plot = false});
}

// log.csv's columns `names` over [t0, t1).
struct Column {
  std::vector<double> v;
  double min() const { return *std::min_element(v.begin(), v.end()); }
  double max() const { return *std::max_element(v.begin(), v.end()); }
  double mean() const {
    double s = 0.0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  }
};

Column column(const std::string& tag, const std::string& name, double t0, double t1) {
  std::ifstream in(std::filesystem::path(::testing::TempDir()) / ("rehab_" + tag) / "log.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::size_t a = 0, b; a <= line.size(); a = b + 1) {
    b = std::min(line.find(',', a), line.size());
    header.push_back(line.substr(a, b - a));
  }
  const auto index = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), n) - header.begin());
  };
  const std::size_t it = index("time"), ic = index(name);
  EXPECT_LT(ic, header.size()) << name;
  Column c;
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::size_t a = 0, b; a <= line.size(); a = b + 1) {
      b = std::min(line.find(',', a), line.size());
      row.push_back(std::stod(line.substr(a, b - a)));
    }
    if (row[it] >= t0 && row[it] < t1) c.v.push_back(row[ic]);
  }
  return c;
}

TEST(Rehab, ThreePhasesWithThePapersForcesAndOneGainSet) {
  const nlohmann::json s = rehab("default");
  SCOPED_TRACE(s.dump());
  EXPECT_EQ(s["verdict"], "stable");
  EXPECT_EQ(s["plant_fault"], "");
  EXPECT_EQ(s["limit_violations"], 0);
  EXPECT_EQ(s["simulator_overflows"], 0);
  const nlohmann::json& phases = s["phases"];
  ASSERT_EQ(phases.size(), 3u);
  const char* names[] = {"patient_leads", "therapist_assists", "therapist_perturbs"};
  const double paper_n[] = {10.0, 20.0, 40.0};  // the paper's figure caption
  double previous = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(phases[i]["name"], names[i]);
    const double peak = phases[i]["peak_force_n"].get<double>();
    EXPECT_GE(peak, 0.5 * paper_n[i]) << names[i];
    EXPECT_LE(peak, 1.6 * paper_n[i]) << names[i];
    EXPECT_GT(peak, previous) << names[i];  // increasing across the phases
    previous = peak;
    EXPECT_LE(phases[i]["rms_force_n"].get<double>(), peak);
    // The replica senses it (observer, tared with the forearm strapped on): within 2 N at peak.
    EXPECT_NEAR(phases[i]["peak_h_e_n"].get<double>(), peak, 2.0) << names[i];
  }
}

TEST(Rehab, ThePatientLeadsTheRobotWhileTheFcIsOnAndTheTherapistFeelsWhatTheyAimAt) {
  rehab("lead");
  // Patient leads (6–28 s): the FC on, the tool covers ≥ 85 % of the 12 cm the patient intends
  // while the therapist's command stays within 4 cm.
  EXPECT_EQ(column("lead", "fc_active", 6.0, 28.0).min(), 1.0);
  const Column y = column("lead", "y", 6.0, 28.0);
  EXPECT_GE(y.max() - y.min(), 0.85 * 0.12);
  const Column y_d = column("lead", "y_d", 6.0, 28.0);
  EXPECT_LE(y_d.max() - y_d.min(), 0.04);
  // Assisting and perturbing, the FC is off: the robot is an impedance again.
  EXPECT_EQ(column("lead", "fc_active", 31.0, 76.0).max(), 0.0);
  // Each push: by its last second the therapist feels 50–150 % of the 6 N they aim at.
  for (const double end : {59.0, 65.0, 71.0, 76.0}) {
    const double push = column("lead", "op_push_n", end - 1.0, end).mean();
    EXPECT_GE(push, 3.0) << end;
    EXPECT_LE(push, 9.0) << end;
  }
}

TEST(Rehab, StableUnderASecondOfDelayAndLoss) {
  const nlohmann::json s = rehab("slow_link", {"link.delay_s=1.0", "link.loss=0.2"});
  SCOPED_TRACE(s.dump());
  EXPECT_EQ(s["verdict"], "stable");
  for (const auto& p : s["phases"]) EXPECT_LE(p["peak_force_n"].get<double>(), 60.0);
}

TEST(Rehab, AnFcHuntingOverThePatientsMotionIsNotCalledStable) {
  // A slow wrench estimate under a fast admittance: the robot overshoots the patient by 3 cm at
  // 1.4 Hz, the force swings 5–18 N (what a user sees on the plot).
  const nlohmann::json s = rehab(
      "hunting",
      {"wrench_observer.gain=5", "wrench_observer.filter_gain=5", "force_control.damping_ns_m=10",
       "force_control.contact_bandwidth_rad_s=100", "force_control.max_speed_m_s=1.0"});
  EXPECT_EQ(s["verdict"], "unstable");
  const auto reasons = s["unstable_reasons"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(reasons.begin(), reasons.end(), "force oscillation during patient_leads"),
            reasons.end())
      << s["unstable_reasons"].dump();
}

}  // namespace
}  // namespace fictel::scenarios
