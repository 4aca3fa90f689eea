// `fictel run SCENARIO --console`: any run paced to the wall clock and shown live in the console
// page. In a scripted teleoperation (one arm: free-space, contact, contact-hold, rehab,
// ultrasound; two arms: bimanual-teleop, chip, scalpel) the script drives the operator; the page
// watches, and may stop the run's replica (STOP, Reset) or change the master's switches — not
// those the script owns (the FC; with two arms also coordination, the relative term and which arm
// the handle moves). A run without an operator (reach, bimanual-lift) is watched: STOP there ends
// the run, as Ctrl-C does. Install it as ScenarioContext::live.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include <fictel/console/console_server.h>
#include <fictel/scenarios/realtime_loop.h>
#include <fictel/scenarios/replica_rig.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/teleop_rig.h>
#include <fictel/scenarios/two_arm_rig.h>
#include <fictel/scenarios/two_arm_teleop_rig.h>

namespace fictel::console {

/// The scenarios a live console can watch.
std::vector<std::string> liveScenarios();

class LiveConsole final : public scenarios::LiveView {
 public:
  /// The server starts at the first tick (it needs the rig's scene). `on_listening` gets its URL.
  LiveConsole(ConsoleServerOptions options, std::string scenario,
              void (*on_listening)(const std::string& url));
  ~LiveConsole();
  LiveConsole(const LiveConsole&) = delete;
  LiveConsole& operator=(const LiveConsole&) = delete;

  /// After each cycle of the run: waits for the cycle's wall-clock slot, applies the page's inputs,
  /// publishes a frame. Never throws: a server that cannot start is reported by error() and the
  /// run goes on unpaced.
  void tick(scenarios::TeleopRig& rig) noexcept override;
  void tick(scenarios::TwoArmTeleopRig& rig) noexcept override;
  void tick(const scenarios::ReplicaRig& rig, const replica::ArmCommand& command) noexcept override;
  void tick(const scenarios::TwoArmRig& rig,
            const replica::BimanualCommand& command) noexcept override;

  const std::string& error() const { return error_; }
  /// {"url", "cycles", "deadline_misses", "inputs_applied", "server": {...}}.
  void writeTo(nlohmann::json& s) const;

 private:
  template <class Rig>
  void tickAny(Rig& rig) noexcept;
  template <class Rig, class Command>
  void tickWatched(const Rig& rig, const Command& command) noexcept;
  // The server, at the first tick (it needs the rig's scene); false when it cannot start.
  bool start(const mjModel& model, const std::string& info) noexcept;

  ConsoleServerOptions options_;
  std::string scenario_;
  void (*on_listening_)(const std::string& url);
  std::unique_ptr<ConsoleServer> server_;
  std::optional<scenarios::RealtimeLoop> loop_;
  std::string error_;
  std::uint64_t inputs_ = 0;
  int publish_every_ = 16;
  ConsoleFrame frame_;
};

}  // namespace fictel::console
