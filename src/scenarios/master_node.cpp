#include <fictel/config/param_loader.h>
#include <fictel/master/teleop_mapping.h>
#include <fictel/scenarios/master_node.h>

namespace fictel::scenarios {
namespace {

constexpr double kTick_s = 1e-3;

}  // namespace

master::MasterParams masterParams(const config::Config& c, const LinkConfig& l,
                                  const math::Pose& start, const fic::FicProfile& replica_nlpd) {
  master::MasterParams p;
  // Section `master`: the knobs worth exploring under delay (its declarations); the rest are
  // MasterParams' defaults. MasterController::configure checks the relations.
  config::loadDeclared(c, "master", p);
  // The master mirrors the replica's spring (one gain set): source nlpd renders what it exerts.
  p.feedback.replica_nlpd = replica_nlpd;
  // The operator's IC switches start as configured (gains.yaml `interaction.*.enabled`), so a
  // term switched off there stays off when the master takes over.
  for (link::InteractionTerms& terms : p.initial_switches.interaction) {
    terms.load_compensation = c.flag("interaction.load_compensation.enabled");
    terms.postural_pd = c.flag("interaction.postural.enabled");
    terms.dynamics_compensation = c.flag("interaction.dynamics_compensation.enabled");
  }
  p.dt = kTick_s;
  p.mapping.q_handle_ee = master::alignedHandleOffset(p.mapping.q_W_D, start.q);
  // The echoed send time of a feedback is up to a round trip plus a feedback period old (more
  // under loss): keep the sent targets for longer than that.
  p.history_s = 2.0 * sizingDelay(l) + 4.0 / l.feedback_hz + 1.0;
  return p;
}

MasterNode::MasterNode(const LinkConfig& l, link::ByteChannel& command_out,
                       link::ByteChannel& feedback_in)
    : link_(l), end_(command_out, feedback_in, l) {}

void MasterNode::start(const config::Config& c, const math::Pose& replica_pose,
                       const fic::FicProfile& replica_nlpd) {
  if (Status s = master_.configure(masterParams(c, link_, replica_pose, replica_nlpd)); !s.ok()) {
    throw config::ConfigError(s.message());
  }
  if (Status s = master_.reset(replica_pose); !s.ok()) {
    throw config::ConfigError("plant.initial_q: " + s.message());
  }
}

bool MasterNode::setForceControl(const link::ForceControlCommand& fc) {
  master::MasterSwitches s = master_.switches();
  s.force[0] = fc;
  return master_.setSwitches(s);
}

void MasterNode::tick(const sim::OperatorIntent& intent, double now_s) {
  // The latest feedback and its age on this node's clock, one master tick, publish.
  double age = 0.0;
  const link::Feedback* fb = end_.receive(now_s, age);
  master_.update(fb, age);
  end_.send(master_.command(), master_.diagnostics().device.time_s);

  // The operator's hand acts on the device.
  master::HapticDeviceState s;
  device_.read(s);
  device_.step(hand_.update(intent, s));
}

double MasterNode::deviceKineticEnergy() const {
  const Vec3 v = device_.twist().head<3>();
  return 0.5 * device_.params().mass_kg * v.squaredNorm();
}

}  // namespace fictel::scenarios
