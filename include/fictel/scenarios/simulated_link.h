// The link of a teleoperation rig in one process: both directions through a SimulatedChannel with
// the scenario's delay, jitter and loss (section `link`), commands at 1 kHz, feedback at
// link.feedback_hz, and at each end the latest message with its freshness (the replica's
// watchdog, the master's feedback age).
#pragma once

#include <fictel/config/config.h>
#include <fictel/link/channel.h>
#include <fictel/link/latest_receiver.h>
#include <fictel/link/messages.h>
#include <fictel/link/simulated_channel.h>
#include <fictel/math/param_table.h>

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

class SimulatedLink {
 public:
  /// Throws config::ConfigError naming the `link` field that does not fit.
  explicit SimulatedLink(const LinkConfig& l);
  SimulatedLink(const SimulatedLink&) = delete;
  SimulatedLink& operator=(const SimulatedLink&) = delete;

  /// Master side at time t: the latest feedback (nullptr: none yet) and its age [s].
  const link::Feedback* masterReceive(double t, double& age);
  void sendCommand(const link::Command& c, double t) { command_tx_.publish(c, t); }
  /// Replica side at time t: the latest command (nullptr: none yet) and whether it is fresh.
  const link::Command* replicaReceive(double t, bool& fresh);
  void sendFeedback(const link::Feedback& f, double t) { feedback_tx_.publish(f, t); }

  const link::SimulatedChannel& commandWire() const { return command_wire_; }
  const link::SimulatedChannel& feedbackWire() const { return feedback_wire_; }

 private:
  link::SimulatedChannel command_wire_, feedback_wire_;
  link::Channel<link::Command> command_tx_{command_wire_}, command_rx_{command_wire_};
  link::Channel<link::Feedback> feedback_tx_{feedback_wire_}, feedback_rx_{feedback_wire_};
  link::LatestReceiver<link::Command> replica_in_{command_rx_};
  link::LatestReceiver<link::Feedback> master_in_{feedback_rx_};
};

}  // namespace fictel::scenarios
