#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <system_error>

#include <fictel/config/data_dir.h>
#include <fictel/config/scenario_layers.h>
#include <fictel/scenarios/node_runs.h>
#include <fictel/scenarios/provenance.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/scenario_source.h>

namespace fictel::scenarios {

namespace {
constexpr std::array kScenarios{
    ScenarioInfo{"reach",
                 "one arm tracks a scripted Cartesian trajectory, is pushed with 30 N, returns",
                 &runReach},
    ScenarioInfo{"free-space",
                 "bilateral teleoperation in free space through a delayed, lossy link",
                 &runFreeSpace},
    ScenarioInfo{"contact",
                 "bilateral teleoperation: press a stiff surface and a soft block, feel h_e",
                 &runContact},
    ScenarioInfo{"contact-hold",
                 "bilateral teleoperation: hold the tool 10 s on a stiff table, 10 s in a soft "
                 "block, under delay",
                 &runContactHold},
    ScenarioInfo{"rehab", "occupational therapy: a braced forearm leads, is assisted, is perturbed",
                 &runRehab},
    ScenarioInfo{
        "ultrasound",
        "remote ultrasound: lean the probe onto a layered gel phantom, scan a line, B-mode",
        &runUltrasound},
    ScenarioInfo{"bimanual-lift",
                 "two arms squeeze a box, lift it, carry it round a circle, set it down",
                 &runBimanualLift},
    ScenarioInfo{"chip",
                 "two arms with tactile domes take a potato chip, yield to a push, carry it",
                 &runChip},
    ScenarioInfo{"bimanual-teleop",
                 "one haptic device carries a box with two arms through a delayed link",
                 &runBimanualTeleop},
    ScenarioInfo{"scalpel",
                 "a hand holds a silicone pad down, a scalpel makes 16 cuts (one device, switched)",
                 &runScalpel},
};

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the stop flag is set from a signal handler");

// Config keys that name files: made absolute (relative to the file that set them) on loading.
constexpr std::array kPathKeys{"plant.model", "plant.arm_model"};

// Files that mark a directory as fictel's: a run's or a sweep's.
constexpr std::array kOutputMarkers{"config.yaml", "summary.json", "log.csv", "sweep.csv",
                                    "sweep.json"};

std::string numberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

void requestStop() noexcept {
  g_stop.store(true, std::memory_order_relaxed);
}

bool stopRequested() noexcept {
  return g_stop.load(std::memory_order_relaxed);
}

void clearStopRequest() noexcept {
  g_stop.store(false, std::memory_order_relaxed);
}

void prepareOutDir(const std::string& dir, OutDirPolicy policy) {
  namespace fs = std::filesystem;
  const fs::path d(dir);
  std::error_code ec;
  if (policy != OutDirPolicy::kOverwrite && fs::exists(d, ec)) {
    if (!fs::is_directory(d, ec)) {
      throw OutputDirError("output directory '" + dir + "' exists and is not a directory");
    }
    if (!fs::is_empty(d, ec)) {
      bool ours = false;
      for (const char* m : kOutputMarkers) ours = ours || fs::exists(d / m, ec);
      if (policy == OutDirPolicy::kRefuse) {
        throw OutputDirError("output directory '" + dir + "' " +
                             (ours ? "holds another run's outputs" : "is not empty") +
                             ": choose another --out, or pass --force to clear it first");
      }
      if (!ours) {
        throw OutputDirError("output directory '" + dir +
                             "' is not empty and holds no fictel outputs: --force clears only "
                             "fictel output directories; choose another --out");
      }
      for (const fs::directory_entry& e : fs::directory_iterator(d)) fs::remove_all(e.path());
    }
  }
  fs::create_directories(d);
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write '" + tmp + "'");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec)
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
}

void checkResourceLimits(const config::Config& c) {
  const auto refuse = [](const std::string& key, double v, const std::string& limit) {
    throw config::ConfigError("config field '" + key + "' (" + numberText(v) + ") " + limit +
                              " (resource limits: docs/logs.md)");
  };
  for (const char* key : {"teleop.duration", "reach.duration", "lift.duration", "task.duration"}) {
    if (!c.has(key)) continue;
    const double v = c.positive(key);
    if (v > kMaxDuration_s) {
      refuse(key, v,
             "exceeds the longest run, " + numberText(kMaxDuration_s) +
                 " s (the log grows about 0.7 MB per simulated second)");
    }
  }
  if (c.has("link.delay_s")) {
    const double delay = c.nonNegative("link.delay_s");
    const double jitter = c.has("link.jitter_s") ? c.nonNegative("link.jitter_s") : 0.0;
    if (delay > kMaxLinkDelay_s) {
      refuse("link.delay_s", delay,
             "exceeds the longest one-way delay, " + numberText(kMaxLinkDelay_s) +
                 " s (the link and the master keep every message of a round trip)");
    }
    if (delay + jitter > kMaxLinkDelay_s) {
      refuse("link.jitter_s", jitter,
             "plus link.delay_s (" + numberText(delay) + ") exceeds " +
                 numberText(kMaxLinkDelay_s) + " s one way");
    }
  }
  if (c.has("link.feedback_hz")) {
    const double fb = c.number("link.feedback_hz");
    if (fb < kMinFeedbackRate_hz) {
      refuse("link.feedback_hz", fb,
             "is below the lowest feedback rate, " + numberText(kMinFeedbackRate_hz) +
                 " Hz (the master keeps its commands for four feedback periods)");
    }
  }
}

std::span<const ScenarioInfo> registeredScenarios() {
  return kScenarios;
}

const ScenarioInfo* findScenario(const std::string& name) {
  for (const ScenarioInfo& s : kScenarios) {
    if (name == s.name) return &s;
  }
  return nullptr;
}

namespace {

config::Config loadConfig(const std::string& name, const std::vector<std::string>& overrides,
                          const std::vector<std::string>& config_files, bool network) {
  const ScenarioSource source = resolveScenarioSource(name);
  const std::filesystem::path root = config::dataDir();
  config::Config c =
      config::layeredScenarioConfig(root, root / "configs" / "scenarios" / (source.base + ".yaml"));
  // The two node commands: how they meet over DDS (sections dds and node), under the user's files.
  if (network) c.merge(config::Config::loadFile((root / "configs" / "network.yaml").string()));
  if (!source.file.empty()) {
    config::Config user = config::Config::loadFile(source.file);
    user.erase("scenario");  // named the base; not a key of the config
    c.overlay(user);
  }
  for (const std::string& f : config_files) c.overlay(config::Config::loadFile(f));
  for (const std::string& o : overrides) c.setAssignment(o);
  for (const char* key : kPathKeys) {
    if (!c.has(key)) continue;
    c.resolvePath(key);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(c.text(key), ec)) {
      throw config::ConfigError("config field '" + std::string(key) + "' names no file: '" +
                                c.text(key) + "'");
    }
  }
  return c;
}

}  // namespace

config::Config loadScenarioConfig(const std::string& name,
                                  const std::vector<std::string>& overrides,
                                  const std::vector<std::string>& config_files) {
  return loadConfig(name, overrides, config_files, false);
}

namespace {

// Loads the config, prepares the output directory when the run is ready, runs `run` and writes
// the summary with its provenance.
nlohmann::json runWith(
    const std::string& name, const std::vector<std::string>& overrides, const ScenarioContext& ctx,
    const std::vector<std::string>& config_files, bool network,
    const std::function<nlohmann::json(const config::Config&, const ScenarioContext&)>& run) {
  const ScenarioSource source = resolveScenarioSource(name);
  const config::Config c = loadConfig(name, overrides, config_files, network);
  checkResourceLimits(c);
  const std::string config_text = c.dump();
  const std::filesystem::path dir(ctx.out_dir);
  ScenarioContext run_ctx = ctx;
  bool prepared = false;
  run_ctx.prepare = [&] {
    prepareOutDir(ctx.out_dir, ctx.out_dir_policy);
    // A summary left by an earlier run in this directory must not pass for this one's.
    std::filesystem::remove(dir / "summary.json");
    writeFileAtomically((dir / "config.yaml").string(), config_text);
    prepared = true;
  };
  nlohmann::json summary;
  try {
    summary = run(c, run_ctx);
  } catch (const config::ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    // Before ready() the scenario was still checking its input (loading the model, building the
    // trajectory): a failure there is bad input, and nothing was written.
    if (!prepared) {
      throw config::ConfigError("cannot set up scenario '" + source.base + "': " + e.what());
    }
    throw;
  }
  if (!prepared) run_ctx.ready();  // a scenario that writes nothing itself
  summary["scenario"] = source.base;
  if (!source.file.empty()) summary["scenario_file"] = source.file;
  summary["provenance"] = provenance(c, config_text);
  writeFileAtomically((dir / "summary.json").string(), summary.dump(2) + "\n");
  return summary;
}

}  // namespace

nlohmann::json runScenario(const std::string& name, const std::vector<std::string>& overrides,
                           const ScenarioContext& ctx,
                           const std::vector<std::string>& config_files) {
  const ScenarioInfo* info = findScenario(resolveScenarioSource(name).base);
  return runWith(name, overrides, ctx, config_files, false, info->run);
}

nlohmann::json runNode(NodeRole role, const std::string& name,
                       const std::vector<std::string>& overrides, const ScenarioContext& ctx,
                       const std::vector<std::string>& config_files) {
  const std::string base = resolveScenarioSource(name).base;
  if (!nodeScenarioSupported(base)) {
    throw config::ConfigError("scenario '" + base +
                              "' does not run as two nodes (free-space, contact, contact-hold do)");
  }
  return runWith(name, overrides, ctx, config_files, true,
                 [&](const config::Config& c, const ScenarioContext& run_ctx) {
                   return role == NodeRole::kMaster ? runMasterNode(c, run_ctx, base)
                                                    : runReplicaNode(c, run_ctx, base);
                 });
}

}  // namespace fictel::scenarios
