// One set of gains for every scenario, as in the paper: each registered scenario's configuration
// (gains.yaml, the safety defaults, the scenario file) holds every value of configs/gains.yaml
// unchanged — the FIC/NLPD gains, the postural gains, the torque limits, the MA's
// `motion_adaptation` section, the FC, the wrench observer. Scenarios change tools (a `tool`
// section declares its payload), environments, links and which terms are on (the `enabled`
// switches), never a gain.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include <fictel/config/config.h>
#include <fictel/config/data_dir.h>
#include <fictel/scenarios/scenario.h>

namespace fictel::scenarios {
namespace {

// Switches, not gains: a scenario may turn a term on or off.
bool isSwitch(const std::string& key) {
  const std::string suffix = ".enabled";
  return key.size() >= suffix.size() &&
         key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A leaf's value as text: a scalar as written, a list as its numbers.
std::string valueOf(const config::Config& c, const std::string& key) {
  try {
    return c.text(key);
  } catch (const config::ConfigError&) {
    std::string out;
    for (double v : c.numbers(key)) out += std::to_string(v) + " ";
    return out;
  }
}

TEST(OneGainSet, EveryScenarioRunsWithTheGainsFileUnchanged) {
  const config::Config gains = config::Config::loadFile(
      (std::filesystem::path(config::dataDir()) / "configs" / "gains.yaml").string());
  const auto keys = gains.leafKeys();
  ASSERT_GT(keys.size(), 50u);  // the whole gain set, not a stub
  int compared = 0;
  for (const ScenarioInfo& s : registeredScenarios()) {
    const config::Config c = loadScenarioConfig(s.name, {}, {});
    for (const std::string& key : keys) {
      if (isSwitch(key)) continue;
      ASSERT_TRUE(c.has(key)) << s.name << " lacks " << key;
      EXPECT_EQ(valueOf(c, key), valueOf(gains, key)) << s.name << " changes " << key;
      ++compared;
    }
  }
  EXPECT_GE(compared, 6 * 50);  // reach … rehab, ultrasound
  // The check can fail: a scenario override of a gain is seen.
  const config::Config changed =
      loadScenarioConfig("contact", {"interaction.nlpd.linear.stiffness=600"}, {});
  EXPECT_NE(valueOf(changed, "interaction.nlpd.linear.stiffness"),
            valueOf(gains, "interaction.nlpd.linear.stiffness"));
}

}  // namespace
}  // namespace fictel::scenarios
