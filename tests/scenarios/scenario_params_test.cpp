// docs/parameters.md is what `fictel params` prints for the headline scenario, and the master's and
// link's declared bounds are enforced when a scenario loads.
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include <fictel/config/declared_params.h>
#include <fictel/config/param_loader.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/scenario_params.h>
#include <fictel/scenarios/teleop_rig.h>

namespace fictel::scenarios {
namespace {

std::string errorOf(const std::vector<std::string>& overrides) {
  try {
    scenarioParameters(loadScenarioConfig(kParametersDocScenario, overrides));
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioParams, DocsParametersMdIsTheGeneratedTable) {
  std::ifstream in(FICTEL_SOURCE_DIR "/docs/parameters.md");
  ASSERT_TRUE(in) << "docs/parameters.md is missing";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const std::string marker = "<!-- generated: fictel params -->\n";
  const std::size_t at = doc.find(marker);
  ASSERT_NE(at, std::string::npos) << "docs/parameters.md lost its marker";
  const config::Config c = loadScenarioConfig(kParametersDocScenario, {});
  EXPECT_EQ(doc.substr(at + marker.size()), config::parametersMarkdown(scenarioParameters(c)))
      << "docs/parameters.md is stale: keep its head, append the output of `fictel params`";
}

TEST(ScenarioParams, MasterAndLinkKeysAreDeclaredAndTheirBoundsEnforced) {
  const config::Config c = loadScenarioConfig(kParametersDocScenario, {});
  std::set<std::string> declared;
  for (const params::TableRow& r : scenarioParameters(c)) declared.insert(r.key);
  for (const std::string& key : c.leafKeys()) {
    if (key.rfind("master.", 0) == 0 || key.rfind("link.", 0) == 0) {
      EXPECT_TRUE(declared.count(key)) << key << " is in the scenario but declared nowhere";
    }
  }
  EXPECT_NE(errorOf({"master.mapping.translation_scale=0"})
                .find("'master.mapping.translation_scale' must be positive"),
            std::string::npos);
  EXPECT_NE(errorOf({"master.feedback.force_scale=1.5"})
                .find("'master.feedback.force_scale' must be in [0, 1]"),
            std::string::npos);
  EXPECT_NE(errorOf({"master.feedback.method=psychic"})
                .find("'master.feedback.method' must be direct | local-model"),
            std::string::npos);
  EXPECT_NE(errorOf({"link.loss=1.5"}).find("'link.loss' must be in [0, 1]"), std::string::npos);
  EXPECT_NE(errorOf({"link.seed=-3"}).find("'link.seed' must be >= 0"), std::string::npos);
  EXPECT_EQ(errorOf({"master.feedback.method=wave", "link.delay_s=0.5"}), "");
}

TEST(ScenarioParams, AnOptionalKeyLeftOutKeepsTheDefault) {
  config::Config c = loadScenarioConfig(kParametersDocScenario, {});
  LinkConfig link;
  link.command_timeout_s = 0.123;
  c.erase("link");
  c.merge(config::Config::parse(
      "link: {delay_s: 0.1, jitter_s: 0.0, loss: 0.0, feedback_hz: 10.0, seed: 1}"));
  config::loadDeclared(c, "link", link);
  EXPECT_EQ(link.command_timeout_s, 0.123);
  EXPECT_EQ(link.delay_s, 0.1);
}

}  // namespace
}  // namespace fictel::scenarios
