#include <fictel/config/scenario_layers.h>

namespace fictel::config {

Config layeredScenarioConfig(const std::filesystem::path& data_root,
                             const std::filesystem::path& scenario_file) {
  Config c = Config::loadFile((data_root / "configs" / "gains.yaml").string());
  // The safety envelope's defaults (none in force), then the scenario, whose own `safety`
  // section, if it has one, is written over them.
  c.merge(Config::loadFile((data_root / "configs" / "safety.yaml").string()));
  Config scenario = Config::loadFile(scenario_file.string());
  const Config scenario_safety = scenario.section("safety");
  scenario.erase("safety");
  c.merge(scenario);
  c.overlay(scenario_safety);
  return c;
}

}  // namespace fictel::config
