// What `fictel run <scenario>` names: a registered scenario, or a user's YAML file whose
// `scenario:` key names the registered one it is written over.
#pragma once

#include <string>

namespace fictel::scenarios {

struct ScenarioSource {
  std::string base;   ///< the registered scenario: its configs/scenarios/<base>.yaml and its code
  std::string file;   ///< the user's scenario file; empty for a registered name
  std::string label;  ///< names the run (default runs/<label>): base, or the file's stem
};

/// A registered name is itself; an argument ending in .yaml / .yml, or naming an existing file, is
/// a scenario file, which must hold a top-level `scenario: <registered name>`. Throws
/// config::ConfigError naming the argument, the file or the key.
ScenarioSource resolveScenarioSource(const std::string& arg);

/// "reach, free-space, ..." for messages and help.
std::string scenarioNames();

}  // namespace fictel::scenarios
