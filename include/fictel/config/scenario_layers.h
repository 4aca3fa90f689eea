// How a scenario's configuration is layered, in one place for the runs and the fuzzers: the
// gains (configs/gains.yaml), the safety envelope's defaults (configs/safety.yaml), the scenario
// file merged over them, and the scenario's own `safety` section written over the defaults.
#pragma once

#include <filesystem>

#include <fictel/config/config.h>

namespace fictel::config {

/// The layers under `data_root` (config::dataDir()) for the scenario file `scenario_file`.
/// Throws ConfigError for a missing or malformed file.
Config layeredScenarioConfig(const std::filesystem::path& data_root,
                             const std::filesystem::path& scenario_file);

}  // namespace fictel::config
