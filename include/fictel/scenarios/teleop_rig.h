// Closed-loop bilateral teleoperation in one process, all on the simulation clock (device time):
//
//   operator hand → haptic device → MasterController ──Command (1 kHz)──▶ LatestReceiver →
//   CommandGate → ReplicaRig (MA → IC → MuJoCo plant) ──Feedback (feedback_hz)──▶ master
//
// Both directions go through a SimulatedChannel with the same one-way delay, jitter and loss
// (section `link:` of the scenario). One tick() is one 1 ms cycle of both sides.
#pragma once

#include <cstdint>

#include <fictel/config/config.h>
#include <fictel/master/master_controller.h>
#include <fictel/replica/command_gate.h>
#include <fictel/replica/force_control.h>
#include <fictel/replica/two_port_tdpa.h>
#include <fictel/replica/wave_command.h>
#include <fictel/scenarios/replica_rig.h>
#include <fictel/scenarios/simulated_link.h>
#include <fictel/sim/haptic_device_sim.h>
#include <fictel/sim/operator_hand.h>

namespace fictel::scenarios {

/// The master's parameters (section `master`, the IC switches of the gains, a history long
/// enough for the link's round trip), its handle aligned with `start`'s orientation and its
/// C_M mirroring the replica's spring `replica_nlpd`.
master::MasterParams masterParams(const config::Config& c, const LinkConfig& l,
                                  const math::Pose& start, const fic::FicProfile& replica_nlpd);

class TeleopRig {
 public:
  /// Builds both sides from the scenario config (plant, interaction, motion_adaptation, link).
  /// Throws config::ConfigError naming the bad field.
  explicit TeleopRig(const config::Config& c);
  TeleopRig(const TeleopRig&) = delete;
  TeleopRig& operator=(const TeleopRig&) = delete;

  /// One 1 ms cycle: master (latest feedback) → command out → hand and device → replica (latest
  /// command, gate, MA/IC, plant) → feedback out. Returns false once the plant has faulted.
  bool tick(const sim::OperatorIntent& intent);

  double time() const { return device_.time(); }
  const master::MasterController& master() const { return master_; }
  const sim::HapticDeviceSim& device() const { return device_; }
  const sim::OperatorHand& hand() const { return hand_; }
  ReplicaRig& replica() { return replica_; }
  const ReplicaRig& replica() const { return replica_; }
  const replica::GateOutput& gate() const { return gate_out_; }
  std::uint64_t gateHolds() const { return gate_.holdCount(); }  ///< following → holding
  const link::SimulatedChannel& commandWire() const { return wire_.commandWire(); }
  const link::SimulatedChannel& feedbackWire() const { return wire_.feedbackWire(); }
  const LinkConfig& linkConfig() const { return link_; }
  /// The state the replica's controller saw this tick (before the plant step).
  const robot::ArmState& replicaStateBefore() const { return before_; }
  /// Measured pose of the control site (from the last controller update).
  const math::Pose& replicaPose() const { return x_measured_; }
  /// The feedback message built this tick (whether or not the wire kept it).
  const link::Feedback& lastFeedback() const { return feedback_; }
  /// The replica side of the two-port TDPA (active while commands ask for it).
  const replica::TwoPortTdpaReplica& replicaTdpa() const { return tdpa_; }
  /// The replica side of the wave variables (active while commands ask for them).
  const replica::WaveCommand& replicaWave() const { return wave_; }
  /// The replica's FC (configs/gains.yaml `force_control`): acts while commands switch it on.
  const replica::ForceControl& forceControl() const { return fc_; }
  /// The operator switches arm 0's FC (a pedal on the master side): sent with the next command.
  bool setForceControl(const link::ForceControlCommand& fc);

  /// Total mechanical energy of the loop [J]: replica kinetic ½q̇ᵀM(q)q̇ + NLPD stored energy +
  /// device handle kinetic energy ½m|v|².
  double replicaKineticEnergy() const;
  double nlpdEnergy() const;
  double deviceKineticEnergy() const;

 private:
  LinkConfig link_;
  ReplicaRig replica_;
  sim::HapticDeviceSim device_;
  sim::OperatorHand hand_;
  master::MasterController master_{device_};
  SimulatedLink wire_;
  replica::CommandGate gate_;
  replica::GateOutput gate_out_;
  replica::TwoPortTdpaReplica tdpa_;
  replica::WaveCommand wave_;
  replica::ForceControl fc_;
  bool wave_active_ = false;
  std::uint64_t last_command_sequence_ = 0;
  link::Feedback feedback_{};
  robot::ArmState before_;
  math::Pose x_measured_;
  bool ok_ = true;
};

}  // namespace fictel::scenarios
