// The `fictel` command line as a user runs it: outputs, reproducibility, and errors that name the
// offending key.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"

namespace {

namespace fs = std::filesystem;

using Result = fictel::testing::CliResult;
using fictel::testing::slurp;

Result run(const std::string& args) {
  return fictel::testing::runCli(args);
}

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("fictel_cli_test_" + name);
  fs::remove_all(d);
  return d;
}

TEST(Cli, RunReachWritesLogSummaryAndPlotAndIsBitForBitReproducible) {
  const fs::path a = tempDir("a"), b = tempDir("b");
  const std::string opts = " --quiet --set reach.duration=4 --set reach.push.start=2.5";
  const Result ra = run("run reach --out " + a.string() + opts);
  ASSERT_EQ(ra.code, 0) << ra.output;
  const Result rb = run("run reach --out " + b.string() + opts);
  ASSERT_EQ(rb.code, 0) << rb.output;

  const std::string log_a = slurp(a / "log.csv");
  ASSERT_FALSE(log_a.empty());
  EXPECT_EQ(log_a, slurp(b / "log.csv")) << "same command, different log";
  EXPECT_EQ(log_a.substr(0, log_a.find('\n')).rfind("time,q1,", 0), 0u) << "header row";

  const auto summary = nlohmann::json::parse(slurp(a / "summary.json"));
  for (const char* key : {"tracking_rms_m", "max_torque_rate_nm_s", "limit_violations",
                          "sim_seconds", "wall_seconds"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_EQ(summary["limit_violations"], 0);
  EXPECT_DOUBLE_EQ(summary["sim_seconds"].get<double>(), 4.0);
  EXPECT_LE(summary["max_torque_rate_nm_s"].get<double>(), 1000.0);
  EXPECT_TRUE(fs::exists(a / "reach.png")) << summary.dump();
  EXPECT_NE(ra.output.find("tracking_rms_m"), std::string::npos) << "prints the summary";
}

TEST(Cli, UnknownKeyOrBadValueIsAnErrorNamingTheKey) {
  const fs::path d = tempDir("bad");
  Result r =
      run("run reach --quiet --out " + d.string() + " --set interaction.nlpd.linear.stifness=1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("interaction.nlpd.linear.stifness"), std::string::npos) << r.output;

  r = run("run reach --quiet --out " + d.string() + " --set interaction.nlpd.linear.stiffness=-5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("interaction.nlpd.linear.stiffness"), std::string::npos) << r.output;

  r = run("run reach --quiet --out " + d.string() + " --set reach.push.force=[1,2]");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("reach.push.force"), std::string::npos) << r.output;

  r = run("run nowhere --quiet --out " + d.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("nowhere"), std::string::npos) << r.output;
}

TEST(Cli, TeleopLinkOverridesReachTheRunAndBadOnesAreNamed) {
  const fs::path d = tempDir("teleop");
  Result r = run("run free-space --quiet --out " + d.string() +
                 " --set link.delay_s=0.25 --set link.feedback_hz=10 --set link.loss=0.1");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto s = nlohmann::json::parse(slurp(d / "summary.json"));
  EXPECT_DOUBLE_EQ(s["link"]["delay_s"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(s["link"]["feedback_hz"].get<double>(), 10.0);
  EXPECT_GT(s["command_link"]["lost"].get<int>(), 0);
  EXPECT_TRUE(fs::exists(d / "free-space.png")) << s.dump();

  r = run("run free-space --quiet --out " + d.string() + " --set link.delay_s=-0.1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("link.delay_s"), std::string::npos) << r.output;
  r = run("run contact --quiet --out " + d.string() + " --set link.loss=2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("link.loss"), std::string::npos) << r.output;
}

TEST(Cli, SweepDelayWritesOneRowPerGridPoint) {
  const fs::path d = tempDir("sweep");
  const Result r =
      run("sweep delay --quiet --delays 0,0.5 --feedback 10 --loss 0,0.1 --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.output;  // 0: every run stable
  std::ifstream in(d / "sweep.csv");
  std::string line;
  int rows = -1;  // header
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 4);
  EXPECT_TRUE(fs::exists(d / "sweep_by_delay.csv"));
  EXPECT_TRUE(fs::exists(d / "sweep.png"));
  EXPECT_NE(run("sweep gain --quiet --out " + d.string()).code, 0);  // only delay is known
}

// A path as the shell must see it: single-quoted, with embedded single quotes escaped.
std::string quoted(const fs::path& p) {
  std::string out = "'";
  for (char ch : p.string()) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

TEST(Cli, ConfigFilesWriteAnOperatorScriptOverTheScenarioFromAnyPath) {
  // A directory with a space and a quote in its name, as users have.
  const fs::path d = tempDir("config dir 'q'");
  fs::create_directories(d);
  const fs::path script = d / "my script.yaml";
  std::ofstream(script) << "teleop:\n  duration: 3.0\n  keyframes:\n"
                           "    - [0.0, 0, 0, 0, 1.0, 0]\n    - [0.3, 0, 0, 0, 1.0, 2]\n"
                           "    - [0.35, 0, 0, 0, 1.0, 0]\n    - [2.0, 0, 0, -0.01, 0.5, 0]\n";
  const fs::path link = d / "link.yaml";
  std::ofstream(link) << "link:\n  delay_s: 0.25\n";
  const fs::path out = d / "out";
  Result r = run("run contact-hold --quiet --out " + quoted(out) + " --config " + quoted(script) +
                 " --config " + quoted(link) + " --set link.loss=0.1");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto s = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_NEAR(s["sim_seconds"].get<double>(), 3.0, 1e-6);
  EXPECT_DOUBLE_EQ(s["link"]["delay_s"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(s["link"]["loss"].get<double>(), 0.1);
  // 3 s cannot show an end window after the last move came back: not a bare false.
  EXPECT_EQ(s["verdict"], "too short") << s.dump();
  EXPECT_FALSE(s["stable"].get<bool>());
  // The config written next to the run is what ran: four keyframes.
  EXPECT_NE(slurp(out / "config.yaml").find("-0.01"), std::string::npos);

  // A typo in the user's file: exit code 2, and the message names the file and the key.
  const fs::path bad = d / "bad.yaml";
  std::ofstream(bad) << "link:\n  dealy_s: 0.5\n";
  r = run("run contact-hold --quiet --out " + quoted(out) + " --config " + quoted(bad));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("link.dealy_s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bad.yaml"), std::string::npos) << r.output;
  // A missing file is refused before anything runs.
  EXPECT_NE(run("run contact-hold --quiet --config " + quoted(d / "none.yaml")).code, 0);
}

TEST(Cli, TheTeleopLogIsAllNumericWithTheDocumentedColumns) {
  const fs::path d = tempDir("teleop_log");
  const Result r = run("run contact-hold --quiet --out " + quoted(d) + " --set teleop.duration=1");
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(d / "log.csv");
  std::string header, line;
  std::getline(in, header);
  for (const char* col :
       {"time,", ",contact_force_n,", ",h_e_norm,", ",device_force_n,", ",x,", ",y,", ",z,", ",q1,",
        ",q7,", ",tau_cmd1,", ",tau_cmd7,", ",tau_meas1,", ",tau_meas7,", ",ft_fx,", ",ft_mz,",
        ",kh_h_e_n,", ",err_norm,", ",err_undelayed,"}) {
    EXPECT_NE(header.find(col), std::string::npos) << col;
  }
  int rows = 0;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) {
      char* end = nullptr;
      std::strtod(cell.c_str(), &end);
      ASSERT_TRUE(end != cell.c_str() && *end == '\0') << "row " << rows << ": '" << cell << "'";
    }
    ++rows;
  }
  EXPECT_EQ(rows, 1000);
}

// A one-point delay sweep of free space (0.1 s one way, 10 Hz, no loss) with `extra` options.
Result oneCellSweep(const std::string& extra, const fs::path& out) {
  return run("sweep delay --quiet --scenario free-space --delays 0.1 --feedback 10 --loss 0 " +
             extra + " --out " + out.string());
}

TEST(Cli, ASweepWhoseRunsFailSaysWhichAndWhyInsteadOfAborting) {
  // The value passes the sweep's up-front check (the config loads) but every run's replica
  // refuses it: a worker thread that met a run's error used to read the null summary and abort.
  const Result r = oneCellSweep("--set teleop.duration=1 --set safety.max_contact_force_n=5",
                                tempDir("sweep_failing_runs"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("sweep run"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("safety.max_contact_force_n"), std::string::npos) << r.output;
}

TEST(Cli, SweepPeersRunsEveryFeedbackMethodOnTheSameGrid) {
  const fs::path d = tempDir("peers");
  const Result r =
      run("sweep peers --quiet --scenario free-space --delays 0.1 --feedback 10 "
          "--loss 0 --kh 0.5 --set teleop.duration=2 --out " +
          d.string());
  EXPECT_NE(r.code, 2) << r.output;  // ran (2 s is too short for a verdict: exit code 4)
  std::ifstream in(d / "free-space" / "sweep.csv");
  std::string line, methods;
  std::getline(in, line);
  EXPECT_NE(line.find(",force_tracking_rms_n,"), std::string::npos) << line;
  int rows = 0;
  while (std::getline(in, line)) {
    methods += line.substr(0, line.find(',')) + " ";
    ++rows;
  }
  EXPECT_EQ(rows, 8);
  EXPECT_EQ(methods, "local-model nlpd direct linear tdpa tank tdpa-2port wave ");
  // Per-cell heat maps (verdict with the peak force, felt error), one map per method and K_H.
  EXPECT_TRUE(fs::exists(d / "free-space" / "cells_verdict.png"));
  EXPECT_TRUE(fs::exists(d / "free-space" / "cells_felt_error.png"));
  // Each run's log keeps every 10th cycle by default (its metrics saw all 2000).
  std::ifstream summary(d / "free-space" / "direct_kh0.5_d100_f10_l0" / "summary.json");
  const auto s = nlohmann::json::parse(summary, nullptr, false);
  ASSERT_TRUE(s.is_object());
  EXPECT_EQ(s["log_rows"].get<int>(), 200);
  EXPECT_EQ(s["log_every_cycles"].get<int>(), 10);
}

TEST(Cli, SweepRunLogsCanKeepEveryCycle) {
  const fs::path d = tempDir("sweep_full_logs");
  const Result r = oneCellSweep("--run-log-every 1 --set teleop.duration=1", d);
  EXPECT_NE(r.code, 2) << r.output;
  std::ifstream summary(d / "d100_f10_l0" / "summary.json");
  const auto s = nlohmann::json::parse(summary, nullptr, false);
  ASSERT_TRUE(s.is_object()) << r.output;
  EXPECT_EQ(s["log_rows"].get<int>(), 1000);
  EXPECT_NE(run("sweep delay --quiet --scenario free-space --run-log-every 0 --out " +
                tempDir("sweep_bad_every").string())
                .code,
            0);
}

TEST(Cli, AnUnknownFeedbackMethodIsAUsageErrorNamingTheKnownOnes) {
  const Result r =
      run("sweep delay --quiet --scenario free-space --delays 0 --feedback 10 --loss 0 "
          "--methods local-model,bogus --out " +
          tempDir("bogus").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("'bogus'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tdpa-2port"), std::string::npos) << r.output;
}

// `--console` shows every run, one without an operator too (reach: the replica alone), and its
// summary says where; a console of a scenario it does not run names those it does.
TEST(Cli, ConsoleOnAnyRunAndItsUsageErrors) {
  Result r = run("run reach --console --port 0 --quiet --set reach.duration=0.3 --out " +
                 tempDir("reach_console").string());
  EXPECT_EQ(r.code, 0) << r.output;
  const std::string out = r.output.substr(r.output.find("{\n"));
  const nlohmann::json s = nlohmann::json::parse(out.substr(0, out.rfind("}") + 1));
  EXPECT_NE(s["console"]["url"].get<std::string>().find("http://127.0.0.1:"), std::string::npos);

  // A two-arm session records (and bimanual-teleop replays it: test_console_two_arm_replay).
  const fs::path rec = tempDir("two_arm_record") / "s.yaml";
  fs::create_directories(rec.parent_path());
  r = run("console bimanual-teleop --port 0 --duration 0.5 --record " + rec.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(slurp(rec).find("keyframes"), std::string::npos);

  r = run("console reach --port 0 --duration 1");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("bimanual-teleop"), std::string::npos) << r.output;
}

TEST(Cli, BenchJsonHasTheDocumentedShape) {
  const Result r = run("bench ic_update_1arm --json --min-time 0.02");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  ASSERT_EQ(j["benchmarks"].size(), 1u);
  const auto& b = j["benchmarks"][0];
  EXPECT_EQ(b["name"], "ic_update_1arm");
  for (const char* key : {"median_us", "p99_us", "max_us"}) {
    EXPECT_GT(b[key].get<double>(), 0.0) << key;
  }
  EXPECT_LE(b["median_us"].get<double>(), b["p99_us"].get<double>());
  EXPECT_LE(b["p99_us"].get<double>(), b["max_us"].get<double>());
}

}  // namespace
