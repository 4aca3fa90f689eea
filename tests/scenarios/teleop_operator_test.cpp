// The operator of a teleoperation scenario from its config: force goals are read row by row, and
// what cannot be meant is refused by name.
#include <gtest/gtest.h>

#include <fictel/scenarios/teleop_operator.h>

#include "../config/config_error_of.h"

namespace fictel::scenarios {
namespace {

config::Config goals(const std::string& rows) {
  return config::Config::parse("teleop: {force_goals: " + rows + "}");
}

TEST(TeleopOperatorConfig, GoalsAreHeldInTimeOrderWithUnitDirections) {
  const auto g = readForceGoals(goals("[[1, 1, 0, 0, -2, 5], [3, 0, 0, 0, 0, 0]]"));
  ASSERT_EQ(g.size(), 2u);
  EXPECT_TRUE(g[0].goal.active);
  EXPECT_NEAR((g[0].goal.direction_D - Vec3(0, 0, -1)).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(g[0].goal.felt_force_N, 5.0);
  EXPECT_FALSE(g[1].goal.active);  // an "off" row needs no direction
}

TEST(TeleopOperatorConfig, BadGoalRowsAreNamed) {
  using config::test::errorOf;
  EXPECT_NE(errorOf([] {
              readForceGoals(goals("[[1, 1, 0, 0, 0, 5]]"));
            }).find("teleop.force_goals[0][2..4]"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              readForceGoals(goals("[[2, 1, 1, 0, 0, 5], [1, 0, 0, 0, 0, 0]]"));
            }).find("teleop.force_goals[1][0]"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              readForceGoals(goals("[[1, 1, 1, 0, 0, -5]]"));
            }).find("teleop.force_goals[0][5]"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              readForceGoals(goals("[[1, 2, 1, 0, 0, 5]]"));
            }).find("teleop.force_goals[0][1]"),
            std::string::npos);
}

TEST(TeleopOperatorConfig, AnOperatorOutsideHumanRangeIsNamed) {
  using config::test::errorOf;
  const std::string base =
      "teleop: {operator: {enabled: true, reaction_time_s: R, bandwidth_hz: 1.5, force_gain: "
      "0.01, max_offset_m: 0.1, max_lean_speed_m_s: 0.05, release_s: 0.5, max_grip: G, "
      "grip_onset_speed: 0.05, "
      "grip_rise_s: 0.1, grip_relax_s: 1.0}}";
  const auto with = [&](const std::string& r, const std::string& g) {
    std::string y = base;
    y.replace(y.find('R'), 1, r);
    y.replace(y.find(" G"), 2, " " + g);
    return config::Config::parse(y);
  };
  EXPECT_EQ(errorOf([&] { readReactiveOperator(with("0.2", "4")); }), "");
  EXPECT_NE(errorOf([&] {
              readReactiveOperator(with("3", "4"));
            }).find("teleop.operator.reaction_time_s"),
            std::string::npos);
  EXPECT_NE(
      errorOf([&] { readReactiveOperator(with("0.2", "0.5")); }).find("teleop.operator.max_grip"),
      std::string::npos);
}

}  // namespace
}  // namespace fictel::scenarios
