// The registry of runnable experiments (`fictel run <name>`), and how their configuration is
// assembled: configs/gains.yaml (the one gain set) + configs/scenarios/<name>.yaml (both in the
// data directory, config/data_dir.h) + a user's scenario file + --config files + --set overrides.
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <fictel/config/config.h>

namespace fictel::replica {
struct ArmCommand;
struct BimanualCommand;
}  // namespace fictel::replica

namespace fictel::scenarios {

class TeleopRig;
class TwoArmTeleopRig;
class ReplicaRig;
class TwoArmRig;

/// Called after every 1 ms cycle of a run with its rig: `fictel run --console` paces the run to
/// the wall clock there and shows it in a web page (console/live_console.h). A teleoperation's
/// view may request the emergency stop or change the master's switches; a run without an
/// operator (reach, bimanual-lift) is only watched. Never throws.
class LiveView {
 public:
  virtual ~LiveView() = default;
  virtual void tick(TeleopRig& rig) noexcept = 0;        ///< one-arm teleoperation
  virtual void tick(TwoArmTeleopRig& rig) noexcept = 0;  ///< bimanual-teleop, chip, scalpel
  virtual void tick(const ReplicaRig& rig, const replica::ArmCommand& command) noexcept = 0;
  virtual void tick(const TwoArmRig& rig, const replica::BimanualCommand& command) noexcept = 0;
};

/// What to do with an output directory that already holds files.
enum class OutDirPolicy {
  kOverwrite,  ///< write over whatever is there (the library default, as before)
  kRefuse,     ///< refuse a non-empty directory (the command line without --force)
  kClear,      ///< empty a directory holding fictel outputs first (--force); refuse any other
};

struct ScenarioContext {
  std::string out_dir;   ///< where log.csv, summary.json, plots and config.yaml go
  bool progress = true;  ///< print a progress line on stderr
  OutDirPolicy out_dir_policy = OutDirPolicy::kOverwrite;
  bool plot = true;  ///< draw the run's figure (gnuplot: most of a short run's time; sweeps opt in)
  /// log.csv keeps every n-th cycle (1: all). The metrics see every cycle whatever it is; sweeps
  /// thin their runs' logs, which would otherwise be most of a point's time and disk.
  std::size_t log_every = 1;
  /// Write the scene's snapshots at the config's `snapshots.times_s` (MuJoCo offscreen, EGL):
  /// `fictel run` does; sweeps opt in (--snapshots); off for the library's other callers (tests).
  bool snapshots = false;
  /// The live view of the run (`fictel run --console`), or none.
  LiveView* live = nullptr;
  /// Set by runScenario: prepares out_dir and writes config.yaml. A scenario calls ready() once
  /// its configuration is fully checked (its rig built), before it writes anything, so a config
  /// error is reported as such whatever the directory holds.
  std::function<void()> prepare{};
  void ready() const {
    if (prepare) prepare();
  }
};

/// A refused output directory (exit code 2 on the command line, like a config error).
class OutputDirError : public config::ConfigError {
 public:
  using config::ConfigError::ConfigError;
};

/// Prepares `dir` per the policy (creates it); throws OutputDirError when refused. A directory
/// holds fictel outputs when it has a config.yaml, summary.json, log.csv, sweep.csv or sweep.json.
void prepareOutDir(const std::string& dir, OutDirPolicy policy);

/// Writes `text` to `path` atomically: a temporary file next to it, then rename(2). A reader sees
/// the old file or the new one, never a part. Throws std::runtime_error.
void writeFileAtomically(const std::string& path, const std::string& text);

// Stopping a run from a signal handler: requestStop() only stores to a lock-free atomic flag
// (async-signal-safe); the scenario loops poll stopRequested() once per cycle, stop at the next
// cycle and write what ran with "completed": false.
void requestStop() noexcept;
bool stopRequested() noexcept;
void clearStopRequest() noexcept;  ///< for tests

// Resource limits, checked before anything is allocated or written (docs/logs.md): every message
// names the key the user set.
inline constexpr double kMaxDuration_s = 3600.0;    ///< teleop, reach, lift, task .duration
inline constexpr double kMaxLinkDelay_s = 30.0;     ///< link.delay_s + link.jitter_s, one way
inline constexpr double kMinFeedbackRate_hz = 0.1;  ///< link.feedback_hz
/// Throws config::ConfigError naming the offending key.
void checkResourceLimits(const config::Config& config);

/// The figure of a run holds at most this many rows (gnuplot keeps what it plots in memory): a
/// longer run's figure is drawn from every plotThinning(rows)-th row, written to plot_data.csv
/// beside log.csv. 0 (no thinning) up to kMaxPlotRows rows.
inline constexpr std::size_t kMaxPlotRows = 40000;
inline std::size_t plotThinning(std::size_t rows) {
  return rows > kMaxPlotRows ? (rows + kMaxPlotRows - 1) / kMaxPlotRows : 0;
}

/// Runs one experiment and returns its summary (also written to out_dir/summary.json).
using ScenarioFn = nlohmann::json (*)(const config::Config& config, const ScenarioContext& ctx);

struct ScenarioInfo {
  const char* name;
  const char* description;
  ScenarioFn run;
};

std::span<const ScenarioInfo> registeredScenarios();
const ScenarioInfo* findScenario(const std::string& name);

/// Loads the gains and the scenario's file, writes each of `config_files` over them in order
/// (Config::overlay: a user's operator script, link or gain changes), then applies every
/// "key=value" override in order. `name` is a registered scenario or a user's scenario file
/// (scenario_source.h), written over its base first. File paths (plant.model) come out absolute,
/// resolved against the file that named them, and must exist. Throws config::ConfigError naming
/// the file and the key.
config::Config loadScenarioConfig(const std::string& name,
                                  const std::vector<std::string>& overrides,
                                  const std::vector<std::string>& config_files = {});

/// Runs a scenario end to end: writes out_dir/config.yaml, runs it, writes summary.json with the
/// run's provenance (provenance.h).
nlohmann::json runScenario(const std::string& name, const std::vector<std::string>& overrides,
                           const ScenarioContext& ctx,
                           const std::vector<std::string>& config_files = {});

// The scenarios themselves.
nlohmann::json runReach(const config::Config& config, const ScenarioContext& ctx);
/// Bilateral teleoperation through a delayed link (teleop_scenario.cpp), free space / contact.
nlohmann::json runFreeSpace(const config::Config& config, const ScenarioContext& ctx);
nlohmann::json runContact(const config::Config& config, const ScenarioContext& ctx);
/// Contact held for seconds on each surface (the case every medical scenario shares).
nlohmann::json runContactHold(const config::Config& config, const ScenarioContext& ctx);
/// Rehabilitation: a braced forearm, the FC switched between the phases (configs/scenarios/
/// rehab.yaml), `phases` in the summary.
nlohmann::json runRehab(const config::Config& config, const ScenarioContext& ctx);
/// Ultrasound: a probe on a layered gel phantom (configs/scenarios/ultrasound.yaml): contact
/// fraction, force error and ceiling over the scan, B-mode images.
nlohmann::json runUltrasound(const config::Config& config, const ScenarioContext& ctx);
/// `bimanual-lift`: two arms squeeze a box, lift, carry and set it down (docs/bimanual.md).
nlohmann::json runBimanualLift(const config::Config& config, const ScenarioContext& ctx);
/// `chip`: two tactile domes take, hold, yield with and carry a potato chip (docs/bimanual.md).
nlohmann::json runChip(const config::Config& config, const ScenarioContext& ctx);
/// `bimanual-teleop`: one device carries a box with two arms through the link (docs/bimanual.md).
nlohmann::json runBimanualTeleop(const config::Config& config, const ScenarioContext& ctx);
/// `scalpel`: a hand holds a silicone pad down while a scalpel cuts it, one device switched
/// between the arms (docs/bimanual.md).
nlohmann::json runScalpel(const config::Config& config, const ScenarioContext& ctx);

}  // namespace fictel::scenarios
