#include <algorithm>
#include <string>
#include <tuple>

#include <fictel/config/param_loader.h>
#include <fictel/scenarios/simulated_link.h>

namespace fictel::scenarios {
namespace {

constexpr double kTick_s = 1e-3;
constexpr double kCommandRate_hz = 1000.0;

}  // namespace

LinkConfig readLinkConfig(const config::Config& c) {
  LinkConfig l;
  config::loadDeclared(c, "link", l);
  if (!(l.command_timeout_s > 2.0 * l.jitter_s + 0.01)) {
    throw config::ConfigError(
        "config field 'link.command_timeout_s' must exceed twice link.jitter_s plus 10 ms, got " +
        std::to_string(l.command_timeout_s));
  }
  return l;
}

link::SimulatedChannelParams wireParams(const LinkConfig& l, double rate_hz, std::uint64_t seed) {
  link::SimulatedChannelParams w;
  w.delay_s = l.delay_s;
  // Nothing may arrive before it was sent: the jitter bound cannot exceed the delay.
  const double jitter = std::min(l.jitter_s, l.delay_s);
  if (jitter > 0.0) {
    w.jitter = link::JitterModel::kUniform;
    w.jitter_bound_s = jitter;
  }
  w.loss_probability = l.loss;
  w.max_rate_hz = rate_hz >= kCommandRate_hz ? 0.0 : rate_hz;
  w.sender_rate_hz = kCommandRate_hz;
  w.receiver_poll_period_s = kTick_s;
  w.seed = seed;
  return w;
}

SimulatedLink::SimulatedLink(const LinkConfig& l) {
  for (auto [wire, rate, seed] : {std::tuple{&command_wire_, kCommandRate_hz, l.seed},
                                  std::tuple{&feedback_wire_, l.feedback_hz, l.seed + 1}}) {
    if (Status s = wire->configure(wireParams(l, rate, seed)); !s.ok()) {
      throw config::ConfigError("link: " + s.message());
    }
  }
  if (Status s = replica_in_.configure({.silence_timeout_s = l.command_timeout_s}); !s.ok()) {
    throw config::ConfigError("link.command_timeout_s: " + s.message());
  }
  const double feedback_silence_s = std::max(0.3, 3.0 / l.feedback_hz);
  if (Status s = master_in_.configure({.silence_timeout_s = feedback_silence_s}); !s.ok()) {
    throw config::ConfigError("link.feedback_hz: " + s.message());
  }
}

const link::Feedback* SimulatedLink::masterReceive(double t, double& age) {
  master_in_.update(t);
  const link::Feedback* fb = master_in_.hasMessage() ? &master_in_.latest() : nullptr;
  age = fb != nullptr ? t - master_in_.monitor().lastArrivalTime() : 0.0;
  return fb;
}

const link::Command* SimulatedLink::replicaReceive(double t, bool& fresh) {
  replica_in_.update(t);
  fresh = !replica_in_.stale(t);
  return replica_in_.hasMessage() ? &replica_in_.latest() : nullptr;
}

}  // namespace fictel::scenarios
