#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <system_error>

#include <nlohmann/json.hpp>

#include <fictel/config/config.h>
#include <fictel/console/console_operator.h>
#include <fictel/console/console_run.h>
#include <fictel/console/scene_json.h>
#include <fictel/link/messages.h>
#include <fictel/scenarios/realtime_loop.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/scenario_source.h>
#include <fictel/scenarios/teleop_rig.h>

namespace fictel::console {
namespace {

namespace fs = std::filesystem;

constexpr double kPeriod_s = 1e-3;

// The console's switches onto the master's (arm 0), and the FC's push along −z of W.
void applySwitch(scenarios::TeleopRig& rig, const ConsoleInput& in, double force_target_N) {
  master::MasterSwitches s = rig.master().switches();
  auto& terms = s.interaction[0];
  switch (in.which) {
    case ConsoleSwitch::kForceControl:
      s.force[0].enabled = in.on;
      s.force[0].axes = 1u << 2;
      s.force[0].h_d_W = {0.0, 0.0, -force_target_N, 0.0, 0.0, 0.0};
      break;
    case ConsoleSwitch::kLoadCompensation:
      terms.load_compensation = in.on;
      break;
    case ConsoleSwitch::kPosturalPd:
      terms.postural_pd = in.on;
      break;
    case ConsoleSwitch::kDynamicsCompensation:
      terms.dynamics_compensation = in.on;
      break;
    case ConsoleSwitch::kHapticFeedback:
      s.haptic_feedback = in.on;
      break;
    case ConsoleSwitch::kLimitFeedback:
      s.replica_limit_feedback = in.on;
      break;
    case ConsoleSwitch::kVelocityMode:
      s.mode = in.on ? link::TeleopMode::kVelocity : link::TeleopMode::kPosition;
      break;
  }
  rig.setSwitches(s);
}

template <std::size_t N>
void copy3(const Vec3& v, std::array<double, N>& out) {
  for (int i = 0; i < 3; ++i) out[static_cast<std::size_t>(i)] = v[i];
}

void copyQuat(const Quat& q, std::array<double, 4>& out) {
  out = {q.w(), q.x(), q.y(), q.z()};
}

// What the page shows of this cycle. No allocation.
void fillFrame(const scenarios::TeleopRig& rig, const ConsoleOperator& op,
               const scenarios::RealtimeLoop& loop, double force_target_N, std::uint64_t inputs,
               ConsoleFrame& f) {
  const auto& plant = rig.replica().plant();
  f.cycle = loop.cycles();
  f.time_s = rig.time();
  copyBodyPoses(plant.model(), plant.data(), f);
  const math::Pose& tcp = rig.replicaPose();
  copy3(tcp.p, f.tcp_p);
  copyQuat(tcp.q, f.tcp_q);
  const replica::GateOutput& gate = rig.gate();
  copy3(gate.x_d.p, f.target_p);
  copyQuat(gate.x_d.q, f.target_q);
  f.commanded_p = rig.master().command().arms[0].p_W_ee_d;
  const Vec6& h = rig.replica().wrench();
  for (int i = 0; i < 6; ++i) f.wrench[static_cast<std::size_t>(i)] = h[i];
  copy3(Vec3(rig.device().renderedWrench().head<3>()), f.felt_force);
  copy3(rig.device().pose().p, f.handle_p);
  copy3(op.intendedPose().p, f.intent_p);
  const auto& nlpd = rig.replica().controller().ic().params().nlpd.linear;
  f.fic_saturation_m = nlpd.saturation;
  f.fic_max_force_N = nlpd.max_force;
  f.tracking_error_m = (gate.x_d.p - tcp.p).norm();
  const auto& fb_in = rig.masterNode().linkEnd().feedbackIn();
  if (fb_in.hasMessage()) {
    f.one_way_delay_s = fb_in.monitor().lastLatency();
    f.round_trip_s = fb_in.monitor().lastArrivalTime() - fb_in.latest().last_command_send_time_s;
  }
  f.k_h = rig.master().command().k_h;
  f.grasp = rig.device().grasp();
  f.force_target_N = force_target_N;
  f.operator_state = static_cast<std::uint8_t>(rig.master().state());
  f.hold_reason = static_cast<std::uint8_t>(gate.reason);
  f.holding = gate.state != replica::GateState::kFollowing;
  const link::Feedback& fb = rig.lastFeedback();
  f.replica_status = fb.status;
  f.arm_status = fb.arms[0].status;
  f.plant_fault = (fb.arms[0].status & link::kArmPlantFault) != 0;
  f.fc_active = (fb.arms[0].status & link::kArmForceControlActive) != 0;
  f.load_compensation = gate.switches.load_compensation;
  f.postural_pd = gate.switches.postural;
  f.dynamics_compensation = gate.switches.dynamics_compensation;
  const master::MasterSwitches& s = rig.master().switches();
  f.haptic_feedback = s.haptic_feedback;
  f.limit_feedback = s.replica_limit_feedback;
  f.velocity_mode = s.mode == link::TeleopMode::kVelocity;
  f.fc_enabled = s.force[0].enabled;
  f.deadline_misses = loop.deadlineMisses();
  f.cycle_work_max_us = loop.maxWork() * 1e6;
  f.inputs = inputs;
}

std::string sceneInfo(const scenarios::TeleopRig& rig, const std::string& scenario,
                      const ConsoleOperatorParams& op) {
  const auto& nlpd = rig.replica().controller().ic().params().nlpd.linear;
  const double scale = rig.master().params().mapping.translation_scale;
  return nlohmann::json{{"scenario", scenario},
                        {"period_s", kPeriod_s},
                        {"drive_speed_m_s", op.speed_linear_m_s},
                        {"drive_rate_rad_s", op.speed_angular_rad_s},
                        {"workspace_radius_m", op.workspace_radius_m},
                        {"translation_scale", scale},
                        {"fic_saturation_m", nlpd.saturation},
                        {"fic_max_force_N", nlpd.max_force},
                        {"delay_s", rig.linkConfig().delay_s},
                        {"loss", rig.linkConfig().loss},
                        {"feedback_hz", rig.linkConfig().feedback_hz},
                        {"switches", kSwitchNames},
                        {"force_target_max_N", kMaxForceTarget_N}}
      .dump();
}

}  // namespace

std::vector<std::string> consoleScenarios() {
  return {"free-space", "contact", "contact-hold"};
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
                              "' is not a one-arm teleoperation; the console runs free-space, "
                              "contact, contact-hold or a file over one");
  }
  const config::Config c = scenarios::loadScenarioConfig(o.scenario, o.overrides, o.config_files);
  scenarios::TeleopRig rig(c);

  ConsoleOperatorParams op_params;
  op_params.workspace_radius_m = 0.9 * rig.device().limits().workspace_radius_m;
  ConsoleOperator op(op_params);

  ConsoleServerOptions server_options = o.server;
  if (server_options.web_root.empty()) server_options.web_root = consoleWebRoot();
  ConsoleServer server(server_options, sceneJson(rig.replica().plant().model(),
                                                 sceneInfo(rig, source.label, op_params)));
  if (o.on_listening) o.on_listening(server.url());

  scenarios::RealtimeLoop loop(net::NodeClock{}, kPeriod_s);
  ConsoleFrame frame;
  double force_target_N = 10.0;
  std::uint64_t inputs = 0;
  bool faulted = false;
  const int publish_every =
      std::max(1, static_cast<int>(1.0 / (server_options.frame_hz * kPeriod_s) / 2.0));
  scenarios::clearStopRequest();
  while (!scenarios::stopRequested() && (o.duration_s <= 0.0 || rig.time() < o.duration_s)) {
    (void)loop.waitNext();
    const double now = rig.time();
    ConsoleInput in;
    while (server.pollInput(in)) {
      ++inputs;
      if (in.kind == InputKind::kButton && in.on && in.button == ConsoleButton::kStop) {
        rig.requestStop();
      } else if (in.kind == InputKind::kButton && in.on && in.button == ConsoleButton::kReset) {
        rig.requestStopReset();
      } else if (in.kind == InputKind::kSwitch) {
        applySwitch(rig, in, force_target_N);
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
    faulted |= !rig.tick(op.intent(now, kPeriod_s));
    // Twice the page's frame rate, so each frame it sends is at most half a frame old.
    if (loop.cycles() % static_cast<std::uint64_t>(publish_every) == 0) {
      fillFrame(rig, op, loop, force_target_N, inputs, frame);
      server.publish(frame);
    }
    loop.endCycle();
  }

  const ConsoleServerCounters& k = server.counters();
  // Ctrl-C is how a console session normally ends: it completes either way.
  nlohmann::json summary = {{"completed", true},
                            {"ended_by", scenarios::stopRequested() ? "signal" : "duration"},
                            {"scenario", source.label},
                            {"sim_seconds", rig.time()},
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

}  // namespace fictel::console
