#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <fictel/sim/arm_plant.h>
#include <fictel/sim/sim_error.h>

namespace fictel::sim {
namespace {

// Relative slack on the torque-rate check so that a ramp of exactly τ̇_max, whose per-step
// increments carry rounding error, is not refused.
constexpr double kRateRoundingSlack = 1e-9;

// "name[i]" (built by appending: GCC 12 warns falsely on "literal" + std::string at -O3).
std::string indexed(const char* name, std::size_t i) {
  std::string s(name);
  s += '[';
  s += std::to_string(i);
  s += ']';
  return s;
}

std::string validateLimits(const robot::JointLimits& lim) {
  for (int i = 0; i < kArmDof; ++i) {
    const std::string j = indexed("", static_cast<std::size_t>(i));
    if (!(lim.q_min[i] < lim.q_max[i])) return "limits.q_min" + j + " must be < q_max" + j;
    if (!(lim.qd_max[i] > 0.0)) return "limits.qd_max" + j + " must be > 0";
    if (!(lim.tau_max[i] > 0.0)) return "limits.tau_max" + j + " must be > 0";
  }
  if (!(lim.tau_rate_max > 0.0)) return "limits.tau_rate_max must be > 0";
  return {};
}

}  // namespace

ArmPlant::ArmPlant(const ArmPlantConfig& config)
    : ArmPlant(robot::loadMjModel(config.model_path), config) {}

ArmPlant::ArmPlant(const mjModel& model, const ArmPlantConfig& config)
    : ArmPlant(robot::copyMjModel(model), config) {}

ArmPlant::ArmPlant(robot::MjModelPtr model, const ArmPlantConfig& config)
    : model_(std::move(model)),
      data_(robot::makeMjData(*model_)),
      gravity_data_(robot::makeMjData(*model_)),
      config_(config) {
  const auto fail = [](const std::string& what) { throw SimError("ArmPlant config: " + what); };
  if (config_.arms.empty()) fail("arms must name at least one arm");
  if (!(model_->opt.timestep > 0.0)) fail("model timestep must be > 0");
  if (model_->opt.integrator != mjINT_EULER) {
    fail("model integrator must be Euler (the brakes rely on its implicit joint damping)");
  }
  if (const std::string e = config_.friction_model.validate(); !e.empty()) {
    fail("friction_model." + e);
  }

  const SensorNoise& sn = config_.sensor_noise;
  if (!(sn.qd_std >= 0.0) || !(sn.tau_std >= 0.0) || !(sn.ft_force_std >= 0.0) ||
      !(sn.ft_torque_std >= 0.0) ||
      !std::isfinite(sn.qd_std + sn.tau_std + sn.ft_force_std + sn.ft_torque_std) ||
      !sn.ft_force_bias.allFinite() || !sn.ft_torque_bias.allFinite() ||
      !sn.tau_offset.allFinite() || !sn.ft_force_drift.allFinite() ||
      !sn.ft_torque_drift.allFinite()) {
    fail("sensor_noise: every σ must be finite and >= 0, every bias, offset and drift finite");
  }
  if (!(config_.collision.force_limit_n >= 0.0) || !(config_.collision.filter_s >= 0.0) ||
      !std::isfinite(config_.collision.force_limit_n + config_.collision.filter_s)) {
    fail("collision.force_limit_n and collision.filter_s must be finite and >= 0");
  }

  arms_.resize(config_.arms.size());
  for (std::size_t a = 0; a < arms_.size(); ++a) {
    Arm& arm = arms_[a];
    arm.prefix = config_.arms[a].prefix;
    for (std::size_t b = 0; b < a; ++b) {
      if (arms_[b].prefix == arm.prefix) fail(indexed("arms", a) + " repeats a prefix");
    }
    arm.joints = robot::MujocoArmJoints::resolve(*model_, arm.prefix);
    arm.root_body = model_->body_rootid[model_->jnt_bodyid[arm.joints.joint_id[0]]];
    arm.noise_rng.seed(config_.sensor_noise.seed + 7919u * a);
    arm.ft_site = mj_name2id(model_.get(), mjOBJ_SITE, (arm.prefix + "ft_sensor").c_str());
    const int fs = mj_name2id(model_.get(), mjOBJ_SENSOR, (arm.prefix + "ft_force").c_str());
    const int ts = mj_name2id(model_.get(), mjOBJ_SENSOR, (arm.prefix + "ft_torque").c_str());
    if (arm.ft_site >= 0 && fs >= 0 && ts >= 0) {
      if (model_->sensor_type[fs] != mjSENS_FORCE || model_->sensor_type[ts] != mjSENS_TORQUE ||
          model_->sensor_objid[fs] != arm.ft_site || model_->sensor_objid[ts] != arm.ft_site) {
        fail(arm.prefix + "ft_force/ft_torque must be force/torque sensors on " + arm.prefix +
             "ft_sensor");
      }
      arm.ft_force_adr = model_->sensor_adr[fs];
      arm.ft_torque_adr = model_->sensor_adr[ts];
      arm.tool_body = model_->site_bodyid[arm.ft_site];
    } else {
      arm.ft_site = -1;  // no F/T sensor: wrench_flange stays zero
    }
  }

  limits_ = config_.limits ? *config_.limits : robot::readJointLimits(*model_, arms_[0].joints);
  if (const std::string e = validateLimits(limits_); !e.empty()) fail(e);

  for (std::size_t a = 0; a < arms_.size(); ++a) {
    Arm& arm = arms_[a];
    const ArmSetup& setup = config_.arms[a];
    const std::string field = indexed("arms", a) + ".";
    for (int i = 0; i < kArmDof; ++i) {
      const std::string j = indexed("", static_cast<std::size_t>(i));
      if (!std::isfinite(setup.initial_q[i]) || setup.initial_q[i] < limits_.q_min[i] ||
          setup.initial_q[i] > limits_.q_max[i]) {
        fail(field + "initial_q" + j + " = " + std::to_string(setup.initial_q[i]) +
             " is outside [" + std::to_string(limits_.q_min[i]) + ", " +
             std::to_string(limits_.q_max[i]) + "]");
      }
      if (!std::isfinite(setup.initial_qd[i]) ||
          std::abs(setup.initial_qd[i]) > limits_.qd_max[i]) {
        fail(field + "initial_qd" + j + " exceeds qd_max");
      }
      data_->qpos[arm.joints.qpos_adr[i]] = setup.initial_q[i];
      data_->qvel[arm.joints.dof_adr[i]] = setup.initial_qd[i];
    }
  }

  pushes_.assign(static_cast<std::size_t>(model_->nsite), Vec6::Zero());
  push_sites_.reserve(static_cast<std::size_t>(model_->nsite));

  // Fill every derived quantity (and the sensors) for the initial state, with the firmware's
  // gravity compensation already acting: otherwise the F/T sensor's first reading is that of an
  // arm in free fall (the tool's weight with the wrong sign) until the first step.
  if (config_.gravity_compensation) {
    computeGravity();
    for (const Arm& arm : arms_) {
      for (int i = 0; i < kArmDof; ++i) {
        const int dof = arm.joints.dof_adr[i];
        data_->qfrc_applied[dof] = gravity_data_->qfrc_bias[dof];
      }
    }
  }
  mj_forward(model_.get(), data_.get());
  for (Arm& arm : arms_) {
    arm.state.time = data_->time;
    arm.state.q = armPositions(arm);
    arm.state.qd = armVelocities(arm);
    readSensors(arm);
    // The joint torque sensors read the firmware holding the arm (no command yet), with their
    // offsets: a controller can start an observer from it. No noise drawn: the streams of the
    // steps stay as they were.
    for (int i = 0; i < kArmDof; ++i) {
      arm.state.tau_measured[i] =
          (config_.gravity_compensation ? data_->qfrc_applied[arm.joints.dof_adr[i]] : 0.0) +
          config_.sensor_noise.tau_offset[i];
    }
  }
}

JointVec ArmPlant::armPositions(const Arm& arm) const {
  JointVec q;
  for (int i = 0; i < kArmDof; ++i) q[i] = data_->qpos[arm.joints.qpos_adr[i]];
  return q;
}

JointVec ArmPlant::armVelocities(const Arm& arm) const {
  JointVec qd;
  for (int i = 0; i < kArmDof; ++i) qd[i] = data_->qvel[arm.joints.dof_adr[i]];
  return qd;
}

void ArmPlant::latchFault(Arm& arm, FaultKind kind, int joint, double value, double limit) {
  if (arm.fault.active()) return;
  PlantFault& f = arm.fault;
  f.kind = kind;
  f.joint = joint;
  f.value = value;
  f.limit = limit;
  f.time = data_->time;
  char who[48] = "";
  if (!arm.prefix.empty()) std::snprintf(who, sizeof(who), "arm '%s': ", arm.prefix.c_str());
  char* out = f.reason.data();
  const std::size_t n = f.reason.size();
  switch (kind) {
    case FaultKind::kNonFiniteTorque:
      std::snprintf(out, n, "%sjoint %d torque %g is not finite", who, joint, value);
      break;
    case FaultKind::kTorqueLimit:
      std::snprintf(out, n, "%sjoint %d torque %.6g Nm exceeds %.6g Nm", who, joint, value, limit);
      break;
    case FaultKind::kTorqueRateLimit:
      std::snprintf(out, n, "%sjoint %d torque rate %.6g Nm/s exceeds %.6g Nm/s", who, joint, value,
                    limit);
      break;
    case FaultKind::kPositionLimit:
      std::snprintf(out, n, "%sjoint %d position %.6g rad outside [%.6g, %.6g] rad", who, joint,
                    value, limits_.q_min[joint - 1], limits_.q_max[joint - 1]);
      break;
    case FaultKind::kVelocityLimit:
      std::snprintf(out, n, "%sjoint %d velocity %.6g rad/s exceeds %.6g rad/s", who, joint, value,
                    limit);
      break;
    case FaultKind::kCommandCount:
      std::snprintf(out, n, "%sexpected %g torque commands, got %g", who, limit, value);
      break;
    case FaultKind::kCollision:
      std::snprintf(out, n, "%scollision reflex: contact force %.4g N exceeds %.4g N", who, value,
                    limit);
      break;
    case FaultKind::kNone:
      break;
  }
  // Brakes: hold where the arm is now, with a stiff damper MuJoCo's Euler integrates implicitly.
  arm.q_hold = armPositions(arm);
  for (int i = 0; i < kArmDof; ++i) model_->dof_damping[arm.joints.dof_adr[i]] = kBrakeDamping;
}

void ArmPlant::validateCommand(Arm& arm, const JointVec& tau) {
  const double dt = model_->opt.timestep;
  const double max_step = limits_.tau_rate_max * dt * (1.0 + kRateRoundingSlack);
  for (int i = 0; i < kArmDof; ++i) {
    if (!std::isfinite(tau[i])) {
      return latchFault(arm, FaultKind::kNonFiniteTorque, i + 1, tau[i], 0.0);
    }
  }
  for (int i = 0; i < kArmDof; ++i) {
    if (std::abs(tau[i]) > limits_.tau_max[i]) {
      return latchFault(arm, FaultKind::kTorqueLimit, i + 1, tau[i], limits_.tau_max[i]);
    }
  }
  for (int i = 0; i < kArmDof; ++i) {
    const double delta = tau[i] - arm.state.tau_commanded[i];
    if (std::abs(delta) > max_step) {
      return latchFault(arm, FaultKind::kTorqueRateLimit, i + 1, std::abs(delta) / dt,
                        limits_.tau_rate_max);
    }
  }
}

void ArmPlant::checkReflexes(Arm& arm) {
  for (int i = 0; i < kArmDof; ++i) {
    const double q = data_->qpos[arm.joints.qpos_adr[i]];
    if (!(q >= limits_.q_min[i] && q <= limits_.q_max[i])) {
      return latchFault(arm, FaultKind::kPositionLimit, i + 1, q, 0.0);
    }
  }
  for (int i = 0; i < kArmDof; ++i) {
    const double qd = data_->qvel[arm.joints.dof_adr[i]];
    if (!(std::abs(qd) <= limits_.qd_max[i])) {
      return latchFault(arm, FaultKind::kVelocityLimit, i + 1, qd, limits_.qd_max[i]);
    }
  }
}

void ArmPlant::computeGravity() {
  // RNE at zero velocity on scratch data: g(q) for every DoF, the plant's own model.
  mjData* g = gravity_data_.get();
  mju_copy(g->qpos, data_->qpos, model_->nq);
  mj_kinematics(model_.get(), g);
  mj_comPos(model_.get(), g);
  mj_comVel(model_.get(), g);  // qvel stays zero: no velocity terms
  mj_rne(model_.get(), g, 0, g->qfrc_bias);
}

int ArmPlant::siteId(std::string_view name) const {
  char buf[256];
  if (name.size() >= sizeof(buf)) return -1;
  name.copy(buf, name.size());
  buf[name.size()] = '\0';
  return mj_name2id(model_.get(), mjOBJ_SITE, buf);
}

bool ArmPlant::setExternalWrench(int site, const Vec6& wrench_world) {
  if (site < 0 || site >= model_->nsite || !wrench_world.allFinite()) return false;
  pushes_[static_cast<std::size_t>(site)] = wrench_world;
  for (int s : push_sites_) {
    if (s == site) return true;
  }
  push_sites_.push_back(site);  // capacity nsite reserved: never reallocates
  return true;
}

void ArmPlant::clearExternalWrenches() {
  for (int s : push_sites_) pushes_[static_cast<std::size_t>(s)].setZero();
  push_sites_.clear();
}

void ArmPlant::applyExternalWrenches() {
  mju_zero(data_->xfrc_applied, 6 * model_->nbody);
  for (int s : push_sites_) {
    // xfrc_applied acts at the body's COM: carry the force's moment arm from the site to it.
    const int body = model_->site_bodyid[s];
    const Vec6& w = pushes_[static_cast<std::size_t>(s)];
    const Vec3 r = Eigen::Map<const Vec3>(data_->site_xpos + 3 * s) -
                   Eigen::Map<const Vec3>(data_->xipos + 3 * body);
    Eigen::Map<Vec6> x(data_->xfrc_applied + 6 * body);
    x.head<3>() += w.head<3>();
    x.tail<3>() += w.tail<3>() + r.cross(w.head<3>());
  }
}

void ArmPlant::readSensors(Arm& arm) {
  if (arm.ft_site < 0) return;
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(data_->site_xmat +
                                                                         9 * arm.ft_site);
  const Vec3 f_link7_on_tool = R * Eigen::Map<const Vec3>(data_->sensordata + arm.ft_force_adr);
  const Vec3 m_link7_on_tool = R * Eigen::Map<const Vec3>(data_->sensordata + arm.ft_torque_adr);
  const Vec3 weight =
      model_->body_subtreemass[arm.tool_body] * Eigen::Map<const Vec3>(model_->opt.gravity);
  const Vec3 lever = Eigen::Map<const Vec3>(data_->subtree_com + 3 * arm.tool_body) -
                     Eigen::Map<const Vec3>(data_->site_xpos + 3 * arm.ft_site);
  arm.state.wrench_flange.head<3>() = -f_link7_on_tool - weight;
  arm.state.wrench_flange.tail<3>() = -m_link7_on_tool - lever.cross(weight);
}

bool ArmPlant::step(std::span<const JointVec> tau_cmd) {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  // Position and velocity stages at the current state (kinematics, contacts, bias).
  mj_step1(m, d);

  if (tau_cmd.size() != arms_.size()) {
    for (Arm& arm : arms_) {
      latchFault(arm, FaultKind::kCommandCount, 0, static_cast<double>(tau_cmd.size()),
                 static_cast<double>(arms_.size()));
    }
  }
  bool need_gravity = false;
  bool braked_now = tau_cmd.size() != arms_.size();
  for (std::size_t a = 0; a < arms_.size(); ++a) {
    if (!arms_[a].fault.active()) {
      validateCommand(arms_[a], tau_cmd[a]);
      braked_now |= arms_[a].fault.active();
    }
    need_gravity |= config_.gravity_compensation && !arms_[a].fault.active();
  }
  // mj_step1 computed the passive forces before these brakes engaged: redo them so the brake
  // damping acts in this very step.
  if (braked_now) mj_passive(m, d);
  if (need_gravity) computeGravity();

  for (std::size_t a = 0; a < arms_.size(); ++a) {
    Arm& arm = arms_[a];
    AppliedTorques& t = arm.torques;
    const JointVec q = armPositions(arm);
    const JointVec qd = armVelocities(arm);
    if (arm.fault.active()) {
      t.motor.setZero();
      t.gravity_compensation.setZero();
      t.friction.setZero();
      t.brake = kBrakeStiffness * (arm.q_hold - q) - kBrakeDamping * qd;
    } else {
      arm.state.tau_commanded = tau_cmd[a];
      t.motor = tau_cmd[a];
      for (int i = 0; i < kArmDof; ++i) {
        t.gravity_compensation[i] =
            config_.gravity_compensation ? gravity_data_->qfrc_bias[arm.joints.dof_adr[i]] : 0.0;
      }
      t.friction = config_.friction ? config_.friction_model.torque(qd) : JointVec::Zero();
      t.brake.setZero();
    }
    for (int i = 0; i < kArmDof; ++i) {
      d->ctrl[arm.joints.actuator_id[i]] = t.motor[i] / arm.joints.gear[i];
      // The brake's damping part is dof_damping (implicit); only its spring is applied here.
      const double brake_spring =
          arm.fault.active() ? kBrakeStiffness * (arm.q_hold[i] - q[i]) : 0.0;
      d->qfrc_applied[arm.joints.dof_adr[i]] =
          t.gravity_compensation[i] - t.friction[i] + brake_spring;
    }
    arm.state.tau_measured = t.motor + t.gravity_compensation - t.friction + t.brake;
  }
  if (environment_ != nullptr) environment_->apply(*this);
  applyExternalWrenches();

  // Actuation, acceleration, constraints, F/T sensors at the current state; then integrate.
  mj_step2(m, d);

  bool ok = true;
  for (Arm& arm : arms_) {
    readSensors(arm);
    readContactForce(arm);
    if (!arm.fault.active()) checkReflexes(arm);
    arm.state.time = d->time;
    arm.state.q = armPositions(arm);
    arm.state.qd = armVelocities(arm);
    addSensorNoise(arm);
    ok = ok && !arm.fault.active();
  }
  return ok;
}

void ArmPlant::readContactForce(Arm& arm) {
  // Contacts of this step (found by mj_step1 at the start-of-step positions, forces solved by
  // mj_step2) between a world geom and one of this arm's geoms. MuJoCo's contact frame has its
  // first axis along the normal from geom1 to geom2; the solved force acts on geom2 along it.
  Vec3 f = Vec3::Zero();
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    const int r1 = model_->body_rootid[model_->geom_bodyid[c.geom1]];
    const int r2 = model_->body_rootid[model_->geom_bodyid[c.geom2]];
    double sign = 0.0;
    if (r1 == 0 && r2 == arm.root_body) sign = 1.0;
    if (r2 == 0 && r1 == arm.root_body) sign = -1.0;
    if (sign == 0.0) continue;
    mjtNum local[6];
    mj_contactForce(model_.get(), data_.get(), i, local);
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> frame(c.frame);
    f += sign * (frame.transpose() * Eigen::Map<const Vec3>(local));
  }
  const int index = static_cast<int>(&arm - arms_.data());
  if (environment_ != nullptr) f += environment_->forceOnArm(index);
  arm.contact_force = f;
  const double dt = model_->opt.timestep;
  const double tau = config_.collision.filter_s;
  const double alpha = tau > 0.0 ? dt / (tau + dt) : 1.0;
  arm.contact_filtered += alpha * (f.norm() - arm.contact_filtered);
  const double limit = config_.collision.force_limit_n;
  if (limit > 0.0 && !arm.fault.active() && arm.contact_filtered > limit) {
    latchFault(arm, FaultKind::kCollision, 0, arm.contact_filtered, limit);
  }
}

void ArmPlant::addSensorNoise(Arm& arm) {
  const SensorNoise& n = config_.sensor_noise;
  if (!n.any()) return;
  std::normal_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < kArmDof; ++i) {
    if (n.qd_std > 0.0) arm.state.qd[i] += n.qd_std * unit(arm.noise_rng);
    arm.state.tau_measured[i] += n.tau_offset[i];
    if (n.tau_std > 0.0) arm.state.tau_measured[i] += n.tau_std * unit(arm.noise_rng);
  }
  if (arm.ft_site < 0) return;
  const double t = data_->time;
  for (int i = 0; i < 3; ++i) {
    arm.state.wrench_flange[i] +=
        n.ft_force_bias[i] + n.ft_force_drift[i] * t + n.ft_force_std * unit(arm.noise_rng);
    arm.state.wrench_flange[3 + i] +=
        n.ft_torque_bias[i] + n.ft_torque_drift[i] * t + n.ft_torque_std * unit(arm.noise_rng);
  }
}

}  // namespace fictel::sim
