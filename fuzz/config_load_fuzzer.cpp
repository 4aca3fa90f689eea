// libFuzzer target for a user's config file (`fictel run <file>`, `--config`): YAML text written
// over gains.yaml + a scenario's file (the first input byte picks which), then the run's load-time
// checks. Properties: only config::ConfigError escapes, and its message names a key or the file;
// a file that loads keeps every key's type (numbers stay finite numbers, booleans booleans), adds
// no key, and its dump (the config.yaml beside a run) parses back to the same tree.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "config_fuzz_base.h"

namespace {

using fictel::config::Config;
using fictel::config::ConfigError;

[[noreturn]] void fail(const char* what, const std::string& key) {
  std::fprintf(stderr, "config load: %s '%s'\n", what, key.c_str());
  std::abort();
}

// The type rule Config::overlay promises, for the keys the user's file wrote.
void requireTypesKept(std::size_t base, const Config& c, const std::vector<std::string>& written) {
  if (c.leafKeys() != fictel::fuzz::baseLeafKeys(base)) fail("the key set changed", "");
  for (const std::string& key : written) {
    if (fictel::fuzz::baseNumberKeys(base).count(key) == 0) continue;
    try {
      (void)c.number(key);
    } catch (const ConfigError&) {
      fail("a number became something else:", key);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t base = data[0];
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  // The base is copied only for a file that parses (most mutated inputs do not): under ASan the
  // copy of a whole layered scenario is most of an input's cost.
  std::optional<Config> c;
  std::vector<std::string> written;
  try {
    Config user = Config::parse(text, "'user.yaml'");
    user.erase("scenario");
    written = user.leafKeys();
    c.emplace(fictel::fuzz::baseConfig(base));
    c->overlay(user);
    // What was written is what config.yaml beside the run will say: it must read back the same.
    const std::string dumped = user.dump();
    if (Config::parse(dumped, "dump").dump() != dumped) fail("the dump does not parse back", "");
  } catch (const ConfigError& e) {
    fictel::fuzz::requireNamedError(e.what(), "config load");
    return 0;
  }
  requireTypesKept(base, *c, written);
  if (std::none_of(written.begin(), written.end(), fictel::fuzz::checkedByARun)) return 0;
  try {
    fictel::fuzz::checkLikeARun(*c);
  } catch (const ConfigError& e) {
    fictel::fuzz::requireNamedError(e.what(), "config load");
  }
  return 0;
}
