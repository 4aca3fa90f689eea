#include <algorithm>
#include <exception>

#include <nlohmann/json.hpp>

#include <fictel/console/console_run.h>
#include <fictel/console/live_console.h>
#include <fictel/console/replica_view.h>
#include <fictel/console/rig_view.h>
#include <fictel/console/scene_json.h>
#include <fictel/console/two_arm_rig_view.h>

namespace fictel::console {

std::vector<std::string> liveScenarios() {
  return {"free-space", "contact",         "contact-hold", "rehab",   "ultrasound",
          "reach",      "bimanual-teleop", "chip",         "scalpel", "bimanual-lift"};
}

LiveConsole::LiveConsole(ConsoleServerOptions options, std::string scenario,
                         void (*on_listening)(const std::string& url))
    : options_(std::move(options)), scenario_(std::move(scenario)), on_listening_(on_listening) {
  if (options_.web_root.empty()) options_.web_root = consoleWebRoot();  // throws before the run
  publish_every_ =
      std::max(1, static_cast<int>(1.0 / (options_.frame_hz * kConsolePeriod_s) / 2.0));
}

LiveConsole::~LiveConsole() = default;

namespace {

// The switches the script owns: the page may not change them.
bool scriptOwns(ConsoleSwitch which) {
  return which == ConsoleSwitch::kForceControl || which == ConsoleSwitch::kCoordination ||
         which == ConsoleSwitch::kRelativeCartesian;
}

}  // namespace

void LiveConsole::tick(scenarios::TeleopRig& rig) noexcept {
  tickAny(rig);
}

void LiveConsole::tick(scenarios::TwoArmTeleopRig& rig) noexcept {
  tickAny(rig);
}

bool LiveConsole::start(const mjModel& model, const std::string& info) noexcept {
  if (!error_.empty()) return false;
  try {
    server_ = std::make_unique<ConsoleServer>(options_, sceneJson(model, info));
    loop_.emplace(net::NodeClock{}, kConsolePeriod_s);
    if (on_listening_) on_listening_(server_->url());
    return true;
  } catch (const std::exception& e) {
    error_ = e.what();
    return false;
  }
}

template <class Rig>
void LiveConsole::tickAny(Rig& rig) noexcept {
  if (!error_.empty()) return;  // no server: the run goes on unpaced
  if (!server_) {
    // Built once, at the first tick (the info's text allocates: never in a later cycle).
    std::string info;
    try {
      info = sceneInfo(rig, scenario_, 0.0, 0.0, rig.device().limits().workspace_radius_m,
                       /*interactive=*/false);
    } catch (const std::exception& e) {
      error_ = e.what();
    }
    if (!start(rig.replica().plant().model(), info)) return;
  }
  (void)loop_->waitNext();
  ConsoleInput in;
  while (server_->pollInput(in)) {
    ++inputs_;
    // The script is the operator: the page may stop the replica and switch, not drive.
    if (in.kind == InputKind::kButton && in.on && in.button == ConsoleButton::kStop) {
      rig.requestStop();
    } else if (in.kind == InputKind::kButton && in.on && in.button == ConsoleButton::kReset) {
      rig.requestStopReset();
    } else if (in.kind == InputKind::kSwitch && !scriptOwns(in.which)) {
      (void)applySwitch(rig, in, 0.0);
    }
  }
  if (loop_->cycles() % static_cast<std::uint64_t>(publish_every_) == 0) {
    fillFrame(rig, rig.device().pose().p, *loop_, 0.0, inputs_, frame_);
    server_->publish(frame_);
  }
  loop_->endCycle();
}

template <class Rig, class Command>
void LiveConsole::tickWatched(const Rig& rig, const Command& command) noexcept {
  if (!error_.empty()) return;
  if (!server_) {
    std::string info;
    try {
      info = sceneInfo(rig, scenario_);
    } catch (const std::exception& e) {
      error_ = e.what();
    }
    if (!start(rig.plant().model(), info)) return;
  }
  (void)loop_->waitNext();
  ConsoleInput in;
  while (server_->pollInput(in)) {
    ++inputs_;
    // No operator, nothing to hold: STOP ends the run (its summary says it was interrupted).
    if (in.kind == InputKind::kButton && in.on && in.button == ConsoleButton::kStop) {
      scenarios::requestStop();
    }
  }
  if (loop_->cycles() % static_cast<std::uint64_t>(publish_every_) == 0) {
    fillFrame(rig, command, *loop_, frame_);
    frame_.inputs = inputs_;
    server_->publish(frame_);
  }
  loop_->endCycle();
}

void LiveConsole::tick(const scenarios::ReplicaRig& rig,
                       const replica::ArmCommand& command) noexcept {
  tickWatched(rig, command);
}

void LiveConsole::tick(const scenarios::TwoArmRig& rig,
                       const replica::BimanualCommand& command) noexcept {
  tickWatched(rig, command);
}

void LiveConsole::writeTo(nlohmann::json& s) const {
  if (!error_.empty()) {
    s["error"] = error_;
    return;
  }
  if (!server_) return;
  const ConsoleServerCounters& k = server_->counters();
  s["url"] = server_->url();
  s["inputs_applied"] = inputs_;
  s["server"] = {{"clients_total", k.clients_total.load()},
                 {"frames_sent", k.frames_sent.load()},
                 {"frames_skipped", k.frames_skipped.load()},
                 {"inputs_refused", k.inputs_refused.load()}};
  nlohmann::json rt;
  loop_->writeTo(rt);
  s["realtime"] = rt;
}

}  // namespace fictel::console
