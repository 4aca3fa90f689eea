#include <algorithm>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <system_error>

#include <nlohmann/json.hpp>

#include <fictel/config/config.h>
#include <fictel/console/console_run.h>
#include <fictel/console/session_recorder.h>
#include <fictel/scenarios/realtime_loop.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/scenario_source.h>
#include <fictel/scenarios/teleop_rig.h>

#include "console_run_parts.h"
#include "console_session.h"

namespace fictel::console {
namespace {

namespace fs = std::filesystem;

}  // namespace

namespace detail {

int publishEvery(double frame_hz, double period_s) {
  return std::max(1, static_cast<int>(1.0 / (frame_hz * period_s) / 2.0));
}

nlohmann::json consoleSummary(const std::string& scenario, double sim_seconds, bool faulted,
                              std::uint64_t inputs, const ConsoleServer& server,
                              const scenarios::RealtimeLoop& loop) {
  const ConsoleServerCounters& k = server.counters();
  nlohmann::json summary = {{"completed", true},
                            {"ended_by", scenarios::stopRequested() ? "signal" : "duration"},
                            {"scenario", scenario},
                            {"sim_seconds", sim_seconds},
                            {"plant_fault", faulted},
                            {"inputs_applied", inputs},
                            {"server",
                             {{"clients_total", k.clients_total.load()},
                              {"clients_dropped", k.clients_dropped.load()},
                              {"frames_sent", k.frames_sent.load()},
                              {"frames_skipped", k.frames_skipped.load()},
                              {"inputs", k.inputs.load()},
                              {"inputs_refused", k.inputs_refused.load()},
                              {"inputs_overflow", k.inputs_overflow.load()},
                              {"http_requests", k.http_requests.load()},
                              {"http_refused", k.http_refused.load()}}}};
  nlohmann::json rt;
  loop.writeTo(rt);
  summary["realtime"] = rt;
  return summary;
}

std::unique_ptr<SessionRecorder> openRecorder(const ConsoleRunOptions& o,
                                              const std::string& label) {
  if (o.record_path.empty()) return nullptr;
  try {
    return std::make_unique<SessionRecorder>(o.record_path, label);
  } catch (const std::runtime_error& e) {
    throw config::ConfigError(e.what());
  }
}

std::unique_ptr<SpaceMouse> openSpaceMouse(const ConsoleRunOptions& o) {
  if (!o.space_mouse) return nullptr;
  try {
    return std::make_unique<SpaceMouse>(o.space_mouse_params);
  } catch (const std::exception& e) {
    throw config::ConfigError(e.what());
  }
}

void writeDevices(const SpaceMouse* space_mouse, const SessionRecorder* recorder,
                  nlohmann::json& summary) {
  if (space_mouse != nullptr) {
    const SpaceMouseCounters& m = space_mouse->counters();
    summary["space_mouse"] = {{"socket", space_mouse->socketPath()},
                              {"motion_events", m.motion_events.load()},
                              {"button_events", m.button_events.load()},
                              {"releases", m.releases.load()},
                              {"dropped", m.dropped.load()}};
  }
  if (recorder != nullptr) {
    summary["recording"] = {{"file", recorder->path()},
                            {"keyframes", recorder->keyframes()},
                            {"lost", recorder->lost()},
                            {"tilt_not_recorded", recorder->tiltSeen()}};
  }
}

}  // namespace detail

std::vector<std::string> consoleScenarios() {
  return {"free-space", "contact", "contact-hold", "bimanual-teleop"};
}

std::vector<std::string> twoArmConsoleScenarios() {
  return {"bimanual-teleop"};
}

fs::path consoleWebRoot() {
  const auto holdsPage = [](const fs::path& dir) {
    std::error_code ec;
    return fs::is_regular_file(dir / "index.html", ec) &&
           fs::is_regular_file(dir / "console.js", ec);
  };
  if (const char* env = std::getenv("FICTEL_WEB_DIR"); env != nullptr && *env != '\0') {
    if (!holdsPage(env)) {
      throw ConsoleServerError("FICTEL_WEB_DIR='" + std::string(env) +
                               "' holds no console page (index.html, console.js)");
    }
    return fs::absolute(env);
  }
  std::error_code ec;
  const fs::path exe = fs::canonical("/proc/self/exe", ec);
  const fs::path installed =
      (exe.parent_path() / ".." / "share" / "fictel" / "web").lexically_normal();
  if (!ec && holdsPage(installed)) return installed;
  const fs::path built = fs::path(FICTEL_BUILD_DIR) / "web";
  if (holdsPage(built)) return built;
  throw ConsoleServerError("no console page in '" + installed.string() + "' or '" + built.string() +
                           "': it is bundled at build time from web/ (npm ci there, then "
                           "build; scripts/setup.sh does both), or set FICTEL_WEB_DIR");
}

nlohmann::json runConsole(const ConsoleRunOptions& o) {
  const scenarios::ScenarioSource source = scenarios::resolveScenarioSource(o.scenario);
  const auto known = consoleScenarios();
  if (std::find(known.begin(), known.end(), source.base) == known.end()) {
    throw config::ConfigError("console: scenario '" + o.scenario +
                              "' is not a teleoperation the console runs: free-space, contact, "
                              "contact-hold, bimanual-teleop or a file over one");
  }
  const auto two_arm = twoArmConsoleScenarios();
  if (std::find(two_arm.begin(), two_arm.end(), source.base) != two_arm.end()) {
    return detail::runTwoArmConsole(o, source);
  }
  const config::Config c = scenarios::loadScenarioConfig(o.scenario, o.overrides, o.config_files);
  const double configured = c.number("link.delay_s") + c.number("link.jitter_s");
  scenarios::TeleopRig rig(c, std::max(o.max_delay_s, configured));

  return detail::runSession(o, source.label, rig,
                            [&rig](const sim::OperatorIntent& intent) { return rig.tick(intent); });
}

}  // namespace fictel::console
