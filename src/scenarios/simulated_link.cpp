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
  if (sizingDelay(l) > l.delay_s + l.jitter_s) {  // room for a longer delay set online
    link::SimulatedChannelParams longest = w;
    longest.delay_s = sizingDelay(l);
    w.capacity = longest.effectiveCapacity();
  }
  return w;
}

SimulatedWires::SimulatedWires(const LinkConfig& l) {
  for (auto [wire, rate, seed] : {std::tuple{&command, kCommandRate_hz, l.seed},
                                  std::tuple{&feedback, l.feedback_hz, l.seed + 1}}) {
    if (Status s = wire->configure(wireParams(l, rate, seed)); !s.ok()) {
      throw config::ConfigError("link: " + s.message());
    }
  }
}

std::string SimulatedWires::retune(LinkConfig& l, double delay_s, double loss) {
  if (!(delay_s >= 0.0 && delay_s + std::min(l.jitter_s, delay_s) <= sizingDelay(l))) {
    return "link.delay_s " + std::to_string(delay_s) + " s (+ " +
           std::to_string(std::min(l.jitter_s, delay_s)) +
           " s of jitter): the link is sized for up to " + std::to_string(sizingDelay(l)) +
           " s one way";
  }
  if (!(loss >= 0.0 && loss <= 1.0)) return "link.loss must be in [0, 1]";
  link::SimulatedChannelParams p[2] = {command.params(), feedback.params()};
  for (auto& w : p) {
    w.delay_s = delay_s;
    w.jitter_bound_s = std::min(l.jitter_s, delay_s);
    w.jitter = w.jitter_bound_s > 0.0 ? link::JitterModel::kUniform : link::JitterModel::kNone;
    w.loss_probability = loss;
    w.delay_sine_amplitude_s = std::min(w.delay_sine_amplitude_s, delay_s);
  }
  // Both directions or neither.
  const link::SimulatedChannelParams command_before = command.params();
  if (Status s = command.retune(p[0]); !s.ok()) return "link: " + s.message();
  if (Status s = feedback.retune(p[1]); !s.ok()) {
    (void)command.retune(command_before);
    return "link: " + s.message();
  }
  l.delay_s = delay_s;
  l.loss = loss;
  return {};
}

SimulatedLink::SimulatedLink(const LinkConfig& l)
    : wires_(l),
      master_(wires_.command, wires_.feedback, l),
      replica_(wires_.command, wires_.feedback, l) {}

const link::Feedback* SimulatedLink::masterReceive(double t, double& age) {
  return master_.receive(t, age);
}
void SimulatedLink::sendCommand(const link::Command& c, double t) {
  master_.send(c, t);
}

const link::Command* SimulatedLink::replicaReceive(double t, bool& fresh) {
  return replica_.receive(t, fresh);
}
void SimulatedLink::sendFeedback(const link::Feedback& f, double t) {
  replica_.send(f, t);
}

}  // namespace fictel::scenarios
