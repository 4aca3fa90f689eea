// The two ends of a teleoperation link over any transport (link::ByteChannel: the simulated wire
// or DDS): the master sends commands and keeps the latest feedback with its age; the replica keeps
// the latest command with its freshness (the watchdog) and sends feedback. One code path for the
// in-process rig and for two processes.
#pragma once

#include <cstdint>

#include <fictel/link/channel.h>
#include <fictel/link/latest_receiver.h>
#include <fictel/link/messages.h>
#include <fictel/scenarios/link_config.h>

namespace fictel::scenarios {

class MasterLinkEnd {
 public:
  /// The transports must outlive the end. Throws config::ConfigError naming the `link` field.
  MasterLinkEnd(link::ByteChannel& command_out, link::ByteChannel& feedback_in,
                const LinkConfig& l);
  MasterLinkEnd(const MasterLinkEnd&) = delete;
  MasterLinkEnd& operator=(const MasterLinkEnd&) = delete;

  /// The latest feedback at time t (nullptr: none yet) and its age [s] on this side's clock.
  const link::Feedback* receive(double t, double& age);
  void send(const link::Command& c, double t) { command_tx_.publish(c, t); }
  const link::LatestReceiver<link::Feedback>& feedbackIn() const { return feedback_in_; }
  const link::Channel<link::Command>& commandOut() const { return command_tx_; }
  /// The transport's view of the replica (DDS liveliness of its feedback writer).
  bool replicaAlive() const { return feedback_rx_.peerAlive(); }
  /// Times the transport reported the replica gone (each forgot its feedback: a restarted
  /// replica numbers its messages from 0 again).
  std::uint64_t replicaLosses() const { return losses_; }

 private:
  link::Channel<link::Command> command_tx_;
  link::Channel<link::Feedback> feedback_rx_;
  link::LatestReceiver<link::Feedback> feedback_in_{feedback_rx_};
  bool was_alive_ = false;
  std::uint64_t losses_ = 0;
};

class ReplicaLinkEnd {
 public:
  /// The transports must outlive the end. Throws config::ConfigError naming the `link` field.
  ReplicaLinkEnd(link::ByteChannel& command_in, link::ByteChannel& feedback_out,
                 const LinkConfig& l);
  ReplicaLinkEnd(const ReplicaLinkEnd&) = delete;
  ReplicaLinkEnd& operator=(const ReplicaLinkEnd&) = delete;

  /// The latest command at time t (nullptr: none yet) and whether it is fresh: the watchdog's
  /// silence timeout, and the transport's own word that the master is there (DDS liveliness).
  const link::Command* receive(double t, bool& fresh);
  void send(const link::Feedback& f, double t) { feedback_tx_.publish(f, t); }
  const link::LatestReceiver<link::Command>& commandIn() const { return command_in_; }
  const link::Channel<link::Feedback>& feedbackOut() const { return feedback_tx_; }
  bool masterAlive() const { return command_rx_.peerAlive(); }
  /// Times the transport reported the master gone. Each time the held command is forgotten (the
  /// gate holds: no command) so that a restarted master, numbering from 0 again, is heard, and
  /// engages only through its operator state machine.
  std::uint64_t masterLosses() const { return losses_; }

 private:
  link::Channel<link::Command> command_rx_;
  link::Channel<link::Feedback> feedback_tx_;
  link::LatestReceiver<link::Command> command_in_{command_rx_};
  bool was_alive_ = false;
  std::uint64_t losses_ = 0;
};

}  // namespace fictel::scenarios
