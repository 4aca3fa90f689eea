// The console's session, the same for a one-arm and a two-arm teleoperation rig (console_run.cpp,
// two_arm_console_run.cpp): the page's operator, the recorder and the space mouse, the server,
// and the 1 kHz loop on the wall clock — the page's inputs, the hand's intent, the rig's tick, the
// frame — until a signal or the duration; then the summary.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include <fictel/console/console_operator.h>
#include <fictel/console/console_run.h>
#include <fictel/console/rig_view.h>
#include <fictel/console/scene_json.h>
#include <fictel/console/two_arm_rig_view.h>
#include <fictel/scenarios/operator_controls.h>
#include <fictel/scenarios/realtime_loop.h>
#include <fictel/scenarios/scenario.h>

#include "console_run_parts.h"

namespace fictel::console::detail {

/// `tick(intent)` runs one 1 ms cycle of `rig` (false once a plant faulted).
template <class Rig, class Tick>
nlohmann::json runSession(const ConsoleRunOptions& o, const std::string& label, Rig& rig,
                          Tick tick) {
  ConsoleOperatorParams op_params;
  op_params.workspace_radius_m = 0.9 * rig.device().limits().workspace_radius_m;
  ConsoleOperator op(op_params);

  // Before the server: a recording path that cannot be written, or no space-mouse daemon, is a
  // usage error said before anything is served.
  std::unique_ptr<SessionRecorder> recorder = openRecorder(o, label);
  std::unique_ptr<SpaceMouse> space_mouse = openSpaceMouse(o);

  ConsoleServerOptions server_options = o.server;
  if (server_options.web_root.empty()) server_options.web_root = consoleWebRoot();
  ConsoleServer server(server_options, sceneJson(rig.replica().plant().model(),
                                                 sceneInfo(rig, label, op_params.speed_linear_m_s,
                                                           op_params.speed_angular_rad_s,
                                                           op_params.workspace_radius_m, true)));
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
        // Two arms only; refused while coordination moves both.
        if constexpr (requires { applyArmSelection(rig, in.arms); }) {
          if (!applyArmSelection(rig, in.arms)) ++selection_refused;
        }
      } else if (in.kind == InputKind::kLink) {
        if (!rig.setLinkImpairment(in.delay_s, in.value).empty()) ++link_refused;
      } else if (in.kind == InputKind::kForceTarget) {
        force_target_N = in.value;
        const auto& force = rig.master().switches().force;
        if (std::any_of(force.begin(), force.end(), [](const auto& f) { return f.enabled; })) {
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
    const sim::OperatorIntent intent = op.intent(now, kConsolePeriod_s);
    if (recorder) {
      scenarios::OperatorControls controls = scenarios::controlsOf(rig);
      controls.bits |= presses;
      recorder->record(now, intent, controls);
    }
    faulted |= !tick(intent);
    if (loop.cycles() % static_cast<std::uint64_t>(publish_every) == 0) {
      fillFrame(rig, op.intendedPose().p, loop, force_target_N, inputs, frame);
      frame.link_refused = link_refused;
      frame.two_arm.selection_refused = selection_refused;
      server.publish(frame);
    }
    loop.endCycle();
  }

  if (recorder) recorder->finish(rig.time());
  // Ctrl-C is how a console session normally ends: it completes either way.
  nlohmann::json summary = consoleSummary(label, rig.time(), faulted, inputs, server, loop);
  writeDevices(space_mouse.get(), recorder.get(), summary);
  if constexpr (requires { applyArmSelection(rig, std::uint8_t{1}); }) {
    summary["selection_refused"] = selection_refused;
  }
  return summary;
}

}  // namespace fictel::console::detail
