#include <algorithm>
#include <cmath>
#include <string>

#include <fictel/config/param_loader.h>
#include <fictel/link/message_conversions.h>
#include <fictel/master/master_controller.h>
#include <fictel/replica/tracking_margin.h>
#include <fictel/scenarios/replica_node.h>

namespace fictel::scenarios {
namespace {

constexpr double kTick_s = 1e-3;

// The wave impedance both ends use (section `master.feedback`: one value for the channel).
double waveImpedance(const config::Config& c) {
  master::MasterParams p;
  config::loadDeclared(c, "master", p);
  return p.feedback.wave_impedance;
}

}  // namespace

ReplicaNode::ReplicaNode(const config::Config& c, const LinkConfig& l,
                         link::ByteChannel& command_in, link::ByteChannel& feedback_out)
    : link_(l), replica_(c), end_(command_in, feedback_out, l) {
  if (std::abs(replica_.dt() - kTick_s) > 1e-12) {
    throw config::ConfigError("plant.model: the teleoperation rig needs a 1 ms timestep");
  }
  if (Status s = gate_.configure({}, 0, kTick_s); !s.ok()) throw config::ConfigError(s.message());
  if (Status s = gate_.reset(replica_.startPose(), replica_.initialSwitches()); !s.ok()) {
    throw config::ConfigError("plant.initial_q: " + s.message());
  }
  if (Status s = tdpa_.configure({}, kTick_s, "replica.two_port_tdpa"); !s.ok()) {
    throw config::ConfigError(s.message());
  }
  tdpa_.reset(replica_.startPose().p);
  if (Status s = wave_.configure({.wave_impedance = waveImpedance(c)}, kTick_s, "replica.wave");
      !s.ok()) {
    throw config::ConfigError(s.message());
  }
  replica::ForceControlParams fc;
  config::loadDeclared(c, "force_control", fc);
  // The per-patient ceiling (configs/safety.yaml) caps what the FC may ask.
  fc.max_force_n = std::min(fc.max_force_n, forceControlCeiling(c));
  // A virtual fixture, not a gain: how far the patient or the surface may take the tool.
  fc.max_offset_m = c.positive("safety.force_control_reach_m");
  if (Status s = fc_.configure(fc, kTick_s, "force_control"); !s.ok()) {
    throw config::ConfigError(s.message());
  }
  x_measured_ = replica_.startPose();
  before_ = replica_.state();
}

bool ReplicaNode::tick(double now_s) {
  // Latest command → watchdog gate → MA/IC → plant.
  bool in_time = false;  // the watchdog: not stale
  const link::Command* cmd = end_.receive(now_s, in_time);
  // A faulted plant (the Panda's reflex) is the replica's own stop: latched until the operator
  // resets it.
  if (replica_.plant().faulted()) gate_.latchStop();
  gate_.update(cmd, in_time, x_measured_, gate_out_);
  replica::ArmCommand ac;
  ac.x_d = gate_out_.x_d;
  ac.twist_d = gate_out_.twist_d;
  ac.switches = gate_out_.switches;
  if (cmd != nullptr && cmd->channel_passivity == link::ChannelPassivity::kTwoPortTdpa) {
    // The replica side of the two-port TDPA shortens the command's steps into the environment
    // to what the master port has taken in (f_r = −h_e, the last reading of the h_e source).
    const Vec3 f_r = -replica_.wrench().head<3>();
    ac.x_d.p = tdpa_.update(gate_out_.x_d.p, f_r, cmd->arms[0].channel_energy_j);
  } else {
    tdpa_.reset(gate_out_.x_d.p);
  }
  if (cmd != nullptr && cmd->channel_passivity == link::ChannelPassivity::kWaveVariables) {
    // Wave variables: the translation follows the wave transform of the forward wave and of the
    // force the replica exerts (f_r = −h_e, tared when the channel starts).
    const Vec3 f_r = -replica_.wrench().head<3>();
    if (!wave_active_) wave_.reset(gate_out_.x_d.p, f_r);
    wave_active_ = true;
    const bool fresh = cmd->header.sequence != last_command_sequence_;
    ac.x_d.p =
        wave_.update(fresh, cmd->header.send_time_s, link::toVec3(cmd->arms[0].wave_integral), f_r);
  } else {
    wave_active_ = false;
  }
  if (cmd != nullptr) last_command_sequence_ = cmd->header.sequence;
  // FC before the MA (after the channel's own command stages): on the axes the operator switched
  // to force, the target yields until the tool presses with h_d (h_e: the last reading of the h_e
  // source). A holding gate (stale or no command) switches it off: its offset returns to the held
  // pose continuously.
  {
    replica::ForceControlInput fc_in;
    if (cmd != nullptr && gate_out_.state == replica::GateState::kFollowing) {
      const link::ForceControlCommand& f = cmd->arms[0].force;
      fc_in.enabled = f.enabled;
      fc_in.axes = f.axes;
      fc_in.h_d_W = Eigen::Map<const Vec6>(f.h_d_W.data());
    }
    fc_in.h_e_W = replica_.wrench();
    fc_in.p_d_W = ac.x_d.p;
    fc_in.v_d_W = ac.twist_d.head<3>();
    fc_in.tool_W = x_measured_.p;
    fc_in.stiffness_W.setConstant(replica_.controller().ic().nlpd().linear().stiffnessBound());
    const replica::ForceControlOutput& fc = fc_.update(fc_in);
    ac.x_d.p += fc.offset_W;
    ac.twist_d.head<3>() += fc.velocity_W;
  }
  before_ = replica_.state();
  ok_ = replica_.step(ac) && ok_;
  x_measured_ = replica_.output().ic.x;

  // Feedback: built every tick; the wire keeps feedback_hz of it.
  feedback_ = link::Feedback{};
  if (cmd != nullptr) {
    feedback_.status = link::kReplicaCommandReceived;
    feedback_.last_command_sequence = cmd->header.sequence;
    feedback_.last_command_send_time_s = cmd->header.send_time_s;
  }
  if (gate_out_.reason == replica::HoldReason::kStale) {
    feedback_.status |= link::kReplicaWatchdogHolding;
  }
  if (gate_.stopLatched()) feedback_.status |= link::kReplicaStopLatched;
  link::ArmFeedback& arm = feedback_.arms[0];
  // The freshest h_e (the observer's at the state of this step's update, or the F/T after the
  // step; plant.sensors.wrench_source): a 10 Hz link holds it for a whole period.
  arm.h_e_W = link::toArray(replica_.wrench());
  link::setMeasuredPose(arm, x_measured_);
  arm.channel_energy_j = tdpa_.energyIn();
  arm.wave_integral = link::toArray(wave_active_ ? wave_.returnIntegral() : Vec3::Zero());
  const replica::MotionAdaptationOutput& ma = replica_.output().ma;
  if (replica_.maEnabled() &&
      (ma.active.any() || ma.status != replica::MotionAdaptationStatus::ok)) {
    arm.status |= link::kArmMaInfeasible;
  }
  // The singularity cue at 100 Hz (a 6×6 eigenproblem: ≈ 1.3 µs; the feedback goes out at
  // feedback_hz ≤ the margin's rate in practice), from the IC's Jacobian at the measured state.
  if (margin_countdown_-- == 0) {
    margin_countdown_ = kTrackingMarginEvery - 1;
    Jacobian J;
    replica_.icData().siteJacobian(replica_.controller().ic().controlSite(), J);
    margin_ = replica::trackingMargin(J, replica_.controller().params().ma);
  }
  if (replica_.maEnabled() && margin_.singularityNear()) {
    arm.status |= link::kArmSingularityNear;
  }
  if (replica_.plant().faulted()) arm.status |= link::kArmPlantFault;
  if (fc_.output().active()) arm.status |= link::kArmForceControlActive;
  end_.send(feedback_, now_s);
  return ok_;
}

double ReplicaNode::kineticEnergy() const {
  // The IC model was evaluated at before_ (the state of this tick's controller update).
  return 0.5 * before_.qd.dot(replica_.icData().massMatrix() * before_.qd);
}

double ReplicaNode::nlpdEnergy() const {
  return replica_.controller().ic().nlpd().storedEnergy();
}

}  // namespace fictel::scenarios
