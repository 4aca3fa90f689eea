// The replica's watchdog on the command stream: decides every tick whether an arm follows the
// operator's latest command or holds a safe pose. It holds when the stream is stale (no fresh
// command for the timeout), when the operator is not engaged (disabled, aligning, clutched), when
// the arm is not addressed, or when a command is not finite. It holds the pose the arm *had* when
// following stopped (a soft hold through the same compliant controller), and when following
// resumes it blends from that pose to the commanded one, so the target never jumps.
#pragma once

#include <cstdint>
#include <string>

#include <fictel/link/messages.h>
#include <fictel/math/se3.h>
#include <fictel/math/status.h>
#include <fictel/replica/interaction_controller.h>

namespace fictel::replica {

struct CommandGateParams {
  double resume_ramp_s = 0.5;  ///< [s] blend from the held pose to the command on resume
  std::string validate(const std::string& prefix = "command_gate") const;
};

enum class GateState : std::uint8_t { kHolding, kFollowing };

enum class HoldReason : std::uint8_t {
  kNone,          ///< following
  kNoCommand,     ///< nothing received yet
  kStale,         ///< the command stream went silent (watchdog)
  kNotEngaged,    ///< operator disabled / aligning / clutched
  kNotAddressed,  ///< the command does not target this arm
  kBadCommand,    ///< non-finite fields
  /// An emergency stop is latched (a Stopped command, or latchStop() on a fault): every command
  /// is held until a fresh Disabled one after a Stopped one — the operator saw the stop and reset
  /// it — clears it.
  kStopped,
};

struct GateOutput {
  math::Pose x_d;               ///< target for MA/IC, world
  Vec6 twist_d = Vec6::Zero();  ///< feed-forward twist, world
  InteractionSwitches switches;
  GateState state = GateState::kHolding;
  HoldReason reason = HoldReason::kNoCommand;
  double blend = 0.0;  ///< 0 = held pose, 1 = command (ramping after a resume)
};

class CommandGate {
 public:
  /// Validates every field (naming the bad one), then applies them.
  Status configure(const CommandGateParams& params, int arm_index, double dt);
  /// Starts holding `x_measured` with the given switches. Refuses, changing nothing, a
  /// non-finite pose or a quaternion that is not unit (math::kUnitQuaternionTolerance).
  Status reset(const math::Pose& x_measured, const InteractionSwitches& switches);
  /// cmd: the latest accepted command, or nullptr before the first; fresh: the watchdog's verdict.
  void update(const link::Command* cmd, bool fresh, const math::Pose& x_measured, GateOutput& out);

  GateState state() const { return state_; }
  std::uint64_t holdCount() const { return holds_; }  ///< transitions following → holding
  /// The replica's own stop (a fault): latched from the next update, as a Stopped command.
  void latchStop() { stop_latched_ = true; }
  bool stopLatched() const { return stop_latched_; }
  std::uint64_t stopCount() const { return stops_; }  ///< times the stop latched

 private:
  CommandGateParams params_;
  int arm_ = 0;
  double dt_ = 1e-3;
  GateState state_ = GateState::kHolding;
  math::Pose hold_;
  InteractionSwitches switches_;
  double blend_ = 0.0;
  std::uint64_t holds_ = 0;
  bool stop_latched_ = false;
  bool stop_acknowledged_ = false;  // a Stopped command came since it latched
  bool stop_counted_ = false;
  std::uint64_t stops_ = 0;
};

}  // namespace fictel::replica
