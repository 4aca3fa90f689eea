// The link of a teleoperation rig in one process: both directions through a SimulatedChannel with
// the scenario's delay, jitter and loss (section `link`), commands at 1 kHz, feedback at
// link.feedback_hz, and at each end the latest message with its freshness (the replica's
// watchdog, the master's feedback age).
#pragma once

#include <string>

#include <fictel/link/messages.h>
#include <fictel/link/simulated_channel.h>
#include <fictel/scenarios/link_config.h>
#include <fictel/scenarios/link_ends.h>

namespace fictel::scenarios {

/// One direction of the simulated link: the section's delay, jitter (capped at the delay) and
/// loss, at `rate_hz` (≥ 1 kHz: unlimited), polled every 1 ms.
link::SimulatedChannelParams wireParams(const LinkConfig& l, double rate_hz, std::uint64_t seed);

/// The two wires of a link in one process, configured from section `link`.
struct SimulatedWires {
  /// Throws config::ConfigError naming the `link` field that does not fit.
  explicit SimulatedWires(const LinkConfig& l);
  /// Both directions' one-way delay [s] and loss probability changed online (the jitter stays
  /// as configured, capped at the delay), without allocating; `l` (the link they were built
  /// from) is updated. Empty when done, else why not (a delay beyond what the link was sized
  /// for, a loss outside [0, 1]); nothing changed then.
  std::string retune(LinkConfig& l, double delay_s, double loss);
  link::SimulatedChannel command, feedback;
};

class SimulatedLink {
 public:
  /// Throws config::ConfigError naming the `link` field that does not fit.
  explicit SimulatedLink(const LinkConfig& l);
  SimulatedLink(const SimulatedLink&) = delete;
  SimulatedLink& operator=(const SimulatedLink&) = delete;

  /// Master side at time t: the latest feedback (nullptr: none yet) and its age [s].
  const link::Feedback* masterReceive(double t, double& age);
  void sendCommand(const link::Command& c, double t);
  /// Replica side at time t: the latest command (nullptr: none yet) and whether it is fresh.
  const link::Command* replicaReceive(double t, bool& fresh);
  void sendFeedback(const link::Feedback& f, double t);

  const link::SimulatedChannel& commandWire() const { return wires_.command; }
  const link::SimulatedChannel& feedbackWire() const { return wires_.feedback; }
  /// SimulatedWires::retune on both wires; `l` is the config the link was built from.
  std::string setImpairment(LinkConfig& l, double delay_s, double loss) {
    return wires_.retune(l, delay_s, loss);
  }
  const MasterLinkEnd& masterEnd() const { return master_; }

 private:
  SimulatedWires wires_;
  MasterLinkEnd master_;
  ReplicaLinkEnd replica_;
};

}  // namespace fictel::scenarios
