// Master and replica on two "hosts": two network namespaces joined by a veth pair, each node
// bound to its own address and discovering the other by unicast. Where `tc netem` exists it
// delays and drops on the wire; else (these machines) the nodes' receiver-side stage does, by the
// same code as the simulated link. Skipped, saying why, where namespaces are not permitted.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "child_process.h"

namespace fictel::testing {
namespace {

namespace fs = std::filesystem;

constexpr const char* kIp = "/usr/sbin/ip";

std::string text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs a command without a shell; its exit code (-1000 when it never ended).
int runQuiet(const std::vector<std::string>& argv, const fs::path& log) {
  Child c(argv, log.string());
  if (c.pid() < 0 || !c.waitFor(20.0)) return -1000;
  return c.exitCode();
}

// Two namespaces, a veth pair between them, 10.77.<subnet>.1 (master) and .2 (replica).
class VethHosts {
 public:
  VethHosts(int subnet, const fs::path& dir) : dir_(dir) {
    const std::string tag = std::to_string(::getpid() % 100000) + "_" + std::to_string(subnet);
    ns_[0] = "fxm" + tag;
    ns_[1] = "fxr" + tag;
    dev_[0] = "vm" + tag;  // interface names: at most 15 characters
    dev_[1] = "vr" + tag;
    addr_[0] = "10.77." + std::to_string(subnet) + ".1";
    addr_[1] = "10.77." + std::to_string(subnet) + ".2";
    if (!fs::exists(kIp)) {
      why_ = std::string(kIp) + " is missing (iproute2)";
      return;
    }
    for (int i = 0; i < 2 && why_.empty(); ++i) step({kIp, "netns", "add", ns_[i]});
    step({kIp, "link", "add", dev_[0], "type", "veth", "peer", "name", dev_[1]});
    for (int i = 0; i < 2; ++i) {
      step({kIp, "link", "set", dev_[i], "netns", ns_[i]});
      step(inNs(i, {kIp, "addr", "add", addr_[i] + "/24", "dev", dev_[i]}));
      step(inNs(i, {kIp, "link", "set", dev_[i], "up"}));
      step(inNs(i, {kIp, "link", "set", "lo", "up"}));
    }
  }
  ~VethHosts() {
    for (const std::string& ns : ns_) runQuiet({kIp, "netns", "del", ns}, dir_ / "cleanup.txt");
  }
  VethHosts(const VethHosts&) = delete;
  VethHosts& operator=(const VethHosts&) = delete;

  /// Empty when both hosts are up, else why not.
  const std::string& whyNot() const { return why_; }
  const std::string& address(int i) const { return addr_[i]; }
  /// `argv` run inside host i (0 master, 1 replica).
  std::vector<std::string> inNs(int i, std::vector<std::string> argv) const {
    std::vector<std::string> a = {kIp, "netns", "exec", ns_[i]};
    a.insert(a.end(), argv.begin(), argv.end());
    return a;
  }
  /// Adds netem delay, jitter and loss on both ends' egress; false where netem is missing.
  bool netem(double delay_s, double jitter_s, double loss) {
    for (int i = 0; i < 2; ++i) {
      const std::vector<std::string> tc = {"/usr/sbin/tc",
                                           "qdisc",
                                           "add",
                                           "dev",
                                           dev_[i],
                                           "root",
                                           "netem",
                                           "delay",
                                           std::to_string(static_cast<int>(delay_s * 1e3)) + "ms",
                                           std::to_string(static_cast<int>(jitter_s * 1e3)) + "ms",
                                           "loss",
                                           std::to_string(static_cast<int>(loss * 100)) + "%"};
      if (runQuiet(inNs(i, tc), dir_ / "netem.txt") != 0) return false;
    }
    return true;
  }

 private:
  void step(const std::vector<std::string>& argv) {
    if (!why_.empty()) return;
    if (runQuiet(argv, dir_ / "ip.txt") != 0) {
      std::string cmd;
      for (const std::string& s : argv) cmd += s + " ";
      why_ = "'" + cmd + "' failed: " + text(dir_ / "ip.txt");
    }
  }

  fs::path dir_;
  std::string ns_[2], dev_[2], addr_[2];
  std::string why_;
};

nlohmann::json summaryOf(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (!in) return nlohmann::json::object();
  return nlohmann::json::parse(in, nullptr, false);
}

void heldPressAcross(int subnet, double delay_s, double jitter_s, double loss) {
  const fs::path d = fs::temp_directory_path() / ("fictel_two_hosts_" + std::to_string(subnet) +
                                                  "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  VethHosts hosts(subnet, d);
  if (!hosts.whyNot().empty()) GTEST_SKIP() << "network namespaces: " << hosts.whyNot();
  const bool netem = hosts.netem(delay_s, jitter_s, loss);
  std::vector<std::string> sets = {
      "link.delay_s=" + std::to_string(delay_s), "link.jitter_s=" + std::to_string(jitter_s),
      "link.loss=" + std::to_string(loss),
      // the watchdog: longer than twice the jitter (readLinkConfig)
      "link.command_timeout_s=" + std::to_string(std::max(0.1, 2.0 * jitter_s + 0.05)),
      std::string("node.impairment=") + (netem ? "false" : "true"), "node.realtime_priority=20",
      "node.lock_memory=true"};
  auto node = [&](int host, const char* role) {
    std::vector<std::string> a = {FICTEL_CLI,     role,
                                  "contact-hold", "--quiet",
                                  "--out",        (d / role).string(),
                                  "--set",        "dds.interface=" + hosts.address(host),
                                  "--set",        "dds.peers=[" + hosts.address(1 - host) + "]"};
    for (const std::string& s : sets) {
      a.push_back("--set");
      a.push_back(s);
    }
    return hosts.inNs(host, a);
  };
  Child replica(node(1, "replica"), (d / "replica.txt").string());
  Child master(node(0, "master"), (d / "master.txt").string());
  ASSERT_TRUE(master.waitFor(150.0)) << text(d / "master.txt");
  ASSERT_TRUE(replica.waitFor(30.0)) << text(d / "replica.txt");
  EXPECT_EQ(master.exitCode(), 0) << text(d / "master.txt");
  EXPECT_EQ(replica.exitCode(), 0) << text(d / "replica.txt");
  const nlohmann::json m = summaryOf(d / "master");
  const nlohmann::json r = summaryOf(d / "replica");
  EXPECT_TRUE(r.value("stable", false)) << r.dump(2);
  EXPECT_TRUE(m.value("stable", false)) << m.dump(2);
  EXPECT_EQ(r.value("end_reason", ""), "master ended the session");
  EXPECT_EQ(r.value("bounces_during_hold", -1), 0);
  EXPECT_GE(r.value("hold_min_within_band", 0.0), 0.9);
  // The measured round trip: twice the delay, within the jitter, plus the wire's own.
  const double rtt = m["measured_rtt_s"].value("median", 0.0);
  EXPECT_GT(rtt, 2.0 * (delay_s - jitter_s)) << m["measured_rtt_s"].dump();
  EXPECT_LT(rtt, 2.0 * (delay_s + jitter_s) + 0.02) << m["measured_rtt_s"].dump();
  // The commands lost on the way: at least the 10 % asked (by netem or the stage; the stage's
  // own share is 10 %), more when a reader thread waits for a core and keep-last 1 replaces a
  // sample it had not taken.
  const double sent = m["command_link"].value("sent", 0.0);
  const double got = r["command_link"].value("delivered", 0.0);
  ASSERT_GT(sent, 0.0);
  EXPECT_GE(1.0 - got / sent, loss - 0.02) << "lost fraction of the commands";
  if (!netem) {
    const double offered = r["impairment"].value("offered", 0.0);
    ASSERT_GT(offered, 0.0);
    EXPECT_NEAR(r["impairment"].value("lost", 0.0) / offered, loss, 0.02);
  }
  EXPECT_EQ(r["dds"].value("interface", ""), hosts.address(1));
}

TEST(TwoHosts, TheHeldPressAcrossAVethPairAt200msOneWayWithJitterAndLoss) {
  heldPressAcross(11, 0.2, 0.02, 0.1);
}

TEST(TwoHosts, TheHeldPressAcrossAVethPairAt1sOneWayWithJitterAndLoss) {
  heldPressAcross(12, 1.0, 0.05, 0.1);
}

}  // namespace
}  // namespace fictel::testing
