#include <cmath>

#include <gtest/gtest.h>

#include <fictel/config/config.h>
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
  EXPECT_EQ(errorOf(c), "config field 'teleop.keyframes[1]' must have 6 or 7 numbers");
}

}  // namespace
}  // namespace fictel::scenarios
