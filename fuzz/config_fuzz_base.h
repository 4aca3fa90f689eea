// What the config fuzz targets share: the configs a user's input is written over
// (configs/gains.yaml
// + one scenario's file, as `fictel run` assembles them), the checks a run applies to them before
// it simulates anything, and the property every rejection must have.
#pragma once

#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include <fictel/config/config.h>

namespace fictel::fuzz {

/// Number of scenario files in the data directory (configs/scenarios/*.yaml).
std::size_t scenarioCount();
/// gains.yaml merged with scenario file `index % scenarioCount()`, loaded once.
const config::Config& baseConfig(std::size_t index);
/// Its leaf keys, and those of them that hold a finite number (computed once: the per-input
/// checks would otherwise spend most of their time here).
const std::vector<std::string>& baseLeafKeys(std::size_t index);
const std::set<std::string>& baseNumberKeys(std::size_t index);

/// True when `key` (a leaf) lies in a section checkLikeARun reads: only then can a change to it
/// change that verdict, which the base config passes.
bool checkedByARun(const std::string& key);

/// The load-time checks of a run that need no simulator: the arm controller's gains
/// (config::readArmController, with the model's 1 ms step) and the scenario's top-level numbers.
/// Throws config::ConfigError naming the key.
void checkLikeARun(const config::Config& c);

/// Aborts (a fuzzer finding) unless `message` names a key or the source: a quoted 'name' in it.
void requireNamedError(const std::string& message, const std::string& input_kind);

}  // namespace fictel::fuzz
