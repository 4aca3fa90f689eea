// `fictel run bimanual-lift`: two arms squeeze a 0.2 kg box, lift it 5 cm, carry it round a
// circle turning it, set it down and let go; the box is held by friction alone. The verdict
// `held` must be false when the box slips in the hands, as a user watching would say.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/scenarios/scenario.h>

namespace fictel::scenarios {
namespace {

nlohmann::json lift(const std::string& tag, const std::vector<std::string>& overrides = {}) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("bimanual_lift_" + tag);
  return runScenario("bimanual-lift", overrides,
                     {.out_dir = dir.string(), .progress = false, .plot = false});
}

TEST(BimanualLift, TheBoxIsLiftedCarriedAndSetDownWithoutSlipping) {
  const nlohmann::json s = lift("default");
  SCOPED_TRACE(s.dump());
  EXPECT_TRUE(s["completed"].get<bool>());
  EXPECT_TRUE(s["held"].get<bool>());
  EXPECT_EQ(s["plant_fault"], "");
  EXPECT_EQ(s["coordination_qp_failures"], 0);
  EXPECT_EQ(s["engage_failures"], 0);
  EXPECT_GE(s["box_max_rise_m"].get<double>(), 0.045);
  EXPECT_LE(s["max_slip_m"].get<double>(), 0.003);
  EXPECT_LE(s["box_tracking_rms_m"].get<double>(), 0.01);
  EXPECT_LE(s["box_final_offset_m"].get<double>(), 0.005);  // back on its pedestal
  EXPECT_NEAR(s["max_planned_squeeze_n"].get<double>(), 3.0, 0.01);
  for (const char* arm : {"left", "right"}) {
    EXPECT_EQ(s[arm]["limit_violations"], 0) << arm;
    EXPECT_LE(s[arm]["max_torque_rate_nm_s"].get<double>(), 1000.0) << arm;
  }
}

TEST(BimanualLift, TurningTheBoxTooFastInTheFingersIsCalledNotHeld) {
  // ±0.2 rad: the fingers' line contacts cannot carry the hands' turning moments and the box
  // turns and slips in them (6 mm measured).
  const nlohmann::json s = lift("turn", {"lift.turn=0.2"});
  SCOPED_TRACE(s.dump());
  EXPECT_TRUE(s["completed"].get<bool>());
  EXPECT_GT(s["max_slip_m"].get<double>(), 0.003);
  EXPECT_FALSE(s["held"].get<bool>());
}

TEST(BimanualLift, ABadScriptOrWorldIsRefusedNamingTheKey) {
  try {
    lift("bad_body", {"lift.object_body=nothing"});
    FAIL() << "accepted a missing body";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("lift.object_body"), std::string::npos) << e.what();
  }
  try {
    lift("bad_squeeze", {"grasp.contact.squeeze_force=-1"});
    FAIL() << "accepted a negative squeeze";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("grasp.contact.squeeze_force"), std::string::npos)
        << e.what();
  }
  try {  // each bound alone passes; together they contradict: named by the scenario's key
    lift("limits", {"grasp.contact.min_normal_force=5", "grasp.contact.max_normal_force=2"});
    FAIL() << "accepted a maximum below the minimum";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("grasp.contact.max_normal_force"), std::string::npos)
        << e.what();
  }
  {  // a scene stepping at 2 ms: the controllers run at 1 ms, so it is refused, not run
    namespace fs = std::filesystem;
    const fs::path d = fs::path(::testing::TempDir()) / "bimanual_lift_slow";
    fs::create_directories(d / "scenes");
    fs::copy_file(FICTEL_SOURCE_DIR "/models/two_pandas.xml", d / "two_pandas.xml",
                  fs::copy_options::overwrite_existing);
    std::ifstream in(FICTEL_SOURCE_DIR "/models/scenes/bimanual_box.xml");
    std::stringstream scene;
    scene << in.rdbuf();
    std::string text = scene.str();
    const std::string option = "<option cone=\"elliptic\" impratio=\"10\"/>";
    ASSERT_NE(text.find(option), std::string::npos);
    text.replace(text.find(option), option.size(),
                 "<option cone=\"elliptic\" impratio=\"10\" timestep=\"0.002\"/>");
    std::ofstream(d / "scenes" / "slow.xml") << text;
    try {
      lift("slow", {"plant.model=" + (d / "scenes" / "slow.xml").string()});
      FAIL() << "ran a 2 ms scene with 1 ms controllers";
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("plant.model"), std::string::npos) << e.what();
    }
  }
  try {
    lift("far", {"grasp.center=[1.5, 0.0, 0.4]"});
    FAIL() << "accepted an unreachable grasp";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("grasp.center"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fictel::scenarios
