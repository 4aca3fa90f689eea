// The whole master side of Fig. 1, one 1 kHz tick:
//
//   read device → operator state machine → T_M (teleop_mapping.h) → C_M (virtual_feedback.h)
//   → write the device wrench → link::Command
//
// It consumes the latest link::Feedback (replica → master, e.g. 10 Hz) with its age and produces
// the link::Command to publish (master → replica) every tick. Publish it with the device time of
// the tick (diagnostics().device.time_s): the replica echoes that send time in its feedback, and
// the master uses the echo to compare the replica's measured pose with the target it was tracking
// at the time (DesiredPoseHistory) for the "replica at its limits" feedback.
//
// Faults never throw and never produce a non-finite output:
// - device read failure or non-finite device state: the wrench written is zero, x_d holds, the
//   fault is counted and (disable_on_device_fault) the operator state drops to Disabled;
// - feedback with non-finite or invalid values: counted once per message and ignored; the last
//   good message keeps ageing, so its contribution fades out smoothly.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include <fictel/link/messages.h>
#include <fictel/master/desired_pose_history.h>
#include <fictel/master/haptic_device.h>
#include <fictel/master/operator_state_machine.h>
#include <fictel/master/teleop_mapping.h>
#include <fictel/master/virtual_feedback.h>
#include <fictel/math/status.h>

namespace fictel::master {

/// What scenarios (or the operator's console) toggle online; carried by every command.
struct MasterSwitches {
  link::TeleopMode mode = link::TeleopMode::kPosition;
  bool haptic_feedback = true;          ///< K_H path: off → K_H = 0 (command.k_h = 0)
  bool replica_limit_feedback = true;   ///< C_M's residual-range-of-motion term
  bool relative_cartesian = false;      ///< → Command::relative_cartesian
  bool multi_arm_coordination = false;  ///< → Command::multi_arm_coordination
  std::array<link::ForceControlCommand, link::kMaxArms> force{};  ///< FC of each arm
  /// IC terms of each arm (on by default, as in configs/gains.yaml).
  std::array<link::InteractionTerms, link::kMaxArms> interaction{
      link::InteractionTerms{true, true, true}, link::InteractionTerms{true, true, true}};

  /// Empty when valid (enum values, force axes), else a message naming the field.
  std::string validate(std::string_view prefix = "switches") const;
};

struct MasterParams {
  double dt = 1e-3;                  ///< [s] > 0; overrides mapping.dt and feedback.dt
  link::ArmMask driven_arms = 0x01;  ///< arms this device drives (non-zero, < kMaxArms bits)
  TeleopMappingParams mapping;
  VirtualFeedbackParams feedback;
  OperatorStateMachineParams operator_states;
  MasterSwitches initial_switches;
  bool disable_on_device_fault = true;
  /// [s] > 0: how far back the sent targets are kept; must cover the longest round trip.
  double history_s = 2.0;
  /// link::ArmStatus bits meaning "the replica is at its limits" (h_limit is rendered only then);
  /// 0 = always (the deadzone alone decides).
  std::uint32_t limit_status_mask =
      link::kArmMaInfeasible | link::kArmJointLimitNear | link::kArmSingularityNear;

  /// Empty when valid for a device with these limits, else a message naming the field.
  std::string validate(const HapticDeviceLimits& limits, std::string_view prefix = "master") const;
};

/// Section `master` (math/param_table.h): the mapping and C_M; the period, the history and
/// the switches are the rig's.
template <class P, class V>
requires params::Describes<P, MasterParams>
void describeParams(P& p, V& v) {
  params::describeSection(v, "mapping", p.mapping);
  params::describeSection(v, "feedback", p.feedback);
  params::describeSection(v, "operator", p.operator_states);
}

enum class MasterStatus : std::uint8_t {
  kOk,
  kDeviceFault,    ///< device read failed or non-finite: zero wrench, x_d held
  kNotConfigured,  ///< configure() has not succeeded: nothing written, command default
};

struct MasterCounters {
  std::uint64_t ticks = 0;
  std::uint64_t device_faults = 0;
  std::uint64_t feedback_messages = 0;   ///< distinct valid feedback messages taken in
  std::uint64_t feedback_faults = 0;     ///< distinct invalid feedback messages (ignored)
  std::uint64_t lag_lookups_missed = 0;  ///< echoed send time older than the history
};

struct MasterDiagnostics {
  HapticDeviceState device;          ///< last valid device sample
  VirtualFeedbackOutput feedback;    ///< C_M's terms and gains of the last tick
  double alignment_error_rad = 0.0;  ///< primary arm
  bool has_feedback = false;         ///< a valid feedback message is held
  double feedback_age_s = 0.0;       ///< its age [s]
  bool replica_at_limit = false;
  Vec3 lag_p_W = Vec3::Zero();     ///< x_d(echo) − x_measured of the most lagging arm [m]
  Vec3 lag_r_W = Vec3::Zero();     ///< [rad]
  bool anchor_valid = false;       ///< the latest feedback's command was found in the history
  Vec3 anchor_p_W = Vec3::Zero();  ///< its position for the primary arm [m]
  MasterStatus status = MasterStatus::kNotConfigured;
};

class MasterController {
 public:
  /// `device` must outlive the controller.
  explicit MasterController(HapticDevice& device) : device_(&device) {}

  /// Validates (naming the bad field), allocates the history and resets with x_d = identity.
  Status configure(const MasterParams& params);
  /// Seeds x_d of every arm (e.g. the replica's start pose; non-driven entries are only echoed in
  /// the command), state Disabled, switches = params.initial_switches. Refuses, changing
  /// nothing, a non-finite pose or a zero quaternion.
  Status reset(const std::array<math::Pose, link::kMaxArms>& x_d_W);
  /// Same x_d for every arm.
  Status reset(const math::Pose& x_d_W);
  /// Re-seeds x_d while Disabled (e.g. from the replica's measured pose in the first feedback).
  /// Refuses, changing nothing, in any other state or for a non-finite or zero-quaternion pose.
  Status reseed(const std::array<math::Pose, link::kMaxArms>& x_d_W);

  /// One 1 kHz tick. `feedback` is the latest feedback received (nullptr: none yet) and
  /// feedback_age_s its age [s] (now − arrival, receiver clock). No allocation, never throws.
  MasterStatus update(const link::Feedback* feedback, double feedback_age_s);
  MasterStatus update() { return update(nullptr, 0.0); }

  /// Online switches (mode, K_H on/off, FC, IC terms, …), applied from the next update.
  /// Returns false (nothing changed) for invalid values.
  bool setSwitches(const MasterSwitches& switches);
  const MasterSwitches& switches() const { return switches_; }
  /// The operator's console switching the device between arms: from the next update the handle
  /// moves `arms` (a non-empty subset of params().driven_arms) and renders their h_e; the other
  /// driven arms keep their targets where the handle left them, still commanded (an arm pressing
  /// on something keeps pressing). C_M restarts on the switch (its contact model was the other
  /// arm's). False, changing nothing, for any other mask.
  bool selectArms(link::ArmMask arms);
  /// The arms the handle moves (params().driven_arms until selectArms()).
  link::ArmMask selectedArms() const { return selected_; }
  /// The arms the handle will move from the next update (a selectArms() not yet applied, else
  /// selectedArms()).
  link::ArmMask requestedArms() const { return pending_select_ != 0 ? pending_select_ : selected_; }
  /// Stops teleoperation at the next update.
  void requestDisable() { states_.requestDisable(); }
  /// The emergency stop (a console's, an application's): latched from the next update; the
  /// replica holds until requestStopReset() and a new engagement. A replica that reports its own
  /// stop (kReplicaStopLatched appearing in the feedback) latches it here too.
  void requestStop() { states_.requestStop(); }
  void requestStopReset() { states_.requestStopReset(); }

  /// The command of the last tick (header unstamped: Channel::publish stamps it).
  const link::Command& command() const { return command_; }
  OperatorState state() const { return states_.state(); }
  const OperatorStateMachine& stateMachine() const { return states_; }
  const TeleopMapping& mapping() const { return mapping_; }
  const VirtualFeedback& virtualFeedback() const { return cm_; }
  const MasterDiagnostics& diagnostics() const { return diag_; }
  const MasterCounters& counters() const { return counters_; }
  const MasterParams& params() const { return params_; }
  /// Wrench written to the device at the last tick [N; N·m] in D.
  const Vec6& wrench() const { return written_.wrench_D; }

 private:
  bool readDevice(HapticDeviceState& s);
  void takeFeedback(const link::Feedback* feedback, double feedback_age_s, double now_s);
  void computeLag();
  void fillCommand();

  HapticDevice* device_;
  MasterParams params_{};
  bool configured_ = false;
  int primary_arm_ = 0;               // the lowest selected arm
  link::ArmMask selected_ = 0x01;     // the arms the handle moves (⊆ driven_arms)
  link::ArmMask pending_select_ = 0;  // asked by selectArms(), applied at the next update
  TeleopMapping mapping_;
  VirtualFeedback cm_;
  OperatorStateMachine states_;
  bool replica_stop_seen_ = false;  // kReplicaStopLatched in the latest feedback
  DesiredPoseHistory history_;
  MasterSwitches switches_{};
  link::Command command_{};
  HapticDeviceCommand written_{};

  // Latest valid feedback, kept by copy so that it can age and fade after the sender goes quiet.
  link::Feedback held_feedback_{};
  bool has_feedback_ = false;
  bool fresh_feedback_ = false;      // a new message was taken this tick
  double feedback_arrival_s_ = 0.0;  // on the device clock
  std::uint64_t last_bad_sequence_ = 0;
  double last_bad_send_time_s_ = -1.0;

  MasterDiagnostics diag_{};
  MasterCounters counters_{};
};

}  // namespace fictel::master
