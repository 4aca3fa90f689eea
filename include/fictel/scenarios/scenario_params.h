// Every declared parameter of a scenario's configuration (math/param_table.h): the gain set and,
// where the scenario has them, its master and link sections. What `fictel params` prints.
#pragma once

#include <string>
#include <vector>

#include <fictel/config/config.h>
#include <fictel/math/param_table.h>

namespace fictel::scenarios {

/// The scenario whose parameters docs/parameters.md lists (the README's headline run).
inline constexpr const char* kParametersDocScenario = "contact-hold";

/// config::gainParameters, then sections `master`, `link`, `plant.model_mismatch`,
/// `plant.sensors` and `plant.collision` when `c` has them, with the values in `c`. Throws
/// config::ConfigError as loading does.
std::vector<params::TableRow> scenarioParameters(const config::Config& c);

}  // namespace fictel::scenarios
