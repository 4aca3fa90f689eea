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
  return wires_.retune(link_, delay_s, loss);
}

bool TeleopRig::tick(const sim::OperatorIntent& intent) {
  const double t = master_.device().time();
  master_.tick(intent, t);
  return replica_.tick(t);
}

}  // namespace fictel::scenarios
