#include <algorithm>
#include <cmath>

#include <fictel/config/param_loader.h>
#include <fictel/link/message_conversions.h>
#include <fictel/scenarios/two_arm_teleop_rig.h>

namespace fictel::scenarios {
namespace {

constexpr double kTick_s = 1e-3;

LinkConfig sizedLink(const config::Config& c, double sized_for_delay_s) {
  LinkConfig l = readLinkConfig(c);
  l.sized_for_delay_s = sized_for_delay_s;
  return l;
}

}  // namespace

replica::GraspedObject readCarriedObject(const config::Config& c, const TwoArmRig& rig) {
  replica::GraspedObject object;
  object.mass = c.nonNegative("teleop.object_mass");
  const std::string name = c.text("teleop.object_body");
  const mjModel& m = rig.plant().model();
  const int body = mj_name2id(&m, mjOBJ_BODY, name.c_str());
  if (body < 0) {
    throw config::ConfigError("config field 'teleop.object_body': the scene has no body '" + name +
                              "'");
  }
  object.com = Eigen::Map<const Vec3>(rig.plant().data().xpos + 3 * body);
  return object;
}

TwoArmTeleopRig::TwoArmTeleopRig(const config::Config& c) : TwoArmTeleopRig(c, 0.0) {}

TwoArmTeleopRig::TwoArmTeleopRig(const config::Config& c, double sized_for_delay_s)
    : link_(sizedLink(c, sized_for_delay_s)), replica_(c), wire_(link_) {
  const replica::BimanualController& ctl = replica_.controller();
  const std::array<math::Pose, 2> start{ctl.arm(0).startPose(), ctl.arm(1).startPose()};
  master::MasterParams mp =
      masterParams(c, link_, start[0], ctl.arm(0).ic().nlpd().params().linear);
  mp.driven_arms = link::kAllArms;  // one device, both arms
  if (Status s = master_.configure(mp); !s.ok()) throw config::ConfigError(s.message());
  if (Status s = master_.reset(start); !s.ok()) throw config::ConfigError("grasp: " + s.message());
  cmd_ = replica_.holdCommand();
  for (int h = 0; h < 2; ++h) {
    if (Status s = gate_[h].configure({}, h, kTick_s); !s.ok()) {
      throw config::ConfigError(s.message());
    }
    if (Status s = gate_[h].reset(start[h], cmd_.arm[h].switches); !s.ok()) {
      throw config::ConfigError("grasp: " + s.message());
    }
  }
  replica::ForceControlParams fc;
  config::loadDeclared(c, "force_control", fc);
  fc.max_force_n = std::min(fc.max_force_n, forceControlCeiling(c));
  fc.max_offset_m = c.positive("safety.force_control_reach_m");
  for (int h = 0; h < 2; ++h) {
    if (Status s = fc_[h].configure(fc, kTick_s, "force_control"); !s.ok()) {
      throw config::ConfigError(s.message());
    }
  }
  object_start_ = object_target_ = {0.5 * (start[0].p + start[1].p), Quat::Identity()};
  left_start_ = start[0];
  before_ = replica_.states();
}

void TwoArmTeleopRig::objectTarget(const TwoArmReplicaInputs& in) {
  const bool following = gate_out_[0].state == replica::GateState::kFollowing &&
                         gate_out_[1].state == replica::GateState::kFollowing;
  const bool was = replica_.output().coordinated;
  // Coordination starts only while both arms follow the operator; once on it stays on while the
  // link is silent (the hands keep the object), until a command switches it off.
  cmd_.coordination = coordinate_ && (was || following);
  if (cmd_.coordination && !was) {
    object_start_ = {0.5 * (replica_.tcp(0).p + replica_.tcp(1).p), Quat::Identity()};
    left_start_ = gate_out_[0].x_d;
    object_target_ = object_start_;
  } else if (cmd_.coordination && following) {
    const math::Pose& x = gate_out_[0].x_d;
    object_target_.p = object_start_.p + (x.p - left_start_.p);
    object_target_.q = (x.q * left_start_.q.conjugate() * object_start_.q).normalized();
  }  // else: a gate holds: the object's target stays where it was
  cmd_.object_d = {object_target_.p + in.object_offset, object_target_.q};
  cmd_.object = in.object;
  cmd_.grasp_closing = in.grasp_closing;
}

bool TwoArmTeleopRig::tick(const sim::OperatorIntent& intent, const TwoArmReplicaInputs& in) {
  const double t = device_.time();

  // Master: the latest feedback and its age on the master clock, one tick, publish.
  double age = 0.0;
  const link::Feedback* fb = wire_.masterReceive(t, age);
  master_.update(fb, age);
  wire_.sendCommand(master_.command(), master_.diagnostics().device.time_s);

  // The operator's hand acts on the device.
  master::HapticDeviceState s;
  device_.read(s);
  device_.step(hand_.update(intent, s));

  // Replica: latest command → a watchdog gate per arm → the two-arm controller → plant.
  bool fresh = false;
  const link::Command* cmd = wire_.replicaReceive(t, fresh);
  for (int h = 0; h < 2; ++h) {
    gate_[h].update(cmd, fresh, replica_.tcp(h), gate_out_[h]);
    cmd_.arm[h].x_d = gate_out_[h].x_d;
    cmd_.arm[h].twist_d = gate_out_[h].twist_d;
    cmd_.arm[h].switches = gate_out_[h].switches;
  }
  if (cmd != nullptr && fresh) {
    coordinate_ = cmd->multi_arm_coordination;
    relative_ = cmd->relative_cartesian;
  }
  cmd_.relative_cartesian = relative_;
  objectTarget(in);
  forceControl(cmd, in);
  before_ = replica_.states();
  ok_ = replica_.step(cmd_) && ok_;
  buildFeedback(cmd, in);
  wire_.sendFeedback(feedback_, t);
  return ok_;
}

void TwoArmTeleopRig::forceControl(const link::Command* cmd, const TwoArmReplicaInputs& in) {
  // Each arm's FC, as in the one-arm rig: on the axes its command switches to force, the target
  // yields until the tool presses with h_d. Coordinated, the object's target rules (the FC's
  // offsets return to zero, unused); a holding gate switches it off.
  for (int h = 0; h < 2; ++h) {
    replica::ForceControlInput f;
    if (cmd != nullptr && gate_out_[h].state == replica::GateState::kFollowing &&
        !cmd_.coordination) {
      const link::ForceControlCommand& fc = cmd->arms[static_cast<std::size_t>(h)].force;
      f.enabled = fc.enabled;
      f.axes = fc.axes;
      f.h_d_W = Eigen::Map<const Vec6>(fc.h_d_W.data());
    }
    f.h_e_W = wrench(h, in);
    f.p_d_W = cmd_.arm[h].x_d.p;
    f.v_d_W = cmd_.arm[h].twist_d.head<3>();
    f.tool_W = replica_.tcp(h).p;
    f.stiffness_W.setConstant(replica_.controller().arm(h).ic().nlpd().linear().stiffnessBound());
    const replica::ForceControlOutput& o = fc_[h].update(f);
    cmd_.arm[h].x_d.p += o.offset_W;
    cmd_.arm[h].twist_d.head<3>() += o.velocity_W;
  }
}

void TwoArmTeleopRig::buildFeedback(const link::Command* cmd, const TwoArmReplicaInputs& in) {
  feedback_ = link::Feedback{};
  feedback_.active_arms = link::kAllArms;
  if (cmd != nullptr) {
    feedback_.status = link::kReplicaCommandReceived;
    feedback_.last_command_sequence = cmd->header.sequence;
    feedback_.last_command_send_time_s = cmd->header.send_time_s;
  }
  if (gate_out_[0].reason == replica::HoldReason::kStale) {
    feedback_.status |= link::kReplicaWatchdogHolding;
  }
  if (gate_[0].stopLatched() || gate_[1].stopLatched()) {
    feedback_.status |= link::kReplicaStopLatched;
  }
  if (replica_.output().coordinated) feedback_.status |= link::kReplicaCoordinationActive;
  const bool fresh_margins = margin_countdown_-- == 0;
  if (fresh_margins) margin_countdown_ = 9;
  for (int h = 0; h < 2; ++h) {
    const replica::ArmController& ac = replica_.controller().arm(h);
    if (fresh_margins) {
      Jacobian J;
      ac.icData().siteJacobian(ac.ic().controlSite(), J);
      margin_[static_cast<std::size_t>(h)] = replica::trackingMargin(J, ac.params().ma);
    }
    link::ArmFeedback& arm = feedback_.arms[static_cast<std::size_t>(h)];
    arm.h_e_W = link::toArray(wrench(h, in));
    link::setMeasuredPose(arm, replica_.tcp(h));
    const replica::ArmControllerOutput& o = replica_.output().arm[h];
    const bool ma_short =
        replica_.output().coordinated
            ? replica_.output().coordination.status != replica::MotionAdaptationStatus::ok
            : o.ma.active.any() || o.ma.status != replica::MotionAdaptationStatus::ok;
    if (ma_short) arm.status |= link::kArmMaInfeasible;
    if (ac.params().ma_enabled && margin_[static_cast<std::size_t>(h)].singularityNear()) {
      arm.status |= link::kArmSingularityNear;
    }
    if (replica_.plant().faulted(h)) arm.status |= link::kArmPlantFault;
    if (fc_[h].output().active()) arm.status |= link::kArmForceControlActive;
  }
}

}  // namespace fictel::scenarios
