// The safety envelope in closed-loop teleoperation (contact-hold: 0.25 s one way, 10 Hz feedback,
// realistic sensing). A workspace floor set 8 mm above the table keeps the tool off it although
// the operator presses 5 cm down; a forbidden sphere round the soft block's press point keeps the
// tool out of it; a ceiling on the contact force caps the IC and the FC; a bound on the tool's
// speed slows the real tool; bad safety values are refused by name.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/config/config.h>
#include <fictel/scenarios/scenario.h>

namespace fictel::scenarios {
namespace {

struct Column {
  std::vector<double> values;
};

// The named columns of a run's log.csv.
std::vector<Column> readColumns(const std::filesystem::path& path,
                                const std::vector<std::string>& names) {
  std::ifstream in(path);
  std::string line, cell;
  std::getline(in, line);
  std::vector<int> index(names.size(), -1);
  int i = 0;
  for (std::stringstream ss(line); std::getline(ss, cell, ','); ++i) {
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (cell == names[k]) index[k] = i;
    }
  }
  for (std::size_t k = 0; k < names.size(); ++k) EXPECT_GE(index[k], 0) << names[k];
  std::vector<Column> out(names.size());
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::stringstream ss(line); std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
    for (std::size_t k = 0; k < names.size(); ++k) out[k].values.push_back(row[index[k]]);
  }
  return out;
}

nlohmann::json run(const std::string& dir, const std::vector<std::string>& sets) {
  return runScenario("contact-hold", sets,
                     {.out_dir = (std::filesystem::path(::testing::TempDir()) / dir).string(),
                      .progress = false,
                      .plot = false});
}

TEST(SafetyEnvelopeLoop, AWorkspaceFloorKeepsThePressingToolOffTheTable) {
  // The tool (control site z) touches the table at ≈ 0.5016 m and the soft block's top at
  // ≈ 0.513 m; a floor at 0.52 m keeps it clear of both while the operator presses 5 and 4 cm
  // down.
  const nlohmann::json s = run("envelope_floor", {"safety.workspace.enabled=true",
                                                  "safety.workspace.min=[0.25, -0.45, 0.52]"});
  SCOPED_TRACE(s.dump());
  EXPECT_EQ(s["plant_fault"], "");
  EXPECT_EQ(s["contact_episodes"], 0);
  EXPECT_EQ(s["max_contact_force_n"].get<double>(), 0.0);
  const auto cols = readColumns(
      std::filesystem::path(::testing::TempDir()) / "envelope_floor" / "log.csv", {"z"});
  const double z_min = *std::min_element(cols[0].values.begin(), cols[0].values.end());
  EXPECT_GE(z_min, 0.52 - 0.002);  // the IC's tracking lag below the adapted pose: ≤ 2 mm
  std::printf("lowest tool z %.5f m\n", z_min);
}

TEST(SafetyEnvelopeLoop, AForbiddenSphereKeepsTheToolOutOfTheBlock) {
  // The soft block's press point (start pose + (0, 0.035, −0.04) in the script) inside a 3 cm
  // sphere centred 2 cm below the block's top.
  const nlohmann::json s =
      run("envelope_sphere", {"safety.forbidden_spheres=[[0.554, 0.035, 0.485, 0.03]]"});
  SCOPED_TRACE(s.dump());
  EXPECT_EQ(s["plant_fault"], "");
  const auto cols = readColumns(
      std::filesystem::path(::testing::TempDir()) / "envelope_sphere" / "log.csv", {"x", "y", "z"});
  double closest = 1e9;
  for (std::size_t k = 0; k < cols[0].values.size(); ++k) {
    const Vec3 p(cols[0].values[k], cols[1].values[k], cols[2].values[k]);
    closest = std::min(closest, (p - Vec3(0.554, 0.035, 0.485)).norm());
  }
  std::printf("closest approach to the sphere's centre %.5f m\n", closest);
  EXPECT_GE(closest, 0.03 - 0.002);
  EXPECT_LE(closest, 0.03 + 0.005);  // pressed against it: the sphere, not the script, stopped it
}

// The largest true contact force over [from, to] s of a run's log.
double peakForce(const std::string& dir, double from, double to) {
  const auto cols = readColumns(std::filesystem::path(::testing::TempDir()) / dir / "log.csv",
                                {"time", "contact_force_n"});
  double peak = 0.0;
  for (std::size_t k = 0; k < cols[0].values.size(); ++k) {
    if (cols[0].values[k] > from && cols[0].values[k] < to) {
      peak = std::max(peak, cols[1].values[k]);
    }
  }
  return peak;
}

TEST(SafetyEnvelopeLoop, AContactForceCeilingCapsTheIcAndTheFc) {
  // K_H 0 (nothing felt): the scripted operator presses the IC into saturation on the table,
  // 50 N by the profile; with a 20 N ceiling the FIC saturates there instead.
  const nlohmann::json ic = run("envelope_ceiling_ic", {"safety.max_contact_force_n=20",
                                                        "master.feedback.k_h.from_grasp=false",
                                                        "master.feedback.k_h.fixed=0"});
  SCOPED_TRACE(ic.dump());
  EXPECT_EQ(ic["plant_fault"], "");
  const double ic_peak = peakForce("envelope_ceiling_ic", 6.0, 14.0);
  std::printf("ceiling 20 N, operator saturating: table peak %.2f N\n", ic_peak);
  EXPECT_NEAR(ic_peak, 20.0, 1.5);
  // The operator's own light press (K_H 0.5), an FC asking 35 N on the table at 7–12 s: held to
  // the 20 N ceiling.
  const nlohmann::json fc = run(
      "envelope_ceiling_fc",
      {"safety.max_contact_force_n=20", "teleop.force_control=[[7,1,4,0,0,-35],[12,0,0,0,0,0]]"});
  SCOPED_TRACE(fc.dump());
  EXPECT_EQ(fc["plant_fault"], "");
  const double fc_peak = peakForce("envelope_ceiling_fc", 9.0, 12.0);
  std::printf("ceiling 20 N, FC asking 35 N: table peak %.2f N\n", fc_peak);
  EXPECT_NEAR(fc_peak, 20.0, 1.5);
}

// The largest value of a column of a run's log.
double columnMax(const std::string& dir, const std::string& column) {
  const auto cols =
      readColumns(std::filesystem::path(::testing::TempDir()) / dir / "log.csv", {column});
  return *std::max_element(cols[0].values.begin(), cols[0].values.end());
}

TEST(SafetyEnvelopeLoop, AToolSpeedBoundSlowsTheRealToolAndTheHoldStays) {
  // The adapted pose's steps follow the commands' irregular arrival (jitter, a 10 Hz feedback):
  // up to 0.9 m/s for a tick without a bound. The real tool (measured TCP, the IC's tracking
  // behind the adapted pose) moves at 0.08 m/s at most here; 0.03 m/s holds it there (the IC's
  // lag overshoots a little), and the presses are still made and held.
  const nlohmann::json s = run("envelope_speed", {"safety.max_tool_speed_m_s=0.03"});
  SCOPED_TRACE(s.dump());
  EXPECT_EQ(s["plant_fault"], "");
  EXPECT_TRUE(s["stable"].get<bool>());
  EXPECT_EQ(s["contact_episodes"], 2);
  EXPECT_EQ(s["hold_min_within_band"].get<double>(), 1.0);
  const double v = columnMax("envelope_speed", "tcp_speed");
  std::printf("tool speed bound 0.03 m/s: fastest measured TCP %.4f m/s\n", v);
  EXPECT_LE(v, 0.03 * 1.3);
  EXPECT_GE(v, 0.03 * 0.8);  // the bound, not the script, set the pace
}

TEST(SafetyEnvelopeLoop, BadSafetyValuesAreRefusedByName) {
  auto error = [](const std::vector<std::string>& sets) {
    try {
      run("envelope_bad", sets);
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(error({"safety.max_contact_force_n=8"}).find("safety.max_contact_force_n"),
            std::string::npos);
  EXPECT_NE(error({"safety.workspace.enabled=true", "safety.workspace.min=[1, 0, 0]"})
                .find("safety.workspace.min[0]"),
            std::string::npos);
  EXPECT_NE(error({"safety.forbidden_spheres=[[0.5, 0, 0.5, -1]]"})
                .find("safety.forbidden_spheres[0] radius"),
            std::string::npos);
  EXPECT_NE(error({"safety.max_tool_speed_m_s=-0.1"}).find("safety.max_tool_speed_m_s"),
            std::string::npos);
  EXPECT_NE(error({"safety.max_tool_angular_speed_rad_s=nan"})
                .find("safety.max_tool_angular_speed_rad_s"),
            std::string::npos);
}

}  // namespace
}  // namespace fictel::scenarios
