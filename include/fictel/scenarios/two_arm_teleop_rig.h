// Bilateral teleoperation of two arms from one haptic device, in one process, on the simulation
// clock:
//
//   operator hand → device → MasterController (drives both arms) ──Command (1 kHz)──▶
//   LatestReceiver → a CommandGate per arm → BimanualController (TwoArmRig: MA → IC → plant)
//   ──Feedback (link.feedback_hz)──▶ master
//
// Independent, each arm follows its own commanded pose (the device moves those the console selects
// alike, selectArms(); the other keeps the target it was left). While the
// command asks for multi-arm coordination and both gates follow, the device moves the object:
// its target is the hands' midpoint when coordination started, moved by the left arm's commanded
// motion since then (translated, and turned about the object's frame). A gate that holds (stale
// link, operator disengaged) freezes the object's target: the hands keep the object where it is,
// they never let go on their own. Independent, each arm has its FC (replica/force_control.h,
// switched per arm by the command: the operator's pedal or console) before its MA, as in the
// one-arm rig. h_e is each arm's joint-torque estimate, or what an instrumented end-effector
// measures (TwoArmReplicaInputs::sensed_wrench): the FC tracks it and the feedback carries it with
// each arm's measured pose; the master renders the driven arms' sum, in which the squeeze cancels:
// the operator feels what the object meets (its weight, a push). One tick() is one 1 ms cycle.
#pragma once

#include <array>
#include <string>

#include <fictel/config/config.h>
#include <fictel/master/master_controller.h>
#include <fictel/replica/command_gate.h>
#include <fictel/replica/force_control.h>
#include <fictel/replica/tracking_margin.h>
#include <fictel/scenarios/simulated_link.h>
#include <fictel/scenarios/teleop_rig.h>
#include <fictel/scenarios/two_arm_rig.h>
#include <fictel/sim/haptic_device_sim.h>
#include <fictel/sim/operator_hand.h>

namespace fictel::scenarios {

/// What the replica side adds to the operator's command each tick (its own loops, the task).
struct TwoArmReplicaInputs {
  replica::GraspedObject object;      ///< what the hands hold (read when coordination starts)
  double grasp_closing = 0.0;         ///< [m] replica/squeeze_control.h
  Vec3 object_offset = Vec3::Zero();  ///< [m] added to the object's target (an admittance)
  /// Each arm's h_e from a sensor on its end-effector [N, Nm, world, at the control site]; null:
  /// the joint-torque estimate.
  const std::array<Vec6, 2>* sensed_wrench = nullptr;
};

/// The object the hands carry, as the two-arm MA is told it: `teleop.object_mass` [kg], its
/// centre where the scene's body `teleop.object_body` starts. Throws config::ConfigError naming
/// the field (a body the scene does not have).
replica::GraspedObject readCarriedObject(const config::Config& c, const TwoArmRig& rig);

class TwoArmTeleopRig {
 public:
  /// Both sides from the scenario config (TwoArmRig's sections, `link`, `master`). Throws
  /// config::ConfigError naming the bad field.
  explicit TwoArmTeleopRig(const config::Config& c);
  /// The same, with the link sized for a one-way delay up to `sized_for_delay_s` (its queues and
  /// the master's history) so that setLinkImpairment() can change it online (a console).
  TwoArmTeleopRig(const config::Config& c, double sized_for_delay_s);
  TwoArmTeleopRig(const TwoArmTeleopRig&) = delete;
  TwoArmTeleopRig& operator=(const TwoArmTeleopRig&) = delete;

  /// One 1 ms cycle of both sides; false once an arm has faulted.
  bool tick(const sim::OperatorIntent& intent, const TwoArmReplicaInputs& in);
  /// The operator's console: the master's switches (coordination, relative term, …), sent with
  /// the next command.
  bool setSwitches(const master::MasterSwitches& s) { return master_.setSwitches(s); }
  /// The console switching the device between the arms (master::MasterController::selectArms):
  /// the other arm keeps the target the handle left it, and its h_e is no longer felt.
  bool selectArms(link::ArmMask arms) { return master_.selectArms(arms); }
  /// The operator's emergency stop and its reset (a console's buttons): both arms' gates latch.
  void requestStop() { master_.requestStop(); }
  void requestStopReset() { master_.requestStopReset(); }
  /// Both directions' delay and loss online, as TeleopRig::setLinkImpairment.
  std::string setLinkImpairment(double delay_s, double loss) {
    return wire_.setImpairment(link_, delay_s, loss);
  }

  double time() const { return device_.time(); }
  TwoArmRig& replica() { return replica_; }
  const TwoArmRig& replica() const { return replica_; }
  const master::MasterController& master() const { return master_; }
  const sim::HapticDeviceSim& device() const { return device_; }
  const sim::OperatorHand& hand() const { return hand_; }
  const replica::GateOutput& gate(int h) const { return gate_out_[h]; }
  const link::SimulatedChannel& commandWire() const { return wire_.commandWire(); }
  const link::SimulatedChannel& feedbackWire() const { return wire_.feedbackWire(); }
  const LinkConfig& linkConfig() const { return link_; }
  /// The master's end of the link (the feedback's measured delay).
  const MasterLinkEnd& masterEnd() const { return wire_.masterEnd(); }
  /// Arm h's singularity margin, as its feedback last flagged it (every 10 ticks).
  const replica::TrackingMargin& trackingMargin(int h) const {
    return margin_[static_cast<std::size_t>(h)];
  }
  /// The object's target as the device sets it (before TwoArmReplicaInputs::object_offset).
  const math::Pose& deviceObjectTarget() const { return object_target_; }
  /// The command the replica's controller was given this tick.
  const replica::BimanualCommand& replicaCommand() const { return cmd_; }
  /// The arms' states the controller saw this tick (before the plant step).
  const std::array<robot::ArmState, 2>& statesBefore() const { return before_; }
  const link::Feedback& lastFeedback() const { return feedback_; }
  /// Arm h's FC (configs/gains.yaml `force_control`): acts while commands switch it on and the
  /// arms are independent.
  const replica::ForceControl& forceControl(int h) const { return fc_[h]; }

 private:
  void objectTarget(const TwoArmReplicaInputs& in);
  void forceControl(const link::Command* cmd, const TwoArmReplicaInputs& in);
  void buildFeedback(const link::Command* cmd, const TwoArmReplicaInputs& in);
  const Vec6& wrench(int h, const TwoArmReplicaInputs& in) const {
    return in.sensed_wrench != nullptr ? (*in.sensed_wrench)[h] : replica_.wrenchEstimate(h);
  }

  LinkConfig link_;
  TwoArmRig replica_;
  sim::HapticDeviceSim device_;
  sim::OperatorHand hand_;
  master::MasterController master_{device_};
  SimulatedLink wire_;
  std::array<replica::CommandGate, 2> gate_;
  std::array<replica::GateOutput, 2> gate_out_;
  std::array<replica::ForceControl, 2> fc_;
  replica::BimanualCommand cmd_;
  bool coordinate_ = false, relative_ = false;  // as the last fresh command asked
  math::Pose object_start_, left_start_;        // at coordination's start
  math::Pose object_target_;                    // the device's part of the object's target
  std::array<robot::ArmState, 2> before_;
  link::Feedback feedback_{};
  // Each arm's singularity margin (replica/tracking_margin.h), every 10 ticks as the one-arm node.
  std::array<replica::TrackingMargin, 2> margin_{};
  int margin_countdown_ = 0;
  bool ok_ = true;
};

}  // namespace fictel::scenarios
