// `fictel master` and `fictel replica` as two processes over DDS on this machine's loopback, on
// the wall clock: the held press, and the faults a user meets (a master or a replica killed, a
// master restarted).
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "child_process.h"

namespace fictel::testing {
namespace {

namespace fs = std::filesystem;

fs::path dirFor(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("fictel_two_nodes_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Both nodes on loopback, on topics of their own.
std::vector<std::string> nodeArgs(const std::string& role, const std::string& scenario,
                                  const fs::path& out, const std::string& topic,
                                  const std::vector<std::string>& sets) {
  std::vector<std::string> a = {
      FICTEL_CLI, role, scenario, "--out", out.string(), "--quiet", "--set", "dds.interface=lo",
      "--set", "dds.peers=[127.0.0.1]", "--set", "dds.topic_prefix=" + topic,
      // what a deployment runs with (granted to root; else reported)
      "--set", "node.realtime_priority=20", "--set", "node.lock_memory=true"};
  for (const std::string& s : sets) {
    a.push_back("--set");
    a.push_back(s);
  }
  return a;
}

nlohmann::json summaryOf(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (!in) return nlohmann::json::object();
  return nlohmann::json::parse(in, nullptr, false);
}

// log.csv as columns by name.
std::map<std::string, std::vector<double>> readLog(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string n; std::getline(header, n, ',');) names.push_back(n);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::size_t i = 0;
    for (std::string v; std::getline(row, v, ',') && i < names.size(); ++i) {
      cols[names[i]].push_back(std::stod(v));
    }
  }
  return cols;
}

std::string text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string topicFor(const char* test) {
  return std::string(test) + std::to_string(::getpid());
}

TEST(TwoNodes, TheHeldPressOverDdsMeetsTheHeldContactCriteriaAndMeasuresItsDelay) {
  const fs::path d = dirFor("press");
  const std::string topic = topicFor("press");
  Child replica(nodeArgs("replica", "contact-hold", d / "replica", topic, {}),
                (d / "replica.txt").string());
  Child master(nodeArgs("master", "contact-hold", d / "master", topic, {}),
               (d / "master.txt").string());
  ASSERT_TRUE(master.waitFor(120.0)) << text(d / "master.txt");
  ASSERT_TRUE(replica.waitFor(30.0)) << "the replica stops by itself once the master has left";
  EXPECT_EQ(master.exitCode(), 0) << text(d / "master.txt");
  EXPECT_EQ(replica.exitCode(), 0) << text(d / "replica.txt");

  const nlohmann::json m = summaryOf(d / "master");
  const nlohmann::json r = summaryOf(d / "replica");
  EXPECT_TRUE(m.value("stable", false)) << m.dump(2);
  EXPECT_TRUE(r.value("stable", false)) << r.dump(2);
  EXPECT_EQ(r.value("end_reason", ""), "master ended the session");
  // 0.25 s each way by the receiver-side stage, plus the loopback's own fraction of a ms.
  const double rtt = m["measured_rtt_s"].value("median", 0.0);
  EXPECT_GT(rtt, 0.5);
  EXPECT_LT(rtt, 0.53);
  EXPECT_GT(m["measured_rtt_s"].value("samples", 0), 100);
  EXPECT_EQ(r.value("bounces_during_hold", -1), 0);
  EXPECT_GE(r.value("hold_min_within_band", 0.0), 0.9);
  EXPECT_EQ(r.value("limit_violations", -1), 0);
  EXPECT_TRUE(r.contains("loop") && r["loop"].contains("deadline_misses"));
  EXPECT_GT(r["loop"].value("cycles", 0), 37000);
  EXPECT_EQ(m.value("log_rows_dropped", 1), 0);
  EXPECT_EQ(r.value("log_rows_dropped", 1), 0);
  EXPECT_GT(m.value("log_rows", 0), 37000);
}

TEST(TwoNodes, AKilledMasterLeavesTheReplicaHoldingWithinTheWatchdogTimeAndSaySo) {
  const fs::path d = dirFor("kill_master");
  const std::string topic = topicFor("killmaster");
  // Without the impairment stage the last command's arrival is the kill's moment.
  const std::vector<std::string> sets = {"node.impairment=false"};
  Child replica(nodeArgs("replica", "free-space", d / "replica", topic, sets),
                (d / "replica.txt").string());
  Child master(nodeArgs("master", "free-space", d / "master", topic, sets),
               (d / "master.txt").string());
  std::this_thread::sleep_for(std::chrono::seconds(6));  // engaged, moving
  master.kill(SIGKILL);
  ASSERT_TRUE(master.waitFor(5.0));
  ASSERT_TRUE(replica.waitFor(10.0)) << "the replica stops by itself";
  EXPECT_NE(replica.exitCode(), 0) << "not a completed session";

  const nlohmann::json r = summaryOf(d / "replica");
  EXPECT_EQ(r.value("end_reason", ""), "master lost") << r.dump(2);
  EXPECT_FALSE(r.value("stable", true));
  const double latency = r.value("watchdog_latency_s", -1.0);
  EXPECT_GE(latency, 0.0);
  EXPECT_LE(latency, 0.1 + 0.02) << "link.command_timeout_s (0.1 s) at most";
  EXPECT_GE(r.value("held_without_master_s", 0.0), 1.0);

  // It holds still: the last 0.5 s of its log, the gate closed and the tool at rest.
  const auto log = readLog(d / "replica" / "log.csv");
  const auto& gate = log.at("gate");
  const auto& speed = log.at("tcp_speed");
  ASSERT_GT(gate.size(), 1000u);
  double max_speed = 0.0;
  for (std::size_t i = gate.size() - 500; i < gate.size(); ++i) {
    EXPECT_EQ(gate[i], 0.0);
    max_speed = std::max(max_speed, speed[i]);
  }
  EXPECT_LT(max_speed, 0.005);
}

TEST(TwoNodes, AKilledReplicaShowsOnTheMasterWhichRendersNoStaleForce) {
  const fs::path d = dirFor("kill_replica");
  const std::string topic = topicFor("killreplica");
  const std::vector<std::string> sets = {"teleop.duration=13"};
  Child replica(nodeArgs("replica", "contact-hold", d / "replica", topic, sets),
                (d / "replica.txt").string());
  Child master(nodeArgs("master", "contact-hold", d / "master", topic, sets),
               (d / "master.txt").string());
  std::this_thread::sleep_for(std::chrono::seconds(9));  // pressing on the table
  replica.kill(SIGKILL);
  ASSERT_TRUE(master.waitFor(30.0));
  EXPECT_NE(master.exitCode(), 0);
  const nlohmann::json m = summaryOf(d / "master");
  EXPECT_FALSE(m.value("stable", true));
  const auto reasons = m.value("unstable_reasons", std::vector<std::string>{});
  EXPECT_NE(std::find(reasons.begin(), reasons.end(), "replica lost during the session"),
            reasons.end())
      << m.dump(2);
  EXPECT_GT(m.value("replica_lost_s", 0.0), 2.0);

  // Pressing before the loss, then nothing felt from the replica once its last feedback has
  // arrived and faded.
  const auto log = readLog(d / "master" / "log.csv");
  const auto& t = log.at("time");
  const auto& alive = log.at("replica_alive");
  const auto& force = log.at("device_force_n");
  const auto& from_replica = log.at("felt_from_replica_n");
  std::size_t lost = 0;
  for (std::size_t i = 1; i < alive.size(); ++i) {
    if (alive[i - 1] == 1.0 && alive[i] == 0.0) lost = i;
  }
  ASSERT_GT(lost, 0u);
  double before = 0.0, after = 0.0, total_after = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t[lost] && t[i] > t[lost] - 1.0) before = std::max(before, force[i]);
    // What was in flight still arrives (the link's 0.25 s), then the fade (0.25 + 0.25 s).
    if (t[i] > t[lost] + 0.8) {
      after = std::max(after, from_replica[i]);
      total_after = std::max(total_after, force[i]);
    }
  }
  EXPECT_GT(before, 2.0) << "the operator felt the table";
  EXPECT_EQ(after, 0.0) << "no stale force from the replica once it went";
  EXPECT_LT(total_after, 1.0) << "N: what is left is the master's own (centring, limits)";
}

TEST(TwoNodes, ARestartedMasterReengagesThroughTheOperatorStateMachineWithoutAJump) {
  const fs::path d = dirFor("restart");
  const std::string topic = topicFor("restart");
  Child replica(
      nodeArgs("replica", "free-space", d / "replica", topic, {"node.replica_stop_after_s=5"}),
      (d / "replica.txt").string());
  {
    Child first(nodeArgs("master", "free-space", d / "master1", topic, {}),
                (d / "master1.txt").string());
    std::this_thread::sleep_for(std::chrono::seconds(6));
    first.kill(SIGKILL);
    ASSERT_TRUE(first.waitFor(5.0));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  Child second(nodeArgs("master", "free-space", d / "master2", topic, {}),
               (d / "master2.txt").string());
  ASSERT_TRUE(second.waitFor(60.0));
  EXPECT_EQ(second.exitCode(), 0) << text(d / "master2.txt");
  ASSERT_TRUE(replica.waitFor(20.0));
  const nlohmann::json r = summaryOf(d / "replica");
  EXPECT_EQ(r.value("end_reason", ""), "master ended the session") << r.dump(2);
  EXPECT_EQ(r.value("master_losses", 0), 2) << "the kill, then the second master's exit";

  // The gate: following, holding after the kill, following again under the second master. The
  // target it hands the arm never jumps while it follows or engages (the second master starts
  // from the measured pose and the gate ramps in; holding, the target is the measured pose), and
  // the tool moves no faster than the script asks around the re-engagement.
  const auto log = readLog(d / "replica" / "log.csv");
  const auto& gate = log.at("gate");
  const auto& speed = log.at("tcp_speed");
  int rises = 0;
  std::size_t second_rise = 0;
  for (std::size_t i = 1; i < gate.size(); ++i) {
    if (gate[i - 1] == 0.0 && gate[i] == 1.0) {
      ++rises;
      second_rise = i;
    }
  }
  EXPECT_EQ(rises, 2);
  double max_step = 0.0, max_speed = 0.0;
  const auto &x = log.at("x_r"), &y = log.at("y_r"), &z = log.at("z_r");
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (gate[i] != 1.0) continue;
    max_step = std::max(max_step, std::hypot(x[i] - x[i - 1], y[i] - y[i - 1], z[i] - z[i - 1]));
  }
  for (std::size_t i = second_rise; i < std::min(second_rise + 2000, speed.size()); ++i) {
    max_speed = std::max(max_speed, speed[i]);
  }
  EXPECT_LT(max_step, 0.001) << "m per 1 ms cycle";
  EXPECT_LT(max_speed, 0.2) << "m/s in the 2 s after re-engaging";
}

TEST(TwoNodes, BadInputIsRefusedNamingTheFieldBeforeAnythingRuns) {
  const fs::path d = dirFor("bad_input");
  struct Case {
    std::vector<std::string> args;
    std::string names;
  };
  const std::vector<Case> cases = {
      {{"master", "rehab"}, "does not run as two nodes"},
      {{"replica", "contact-hold", "--set", "dds.peers=[not a host]"}, "dds.peers[0]"},
      {{"replica", "contact-hold", "--set", "dds.interface=eth0\"/><x"}, "dds.interface"},
      {{"master", "contact-hold", "--secure"}, "dds.security.dir"},
      {{"master", "contact-hold", "--secure", "--set", "dds.security.dir=/nonexistent"},
       "dds.security.identity_ca"},
      {{"replica", "free-space", "--set", "node.realtime_priority=120"}, "node.realtime_priority"},
      {{"replica", "free-space", "--set", "dds.domain_id=300"}, "dds.domain_id"},
  };
  int i = 0;
  for (const Case& k : cases) {
    std::vector<std::string> argv = {FICTEL_CLI};
    argv.insert(argv.end(), k.args.begin(), k.args.end());
    argv.insert(argv.end(), {"--out", (d / std::to_string(i)).string()});
    const fs::path log = d / (std::to_string(i++) + ".txt");
    Child c(argv, log.string());
    ASSERT_TRUE(c.waitFor(30.0));
    EXPECT_EQ(c.exitCode(), 2) << text(log);
    EXPECT_NE(text(log).find(k.names), std::string::npos) << text(log);
    EXPECT_FALSE(fs::exists(d / std::to_string(i - 1) / "log.csv")) << "nothing ran";
  }
}

}  // namespace
}  // namespace fictel::testing
