#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <system_error>

#include <nlohmann/json.hpp>

#include <fictel/config/config.h>
#include <fictel/console/console_operator.h>
#include <fictel/console/console_run.h>
#include <fictel/console/rig_view.h>
#include <fictel/console/scene_json.h>
#include <fictel/console/session_recorder.h>
#include <fictel/link/messages.h>
#include <fictel/scenarios/operator_controls.h>
#include <fictel/scenarios/realtime_loop.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/scenario_source.h>
#include <fictel/scenarios/teleop_rig.h>

#include "console_run_parts.h"

namespace fictel::console {
namespace {

namespace fs = std::filesystem;

constexpr double kPeriod_s = kConsolePeriod_s;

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

  ConsoleOperatorParams op_params;
  op_params.workspace_radius_m = 0.9 * rig.device().limits().workspace_radius_m;
  ConsoleOperator op(op_params);

  // The recording's file before the server: a path that cannot be written is a usage error, and
  // nothing has been served yet.
  std::unique_ptr<SessionRecorder> recorder;
  if (!o.record_path.empty()) {
    try {
      recorder = std::make_unique<SessionRecorder>(o.record_path, source.label);
    } catch (const std::runtime_error& e) {
      throw config::ConfigError(e.what());
    }
  }

  // The space mouse before the server too: no daemon is a usage error, said before serving.
  std::unique_ptr<SpaceMouse> space_mouse;
  if (o.space_mouse) {
    try {
      space_mouse = std::make_unique<SpaceMouse>(o.space_mouse_params);
    } catch (const std::exception& e) {
      throw config::ConfigError(e.what());
    }
  }

  ConsoleServerOptions server_options = o.server;
  if (server_options.web_root.empty()) server_options.web_root = consoleWebRoot();
  ConsoleServer server(
      server_options,
      sceneJson(rig.replica().plant().model(),
                sceneInfo(rig, source.label, op_params.speed_linear_m_s,
                          op_params.speed_angular_rad_s, op_params.workspace_radius_m, true)));
  if (o.on_listening) o.on_listening(server.url());

  scenarios::RealtimeLoop loop(net::NodeClock{}, kPeriod_s);
  ConsoleFrame frame;
  double force_target_N = 10.0;
  std::uint64_t inputs = 0, link_refused = 0;
  bool faulted = false;
  const int publish_every = detail::publishEvery(server_options.frame_hz, kPeriod_s);
  scenarios::clearStopRequest();
  while (!scenarios::stopRequested() && (o.duration_s <= 0.0 || rig.time() < o.duration_s)) {
    (void)loop.waitNext();
    const double now = rig.time();
    ConsoleInput in;
    std::uint32_t presses = 0;  // STOP and Reset this cycle, for the recording
    while (server.pollInput(in)) {
      ++inputs;
      if (in.kind == InputKind::kButton && in.on && in.button == ConsoleButton::kStop) {
        rig.requestStop();
        presses |= scenarios::kControlStop;
      } else if (in.kind == InputKind::kButton && in.on && in.button == ConsoleButton::kReset) {
        rig.requestStopReset();
        presses |= scenarios::kControlStopReset;
      } else if (in.kind == InputKind::kSwitch) {
        applySwitch(rig, in, force_target_N);
      } else if (in.kind == InputKind::kLink) {
        if (!rig.setLinkImpairment(in.delay_s, in.value).empty()) ++link_refused;
      } else if (in.kind == InputKind::kForceTarget) {
        force_target_N = in.value;
        if (rig.master().switches().force[0].enabled) {
          ConsoleInput fc;
          fc.kind = InputKind::kSwitch;
          fc.which = ConsoleSwitch::kForceControl;
          fc.on = true;
          applySwitch(rig, fc, force_target_N);
        }
      } else {
        op.apply(in, now);
      }
    }
    // The space mouse moves the hand only (its buttons: clutch, engage).
    while (space_mouse && space_mouse->pop(in)) {
      ++inputs;
      op.apply(in, now);
    }
    const sim::OperatorIntent intent = op.intent(now, kPeriod_s);
    if (recorder) {
      scenarios::OperatorControls controls = scenarios::controlsOf(rig);
      controls.bits |= presses;
      recorder->record(now, intent, controls);
    }
    faulted |= !rig.tick(intent);
    if (loop.cycles() % static_cast<std::uint64_t>(publish_every) == 0) {
      fillFrame(rig, op.intendedPose().p, loop, force_target_N, inputs, frame);
      frame.link_refused = link_refused;
      server.publish(frame);
    }
    loop.endCycle();
  }

  if (recorder) recorder->finish(rig.time());
  // Ctrl-C is how a console session normally ends: it completes either way.
  nlohmann::json summary =
      detail::consoleSummary(source.label, rig.time(), faulted, inputs, server, loop);
  if (space_mouse) {
    const SpaceMouseCounters& m = space_mouse->counters();
    summary["space_mouse"] = {{"socket", space_mouse->socketPath()},
                              {"motion_events", m.motion_events.load()},
                              {"button_events", m.button_events.load()},
                              {"releases", m.releases.load()},
                              {"dropped", m.dropped.load()}};
  }
  if (recorder) {
    summary["recording"] = {{"file", recorder->path()},
                            {"keyframes", recorder->keyframes()},
                            {"lost", recorder->lost()},
                            {"tilt_not_recorded", recorder->tiltSeen()}};
  }
  return summary;
}

}  // namespace fictel::console
