#include <algorithm>
#include <string>

#include <fictel/scenarios/teleop_rig.h>

namespace fictel::scenarios {

namespace {

LinkConfig sizedLink(const config::Config& c, double sized_for_delay_s) {
  LinkConfig l = readLinkConfig(c);
  l.sized_for_delay_s = sized_for_delay_s;
  return l;
}

}  // namespace

TeleopRig::TeleopRig(const config::Config& c) : TeleopRig(c, 0.0) {}

TeleopRig::TeleopRig(const config::Config& c, double sized_for_delay_s)
    : link_(sizedLink(c, sized_for_delay_s)),
      wires_(link_),
      replica_(c, link_, wires_.command, wires_.feedback),
      master_(link_, wires_.command, wires_.feedback) {
  master_.start(c, replica_.replica().startPose(),
                replica_.replica().controller().ic().nlpd().params().linear);
}

std::string TeleopRig::setLinkImpairment(double delay_s, double loss) {
  if (!(delay_s >= 0.0 && delay_s + std::min(link_.jitter_s, delay_s) <= sizingDelay(link_))) {
    return "link.delay_s " + std::to_string(delay_s) + " s: the link is sized for up to " +
           std::to_string(sizingDelay(link_)) + " s one way";
  }
  if (!(loss >= 0.0 && loss <= 1.0)) return "link.loss must be in [0, 1]";
  link::SimulatedChannelParams p[2] = {wires_.command.params(), wires_.feedback.params()};
  for (auto& w : p) {
    w.delay_s = delay_s;
    w.jitter_bound_s = std::min(link_.jitter_s, delay_s);
    w.jitter = w.jitter_bound_s > 0.0 ? link::JitterModel::kUniform : link::JitterModel::kNone;
    w.loss_probability = loss;
    w.delay_sine_amplitude_s = std::min(w.delay_sine_amplitude_s, delay_s);
  }
  // Both directions or neither.
  const link::SimulatedChannelParams command_before = wires_.command.params();
  if (Status s = wires_.command.retune(p[0]); !s.ok()) return "link: " + s.message();
  if (Status s = wires_.feedback.retune(p[1]); !s.ok()) {
    (void)wires_.command.retune(command_before);
    return "link: " + s.message();
  }
  link_.delay_s = delay_s;
  link_.loss = loss;
  return {};
}

bool TeleopRig::tick(const sim::OperatorIntent& intent) {
  const double t = master_.device().time();
  master_.tick(intent, t);
  return replica_.tick(t);
}

}  // namespace fictel::scenarios
