// What every two-arm run writes and reports alike (bimanual-lift, chip, bimanual-teleop):
// log.csv streamed (plot_data.csv for a long run), each arm's RunMetrics, the snapshots, the
// wall clock, the figure, and the summary fields common to all: each arm's metrics, the time
// simulated and taken, completed / interrupted, the log's rows, the plot, the plant's fault, the
// two-arm MA's failures. The scenario adds its own fields and verdicts.
#pragma once

#include <array>
#include <chrono>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <fictel/config/config.h>
#include <fictel/scenarios/plot.h>
#include <fictel/scenarios/run_metrics.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/snapshots.h>
#include <fictel/scenarios/two_arm_rig.h>
#include <fictel/sim/recorder.h>

namespace fictel::scenarios {

class TwoArmRun {
 public:
  /// Opens the outputs in ctx.out_dir (ctx.ready() is called here) for `duration` [s].
  TwoArmRun(const config::Config& c, const ScenarioContext& ctx, const TwoArmRig& rig,
            const std::vector<std::string>& columns, double duration);

  std::size_t cycles() const { return cycles_; }
  sim::Recorder& log() { return rec_; }
  RunMetrics& metrics(int h) { return metrics_[h]; }
  /// Takes the snapshots due at t, and counts cycle k as run.
  void afterCycle(std::size_t k, double t);
  bool interrupted() const { return cycles_run_ < cycles_; }

  /// Closes the log, draws `png` from it, and writes the common fields into s.
  void finish(const PlotSpec& spec, const std::string& png, bool ok, nlohmann::json& s);

 private:
  const ScenarioContext& ctx_;
  const TwoArmRig& rig_;
  std::string dir_;
  std::size_t cycles_ = 0, cycles_run_ = 0;
  sim::Recorder rec_;
  std::array<RunMetrics, 2> metrics_;
  Snapshots snapshots_;
  std::chrono::steady_clock::time_point wall0_;
};

}  // namespace fictel::scenarios
