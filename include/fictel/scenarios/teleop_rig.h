// Closed-loop bilateral teleoperation in one process, all on the simulation clock (device time):
//
//   operator hand → haptic device → MasterController ──Command (1 kHz)──▶ LatestReceiver →
//   CommandGate → ReplicaRig (MA → IC → MuJoCo plant) ──Feedback (feedback_hz)──▶ master
//
// The two nodes (master_node.h, replica_node.h) joined by two SimulatedChannels with the same
// one-way delay, jitter and loss (section `link:` of the scenario). One tick() is one 1 ms cycle
// of both sides.
#pragma once

#include <cstdint>

#include <fictel/config/config.h>
#include <fictel/scenarios/master_node.h>
#include <fictel/scenarios/replica_node.h>
#include <fictel/scenarios/simulated_link.h>

namespace fictel::scenarios {

class TeleopRig {
 public:
  /// Builds both sides from the scenario config (plant, interaction, motion_adaptation, link).
  /// Throws config::ConfigError naming the bad field.
  explicit TeleopRig(const config::Config& c);
  /// The same, with the link sized for a one-way delay up to `sized_for_delay_s` (its queues and
  /// the master's history) so that setLinkImpairment() can change it online.
  TeleopRig(const config::Config& c, double sized_for_delay_s);
  TeleopRig(const TeleopRig&) = delete;
  TeleopRig& operator=(const TeleopRig&) = delete;

  /// One 1 ms cycle: master (latest feedback) → command out → hand and device → replica (latest
  /// command, gate, MA/IC, plant) → feedback out. Returns false once the plant has faulted.
  bool tick(const sim::OperatorIntent& intent);

  double time() const { return master_.device().time(); }
  const master::MasterController& master() const { return master_.master(); }
  const sim::HapticDeviceSim& device() const { return master_.device(); }
  const sim::OperatorHand& hand() const { return master_.hand(); }
  ReplicaRig& replica() { return replica_.replica(); }
  const ReplicaRig& replica() const { return replica_.replica(); }
  const MasterNode& masterNode() const { return master_; }
  const ReplicaNode& replicaNode() const { return replica_; }
  const replica::GateOutput& gate() const { return replica_.gate(); }
  std::uint64_t gateHolds() const { return replica_.gateHolds(); }  ///< following → holding
  const link::SimulatedChannel& commandWire() const { return wires_.command; }
  const link::SimulatedChannel& feedbackWire() const { return wires_.feedback; }
  const LinkConfig& linkConfig() const { return link_; }
  /// The state the replica's controller saw this tick (before the plant step).
  const robot::ArmState& replicaStateBefore() const { return replica_.stateBefore(); }
  /// Measured pose of the control site (from the last controller update).
  const math::Pose& replicaPose() const { return replica_.pose(); }
  /// The feedback message built this tick (whether or not the wire kept it).
  const link::Feedback& lastFeedback() const { return replica_.lastFeedback(); }
  /// The replica side of the two-port TDPA (active while commands ask for it).
  const replica::TwoPortTdpaReplica& replicaTdpa() const { return replica_.tdpa(); }
  /// The replica side of the wave variables (active while commands ask for them).
  const replica::WaveCommand& replicaWave() const { return replica_.wave(); }
  /// The replica's FC (configs/gains.yaml `force_control`): acts while commands switch it on.
  const replica::ForceControl& forceControl() const { return replica_.forceControl(); }
  /// The operator switches arm 0's FC (a pedal on the master side): sent with the next command.
  bool setForceControl(const link::ForceControlCommand& fc) { return master_.setForceControl(fc); }
  /// Changes both directions' one-way delay [s] and loss probability online (the jitter stays as
  /// configured, capped at the delay), without allocating. Empty when done, else why not (a delay
  /// beyond what the link was sized for, a loss outside [0, 1]); nothing changed then.
  std::string setLinkImpairment(double delay_s, double loss);
  /// The operator's online switches (a console's): sent with the next command.
  bool setSwitches(const master::MasterSwitches& s) { return master_.setSwitches(s); }
  /// The operator's emergency stop and its reset (a console's buttons).
  void requestStop() { master_.requestStop(); }
  void requestStopReset() { master_.requestStopReset(); }

  /// Total mechanical energy of the loop [J]: replica kinetic ½q̇ᵀM(q)q̇ + NLPD stored energy +
  /// device handle kinetic energy ½m|v|².
  double replicaKineticEnergy() const { return replica_.kineticEnergy(); }
  double nlpdEnergy() const { return replica_.nlpdEnergy(); }
  double deviceKineticEnergy() const { return master_.deviceKineticEnergy(); }

 private:
  LinkConfig link_;
  SimulatedWires wires_;
  ReplicaNode replica_;
  MasterNode master_;
};

}  // namespace fictel::scenarios
