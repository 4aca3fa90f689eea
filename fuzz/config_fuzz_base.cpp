#include "config_fuzz_base.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include <fictel/config/data_dir.h>
#include <fictel/config/gains.h>
#include <fictel/config/scenario_layers.h>

namespace fictel::fuzz {
namespace {

// The panda model's timestep: the period the gains are checked against in a run.
constexpr double kModelStep_s = 1e-3;

struct Base {
  config::Config config;
  std::vector<std::string> leaves;
  std::set<std::string> numbers;
};

const std::vector<Base>& bases() {
  static const std::vector<Base> all = [] {
    const std::filesystem::path root = config::dataDir();
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(root / "configs" / "scenarios")) {
      if (e.path().extension() == ".yaml") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());  // the first byte picks the same file on every machine
    std::vector<Base> out;
    for (const auto& f : files) {
      Base b;
      b.config = config::layeredScenarioConfig(root, f);  // as a run layers it
      b.leaves = b.config.leafKeys();
      for (const std::string& key : b.leaves) {
        try {
          (void)b.config.number(key);
          b.numbers.insert(key);
        } catch (const config::ConfigError&) {
        }
      }
      checkLikeARun(b.config);  // the committed configs pass: a finding is the input's doing
      out.push_back(std::move(b));
    }
    if (out.empty()) std::abort();
    return out;
  }();
  return all;
}

}  // namespace

std::size_t scenarioCount() {
  return bases().size();
}

const config::Config& baseConfig(std::size_t index) {
  return bases()[index % bases().size()].config;
}

const std::vector<std::string>& baseLeafKeys(std::size_t index) {
  return bases()[index % bases().size()].leaves;
}

const std::set<std::string>& baseNumberKeys(std::size_t index) {
  return bases()[index % bases().size()].numbers;
}

bool checkedByARun(const std::string& key) {
  return key.rfind("interaction.", 0) == 0 || key.rfind("motion_adaptation.", 0) == 0;
}

void checkLikeARun(const config::Config& c) {
  (void)config::readArmController(c, kModelStep_s);
}

void requireNamedError(const std::string& message, const std::string& input_kind) {
  const auto open = message.find('\'');
  const bool named = open != std::string::npos && message.find('\'', open + 2) != std::string::npos;
  if (!named) {
    std::fprintf(stderr, "%s: a config error that names no key: %s\n", input_kind.c_str(),
                 message.c_str());
    std::abort();
  }
}

}  // namespace fictel::fuzz
