// The operator's side of a teleoperation, whole: the simulated haptic device, the operator's hand
// on it, the master controller (T_M, C_M, K_H) and its end of the link. The same node runs in
// the in-process rig (teleop_rig.h, over the simulated wire) and as `fictel master` (over DDS).
#pragma once

#include <fictel/config/config.h>
#include <fictel/fic/fic_profile.h>
#include <fictel/link/channel.h>
#include <fictel/master/master_controller.h>
#include <fictel/scenarios/link_config.h>
#include <fictel/scenarios/link_ends.h>
#include <fictel/sim/haptic_device_sim.h>
#include <fictel/sim/operator_hand.h>

namespace fictel::scenarios {

/// The master's parameters (section `master`, the IC switches of the gains, a history long
/// enough for the link's round trip), its handle aligned with `start`'s orientation and its
/// C_M mirroring the replica's spring `replica_nlpd`.
master::MasterParams masterParams(const config::Config& c, const LinkConfig& l,
                                  const math::Pose& start, const fic::FicProfile& replica_nlpd);

class MasterNode {
 public:
  /// The transports must outlive the node. Throws config::ConfigError naming the bad field.
  MasterNode(const LinkConfig& l, link::ByteChannel& command_out, link::ByteChannel& feedback_in);
  MasterNode(const MasterNode&) = delete;
  MasterNode& operator=(const MasterNode&) = delete;

  /// Configures the master for a replica at `replica_pose` whose spring is `replica_nlpd`:
  /// its handle aligned with that orientation, its targets starting there. Before the first
  /// tick. Throws config::ConfigError naming the bad field.
  void start(const config::Config& c, const math::Pose& replica_pose,
             const fic::FicProfile& replica_nlpd);

  /// One 1 ms cycle at now_s [s, this node's clock]: the latest feedback → master → command out,
  /// then the operator's hand acts on the device.
  void tick(const sim::OperatorIntent& intent, double now_s);

  /// The latest feedback at now_s (nullptr: none yet), before start(): what the replica says of
  /// itself (its measured pose) is where the master starts.
  const link::Feedback* pollFeedback(double now_s) {
    double age = 0.0;
    return end_.receive(now_s, age);
  }

  /// Ends teleoperation (the operator state drops to Disabled: the replica holds); the next
  /// commands say so.
  void endSession() { master_.requestDisable(); }
  /// The emergency stop (latched: the replica holds) and its reset (→ Disabled: engage again).
  void requestStop() { master_.requestStop(); }
  void requestStopReset() { master_.requestStopReset(); }

  /// The operator switches arm 0's FC (a pedal on the master side): sent with the next command.
  bool setForceControl(const link::ForceControlCommand& fc);
  /// Every online switch at once (mode, K_H path, C_M's limit term, FC and IC terms per arm), sent
  /// with the next command. False (nothing changed) when invalid.
  bool setSwitches(const master::MasterSwitches& s) { return master_.setSwitches(s); }

  const master::MasterController& master() const { return master_; }
  const sim::HapticDeviceSim& device() const { return device_; }
  const sim::OperatorHand& hand() const { return hand_; }
  const MasterLinkEnd& linkEnd() const { return end_; }
  const LinkConfig& linkConfig() const { return link_; }
  /// Handle kinetic energy ½m|v|² [J].
  double deviceKineticEnergy() const;

 private:
  LinkConfig link_;
  sim::HapticDeviceSim device_;
  sim::OperatorHand hand_;
  master::MasterController master_{device_};
  MasterLinkEnd end_;
};

}  // namespace fictel::scenarios
