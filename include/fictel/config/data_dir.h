// Where fictel's data (configs/, models/) is, for a binary run from anywhere: installed, moved, or
// in its build tree.
#pragma once

#include <filesystem>

namespace fictel::config {

/// The data directory, holding configs/gains.yaml, configs/scenarios/ and models/. In order:
/// $FICTEL_DATA_DIR if set (an error if it holds no configs/gains.yaml: never silently another);
/// <directory of the running executable>/../share/fictel (an installed fictel); the source tree,
/// only when the executable lies in the build tree it was built in. Throws ConfigError naming
/// every place looked in.
std::filesystem::path dataDir();

}  // namespace fictel::config
