// The run loop every teleoperation scenario shares (teleop_scenario.cpp): the rig, the operator,
// the log, the metrics, the verdict, the figure, the summary. A scenario adds what is its own
// through TeleopExtras: per-tick observations, summary fields and verdict reasons, its figure.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <fictel/config/config.h>
#include <fictel/scenarios/plot.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/teleop_rig.h>

namespace fictel::scenarios {

struct TeleopExtras {
  /// After every tick (operator time t): observe the rig. May write files at chosen instants.
  std::function<void(const TeleopRig& rig, double t)> after_tick{};
  /// At the end: add to the summary; append verdict reasons (any makes the run unstable).
  std::function<void(nlohmann::json& summary, std::vector<std::string>& reasons)> finish{};
  /// The figure's panels (empty: command, position, forces, energy).
  std::vector<PlotPanel> panels{};
};

nlohmann::json runTeleop(const config::Config& c, const ScenarioContext& ctx, const char* name,
                         const TeleopExtras& extras = {});

}  // namespace fictel::scenarios
