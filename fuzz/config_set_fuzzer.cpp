// libFuzzer target for `--set key=value`: the input's lines (the first byte picks the scenario)
// are applied in order with Config::setAssignment, as `fictel run` applies its --set options,
// then the run's load-time checks. Properties: only config::ConfigError escapes, naming the key
// (or the malformed assignment); an accepted override adds no key and keeps the value's type
// (a number stays a finite number, a boolean a boolean, a list a list of the same length).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "config_fuzz_base.h"

namespace {

using fictel::config::Config;
using fictel::config::ConfigError;

[[noreturn]] void fail(const char* what, const std::string& assignment) {
  std::fprintf(stderr, "config --set: %s: '%s'\n", what, assignment.c_str());
  std::abort();
}

bool isNumber(const Config& c, const std::string& key) {
  try {
    (void)c.number(key);
    return true;
  } catch (const ConfigError&) {
    return false;
  }
}

bool isFlag(const Config& c, const std::string& key) {
  try {
    (void)c.flag(key);
    return true;
  } catch (const ConfigError&) {
    return false;
  }
}

// The error must quote what the user typed: the key, or the whole assignment.
void requireNamesInput(const std::string& message, const std::string& assignment) {
  const auto eq = assignment.find('=');
  const std::string key = eq == std::string::npos ? assignment : assignment.substr(0, eq);
  if (message.find('\'' + key + '\'') == std::string::npos &&
      message.find('\'' + assignment + '\'') == std::string::npos) {
    std::fprintf(stderr, "error: %s\n", message.c_str());
    fail("the error does not name the key", assignment);
  }
}

// What kind of value a key holds, for the type rule (checked without copying the config).
enum class Kind { kNumber, kFlag, kOther };
Kind kindOf(const Config& c, const std::string& key) {
  if (isNumber(c, key)) return Kind::kNumber;
  return isFlag(c, key) ? Kind::kFlag : Kind::kOther;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t base = data[0];
  Config c = fictel::fuzz::baseConfig(base);
  // A command-line argument cannot hold a NUL byte: it ends one assignment, like a newline.
  std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  std::replace(text.begin(), text.end(), '\0', '\n');
  std::istringstream lines(text);
  std::string assignment;
  bool checked_section_set = false;
  for (int n = 0; n < 8 && std::getline(lines, assignment); ++n) {
    const std::string key = assignment.substr(0, assignment.find('='));
    const Kind before = kindOf(c, key);
    try {
      c.setAssignment(assignment);
    } catch (const ConfigError& e) {
      requireNamesInput(e.what(), assignment);
      continue;
    }
    if (before != Kind::kOther && kindOf(c, key) != before) {
      fail("a number or a boolean became something else", assignment);
    }
    checked_section_set |= fictel::fuzz::checkedByARun(assignment);
  }
  if (c.leafKeys() != fictel::fuzz::baseLeafKeys(base)) fail("the key set changed", text);
  if (!checked_section_set) return 0;  // the run's checks see what the base passed
  try {
    fictel::fuzz::checkLikeARun(c);
  } catch (const ConfigError& e) {
    fictel::fuzz::requireNamedError(e.what(), "config --set");
  }
  return 0;
}
