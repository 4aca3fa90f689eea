// DDS Security between `fictel master --secure` and `fictel replica --secure` (two processes on
// loopback, the test PKI of scripts/make_test_security.sh): rogue participants — unauthenticated,
// with an identity of another CA, or authenticated but not permitted to command — publish forged
// commands and replay what they can read, and try to read the replica's feedback, while the
// legitimate master runs its session. None of theirs is accepted, none reads a thing, and the
// master keeps control.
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

std::string text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json jsonOf(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nlohmann::json::object();
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_discarded() ? nlohmann::json::object() : j;
}

// The rogue's report: the last line of its output that is a JSON object (DDS logs come first).
nlohmann::json rogueReport(const fs::path& p) {
  std::ifstream in(p);
  nlohmann::json out = nlohmann::json::object();
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] != '{') continue;
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (!j.is_discarded()) out = j;
  }
  return out;
}

bool makePki(const fs::path& dir, const std::string& prefix, const fs::path& log) {
  Child c(
      {"/bin/bash", FICTEL_SOURCE_DIR "/scripts/make_test_security.sh", dir.string(), prefix, "0"},
      log.string());
  return c.waitFor(60.0) && c.exitCode() == 0;
}

TEST(DdsSecurity, RogueParticipantsNeitherCommandTheReplicaNorReadItAndTheMasterKeepsControl) {
  const fs::path d =
      fs::temp_directory_path() / ("fictel_dds_security_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  const std::string prefix = "sec" + std::to_string(::getpid());
  ASSERT_TRUE(makePki(d / "pki", prefix, d / "pki.txt")) << text(d / "pki.txt");
  // Same subject names, another CA: a forged identity.
  ASSERT_TRUE(makePki(d / "forged", prefix, d / "forged.txt")) << text(d / "forged.txt");

  auto node = [&](const char* role) {
    return std::vector<std::string>{FICTEL_CLI,
                                    role,
                                    "free-space",
                                    "--secure",
                                    "--quiet",
                                    "--out",
                                    (d / role).string(),
                                    "--set",
                                    "dds.interface=lo",
                                    "--set",
                                    "dds.peers=[127.0.0.1]",
                                    "--set",
                                    "dds.topic_prefix=" + prefix,
                                    "--set",
                                    "dds.security.dir=" + (d / "pki").string(),
                                    "--set",
                                    "node.realtime_priority=20",
                                    "--set",
                                    "node.lock_memory=true"};
  };
  Child replica(node("replica"), (d / "replica.txt").string());
  Child master(node("master"), (d / "master.txt").string());
  std::this_thread::sleep_for(std::chrono::seconds(2));  // the session under way
  const std::string seconds = "8";
  Child unsigned_rogue({ROGUE, prefix, seconds}, (d / "rogue_unsigned.json").string());
  Child forged_rogue({ROGUE, prefix, seconds, (d / "forged").string(), "master"},
                     (d / "rogue_forged.json").string());
  // Authenticated by our CA, permitted neither topic.
  Child unpermitted_rogue({ROGUE, prefix, seconds, (d / "pki").string(), "observer"},
                          (d / "rogue_unpermitted.json").string());
  // The replica's own identity (a stolen key) may read commands, as the replica does, but not
  // publish them nor read the feedback.
  Child stolen_rogue({ROGUE, prefix, seconds, (d / "pki").string(), "replica"},
                     (d / "rogue_stolen.json").string());
  for (Child* r : {&unsigned_rogue, &forged_rogue, &unpermitted_rogue, &stolen_rogue}) {
    ASSERT_TRUE(r->waitFor(60.0));
  }
  ASSERT_TRUE(master.waitFor(90.0)) << text(d / "master.txt");
  ASSERT_TRUE(replica.waitFor(30.0)) << text(d / "replica.txt");

  const nlohmann::json u = rogueReport(d / "rogue_unsigned.json");
  const nlohmann::json f = rogueReport(d / "rogue_forged.json");
  const nlohmann::json p = rogueReport(d / "rogue_unpermitted.json");
  const nlohmann::json k = rogueReport(d / "rogue_stolen.json");
  // The unsigned participant joins, alone: it reads nothing of the session's. The forged one
  // is refused at creation (its permissions do not verify against our governance... or, if it
  // joins, it authenticates with nobody): either way it reads nothing.
  for (const nlohmann::json* r : {&u, &f, &p}) {
    EXPECT_EQ(r->value("feedback_received", 0), 0) << r->dump();
    EXPECT_EQ(r->value("commands_seen", 0), 0) << r->dump();
    EXPECT_EQ(r->value("replayed", 0), 0) << r->dump();
  }
  EXPECT_TRUE(u.value("joined", false)) << u.dump();
  EXPECT_GT(u.value("forged_sent", 0), 1000) << "it did try";
  // The authenticated replica identity is refused the command writer.
  EXPECT_TRUE(p.value("joined", false)) << p.dump();
  for (const nlohmann::json* r : {&p, &k}) {
    EXPECT_FALSE(r->value("command_writer", true)) << r->dump();
    EXPECT_FALSE(r->value("feedback_reader", true)) << r->dump();
  }

  const nlohmann::json m = jsonOf(d / "master" / "summary.json");
  const nlohmann::json r = jsonOf(d / "replica" / "summary.json");
  EXPECT_EQ(master.exitCode(), 0) << text(d / "master.txt");
  EXPECT_EQ(replica.exitCode(), 0) << text(d / "replica.txt");
  EXPECT_TRUE(r["dds"].value("secure", false));
  EXPECT_TRUE(m.value("stable", false)) << m.dump(2);
  EXPECT_TRUE(r.value("stable", false)) << r.dump(2);
  EXPECT_EQ(r.value("end_reason", ""), "master ended the session");
  // 0 accepted: everything the replica decoded, the master sent.
  const auto sent = m["command_link"].value("sent", 0ull);
  const auto delivered = r["command_link"].value("delivered", 0ull);
  EXPECT_GT(delivered, 0ull);
  EXPECT_LE(delivered, sent);
  EXPECT_EQ(r["command_link"].value("rejected_malformed", 1ull), 0ull);
}

}  // namespace
}  // namespace fictel::testing
