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
#include <fictel/link/channel.h>
#include <fictel/link/latest_receiver.h>
#include <fictel/link/simulated_channel.h>
#include <fictel/master/master_controller.h>
#include <fictel/replica/command_gate.h>
#include <fictel/replica/force_control.h>
#include <fictel/replica/two_port_tdpa.h>
#include <fictel/replica/wave_command.h>
#include <fictel/scenarios/replica_rig.h>
#include <fictel/sim/haptic_device_sim.h>
#include <fictel/sim/operator_hand.h>

namespace fictel::scenarios {

/// Section `link:` of a teleoperation scenario.
struct LinkConfig {
  double delay_s = 0.0;       ///< one-way delay, each direction [s] ≥ 0
  double jitter_s = 0.0;      ///< uniform jitter bound [s] ≥ 0 (capped at delay_s: causality)
  double loss = 0.0;          ///< loss probability per datagram, each direction, [0, 1]
  double feedback_hz = 10.0;  ///< replica → master rate [Hz], (0, 1000]
  std::uint64_t seed = 1;     ///< seeds both channels (feedback gets seed + 1)
  double command_timeout_s = 0.1;  ///< replica watchdog silence timeout [s] > jitter
};

/// Section `link` (math/param_table.h).
template <class P, class V>
requires params::Describes<P, LinkConfig>
void describeParams(P& p, V& v) {
  using params::kNonNegative;
  v(p.delay_s, {"delay_s", "s", kNonNegative, "one-way delay, each direction"});
  v(p.jitter_s, {"jitter_s", "s", kNonNegative, "uniform jitter bound (capped at the delay)"});
  v(p.loss, {"loss", "", params::kUnitInterval, "loss probability per datagram, each way"});
  v(p.feedback_hz, {"feedback_hz", "Hz", {1e-3, 1000.0, false, false}, "replica → master rate"});
  v(p.seed, {"seed", "", kNonNegative, "seeds both channels (feedback: seed + 1)"});
  v(p.command_timeout_s, {"command_timeout_s", "s", params::kPositive,
                          "the replica's watchdog: > 2·jitter + 10 ms", params::kOptional});
}

/// Reads and validates section `link`; throws config::ConfigError naming the bad field.
LinkConfig readLinkConfig(const config::Config& c);

/// One direction of the simulated link: the section's delay, jitter (capped at the delay) and
/// loss, at `rate_hz` (≥ 1 kHz: unlimited), polled every 1 ms.
link::SimulatedChannelParams wireParams(const LinkConfig& l, double rate_hz, std::uint64_t seed);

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
  const link::SimulatedChannel& commandWire() const { return command_wire_; }
  const link::SimulatedChannel& feedbackWire() const { return feedback_wire_; }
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
  link::SimulatedChannel command_wire_, feedback_wire_;
  link::Channel<link::Command> command_tx_{command_wire_}, command_rx_{command_wire_};
  link::Channel<link::Feedback> feedback_tx_{feedback_wire_}, feedback_rx_{feedback_wire_};
  link::LatestReceiver<link::Command> replica_in_;
  link::LatestReceiver<link::Feedback> master_in_;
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
