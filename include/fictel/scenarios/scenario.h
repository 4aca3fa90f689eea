// The registry of runnable experiments (`fictel run <name>`), and how their configuration is
// assembled: configs/gains.yaml (the one gain set) + configs/scenarios/<name>.yaml + --set
// overrides.
#pragma once

#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <fictel/config/config.h>

namespace fictel::scenarios {

struct ScenarioContext {
  std::string out_dir;   ///< where log.csv, summary.json, plots and config.yaml go
  bool progress = true;  ///< print a progress line on stderr
};

/// Runs one experiment and returns its summary (also written to out_dir/summary.json).
using ScenarioFn = nlohmann::json (*)(const config::Config& config, const ScenarioContext& ctx);

struct ScenarioInfo {
  const char* name;
  const char* description;
  ScenarioFn run;
};

std::span<const ScenarioInfo> registeredScenarios();
const ScenarioInfo* findScenario(const std::string& name);

/// Loads the gains and the scenario's file, writes each of `config_files` over them in order
/// (Config::overlay: a user's operator script, link or gain changes), then applies every
/// "key=value" override in order. Throws config::ConfigError naming the file and the key.
config::Config loadScenarioConfig(const std::string& name,
                                  const std::vector<std::string>& overrides,
                                  const std::vector<std::string>& config_files = {});

/// Runs a scenario end to end: writes out_dir/config.yaml, runs it, writes summary.json.
nlohmann::json runScenario(const std::string& name, const std::vector<std::string>& overrides,
                           const ScenarioContext& ctx,
                           const std::vector<std::string>& config_files = {});

// The scenarios themselves.
nlohmann::json runReach(const config::Config& config, const ScenarioContext& ctx);
/// Bilateral teleoperation through a delayed link (teleop_scenario.cpp), free space / contact.
nlohmann::json runFreeSpace(const config::Config& config, const ScenarioContext& ctx);
nlohmann::json runContact(const config::Config& config, const ScenarioContext& ctx);
/// Contact held for seconds on each surface (the case every medical scenario shares).
nlohmann::json runContactHold(const config::Config& config, const ScenarioContext& ctx);

}  // namespace fictel::scenarios
