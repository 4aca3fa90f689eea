// One exit-code table for every subcommand (apps/fictel/exit_codes.h, README "Exit codes"): 0 ok,
// 2 bad input (nothing ran), 3 run did not complete, 4 sweep with an unstable run. CLI11's own
// parse-error codes (105, 106, 109...) never reach the shell.
#include <regex>

#include <gtest/gtest.h>

#include "run_cli.h"

namespace fictel::testing {
namespace {

TEST(ExitCodes, VersionPrintsTheVersionAndTheGitRevision) {
  const CliResult r = runCli("--version");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::regex_search(
      r.output, std::regex("^fictel " FICTEL_VERSION " \\(git ([0-9a-f]{12}(-dirty)?|unknown)\\)")))
      << r.output;
}

TEST(ExitCodes, HelpAndListAreZero) {
  EXPECT_EQ(runCli("--help").code, 0);
  EXPECT_EQ(runCli("run --help").code, 0);
  const CliResult list = runCli("list");
  EXPECT_EQ(list.code, 0);
  for (const char* name : {"reach", "free-space", "contact", "contact-hold"}) {
    EXPECT_NE(list.output.find(name), std::string::npos) << list.output;
  }
  EXPECT_EQ(runCli("list extra").code, 2);
}

TEST(ExitCodes, EveryCommandLineErrorIsTwo) {
  for (const char* args :
       {"", "nosuch", "--nosuch", "run", "run reach --nosuch", "run reach --out",
        "run reach --config /nonexistent/file.yaml", "sweep", "sweep nosuch",
        "sweep delay --delays x", "sweep delay --resume --force", "bench --min-time x"}) {
    const CliResult r = runCli(args);
    EXPECT_EQ(r.code, 2) << "fictel " << args << "\n" << r.output;
    EXPECT_FALSE(r.output.empty()) << "fictel " << args << ": says why";
  }
}

TEST(ExitCodes, AnUnknownScenarioOrABadKeyIsTwoNamingIt) {
  const auto d = freshDir("fictel_exit_codes_bad");
  CliResult r = runCli("run nosuch --quiet --out " + shellQuote((d / "a").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("unknown scenario 'nosuch'"), std::string::npos) << r.output;
  r = runCli("run reach --quiet --set reach.nosuch=1 --out " + shellQuote((d / "b").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("reach.nosuch"), std::string::npos) << r.output;
}

TEST(ExitCodes, BenchWithABadRegexOrOneMatchingNothingIsTwo) {
  CliResult r = runCli("bench '['");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("'[' is not a regular expression"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("median_us"), std::string::npos) << "no empty table: " << r.output;

  r = runCli("bench '^link_encode_command$' --min-time 0.01");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("link_encode_command"), std::string::npos) << r.output;

  r = runCli("bench no_benchmark_is_called_this");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("no benchmark name matches 'no_benchmark_is_called_this'"),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace fictel::testing
