// The operator state machine, in the spirit of the dVRK teleoperation components:
//
//   Disabled ──gesture──▶ Aligning ──aligned──▶ Enabled ◀──clutch released── Clutched
//       ▲                   │ (skipped when           │ ──clutch pressed──▶     │
//       │                   │  no alignment needed)   │                         │
//       └── engage press / fault / request ───────────┴─────────────────────────┘
//
//   any state ──stop button / requestStop()──▶ Stopped ──requestStopReset()──▶ Disabled
//
// - gesture: the rising edge of "engage button held AND grasp ≥ grasp_closed", so a single
//   accidental press (grasp open) or a squeeze alone never engages;
// - aligned: the alignment error (handle orientation mapped to W vs the replica's desired
//   orientation, teleop_mapping.h) within alignment_tolerance_rad. When no alignment is needed
//   (rotation off, velocity mode), the gesture enables directly;
// - a new press of the engage button while Aligning, Enabled or Clutched stops teleoperation
//   (→ Disabled); a fault or requestDisable() does the same from any state;
// - the master re-indexes T_M whenever Enabled is entered (enteredEnabled()), so the replica
//   target never jumps;
// - the emergency stop latches: nothing but an explicit requestStopReset() leaves Stopped, and
//   then only to Disabled (a new gesture engages); a fault does not clear it;
// - with require_deadman, Enabled needs the deadman held: released, Enabled → Clutched (the
//   replica holds), and back to Enabled (re-indexed) once it is held again, clutch released.
// Every transition is logged (time, from, to, cause) in a fixed-size ring; update() never
// allocates and never throws.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <fictel/link/messages.h>
#include <fictel/master/haptic_device.h>
#include <fictel/math/param_table.h>
#include <fictel/math/status.h>

namespace fictel::master {

using OperatorState = link::OperatorState;

struct OperatorStateMachineParams {
  std::uint32_t engage_button = kButtonEngage;    ///< button bit(s) of the engage gesture
  std::uint32_t clutch_button = kButtonClutch;    ///< button bit(s) of the clutch
  std::uint32_t stop_button = kButtonStop;        ///< button bit(s) of the emergency stop
  std::uint32_t deadman_button = kButtonDeadman;  ///< button bit(s) of the deadman
  bool require_deadman = false;                   ///< Enabled only while the deadman is held
  double grasp_closed = 0.8;                      ///< grasp ≥ this counts as closed, in (0, 1]
  double alignment_tolerance_rad = 5.0 * 3.14159265358979323846 / 180.0;  ///< (0, π]

  std::string validate(std::string_view prefix = "operator") const;
};

/// Section `master.operator` (math/param_table.h): what a scenario may set.
template <class P, class V>
requires params::Describes<P, OperatorStateMachineParams>
void describeParams(P& p, V& v) {
  v(p.require_deadman,
    {"require_deadman", "", {}, "teleoperate only while the deadman is held", params::kOptional});
}

enum class TransitionCause : std::uint8_t {
  kGesture,          ///< engage gesture (Disabled → Aligning, or → Enabled without alignment)
  kAligned,          ///< alignment reached (Aligning → Enabled)
  kClutchPressed,    ///< Enabled → Clutched
  kClutchReleased,   ///< Clutched → Enabled
  kEngagePressed,    ///< a new engage press stopped teleoperation (→ Disabled)
  kFault,            ///< device or input fault (→ Disabled)
  kRequest,          ///< requestDisable() (→ Disabled)
  kStop,             ///< stop button or requestStop() (→ Stopped, latched)
  kStopReset,        ///< requestStopReset() (Stopped → Disabled)
  kDeadmanReleased,  ///< the deadman let go (Enabled → Clutched)
};
const char* toString(TransitionCause cause);
const char* toString(OperatorState state);

struct OperatorEvent {
  double time_s = 0.0;
  OperatorState from = OperatorState::kDisabled;
  OperatorState to = OperatorState::kDisabled;
  TransitionCause cause = TransitionCause::kGesture;
};

struct OperatorInputs {
  double time_s = 0.0;
  std::uint32_t buttons = 0;
  double grasp = 0.0;
  /// Alignment error [rad]; NaN counts as not aligned.
  double alignment_error_rad = 0.0;
  bool alignment_needed = true;  ///< false: rotation off or velocity mode
  bool fault = false;            ///< forces Disabled
};

class OperatorStateMachine {
 public:
  static constexpr std::size_t kEventCapacity = 64;

  Status configure(const OperatorStateMachineParams& params, std::string_view prefix = "operator");
  /// Disabled, no events. The engage button must be released before a gesture counts.
  void reset();
  /// One tick. Returns the new state.
  OperatorState update(const OperatorInputs& in);
  /// Stops teleoperation at the next update (e.g. an application's stop button).
  void requestDisable() { disable_requested_ = true; }
  /// Latches the emergency stop at the next update (a console, the replica's report).
  void requestStop() { stop_requested_ = true; }
  /// Clears a latched stop at the next update (→ Disabled); ignored when not Stopped.
  void requestStopReset() { stop_reset_requested_ = true; }

  OperatorState state() const { return state_; }
  /// True during the tick in which the state became Enabled (re-index the mapping then).
  bool enteredEnabled() const { return entered_enabled_; }

  /// Transitions since reset (the ring keeps the last kEventCapacity of them).
  std::uint64_t eventCount() const { return event_count_; }
  /// The k-th oldest transition still in the ring, k < min(eventCount(), kEventCapacity).
  const OperatorEvent& event(std::size_t k) const;
  /// The most recent transition (a default event when there is none).
  const OperatorEvent& lastEvent() const;
  const OperatorStateMachineParams& params() const { return params_; }

 private:
  void transition(double time_s, OperatorState to, TransitionCause cause);

  OperatorStateMachineParams params_{};
  OperatorState state_ = OperatorState::kDisabled;
  bool entered_enabled_ = false;
  bool engage_was_held_ = true;  // a button held at start is not a press
  bool gesture_was_on_ = true;
  bool disable_requested_ = false;
  bool stop_requested_ = false, stop_reset_requested_ = false;
  std::array<OperatorEvent, kEventCapacity> events_{};
  std::uint64_t event_count_ = 0;
};

}  // namespace fictel::master
