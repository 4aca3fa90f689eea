// What a run leaves behind when it is killed, interrupted or pointed at another run's folder, and
// the resource limits: the `fictel` binary as a user (or a script) runs it, with real signals.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <set>
#include <signal.h>
#include <spawn.h>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

extern char** environ;

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("fictel_outputs_test_" + name);
  fs::remove_all(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  return out;
}

// The binary started with an argument vector (no shell), its output into `log`.
class Child {
 public:
  Child(const std::vector<std::string>& args, const fs::path& log) {
    std::vector<std::string> a{FICTEL_CLI};
    a.insert(a.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& s : a) argv.push_back(s.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    if (posix_spawn(&pid_, argv[0], &fa, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  ~Child() {
    if (pid_ > 0 && !reaped_) {
      kill(pid_, SIGKILL);
      wait();
    }
  }
  pid_t pid() const { return pid_; }
  /// Waits for the exit; the wait status (WIFEXITED…).
  int wait() {
    rusage ru{};
    wait4(pid_, &status_, 0, &ru);
    max_rss_kb_ = ru.ru_maxrss;
    reaped_ = true;
    return status_;
  }
  long maxRssKb() const { return max_rss_kb_; }

 private:
  pid_t pid_ = -1;
  int status_ = 0;
  long max_rss_kb_ = 0;
  bool reaped_ = false;
};

int exitCode(const std::vector<std::string>& args, const fs::path& log) {
  Child c(args, log);
  const int st = c.wait();
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// Waits until `file` holds at least `min_lines` lines (or the time is up).
bool waitForLines(const fs::path& file, std::size_t min_lines, std::chrono::seconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    const std::string t = slurp(file);
    if (static_cast<std::size_t>(std::count(t.begin(), t.end(), '\n')) >= min_lines) return true;
    std::this_thread::sleep_for(20ms);
  }
  return false;
}

// Linux checks for a fatal signal between the pages a write(2) copies into the page cache, so a
// SIGKILL that lands during a flush can cut it short there — and only there: at a multiple of the
// page size (4 KiB, or of a larger folio) of the file.
constexpr std::size_t kPage = 4096;

// Every line complete (the file ends with a newline), as many fields as the header, all numbers;
// returns the data rows. With `killed`, a last line cut at a page boundary is dropped (as
// docs/logs.md tells readers to); a cut anywhere else fails.
std::size_t checkWholeNumericRows(std::string text, bool killed = false) {
  EXPECT_FALSE(text.empty());
  if (text.empty()) return 0;
  if (killed && text.back() != '\n') {
    EXPECT_EQ(text.size() % kPage, 0u) << "a row torn off a page boundary (" << text.size() << " B)";
    text.erase(text.rfind('\n') + 1);
  }
  EXPECT_EQ(text.back(), '\n') << "a torn last row";
  const std::vector<std::string> ls = lines(text);
  const std::size_t n = cells(ls[0]).size();
  double last_t = -1.0;
  for (std::size_t i = 1; i < ls.size(); ++i) {
    const std::vector<std::string> c = cells(ls[i]);
    EXPECT_EQ(c.size(), n) << "line " << i;
    for (const std::string& v : c) {
      char* end = nullptr;
      std::strtod(v.c_str(), &end);
      EXPECT_TRUE(!v.empty() && *end == '\0') << "line " << i << ": '" << v << "'";
    }
    const double t = std::strtod(c[0].c_str(), nullptr);
    EXPECT_GT(t, last_t) << "line " << i;
    last_t = t;
  }
  return ls.size() - 1;
}

TEST(RunOutputs, ASigkilledRunLeavesALogOfWholeParseableRows) {
  const fs::path d = tempDir("sigkill");
  Child c({"run", "contact-hold", "--quiet", "--out", d.string(), "--set", "teleop.duration=200"},
          d.string() + ".out");
  ASSERT_GT(c.pid(), 0);
  ASSERT_TRUE(waitForLines(d / "log.csv", 3000, 60s)) << "rows streamed while running";
  kill(c.pid(), SIGKILL);
  const int st = c.wait();
  ASSERT_TRUE(WIFSIGNALED(st));
  const std::size_t rows = checkWholeNumericRows(slurp(d / "log.csv"), /*killed=*/true);
  EXPECT_GE(rows, 3000u) << "rows from before the kill";
  EXPECT_LT(rows, 200000u);
  EXPECT_TRUE(fs::exists(d / "config.yaml"));
  EXPECT_FALSE(fs::exists(d / "summary.json")) << "no summary pretends the run ended";
}

TEST(RunOutputs, SigintStopsTheRunCleanlyWithASummaryOfWhatRan) {
  const fs::path d = tempDir("sigint");
  Child c({"run", "contact-hold", "--quiet", "--out", d.string(), "--set", "teleop.duration=200"},
          d.string() + ".out");
  ASSERT_TRUE(waitForLines(d / "log.csv", 2000, 60s));
  kill(c.pid(), SIGINT);
  const int st = c.wait();
  ASSERT_TRUE(WIFEXITED(st)) << slurp(d.string() + ".out");
  EXPECT_EQ(WEXITSTATUS(st), 3) << "not completed";
  const auto s = nlohmann::json::parse(slurp(d / "summary.json"));
  EXPECT_EQ(s["completed"], false);
  EXPECT_EQ(s["interrupted"], true);
  EXPECT_EQ(s["verdict"], "interrupted");
  EXPECT_LT(s["sim_seconds"].get<double>(), 200.0);
  const std::size_t rows = checkWholeNumericRows(slurp(d / "log.csv"));
  EXPECT_EQ(rows, s["log_rows"].get<std::size_t>()) << "every row that ran is in the log";
  EXPECT_NEAR(static_cast<double>(rows) * 1e-3, s["sim_seconds"].get<double>(), 1e-9);
  EXPECT_FALSE(fs::exists(d / "summary.json.tmp"));
}

// A script's background job starts with SIGINT ignored; the run must stop on it all the same.
TEST(RunOutputs, SigintStopsARunStartedWithSigintIgnoredAndSigtermStopsItToo) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path d = tempDir(sig == SIGINT ? "bg_sigint" : "sigterm");
    struct sigaction ignore {
    }, old{};
    ignore.sa_handler = SIG_IGN;
    sigaction(SIGINT, &ignore, &old);  // inherited by the child, as in `fictel run ... &`
    Child c({"run", "reach", "--quiet", "--out", d.string(), "--set", "reach.duration=300"},
            d.string() + ".out");
    sigaction(SIGINT, &old, nullptr);
    ASSERT_TRUE(waitForLines(d / "log.csv", 2000, 60s));
    kill(c.pid(), sig);
    const int st = c.wait();
    ASSERT_TRUE(WIFEXITED(st)) << sig;
    EXPECT_EQ(WEXITSTATUS(st), 3);
    const auto s = nlohmann::json::parse(slurp(d / "summary.json"));
    EXPECT_EQ(s["completed"], false);
    EXPECT_EQ(s["interrupted"], true);
    EXPECT_EQ(checkWholeNumericRows(slurp(d / "log.csv")), s["log_rows"].get<std::size_t>());
  }
}

TEST(RunOutputs, ACompletedRunSaysSoAndItsSummaryIsWrittenWhole) {
  const fs::path d = tempDir("completed");
  ASSERT_EQ(exitCode({"run", "reach", "--quiet", "--out", d.string(), "--set", "reach.duration=2"},
                     d.string() + ".out"),
            0);
  const auto s = nlohmann::json::parse(slurp(d / "summary.json"));
  EXPECT_EQ(s["completed"], true);
  EXPECT_EQ(s["interrupted"], false);
  EXPECT_EQ(checkWholeNumericRows(slurp(d / "log.csv")), 2000u);
  EXPECT_FALSE(fs::exists(d / "summary.json.tmp"));
}

TEST(RunOutputs, TheWroteLineListsEveryFileTheRunWroteAndNoOther) {
  const fs::path d = tempDir("wrote");
  const std::string out = d.string() + ".out";
  ASSERT_EQ(
      exitCode({"run", "reach", "--quiet", "--out", d.string(), "--set", "reach.duration=3"}, out),
      0);
  const std::string text = slurp(out);
  const std::string prefix = "wrote " + d.string() + "/{";
  const std::size_t at = text.find(prefix);
  ASSERT_NE(at, std::string::npos) << text;
  const std::size_t end = text.find('}', at);
  ASSERT_NE(end, std::string::npos) << text;
  std::stringstream list(text.substr(at + prefix.size(), end - at - prefix.size()));
  std::vector<std::string> files;
  for (std::string f; std::getline(list, f, ',');) files.push_back(f);
  for (const std::string& f : files) EXPECT_TRUE(fs::exists(d / f)) << f << " listed, not there";
  // The snapshot at 2 s was taken and is listed with the plot; nothing on disk goes unlisted.
  EXPECT_NE(std::find(files.begin(), files.end(), "snapshot_002.00s.png"), files.end()) << text;
  EXPECT_NE(std::find(files.begin(), files.end(), "reach.png"), files.end()) << text;
  for (const auto& entry : fs::directory_iterator(d)) {
    const std::string name = entry.path().filename().string();
    if (name == "plot_data.csv") continue;  // the plot's thinned input (long runs)
    EXPECT_NE(std::find(files.begin(), files.end(), name), files.end()) << name << " unlisted";
  }
}

TEST(RunOutputs, AnOutHoldingAnotherRunIsRefusedUnlessForceWhichClearsIt) {
  const fs::path d = tempDir("existing");
  const std::vector<std::string> run{"run",      "reach", "--quiet",         "--out",
                                     d.string(), "--set", "reach.duration=1"};
  ASSERT_EQ(exitCode(run, d.string() + ".out"), 0);
  std::ofstream(d / "stale.txt") << "from the first run\n";
  const std::string before = slurp(d / "summary.json");

  EXPECT_EQ(exitCode(run, d.string() + ".out"), 2);
  const std::string msg = slurp(d.string() + ".out");
  EXPECT_NE(msg.find("holds another run's outputs"), std::string::npos) << msg;
  EXPECT_NE(msg.find("--force"), std::string::npos) << msg;
  EXPECT_EQ(slurp(d / "summary.json"), before) << "untouched";

  std::vector<std::string> forced = run;
  forced.push_back("--force");
  EXPECT_EQ(exitCode(forced, d.string() + ".out"), 0);
  EXPECT_FALSE(fs::exists(d / "stale.txt")) << "--force clears the old outputs";
  EXPECT_TRUE(fs::exists(d / "summary.json"));

  // A folder that is not fictel's is never cleared, --force or not.
  const fs::path mine = tempDir("not_ours");
  fs::create_directories(mine);
  std::ofstream(mine / "thesis.tex") << "\\documentclass{article}\n";
  std::vector<std::string> into_mine{"run",         "reach", "--quiet",          "--out",
                                     mine.string(), "--set", "reach.duration=1", "--force"};
  EXPECT_EQ(exitCode(into_mine, mine.string() + ".out"), 2);
  EXPECT_TRUE(fs::exists(mine / "thesis.tex"));

  // A sweep into a run's folder: refused before anything runs.
  EXPECT_EQ(exitCode({"sweep", "delay", "--quiet", "--delays", "0", "--feedback", "10", "--loss",
                      "0", "--out", d.string()},
                     d.string() + ".out"),
            2);
  EXPECT_NE(slurp(d.string() + ".out").find("--force"), std::string::npos);
}

TEST(RunOutputs, SizesBeyondTheLimitsAreRefusedUpFrontNamingTheKeySet) {
  const fs::path d = tempDir("limits");
  const struct {
    std::vector<std::string> args;
    const char* key;
  } cases[] = {
      {{"run", "contact-hold", "--set", "teleop.duration=1e9"}, "teleop.duration"},
      {{"run", "free-space", "--set", "link.delay_s=9000"}, "link.delay_s"},
      {{"run", "contact", "--set", "link.delay_s=20", "--set", "link.jitter_s=15"},
       "link.jitter_s"},
      {{"run", "free-space", "--set", "link.feedback_hz=0.001"}, "link.feedback_hz"},
      {{"run", "reach", "--set", "reach.duration=1e6"}, "reach.duration"},
      {{"run", "bimanual-lift", "--set", "lift.duration=1e6"}, "lift.duration"},
      {{"run", "chip", "--set", "task.duration=1e6"}, "task.duration"},
      {{"sweep", "delay", "--delays", "0", "--feedback", "10", "--loss", "0", "--set",
        "teleop.duration=1e9"},
       "teleop.duration"},
      {{"sweep", "delay", "--delays", "0,9000", "--feedback", "10", "--loss", "0"}, "--delays"},
  };
  for (const auto& k : cases) {
    std::vector<std::string> args = k.args;
    for (const char* a : {"--quiet", "--out"}) args.emplace_back(a);
    args.push_back(d.string());
    Child c(args, d.string() + ".out");
    const auto t0 = std::chrono::steady_clock::now();
    const int st = c.wait();
    const std::string msg = slurp(d.string() + ".out");
    ASSERT_TRUE(WIFEXITED(st)) << msg;
    EXPECT_EQ(WEXITSTATUS(st), 2) << msg;
    EXPECT_NE(msg.find(k.key), std::string::npos) << msg;
    EXPECT_EQ(msg.find("master.history_s"), std::string::npos) << msg;
    EXPECT_LT(c.maxRssKb(), 200 * 1024) << "refused before allocating: " << msg;
    EXPECT_LT(std::chrono::steady_clock::now() - t0, 20s);
    EXPECT_FALSE(fs::exists(d)) << "nothing written";
  }
}

TEST(RunOutputs, MemoryDoesNotGrowWithTheRunLength) {
  const fs::path a = tempDir("rss_default"), b = tempDir("rss_long");
  Child short_run({"run", "contact-hold", "--quiet", "--out", a.string()}, a.string() + ".out");
  ASSERT_TRUE(WIFEXITED(short_run.wait()));
  Child long_run(
      {"run", "contact-hold", "--quiet", "--out", b.string(), "--set", "teleop.duration=150"},
      b.string() + ".out");
  ASSERT_TRUE(WIFEXITED(long_run.wait()));
  // The in-memory log took 480 bytes per ms: 54 MB more for these 113 s.
  EXPECT_LT(long_run.maxRssKb(), short_run.maxRssKb() + 8 * 1024)
      << short_run.maxRssKb() << " kB for 37 s, " << long_run.maxRssKb() << " kB for 150 s";
}

TEST(RunOutputs, AnInterruptedSweepResumedRunsEveryPointExactlyOnce) {
  const fs::path d = tempDir("sweep");
  const std::vector<std::string> sweep{"sweep",      "delay",    "--quiet",           "--scenario",
                                       "free-space", "--delays", "0,0.05,0.1,0.2",    "--feedback",
                                       "10",         "--loss",   "0,0.1,0.2",         "--jobs",
                                       "1",          "--set",    "teleop.duration=3", "--out",
                                       d.string()};
  Child c(sweep, d.string() + ".out");
  ASSERT_TRUE(waitForLines(d / "sweep.csv", 3, 120s)) << "rows written as points finish";
  kill(c.pid(), SIGINT);
  const int st = c.wait();
  ASSERT_TRUE(WIFEXITED(st));
  ASSERT_EQ(WEXITSTATUS(st), 3) << slurp(d.string() + ".out");
  EXPECT_NE(slurp(d.string() + ".out").find("--resume"), std::string::npos);
  const std::vector<std::string> partial = lines(slurp(d / "sweep.csv"));
  ASSERT_GE(partial.size(), 3u);
  ASSERT_LT(partial.size(), 13u) << "interrupted before the end";

  std::vector<std::string> resume = sweep;
  resume.emplace_back("--resume");
  const int code = exitCode(resume, d.string() + ".out");
  EXPECT_TRUE(code == 0 || code == 4) << slurp(d.string() + ".out");
  const std::vector<std::string> all = lines(slurp(d / "sweep.csv"));
  ASSERT_EQ(all.size(), 13u) << "header and 12 points";
  std::set<std::string> points;
  for (std::size_t i = 1; i < all.size(); ++i) {
    const auto c_ = cells(all[i]);
    points.insert(c_[2] + "," + c_[3] + "," + c_[4]);
  }
  EXPECT_EQ(points.size(), 12u) << "every point exactly once";
  const auto j = nlohmann::json::parse(slurp(d / "sweep.json"));
  EXPECT_EQ(j["runs"].size(), 12u);
  EXPECT_EQ(j["points_resumed"].get<std::size_t>(), partial.size() - 1);
  EXPECT_TRUE(fs::exists(d / "sweep_by_delay.csv"));

  // Without --resume the finished sweep's folder is refused.
  EXPECT_EQ(exitCode(sweep, d.string() + ".out"), 2);
}

}  // namespace
