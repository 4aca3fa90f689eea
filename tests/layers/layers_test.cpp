// The layers are a build fact: every #include of every source and public header is checked against
// the allowed-dependency table below. The core (math, qp, fic, robot's interface, link, replica,
// master) sees the C++ standard library, Eigen and the core modules it may use — no simulator,
// no YAML, no JSON — so an application on real hardware can link `fictel_core` alone.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace fictel::testing {
namespace {

namespace fs = std::filesystem;

// Module → the fictel modules it may include (itself always). robot/mujoco_* files form the
// module robot_mujoco: the MuJoCo implementation of robot's interface.
const std::map<std::string, std::set<std::string>>& allowedModules() {
  static const std::map<std::string, std::set<std::string>> table = {
      {"math", {}},
      {"qp", {"math"}},
      {"fic", {"math"}},
      {"robot", {"math"}},
      {"link", {"math"}},
      {"replica", {"math", "qp", "fic", "robot", "link"}},
      {"master", {"math", "fic", "link"}},
      {"robot_mujoco", {"math", "robot"}},
      {"sim", {"math", "robot", "robot_mujoco", "master"}},
      {"config", {"math", "qp", "fic", "robot", "link", "replica", "master"}},
      {"net", {"math", "link"}},
      {"scenarios",
       {"math", "qp", "fic", "robot", "link", "replica", "master", "robot_mujoco", "sim", "config",
        "net"}},
      // The operator console: a web page that drives the in-process rig (console_run.h).
      {"console",
       {"math", "robot", "link", "replica", "master", "robot_mujoco", "sim", "config", "net",
        "scenarios"}},
  };
  return table;
}

// The POSIX headers a layer may be allowed ("posix" in allowedExternal()).
const std::set<std::string> kPosixHeaders = {
    "fcntl.h",   "spawn.h", "unistd.h",   "sys/wait.h",   "sys/prctl.h", "time.h",
    "pthread.h", "sched.h", "sys/mman.h", "sys/socket.h", "sys/un.h",    "poll.h"};

const std::set<std::string> kCore = {"math", "qp", "fic", "robot", "link", "replica", "master"};

// Third-party include prefixes each layer above the core may use (the core: Eigen only).
const std::map<std::string, std::set<std::string>>& allowedExternal() {
  static const std::map<std::string, std::set<std::string>> table = {
      {"robot_mujoco", {"mujoco"}},
      {"sim", {"mujoco", "EGL"}},  // EGL: the headless snapshots (offscreen_renderer.cpp)
      {"config", {"yaml-cpp"}},
      {"net", {"dds", "fictel_frame.h"}},  // Cyclone DDS and idlc's type from idl/
      // posix: spawning gnuplot without a shell; the nodes' 1 kHz loop (clock_nanosleep, prctl)
      {"scenarios", {"nlohmann", "posix"}},
      // Boost.Asio/Beast: the web server; MuJoCo: the scene's geometry for the page; libspnav
      // and a UNIX socket: the space mouse's daemon
      {"console", {"boost", "nlohmann", "mujoco", "spnav.h", "posix"}},
  };
  return table;
}

std::string moduleOf(const fs::path& rel) {
  // rel: src/<mod>/..., or include/fictel/<mod>/...
  auto it = rel.begin();
  std::string top = it->string();
  ++it;
  if (top == "include") ++it;  // fictel/
  const std::string mod = it->string();
  if (mod == "robot" && rel.filename().string().rfind("mujoco_", 0) == 0) return "robot_mujoco";
  return mod;
}

std::string moduleOfInclude(const std::string& target) {
  // fictel/<mod>/<file>
  const auto a = target.find('/');
  const auto b = target.find('/', a + 1);
  const std::string mod = target.substr(a + 1, b - a - 1);
  const std::string file = target.substr(b + 1);
  if (mod == "robot" && file.rfind("mujoco_", 0) == 0) return "robot_mujoco";
  return mod;
}

bool isStandardHeader(const std::string& target) {
  // <vector>, <cmath>, <cstdint>...: no directory and no extension.
  return target.find('/') == std::string::npos && target.find('.') == std::string::npos;
}

struct Violation {
  std::string file, include, why;
};

std::vector<Violation> scan() {
  const fs::path root = FICTEL_SOURCE_DIR;
  std::vector<Violation> out;
  const std::regex include_re(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  for (const char* top : {"src", "include/fictel"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / top)) {
      const auto ext = entry.path().extension();
      if (!entry.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
      const fs::path rel = fs::relative(entry.path(), root);
      const std::string mod = moduleOf(rel);
      const auto allowed = allowedModules().find(mod);
      if (allowed == allowedModules().end()) {
        out.push_back({rel.string(), "", "module '" + mod + "' is not in the table"});
        continue;
      }
      std::ifstream in(entry.path());
      for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (!std::regex_search(line, m, include_re)) continue;
        const bool quoted = m[1] == "\"";
        const std::string target = m[2];
        if (quoted) {  // a private header next to the file
          if (!fs::exists(entry.path().parent_path() / target)) {
            out.push_back({rel.string(), target, "quoted include is not a local file"});
          }
          continue;
        }
        if (target.rfind("fictel/", 0) == 0) {
          const std::string dep = moduleOfInclude(target);
          if (dep != mod && !allowed->second.count(dep)) {
            out.push_back({rel.string(), target, mod + " may not include " + dep});
          }
          continue;
        }
        if (isStandardHeader(target) || target.rfind("Eigen/", 0) == 0) continue;
        const std::string prefix =
            kPosixHeaders.count(target) ? "posix" : target.substr(0, target.find('/'));
        const auto ext_allowed = allowedExternal().find(mod);
        if (ext_allowed != allowedExternal().end() && ext_allowed->second.count(prefix)) continue;
        out.push_back({rel.string(), target,
                       (kCore.count(mod) ? "the core (" + mod +
                                               ") sees the standard library "
                                               "and Eigen only"
                                         : mod + " may not use " + prefix)});
      }
    }
  }
  return out;
}

TEST(Layers, EveryIncludeIsAllowedByTheTable) {
  const auto violations = scan();
  for (const auto& v : violations) {
    ADD_FAILURE() << v.file << ": #include <" << v.include << ">: " << v.why;
  }
  EXPECT_TRUE(violations.empty());
}

TEST(Layers, TheTableIsAcyclic) {
  // Depth-first search for a cycle over the allowed edges.
  std::map<std::string, int> state;  // 0 new, 1 on the stack, 2 done
  std::function<bool(const std::string&)> cyclic = [&](const std::string& m) {
    state[m] = 1;
    for (const auto& d : allowedModules().at(m)) {
      if (state[d] == 1 || (state[d] == 0 && cyclic(d))) return true;
    }
    state[m] = 2;
    return false;
  };
  for (const auto& [m, deps] : allowedModules()) {
    if (state[m] == 0) {
      EXPECT_FALSE(cyclic(m)) << "cycle through " << m;
    }
  }
}

TEST(Layers, TheCoreDependsOnTheCoreOnly) {
  for (const auto& m : kCore) {
    for (const auto& d : allowedModules().at(m)) {
      EXPECT_TRUE(kCore.count(d)) << m << " -> " << d;
    }
    EXPECT_FALSE(allowedExternal().count(m)) << m;
  }
}

TEST(Layers, NothingStartsAShell) {
  // A path or a value from the user is never parsed by a shell: no std::system, popen or
  // exec through /bin/sh anywhere in the product (plots spawn gnuplot with an argument vector).
  const fs::path root = FICTEL_SOURCE_DIR;
  const std::regex shell_re(R"(\bstd::system\s*\(|\bpopen\s*\(|"/bin/sh")");
  for (const char* top : {"src", "include/fictel", "apps"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / top)) {
      const auto ext = entry.path().extension();
      if (!entry.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
      std::ifstream in(entry.path());
      int line_no = 0;
      for (std::string line; std::getline(in, line);) {
        ++line_no;
        EXPECT_FALSE(std::regex_search(line, shell_re))
            << fs::relative(entry.path(), root).string() << ":" << line_no << ": " << line;
      }
    }
  }
}

TEST(Layers, TheScanSeesAViolation) {
  // The checker itself: a core file including the simulator would be reported.
  EXPECT_EQ(moduleOf("src/robot/mujoco_arm_model.cpp"), "robot_mujoco");
  EXPECT_EQ(moduleOf("include/fictel/robot/arm_model.h"), "robot");
  EXPECT_EQ(moduleOfInclude("fictel/robot/mujoco_arm_model.h"), "robot_mujoco");
  EXPECT_FALSE(allowedModules().at("replica").count("robot_mujoco"));
  EXPECT_FALSE(allowedModules().at("master").count("replica"));
  EXPECT_FALSE(isStandardHeader("mujoco/mujoco.h"));
  EXPECT_TRUE(isStandardHeader("cstdint"));
}

}  // namespace
}  // namespace fictel::testing
