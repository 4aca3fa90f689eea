#include <filesystem>
#include <system_error>

#include <fictel/config/config.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/scenario_source.h>

namespace fictel::scenarios {

std::string scenarioNames() {
  std::string names;
  for (const ScenarioInfo& s : registeredScenarios()) {
    names += std::string(names.empty() ? "" : ", ") + s.name;
  }
  return names;
}

ScenarioSource resolveScenarioSource(const std::string& arg) {
  if (findScenario(arg) != nullptr) return {arg, "", arg};
  namespace fs = std::filesystem;
  const fs::path p(arg);
  std::error_code ec;
  const bool yaml_name = p.extension() == ".yaml" || p.extension() == ".yml";
  if (!yaml_name && !fs::is_regular_file(p, ec)) {
    throw config::ConfigError("unknown scenario '" + arg + "' (one of: " + scenarioNames() +
                              "; or a scenario file, .yaml)");
  }
  if (!fs::is_regular_file(p, ec)) {
    throw config::ConfigError("scenario file '" + arg + "' does not exist or is not a file");
  }
  const config::Config file = config::Config::loadFile(arg);
  if (!file.has("scenario")) {
    throw config::ConfigError(arg +
                              ": a scenario file needs a top-level key 'scenario' naming the "
                              "scenario it is written over (one of: " +
                              scenarioNames() + ")");
  }
  std::string base;
  try {
    base = file.text("scenario");
  } catch (const config::ConfigError& e) {
    throw config::ConfigError(arg + ": " + e.what());
  }
  if (findScenario(base) == nullptr) {
    throw config::ConfigError(arg + ": config key 'scenario' names no scenario ('" + base +
                              "'; one of: " + scenarioNames() + ")");
  }
  return {base, fs::absolute(p).lexically_normal().string(), p.stem().string()};
}

}  // namespace fictel::scenarios
