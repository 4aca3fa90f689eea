// The bad-input corpus of the configuration, key by key over every scenario's assembled config
// (gains.yaml + the scenario file): each leaf mistyped, non-finite or removed is an error that
// names that key, through --set, through a user's file and through the gain reader.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fictel/config/config.h>
#include <fictel/config/gains.h>

#include "config_error_of.h"

namespace fictel::config {
namespace {

const std::string kData = FICTEL_SOURCE_DIR "/configs";

std::vector<std::string> scenarioFiles() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(kData + "/scenarios")) {
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  }
  return out;
}

Config assembled(const std::string& scenario_file) {
  Config c = Config::loadFile(kData + "/gains.yaml");
  c.merge(Config::loadFile(scenario_file));
  return c;
}

using test::errorOf;

bool isNumber(const Config& c, const std::string& key) {
  return errorOf([&] { (void)c.number(key); }).empty();
}
bool isFlag(const Config& c, const std::string& key) {
  return errorOf([&] { (void)c.flag(key); }).empty();
}
bool isList(const Config& c, const std::string& key) {
  return errorOf([&] { (void)c.numbers(key); }).empty() ||
         errorOf([&] { (void)c.text(key); }).find("must be a string") != std::string::npos;
}

// `key: value` as a nested YAML document, for a user's file that sets just that key.
std::string nestedYaml(const std::string& key, const std::string& value) {
  std::string out, indent;
  std::size_t start = 0;
  for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1) {
    out += indent + key.substr(start, dot - start) + ":\n";
    indent += "  ";
  }
  return out + indent + key.substr(start) + ": " + value + "\n";
}

// The values that break a leaf of each type, with what the error must say besides the key.
std::vector<std::string> badValuesFor(const Config& c, const std::string& key) {
  if (isNumber(c, key)) return {"fast", ".nan", ".inf", "-.inf", "[1, 2]", "true"};
  if (isFlag(c, key)) return {"3", "maybe", "[true]"};
  if (isList(c, key)) return {"7", "text"};
  return {"[a, b]", "{x: 1}"};  // text: a single value only
}

TEST(ConfigBadInput, EveryLeafMistypedOrNonFiniteIsAnErrorNamingIt) {
  int cases = 0;
  for (const std::string& file : scenarioFiles()) {
    const Config base = assembled(file);
    for (const std::string& key : base.leafKeys()) {
      for (const std::string& bad : badValuesFor(base, key)) {
        Config viaSet = base;
        const std::string set_error = errorOf([&] { viaSet.set(key, bad); });
        EXPECT_NE(set_error.find("'" + key + "'"), std::string::npos)
            << file << ": --set " << key << "=" << bad << " -> '" << set_error << "'";
        Config viaFile = base;
        const std::string file_error =
            errorOf([&] { viaFile.overlay(Config::parse(nestedYaml(key, bad), "user.yaml")); });
        EXPECT_NE(file_error.find("'" + key + "'"), std::string::npos)
            << file << ": user.yaml " << key << ": " << bad << " -> '" << file_error << "'";
        EXPECT_NE(file_error.find("user.yaml"), std::string::npos) << file_error;
        ++cases;
      }
    }
  }
  EXPECT_GT(cases, 500);
}

TEST(ConfigBadInput, AnUnknownKeyAnywhereIsAnErrorNamingIt) {
  for (const std::string& file : scenarioFiles()) {
    const Config base = assembled(file);
    for (const std::string& key : base.leafKeys()) {
      const std::string typo = key + "_typo";
      Config c = base;
      EXPECT_NE(errorOf([&] { c.set(typo, "1"); }).find("'" + typo + "'"), std::string::npos);
      EXPECT_NE(errorOf([&] {
                  c.overlay(Config::parse(nestedYaml(typo, "1"), "user.yaml"));
                }).find("'" + typo + "'"),
                std::string::npos)
          << typo;
    }
  }
}

TEST(ConfigBadInput, AKeyThatIsNotANameIsAConfigErrorNamingItsSection) {
  // Found by fuzz_config_load: YAML allows a list, a map or null as a key, and reading the key
  // as a name threw yaml-cpp's conversion error (an internal error, not a bad-input one).
  for (const char* text : {"interaction:\n? switch_ramp_s: 0.5\n", "link: {[1, 2]: 3}\n",
                           "link: {~: 3}\n", "? [a]\n: 1\n", "teleop: [{a: 1, ? [b]: 2}]\n"}) {
    const std::string e = errorOf([&] { (void)Config::parse(text, "user.yaml"); });
    EXPECT_NE(e.find("is not a name"), std::string::npos) << text << " -> '" << e << "'";
    EXPECT_NE(e.find("user.yaml"), std::string::npos) << e;
  }
  EXPECT_NE(errorOf([] { (void)Config::parse("link:\n  ? {x: 1}\n  : 2\n"); }).find("'link'"),
            std::string::npos);
  Config c = Config::parse("teleop: {keys: [1, 2]}");
  EXPECT_NE(errorOf([&] { c.set("teleop.keys", "[{[1]: 2}]"); }).find("teleop.keys"),
            std::string::npos);
}

TEST(ConfigBadInput, AYamlTagAnywhereIsAConfigErrorNamingWhereItIs) {
  // Found by fuzz_config_load: a tagged map loaded, and the config.yaml dumped beside the run
  // ("!<!x>") read back as a different tree.
  const std::pair<const char*, const char*> cases[] = {
      {"!knter?ts.:\nscenario:\n", "<top level>"},
      {"link: !x {delay_s: 0.1}\n", "'link'"},
      {"link:\n  !t delay_s: 0.1\n", "'link.delay_s'"},
      {"link: {delay_s: !!float 0.1}\n", "'link.delay_s'"},
      {"teleop: {keys: [1, !x 2]}\n", "'teleop.keys[1]'"},
  };
  for (const auto& [text, where] : cases) {
    const std::string e = errorOf([&] { (void)Config::parse(text, "user.yaml"); });
    EXPECT_NE(e.find("YAML tag"), std::string::npos) << text << " -> '" << e << "'";
    EXPECT_NE(e.find(where), std::string::npos) << text << " -> '" << e << "'";
    EXPECT_NE(e.find("user.yaml"), std::string::npos) << e;
  }
  // Quoted and plain values are untagged: they still load.
  EXPECT_TRUE(errorOf([] { (void)Config::parse("link: {name: 'a', delay_s: 0.1}\n"); }).empty());
  Config c = Config::parse("link: {delay_s: 0.1}");
  const std::string e = errorOf([&] { c.set("link.delay_s", "!!str 0.2"); });
  EXPECT_NE(e.find("link.delay_s"), std::string::npos) << e;
  EXPECT_NE(e.find("YAML tag"), std::string::npos) << e;
  EXPECT_EQ(c.number("link.delay_s"), 0.1);
}

// Removes `key` from the tree (a field missing from a user's gain file).
Config without(const Config& c, const std::string& key) {
  YAML::Node root = YAML::Load(c.dump());
  YAML::Node parent = root;
  std::size_t start = 0;
  for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1) {
    parent.reset(parent[key.substr(start, dot - start)]);
  }
  parent.remove(key.substr(start));
  return Config::parse(YAML::Dump(root), "gains.yaml");
}

TEST(ConfigBadInput, EveryGainTheArmControllerReadsIsRequiredAndNamedWhenMissing) {
  const Config base = Config::loadFile(kData + "/gains.yaml");
  ASSERT_TRUE(errorOf([&] { readArmController(base, 1e-3); }).empty());
  int required = 0;
  for (const std::string& key : base.leafKeys()) {
    if (key.rfind("interaction.", 0) != 0 && key.rfind("motion_adaptation.", 0) != 0) continue;
    const std::string e = errorOf([&] { readArmController(without(base, key), 1e-3); });
    EXPECT_NE(e.find("missing config field '" + key + "'"), std::string::npos)
        << key << " removed -> '" << e << "'";
    ++required;
  }
  EXPECT_GT(required, 20);
}

TEST(ConfigBadInput, GainsOutOfRangeAreErrorsNamingTheKeyOrItsSection) {
  // Zero and hugely negative: every gain is a stiffness, a limit, a period or a weight. What is
  // rejected names the key set, or (a relation between two keys) its section; nothing else throws.
  const Config base = Config::loadFile(kData + "/gains.yaml");
  int rejected = 0;
  for (const std::string& key : base.leafKeys()) {
    if (key.rfind("interaction.", 0) != 0 && key.rfind("motion_adaptation.", 0) != 0) continue;
    if (!isNumber(base, key)) continue;
    for (const char* bad : {"0", "-1e9"}) {
      Config c = base;
      c.set(key, bad);
      std::string e;
      try {
        readArmController(c, 1e-3);
      } catch (const ConfigError& err) {
        e = err.what();
      }
      if (e.empty()) continue;
      const std::string section = key.substr(0, key.rfind('.'));
      const std::string leaf = key.substr(key.rfind('.') + 1);
      EXPECT_TRUE(e.find(key) != std::string::npos || e.find(section) != std::string::npos ||
                  e.find(leaf) != std::string::npos)
          << key << "=" << bad << " -> '" << e << "'";
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 20);
}

}  // namespace
}  // namespace fictel::config
