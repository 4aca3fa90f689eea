// `fictel console [SCENARIO]`: a teleoperation (one arm: free-space, contact, contact-hold; one
// device and two arms: bimanual-teleop; or a file over one) run on the wall clock at 1 kHz, in one
// process (the in-process rig with its simulated link), driven by the operator in the console page
// instead of a script:
//
//   page (keys, mouse, gamepad) ─WebSocket→ ConsoleServer ─SpscQueue→ 1 kHz loop:
//     inputs → ConsoleOperator (the hand's intent) → TeleopRig (device, master, link, replica,
//     plant) → ConsoleFrame ─LatestSlot→ ConsoleServer ─WebSocket→ page (3D view, plots, status)
//
// Runs until SIGINT/SIGTERM (or `duration_s`), then prints a summary.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include <fictel/console/console_server.h>
#include <fictel/console/space_mouse.h>

namespace fictel::console {

struct ConsoleRunOptions {
  std::string scenario = "contact";
  std::vector<std::string> overrides, config_files;
  ConsoleServerOptions server;
  double duration_s = 0.0;  ///< 0: until stopped
  /// The page may set the link's one-way delay up to this [s] (its queues and the master's history
  /// are sized for it at the start).
  double max_delay_s = 2.0;
  /// Non-empty: the operator's hand is recorded there (session_recorder.h), for
  /// `fictel run SCENARIO --operator-from FILE`.
  std::string record_path;
  /// A 3Dconnexion space mouse drives the hand too (space_mouse.h), summed with the page.
  bool space_mouse = false;
  SpaceMouseParams space_mouse_params;
  bool quiet = false;
  /// Called once the server listens, with its URL (the CLI prints it; tests read it).
  void (*on_listening)(const std::string& url) = nullptr;
};

/// The scenarios the console runs (one-arm teleoperation, and one device driving two arms).
std::vector<std::string> consoleScenarios();
/// Those of them with two arms.
std::vector<std::string> twoArmConsoleScenarios();

/// The page's files: $FICTEL_WEB_DIR, else <exe>/../share/fictel/web (installed), else the build
/// tree's web/ (a binary run where it was built). Throws ConsoleServerError naming where it looked.
std::filesystem::path consoleWebRoot();

/// Runs the console; returns its summary {completed, sim_seconds, cycles, deadline_misses,
/// server counters, ...}. Throws config::ConfigError naming a bad key, ConsoleServerError for the
/// server's options.
nlohmann::json runConsole(const ConsoleRunOptions& options);

}  // namespace fictel::console
