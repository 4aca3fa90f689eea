#include <fictel/scenarios/teleop_rig.h>

namespace fictel::scenarios {

TeleopRig::TeleopRig(const config::Config& c)
    : link_(readLinkConfig(c)),
      wires_(link_),
      replica_(c, link_, wires_.command, wires_.feedback),
      master_(link_, wires_.command, wires_.feedback) {
  master_.start(c, replica_.replica().startPose(),
                replica_.replica().controller().ic().nlpd().params().linear);
}

bool TeleopRig::tick(const sim::OperatorIntent& intent) {
  const double t = master_.device().time();
  master_.tick(intent, t);
  return replica_.tick(t);
}

}  // namespace fictel::scenarios
