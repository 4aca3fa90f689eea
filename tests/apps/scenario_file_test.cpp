// `fictel run my-scenario.yaml`: a user's file whose `scenario:` key names the scenario it is
// written over, like --config; relative paths in it are relative to the file.
#include <cstdlib>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"

namespace fictel::testing {
namespace {

namespace fs = std::filesystem;

// A directory whose path has a space and a quote: every path must reach the program whole.
fs::path awkwardDir(const std::string& name) {
  return freshDir("fictel scenario file's " + name);
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

TEST(ScenarioFile, AFileNamingItsBaseScenarioRunsMergedOverIt) {
  const fs::path d = awkwardDir("run");
  // The model beside the file, named relative to it.
  fs::copy_file(fs::path(FICTEL_SOURCE_DIR) / "models" / "panda.xml", d / "my panda.xml");
  const fs::path file = d / "short reach.yaml";
  write(file,
        "scenario: reach\n"
        "plant:\n"
        "  model: my panda.xml\n"
        "reach:\n"
        "  duration: 2.0\n"
        "  push: {start: 0.5}\n");
  const fs::path out = d / "out";
  const CliResult r = runCli("run " + shellQuote(file.string()) + " --quiet --out " +
                             shellQuote(out.string()) + " --set plant.sensors.seed=5");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary.at("scenario"), "reach");
  EXPECT_EQ(summary.at("scenario_file"), file.string());
  EXPECT_DOUBLE_EQ(summary.at("sim_seconds").get<double>(), 2.0) << "the file's duration";
  EXPECT_EQ(summary.at("provenance").at("seeds").at("plant.sensors.seed"), 5) << "--set after it";
  const std::string config = slurp(out / "config.yaml");
  EXPECT_NE(config.find((d / "my panda.xml").string()), std::string::npos)
      << "the model beside the file, by its absolute path:\n"
      << config;
  EXPECT_EQ(config.find("scenario:"), std::string::npos) << "not a config key";
}

TEST(ScenarioFile, ItsDefaultOutputDirectoryIsNamedAfterTheFile) {
  const fs::path d = awkwardDir("default_out");
  write(d / "tiny.yml",
        "scenario: reach\nreach: {duration: 0.5, push: {start: 0.1, duration: 0.1}}\n");
  // Run from inside the directory: the file is named by its relative path.
  const std::string cmd = "cd " + shellQuote(d.string()) + " && " + FICTEL_CLI +
                          " run tiny.yml --quiet > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_TRUE(fs::exists(d / "runs" / "tiny" / "summary.json"));
}

TEST(ScenarioFile, BadFilesAreErrorsNamingTheFileAndTheKey) {
  const fs::path d = awkwardDir("bad");
  const auto expectError = [&](const std::string& name, const std::string& text,
                               const std::string& needle) {
    if (!text.empty()) write(d / name, text);
    const CliResult r = runCli("run " + shellQuote((d / name).string()) + " --quiet --out " +
                               shellQuote((d / ("out_" + name)).string()));
    EXPECT_EQ(r.code, 2) << name << ": " << r.output;
    EXPECT_NE(r.output.find(needle), std::string::npos) << name << ": " << r.output;
    EXPECT_FALSE(fs::exists(d / ("out_" + name))) << name << ": nothing written";
  };
  expectError("missing.yaml", "", "missing.yaml' does not exist");
  expectError("no_base.yaml", "reach: {duration: 2.0}\n", "needs a top-level key 'scenario'");
  expectError("bad_base.yaml", "scenario: nosuch\n", "names no scenario ('nosuch'");
  expectError("bad_key.yaml", "scenario: reach\nreach: {durashun: 2.0}\n", "reach.durashun");
  expectError("bad_value.yaml", "scenario: reach\nreach: {duration: long}\n", "reach.duration");
  expectError("bad_yaml.yaml", "scenario: reach\nreach: [\n", "YAML error");
  expectError("no_model.yaml", "scenario: reach\nplant: {model: nowhere.xml}\n",
              "config field 'plant.model' names no file");
  write(d / "not a model.xml", "<mujoco><nonsense/></mujoco>\n");
  expectError("bad_model.yaml", "scenario: reach\nplant: {model: not a model.xml}\n",
              "cannot load MuJoCo model");
}

}  // namespace
}  // namespace fictel::testing
