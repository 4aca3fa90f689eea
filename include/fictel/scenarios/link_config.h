// Section `link` of a teleoperation scenario: the (simulated) network between master and
// replica and the replica's watchdog.
#pragma once

#include <cstdint>

#include <fictel/config/config.h>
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
  /// Not a config key: the one-way delay (jitter included) the link's queues and the master's
  /// history are sized for, when the delay may change online (the console); 0: as configured.
  double sized_for_delay_s = 0.0;
};

/// The one-way delay (with jitter) the link is sized for [s].
inline double sizingDelay(const LinkConfig& l) {
  return l.sized_for_delay_s > l.delay_s + l.jitter_s ? l.sized_for_delay_s
                                                      : l.delay_s + l.jitter_s;
}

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

}  // namespace fictel::scenarios
