// The replica's FC in closed-loop teleoperation (scenario contact-hold: 0.25 s one way, 10 Hz
// feedback, K_H 0.5 from the grasp, realistic sensing, h_e from the momentum observer). Switched
// on while the operator holds the tool on the stiff table or in the soft block it makes the tool
// press with h_d; switched on and off at random instants with random h_d it keeps the contact
// force bounded, the contact kept and the loop stable.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/scenarios/scenario.h>

namespace fictel::scenarios {
namespace {

constexpr double kFicMaxForce_N = 50.0;  // interaction.nlpd.linear.max_force (gains.yaml)

struct Log {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::size_t col(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (columns[i] == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Log readLog(const std::filesystem::path& path) {
  Log log;
  std::ifstream in(path);
  std::string line, cell;
  std::getline(in, line);
  for (std::stringstream ss(line); std::getline(ss, cell, ',');) log.columns.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::stringstream ss(line); std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
    log.rows.push_back(std::move(row));
  }
  return log;
}

std::string event(double t, bool on, int axes, double f_z) {
  return "[" + std::to_string(t) + "," + (on ? "1" : "0") + "," + std::to_string(axes) + ",0,0," +
         std::to_string(f_z) + "]";
}

struct Window {
  double mean = 0.0, worst = 0.0;  // mean true force, largest |force − h_d| [N]
};

Window forceIn(const Log& log, double from, double to, double h_d) {
  const std::size_t t = log.col("time"), f = log.col("contact_force_n");
  double sum = 0.0, n = 0.0;
  Window w;
  for (const auto& r : log.rows) {
    if (r[t] >= from && r[t] <= to) {
      sum += r[f];
      w.worst = std::max(w.worst, std::abs(r[f] - h_d));
      n += 1.0;
    }
  }
  EXPECT_GT(n, 0.0);
  w.mean = sum / std::max(n, 1.0);
  return w;
}

TEST(ForceControlLoop, OnTheTableAndInTheBlockTheToolPressesWithTheDesiredForce) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "fc_press";
  // Operator time: the tool rests on the table from ≈ 4 s (the operator's own press: ≈ 8 N), in
  // the soft block from ≈ 17.5 s (≈ 5.6 N). FC on z asking 12 N down at 7–12 s and 21–26 s; the
  // replica sees each switch 0.25 s later.
  const nlohmann::json s = runScenario(
      "contact-hold",
      {"teleop.force_control=[" + event(7.0, true, 4, -12.0) + "," + event(12.0, false, 0, 0.0) +
       "," + event(21.0, true, 4, -12.0) + "," + event(26.0, false, 0, 0.0) + "]"},
      {.out_dir = dir.string(), .progress = false, .plot = false});
  SCOPED_TRACE(s.dump());
  EXPECT_EQ(s["plant_fault"], "");
  EXPECT_LE(s["max_contact_force_after_impact_n"].get<double>(), 1.2 * kFicMaxForce_N);
  const Log log = readLog(dir / "log.csv");
  // The table: within 10 % from 0.5 s after the switch reached the replica, then settled
  // (measured: 0.14 s to 10 %; 11.99 N mean, 0.32 N worst over 9–12 s).
  const Window table_early = forceIn(log, 7.75, 12.25, 12.0);
  EXPECT_LT(table_early.worst, 1.2);
  const Window table = forceIn(log, 9.0, 12.0, 12.0);
  EXPECT_NEAR(table.mean, 12.0, 0.6);  // within 5 % of h_d (true force, not h_e)
  EXPECT_LT(table.worst, 1.2);         // and no excursion beyond 10 %
  // The block gives way: ≈ 4 cm of travel at ≈ 9 N before it presses back with 12 N (measured:
  // 12.18 N mean, 0.62 N worst over 24.5–26 s).
  const Window block = forceIn(log, 24.5, 26.0, 12.0);
  EXPECT_NEAR(block.mean, 12.0, 0.6);
  EXPECT_LT(block.worst, 1.2);
  double active = 0.0;
  const std::size_t on = log.col("fc_active");
  for (const auto& r : log.rows) active += r[on];
  EXPECT_NEAR(active * 1e-3, 10.0, 0.05);  // on for the 10 s it was switched on (a delay later)
}

TEST(ForceControlLoop, SwitchingAtRandomInstantsInContactKeepsForcesBoundedAndContactKept) {
  // Toggled on and off at random instants while the tool is held on the table (operator time
  // 4–14 s) and in the soft block (17.5–27.5 s), asking random forces of 2–35 N, and off before
  // each lift. The holds' band and stillness criteria do not apply (h_d changes within a hold, and
  // the tool follows it); what must hold is the loop: no fault, no impact beyond 1.2·Fmax, the
  // contact never lost or hammered, energy not growing, and the holds settling once the FC is off.
  for (unsigned seed : {1u, 2u, 3u}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> force(2.0, 35.0);
    std::string events;
    for (auto [from, to] : {std::pair{5.0, 13.0}, std::pair{18.5, 26.5}}) {
      std::uniform_real_distribution<double> time(from, to);
      std::vector<double> times(6);
      for (double& x : times) x = time(rng);
      std::sort(times.begin(), times.end());
      times.push_back(to + 0.5);  // off before the lift
      bool on = false;
      for (double x : times) {
        on = !on && x <= to;
        events += (events.empty() ? "" : ",") + event(x, on, on ? 4 : 0, on ? -force(rng) : 0.0);
      }
    }
    const auto dir =
        std::filesystem::path(::testing::TempDir()) / ("fc_random_" + std::to_string(seed));
    const nlohmann::json s =
        runScenario("contact-hold", {"teleop.force_control=[" + events + "]"},
                    {.out_dir = dir.string(), .progress = false, .plot = false});
    SCOPED_TRACE(s.dump());
    EXPECT_EQ(s["plant_fault"], "");
    EXPECT_LE(s["max_contact_force_after_impact_n"].get<double>(), 1.2 * kFicMaxForce_N);
    EXPECT_EQ(s["bounces_during_hold"], 0);
    EXPECT_EQ(s["contact_episodes"], 2);  // one per surface: never lost in between
    EXPECT_TRUE(s["energy_window_after_rest"].get<bool>());
    EXPECT_LE(s["energy_growth_ratio"].get<double>(), 1.0);
    EXPECT_EQ(s["limit_violations"], 0);
    EXPECT_EQ(s["simulator_overflows"], 0);
  }
}

TEST(ForceControlLoop, ABadSwitchRowIsRefusedByName) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "fc_bad";
  try {
    runScenario("contact-hold", {"teleop.force_control=[[5,1,9,0,0,-5]]"},
                {.out_dir = dir.string(), .progress = false, .plot = false});
    ADD_FAILURE() << "accepted axes 9";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("teleop.force_control[0][2]"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace fictel::scenarios
