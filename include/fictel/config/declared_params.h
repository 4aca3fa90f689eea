// The parameters of configs/gains.yaml, listed from their structs' declarations
// (math/param_table.h): what `fictel params` prints and docs/parameters.md holds.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <fictel/config/config.h>
#include <fictel/config/param_loader.h>
#include <fictel/math/param_table.h>

namespace fictel::config {

/// Loads `p` from section `prefix` of `c` through its declarations, then appends its rows (the
/// values shown are the ones the loader read). Throws ConfigError as loading does.
template <class Struct>
void listDeclared(const Config& c, const char* prefix, Struct& p,
                  std::vector<params::TableRow>& rows) {
  loadDeclared(c, prefix, p);
  params::TableWriter table(prefix);
  describeParams(std::as_const(p), table);
  rows.insert(rows.end(), table.rows().begin(), table.rows().end());
}

/// Every declared parameter of the gain set — sections interaction, motion_adaptation,
/// wrench_observer and force_control — with its value in `gains` (ConfigError as when loading).
std::vector<params::TableRow> gainParameters(const Config& gains);

/// The rows as a Markdown table, one section per top-level key.
std::string parametersMarkdown(const std::vector<params::TableRow>& rows);

}  // namespace fictel::config
