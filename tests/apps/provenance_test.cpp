// Every summary.json says what produced it: fictel's version and git revision, every seed, and a
// hash of the config.yaml written beside it (docs/logs.md, "Provenance").
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fictel/scenarios/provenance.h>

#include "run_cli.h"

namespace fictel::testing {
namespace {

TEST(Provenance, Fnv1a64MatchesThePublishedTestVectors) {
  EXPECT_EQ(scenarios::fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(scenarios::fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(scenarios::fnv1a64("foobar"), 0x85944171f73967e8ull);
}

nlohmann::json runAndReadProvenance(const std::string& name, const std::string& extra) {
  const auto d = freshDir("fictel_provenance_" + name);
  const CliResult r = runCli("run reach --quiet --out " + shellQuote((d / "run").string()) +
                             " --set reach.duration=2 --set reach.push.start=0.5 " + extra);
  EXPECT_EQ(r.code, 0) << r.output;
  const auto summary = nlohmann::json::parse(slurp(d / "run" / "summary.json"));
  nlohmann::json p = summary.at("provenance");
  char hex[17];
  std::snprintf(
      hex, sizeof hex, "%016llx",
      static_cast<unsigned long long>(scenarios::fnv1a64(slurp(d / "run" / "config.yaml"))));
  p["config_file_fnv1a64"] = hex;  // of the file's bytes, as a reader would compute it
  return p;
}

TEST(Provenance, EverySummaryNamesTheBuildTheSeedsAndTheConfigItRan) {
  const nlohmann::json a = runAndReadProvenance("a", "");
  EXPECT_EQ(a.at("fictel_version"), FICTEL_VERSION);
  EXPECT_EQ(a.at("git_revision"), scenarios::fictelGitRevision());
  EXPECT_FALSE(a.at("git_revision").get<std::string>().empty());
  EXPECT_EQ(a.at("seeds").at("plant.sensors.seed"), 11) << a.dump();
  EXPECT_EQ(a.at("config_fnv1a64"), a.at("config_file_fnv1a64")) << "hash of config.yaml";

  // Another seed: it is recorded, and the config's hash changes with it.
  const nlohmann::json b = runAndReadProvenance("b", "--set plant.sensors.seed=12");
  EXPECT_EQ(b.at("seeds").at("plant.sensors.seed"), 12);
  EXPECT_NE(b.at("config_fnv1a64"), a.at("config_fnv1a64"));
}

}  // namespace
}  // namespace fictel::testing
