#include <cmath>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include <fictel/config/config.h>
#include <fictel/scenarios/operator_controls.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/teleop_script.h>

namespace fictel::scenarios {
namespace {

std::string errorOf(const config::Config& c) {
  try {
    readKeyframeScript(c);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return {};
}

// A 7th column turns the handle about the device's z axis (a scalpel's heading); rows without it
// keep the handle unturned, and the script slerps between.
TEST(TeleopScript, AnOptionalSeventhColumnTurnsTheHandle) {
  const config::Config c = config::Config::parse(
      "teleop: {keyframes: [[0, 0, 0, 0, 1, 0], [1, 0.01, 0, 0, 1, 0, 1.5707963267948966], "
      "[2, 0, 0, 0, 1, 0]]}");
  const sim::KeyframeScript s = readKeyframeScript(c);
  EXPECT_NEAR(s.at(0.0).pose_D.q.angularDistance(Quat::Identity()), 0.0, 1e-12);
  const Quat q1 = s.at(1.0).pose_D.q;
  EXPECT_NEAR((q1 * Vec3::UnitX() - Vec3::UnitY()).norm(), 0.0, 1e-12);  // x turned onto y
  EXPECT_NEAR(s.at(0.5).pose_D.q.angularDistance(Quat::Identity()), M_PI / 4, 1e-9);
  EXPECT_NEAR(s.at(2.0).pose_D.q.angularDistance(Quat::Identity()), 0.0, 1e-12);
}

TEST(TeleopScript, ARowOfTheWrongLengthIsNamed) {
  const config::Config c = config::Config::parse(
      "teleop: {keyframes: [[0, 0, 0, 0, 1, 0], [1, 0, 0, 0, 1, 0, 0.1, 2]]}");
  EXPECT_EQ(errorOf(c), "config field 'teleop.keyframes[1]' must have 6, 7 or 11 numbers");
  EXPECT_EQ(errorOf(config::Config::parse("teleop: {keyframes: [[0, 0, 0, 0, 1, 0, 0, 0, 0, 0, "
                                          "0, 0]]}")),
            "config field 'teleop.keyframes[0]' must have 6 or up to 11 numbers");
}

std::string controlsError(const std::string& rows) {
  try {
    (void)ControlsTrack(config::Config::parse("teleop: {keyframes: [" + rows + "]}"));
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return {};
}

TEST(OperatorControls, EveryBadControlsColumnIsNamed) {
  const std::string ok = "[0, 0, 0, 0, 1, 0, 0, 20, 10, 0.1, 0.05]";
  EXPECT_EQ(controlsError(ok), "");
  EXPECT_TRUE(
      ControlsTrack(config::Config::parse("teleop: {keyframes: [[0, 0, 0, 0, 1, 0]]}")).empty());
  EXPECT_EQ(controlsError(ok + ", [1, 0, 0, 0, 1, 0, 0]"),
            "config field 'teleop.keyframes[1]' has 7 numbers: with the controls columns (11) "
            "every row has them");
  const std::pair<const char*, const char*> bad[] = {
      {"[0, 0, 0, 0, 1, 0, 0, 8192, 10, 0.1, 0]", "[7]' (controls"},
      {"[0, 0, 0, 0, 1, 0, 0, 1.5, 10, 0.1, 0]", "[7]' (controls"},
      {"[0, 0, 0, 0, 1, 0, 0, -1, 10, 0.1, 0]", "[7]' (controls"},
      {"[0, 0, 0, 0, 1, 0, 0, 1, -1, 0.1, 0]", "[8]' (fc_N"},
      {"[0, 0, 0, 0, 1, 0, 0, 1, 101, 0.1, 0]", "[8]' (fc_N"},
      {"[0, 0, 0, 0, 1, 0, 0, 1, 10, -0.1, 0]", "[9]' (delay_s"},
      {"[0, 0, 0, 0, 1, 0, 0, 1, 10, 9000, 0]", "[9]' (delay_s"},
      {"[0, 0, 0, 0, 1, 0, 0, 1, 10, 0.1, 1.5]", "[10]' (loss"},
      {"[0, 0, 0, 0, 1, 0, 0, 1, 10, .nan, 0]", "[9]'"},
  };
  for (const auto& [row, field] : bad) {
    const std::string e = controlsError(ok + ", " + row);
    EXPECT_NE(e.find(std::string("'teleop.keyframes[1]") + field), std::string::npos)
        << row << " -> '" << e << "'";
  }
}

// The two-arm bits (coordination 512, relative term 1024, the arms 2048/4096) parse, and a
// one-arm rig refuses them rather than replay a session without its coordination.
TEST(OperatorControls, AOneArmRunRefusesTheTwoArmControls) {
  EXPECT_EQ(controlsError("[0, 0, 0, 0, 1, 0, 0, 7680, 10, 0.1, 0]"), "");
  TeleopRig rig(loadScenarioConfig("free-space", {}));
  OperatorControls to = controlsOf(rig);
  EXPECT_EQ(applyControls(rig, to, to), "");
  to.bits |= kControlCoordination;
  EXPECT_NE(applyControls(rig, controlsOf(rig), to).find("two-arm"), std::string::npos);
}

TEST(OperatorControls, RunsThatCannotReplayThemRefuseThem) {
  const config::Config with =
      config::Config::parse("teleop: {keyframes: [[0, 0, 0, 0, 1, 0, 0, 20, 10, 0.1, 0.05]]}");
  try {
    refuseControls(with, "chip");
    ADD_FAILURE() << "accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("which chip does not replay"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(
      refuseControls(config::Config::parse("teleop: {keyframes: [[0, 0, 0, 0, 1, 0]]}"), "chip"));
}

}  // namespace
}  // namespace fictel::scenarios
