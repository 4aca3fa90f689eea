// `fictel console bimanual-teleop`: the two-arm teleoperation rig (one device, two Pandas, the
// simulated link) on the wall clock, the page as its operator: the handle moves the arms the page
// selects, or the object they hold once coordination is on.
#include <algorithm>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include <fictel/config/config.h>
#include <fictel/console/console_operator.h>
#include <fictel/console/rig_view.h>
#include <fictel/console/scene_json.h>
#include <fictel/console/session_recorder.h>
#include <fictel/console/two_arm_rig_view.h>
#include <fictel/scenarios/operator_controls.h>
#include <fictel/scenarios/realtime_loop.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/two_arm_teleop_rig.h>

#include "console_run_parts.h"

namespace fictel::console::detail {

nlohmann::json runTwoArmConsole(const ConsoleRunOptions& o,
                                const scenarios::ScenarioSource& source) {
  const config::Config c = scenarios::loadScenarioConfig(o.scenario, o.overrides, o.config_files);
  const double configured = c.number("link.delay_s") + c.number("link.jitter_s");
  scenarios::TwoArmTeleopRig rig(c, std::max(o.max_delay_s, configured));
  scenarios::TwoArmReplicaInputs replica_inputs;
  replica_inputs.object = scenarios::readCarriedObject(c, rig.replica());

  // The recording's file before the server: a path that cannot be written is a usage error.
  std::unique_ptr<SessionRecorder> recorder;
  if (!o.record_path.empty()) {
    try {
      recorder = std::make_unique<SessionRecorder>(o.record_path, source.label);
    } catch (const std::runtime_error& e) {
      throw config::ConfigError(e.what());
    }
  }

  ConsoleOperatorParams op_params;
  op_params.workspace_radius_m = 0.9 * rig.device().limits().workspace_radius_m;
  ConsoleOperator op(op_params);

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

  scenarios::RealtimeLoop loop(net::NodeClock{}, kConsolePeriod_s);
  ConsoleFrame frame;
  double force_target_N = 10.0;
  std::uint64_t inputs = 0, link_refused = 0, selection_refused = 0;
  bool faulted = false;
  const int publish_every = publishEvery(server_options.frame_hz, kConsolePeriod_s);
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
      } else if (in.kind == InputKind::kArms) {
        if (!applyArmSelection(rig, in.arms)) ++selection_refused;
      } else if (in.kind == InputKind::kLink) {
        if (!rig.setLinkImpairment(in.delay_s, in.value).empty()) ++link_refused;
      } else if (in.kind == InputKind::kForceTarget) {
        force_target_N = in.value;
        const auto& force = rig.master().switches().force;
        if (force[0].enabled || force[1].enabled) {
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
    while (space_mouse && space_mouse->pop(in)) {
      ++inputs;
      op.apply(in, now);
    }
    const sim::OperatorIntent intent = op.intent(now, kConsolePeriod_s);
    if (recorder) {
      scenarios::OperatorControls controls = scenarios::controlsOf(rig);
      controls.bits |= presses;
      recorder->record(now, intent, controls);
    }
    faulted |= !rig.tick(intent, replica_inputs);
    if (loop.cycles() % static_cast<std::uint64_t>(publish_every) == 0) {
      fillFrame(rig, op.intendedPose().p, loop, force_target_N, inputs, frame);
      frame.link_refused = link_refused;
      frame.two_arm.selection_refused = selection_refused;
      server.publish(frame);
    }
    loop.endCycle();
  }

  if (recorder) recorder->finish(rig.time());
  nlohmann::json summary = consoleSummary(source.label, rig.time(), faulted, inputs, server, loop);
  if (recorder) {
    summary["recording"] = {{"file", recorder->path()},
                            {"keyframes", recorder->keyframes()},
                            {"lost", recorder->lost()},
                            {"tilt_not_recorded", recorder->tiltSeen()}};
  }
  summary["arms"] = 2;
  summary["selection_refused"] = selection_refused;
  return summary;
}

}  // namespace fictel::console::detail
