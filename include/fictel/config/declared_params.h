// The parameters of configs/gains.yaml, listed from their structs' declarations
// (math/param_table.h): what `fictel params` prints and docs/parameters.md holds.
#pragma once

#include <string>
#include <vector>

#include <fictel/config/config.h>
#include <fictel/math/param_table.h>

namespace fictel::config {

/// Every declared parameter of the gain set — sections interaction, motion_adaptation,
/// wrench_observer and force_control — with its value in `gains` (ConfigError as when loading).
std::vector<params::TableRow> gainParameters(const Config& gains);

/// The rows as a Markdown table, one section per top-level key.
std::string parametersMarkdown(const std::vector<params::TableRow>& rows);

}  // namespace fictel::config
