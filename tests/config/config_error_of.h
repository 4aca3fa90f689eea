// The message of the ConfigError a call throws, or "" when it throws none: how the config tests
// check that a refusal names its key.
#pragma once

#include <functional>
#include <string>

#include <fictel/config/config.h>

namespace fictel::config::test {

inline std::string errorOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace fictel::config::test
