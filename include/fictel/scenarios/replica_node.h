// The patient's side of a teleoperation, whole: the link's watchdog gate, the channel's command
// stages (two-port TDPA, wave variables), the FC, one arm's MA → IC and its plant, and the
// replica's end of the link. The same node runs in the in-process rig (teleop_rig.h) and as
// `fictel replica` (over DDS).
#pragma once

#include <cstdint>

#include <fictel/config/config.h>
#include <fictel/link/channel.h>
#include <fictel/replica/command_gate.h>
#include <fictel/replica/force_control.h>
#include <fictel/replica/tracking_margin.h>
#include <fictel/replica/two_port_tdpa.h>
#include <fictel/replica/wave_command.h>
#include <fictel/scenarios/link_config.h>
#include <fictel/scenarios/link_ends.h>
#include <fictel/scenarios/replica_rig.h>

namespace fictel::scenarios {

class ReplicaNode {
 public:
  /// Builds the replica from the scenario config (plant, interaction, motion_adaptation, FC).
  /// The transports must outlive the node. Throws config::ConfigError naming the bad field.
  ReplicaNode(const config::Config& c, const LinkConfig& l, link::ByteChannel& command_in,
              link::ByteChannel& feedback_out);
  ReplicaNode(const ReplicaNode&) = delete;
  ReplicaNode& operator=(const ReplicaNode&) = delete;

  /// One 1 ms cycle at now_s [s, this node's clock]: the latest command → watchdog gate → the
  /// channel's stages → FC → MA/IC → plant → feedback out. Returns false once the plant faulted.
  bool tick(double now_s);

  ReplicaRig& replica() { return replica_; }
  const ReplicaRig& replica() const { return replica_; }
  const replica::GateOutput& gate() const { return gate_out_; }
  std::uint64_t gateHolds() const { return gate_.holdCount(); }  ///< following → holding
  /// Emergency stops latched (the master's, or the replica's own on a plant fault).
  std::uint64_t stops() const { return gate_.stopCount(); }
  bool stopLatched() const { return gate_.stopLatched(); }
  const ReplicaLinkEnd& linkEnd() const { return end_; }
  /// The state the controller saw this tick (before the plant step).
  const robot::ArmState& stateBefore() const { return before_; }
  /// The singularity margin of the measured posture (replica/tracking_margin.h), every 10 ticks.
  const replica::TrackingMargin& trackingMargin() const { return margin_; }
  /// Measured pose of the control site (from the last controller update).
  const math::Pose& pose() const { return x_measured_; }
  /// The feedback message built this tick (whether or not the wire kept it).
  const link::Feedback& lastFeedback() const { return feedback_; }
  const replica::TwoPortTdpaReplica& tdpa() const { return tdpa_; }
  const replica::WaveCommand& wave() const { return wave_; }
  /// The FC (configs/gains.yaml `force_control`): acts while commands switch it on.
  const replica::ForceControl& forceControl() const { return fc_; }

  /// Replica kinetic energy ½q̇ᵀM(q)q̇ at the state of this tick's update [J].
  double kineticEnergy() const;
  double nlpdEnergy() const;

 private:
  LinkConfig link_;
  ReplicaRig replica_;
  ReplicaLinkEnd end_;
  replica::CommandGate gate_;
  replica::GateOutput gate_out_;
  replica::TwoPortTdpaReplica tdpa_;
  replica::WaveCommand wave_;
  replica::ForceControl fc_;
  bool wave_active_ = false;
  std::uint64_t last_command_sequence_ = 0;
  link::Feedback feedback_{};
  static constexpr int kTrackingMarginEvery = 10;  ///< ticks between two singularity margins
  int margin_countdown_ = 0;
  replica::TrackingMargin margin_{};
  robot::ArmState before_;
  math::Pose x_measured_;
  bool ok_ = true;
};

}  // namespace fictel::scenarios
