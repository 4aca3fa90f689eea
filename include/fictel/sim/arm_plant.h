// The simulated robot: MuJoCo stepped at the model's timestep (1 kHz) from commanded joint torques,
// behaving like a Franka Panda in torque-control mode.
//
// Per step, for every arm, the joint torque is
//   τ = τ_cmd + g(q) − τ_f(q̇)            (running)
//   τ = K_b (q_hold − q) − B_b q̇          (after a fault: brakes)
// τ_cmd drives the arm's <motor> actuators; the firmware's gravity compensation g(q) (computed from
// the plant's own model, including whatever is mounted in the tool body) and the Gaz friction go
// through qfrc_applied. Commands exclude gravity and friction, as on the real robot.
//
// Safety, as the real robot: a command is refused when any τ_i is NaN/Inf, |τ_i| > τ_max,i, or
// |τ_i − τ_i,last|/Δt > τ̇_max (the last accepted command starts at 0). Reflexes trip when q leaves
// [q_min, q_max] or |q̇| > q̇_max after a step. Any of these latches a PlantFault on that arm and
// engages its brakes for the rest of the run: the motor torque drops to zero and a very stiff,
// implicitly integrated joint damper plus a position spring hold the pose the arm had.
//
// Sensors (ArmState), sampled each step:
// - q, q̇ at the end of the step (time = state().time);
// - tau_measured: τ_J, the joint torque over the step as the Panda's link-side joint torque sensors
//   see it: motor incl. gravity compensation, after the gearbox friction (so friction is never in
//   it; brake torque when braked). The rotor inertia reaction B·q̈ is not subtracted: it is the
//   torque that drives M(q) with the armature B counted in M, as every model here counts it (for
//   a momentum observer the two conventions are the same equation). Before the first step it is
//   the gravity compensation holding the arm at rest;
// - tau_commanded: the last accepted command;
// - wrench_flange: the wrench the environment applies to the tool, [f; m] in the world frame, the
//   moment taken about the ft_sensor site point, sampled at the start of the step. MuJoCo's
//   force/torque sensors at `ft_sensor` give the force F_s and moment M_s that link 7 applies to
//   the tool subtree (in the site frame); the tool's own weight is removed:
//     f = −R F_s − m_tool g⃗,  m = −R M_s − (c_tool − p_site) × m_tool g⃗.
//   The tool's inertial forces are not removed (a real F/T sensor sees them too).
//
// Sensor imperfections (SensorNoise, off by default): zero-mean Gaussian noise on q̇ and τ_J, a
// constant offset per joint on τ_J (strain-gauge zero error), and on the F/T wrench a bias that
// drifts linearly with time plus noise, all seeded, so runs stay reproducible bit for bit.
// The reflexes and the true contact force (contactForce()) see the true state.
//
// Cartesian collision reflex (CollisionReflex), like the Panda's: the true contact force the
// environment applies to the arm, low-passed as the robot's estimate is, above force_limit_n
// latches a kCollision fault (brakes). contactForce() is for metrics and tests: controllers never
// read it (real hardware has no such sensor).
//
// Ownership: the plant owns its mjModel copy and mjData. It writes ctrl of the arms' motors, the
// arms' rows of qfrc_applied and all of xfrc_applied every step; environments add their own
// forces through setExternalWrench() or on their own coordinates.
#pragma once

#include <optional>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fictel/math/param_table.h>
#include <fictel/robot/arm_state.h>
#include <fictel/robot/mujoco_arm_joints.h>
#include <fictel/robot/panda_limits.h>
#include <fictel/sim/environment.h>
#include <fictel/sim/joint_friction.h>
#include <fictel/sim/plant_fault.h>
#include <fictel/sim/sim_error.h>

namespace fictel::sim {

/// One arm of the plant, found in the model by its joint-name prefix.
struct ArmSetup {
  std::string prefix;                        ///< "" for panda.xml, "left_" / "right_" in scenes
  JointVec initial_q = robot::panda::kHome;  ///< [rad]
  JointVec initial_qd = JointVec::Zero();    ///< [rad/s]
};

/// Sensor imperfections of one arm's readings [SI units]. All zero: ideal sensors.
struct SensorNoise {
  double qd_std = 0.0;                     ///< q̇ noise σ [rad/s]
  double tau_std = 0.0;                    ///< τ_J noise σ [Nm]
  double ft_force_std = 0.0;               ///< F/T force noise σ [N], per axis
  double ft_torque_std = 0.0;              ///< F/T moment noise σ [Nm], per axis
  Vec3 ft_force_bias = Vec3::Zero();       ///< constant F/T force bias [N], world axes
  Vec3 ft_torque_bias = Vec3::Zero();      ///< constant F/T moment bias [Nm]
  JointVec tau_offset = JointVec::Zero();  ///< constant τ_J offset per joint [Nm]
  Vec3 ft_force_drift = Vec3::Zero();      ///< F/T force bias drift [N/s], world axes
  Vec3 ft_torque_drift = Vec3::Zero();     ///< F/T moment bias drift [Nm/s]
  std::uint64_t seed = 1;                  ///< noise stream seed

  bool any() const {
    return qd_std > 0.0 || tau_std > 0.0 || ft_force_std > 0.0 || ft_torque_std > 0.0 ||
           !ft_force_bias.isZero() || !ft_torque_bias.isZero() || !tau_offset.isZero() ||
           !ft_force_drift.isZero() || !ft_torque_drift.isZero();
  }
};

/// The Cartesian collision reflex. force_limit_n = 0 turns it off.
struct CollisionReflex {
  double force_limit_n = 0.0;  ///< [N] ≥ 0, on the filtered contact force
  double filter_s = 0.005;     ///< [s] ≥ 0, first-order filter of the contact force (0 = none)
};

/// Sections `plant.sensors` and `plant.collision` (math/param_table.h).
template <class P, class V>
requires params::Describes<P, SensorNoise>
void describeParams(P& p, V& v) {
  using params::kAnyFinite;
  using params::kNonNegative;
  using params::kOptional;
  v(p.qd_std, {"qd_std", "rad/s", kNonNegative, "joint velocity noise σ"});
  v(p.tau_std, {"tau_std", "Nm", kNonNegative, "joint torque sensor noise σ"});
  v(p.tau_offset, {"tau_offset", "Nm", kAnyFinite, "τ_J zero error per joint", kOptional});
  v(p.ft_force_std, {"ft_force_std", "N", kNonNegative, "F/T force noise σ, per axis"});
  v(p.ft_torque_std, {"ft_torque_std", "Nm", kNonNegative, "F/T moment noise σ"});
  v(p.ft_force_bias, {"ft_force_bias", "N", kAnyFinite, "F/T force bias (world axes)"});
  v(p.ft_torque_bias, {"ft_torque_bias", "Nm", kAnyFinite, "F/T moment bias"});
  v(p.ft_force_drift,
    {"ft_force_drift", "N/s", kAnyFinite, "F/T force bias drift (world axes)", kOptional});
  v(p.ft_torque_drift, {"ft_torque_drift", "Nm/s", kAnyFinite, "F/T moment drift", kOptional});
  v(p.seed, {"seed", "", kNonNegative, "the noise stream's seed"});
}
template <class P, class V>
requires params::Describes<P, CollisionReflex>
void describeParams(P& p, V& v) {
  v(p.force_limit_n, {"force_limit_n", "N", params::kNonNegative,
                      "the reflex stops the arm above this filtered contact force (0: off)"});
  v(p.filter_s, {"filter_s", "s", params::kNonNegative, "its first-order filter (0: none)"});
}

struct ArmPlantConfig {
  std::string model_path = FICTEL_SOURCE_DIR "/models/panda.xml";
  std::vector<ArmSetup> arms{ArmSetup{}};
  bool gravity_compensation = true;  ///< the firmware adds g(q): commands exclude gravity
  bool friction = true;              ///< apply the Gaz sigmoid joint friction
  SigmoidFriction friction_model = SigmoidFriction::pandaGaz();
  SensorNoise sensor_noise;   ///< applied to every arm's readings (each its own stream)
  CollisionReflex collision;  ///< off by default
  /// Safety limits; empty = the model's (jnt_range, motor ctrlrange) with the datasheet rates.
  std::optional<robot::JointLimits> limits;
};

/// Split of the joint torque applied in the last step, for logging and tests [Nm].
struct AppliedTorques {
  JointVec motor = JointVec::Zero();                 ///< accepted command (0 when braked)
  JointVec gravity_compensation = JointVec::Zero();  ///< + g(q) (0 when off or braked)
  JointVec friction = JointVec::Zero();              ///< τ_f(q̇), applied as −τ_f
  JointVec brake = JointVec::Zero();                 ///< brake torque (0 unless faulted)
};

class ArmPlant {
 public:
  /// Loads the model and places every arm at its initial state. Throws SimError naming
  /// the bad field (model file, prefix, initial_q outside the limits, timestep, …).
  explicit ArmPlant(const ArmPlantConfig& config);
  /// Same, on a copy of an already compiled model (config.model_path is ignored).
  ArmPlant(const mjModel& model, const ArmPlantConfig& config);
  ArmPlant(const ArmPlant&) = delete;
  ArmPlant& operator=(const ArmPlant&) = delete;

  /// One step with one torque command per arm. Returns false when any arm is faulted after it
  /// (refused command, reflex, or an earlier fault). No allocation, no throw.
  bool step(std::span<const JointVec> tau_cmd);
  /// Single-arm convenience: step({tau_cmd}).
  bool step(const JointVec& tau_cmd) { return step(std::span<const JointVec>(&tau_cmd, 1)); }

  int numArms() const { return static_cast<int>(arms_.size()); }
  const robot::ArmState& state(int arm = 0) const { return arms_[arm].state; }
  const PlantFault& fault(int arm = 0) const { return arms_[arm].fault; }
  bool faulted(int arm = 0) const { return arms_[arm].fault.active(); }
  const AppliedTorques& appliedTorques(int arm = 0) const { return arms_[arm].torques; }
  const robot::JointLimits& limits() const { return limits_; }
  const robot::MujocoArmJoints& joints(int arm = 0) const { return arms_[arm].joints; }
  /// True force the environment (geoms of the world body, and the Environment if one is set)
  /// applied to the arm in the last step [N], world frame: ground truth for metrics, never a
  /// controller input. The collision reflex watches it.
  const Vec3& contactForce(int arm = 0) const { return arms_[arm].contact_force; }
  /// The collision reflex's filtered contact force magnitude [N].
  double filteredContactForce(int arm = 0) const { return arms_[arm].contact_filtered; }

  /// Id of a named site, −1 if none.
  int siteId(std::string_view name) const;
  /// Pushes with `wrench_world` = [force; moment] (world frame), the force acting through the
  /// site's current position, from the next step on until changed. Returns false for a bad site.
  bool setExternalWrench(int site, const Vec6& wrench_world);
  void clearExternalWrenches();
  /// An environment acting on the arms every step from now on (nullptr: none). Not owned: it must
  /// outlive the plant's steps.
  void setEnvironment(Environment* env) { environment_ = env; }
  const Environment* environment() const { return environment_; }

  double time() const { return data_->time; }
  double timestep() const { return model_->opt.timestep; }
  /// The world, for environments (contacts, objects, rendering). Edits take effect at next step.
  const mjModel& model() const { return *model_; }
  mjModel& model() { return *model_; }
  /// Steps in which MuJoCo ran out of room for contacts or constraints (the model's <size> njmax,
  /// nconmax) and dropped some: the physics of such a run is not to be trusted.
  int simulatorOverflows() const {
    return data_->warning[mjWARN_CONTACTFULL].number + data_->warning[mjWARN_CNSTRFULL].number;
  }
  const mjData& data() const { return *data_; }
  mjData& data() { return *data_; }

  /// Brake parameters: the damper is integrated implicitly by MuJoCo's Euler integrator (stable
  /// for any value); spring/damper ratio 200 s⁻¹ settles the position in ~20 steps of 1 ms.
  static constexpr double kBrakeDamping = 1e5;    ///< [Nm·s/rad]
  static constexpr double kBrakeStiffness = 2e7;  ///< [Nm/rad], 70 Nm of load → 3.5e-6 rad

 private:
  struct Arm {
    std::string prefix;
    robot::MujocoArmJoints joints;
    robot::ArmState state;
    AppliedTorques torques;
    PlantFault fault;
    JointVec q_hold = JointVec::Zero();
    int ft_site = -1, ft_force_adr = -1, ft_torque_adr = -1, tool_body = -1;
    int root_body = -1;  // the arm's base body (body_rootid of its joints' bodies)
    Vec3 contact_force = Vec3::Zero();
    double contact_filtered = 0.0;
    std::mt19937_64 noise_rng;
  };

  ArmPlant(robot::MjModelPtr model, const ArmPlantConfig& config);
  void validateCommand(Arm& arm, const JointVec& tau);
  void latchFault(Arm& arm, FaultKind kind, int joint, double value, double limit);
  void checkReflexes(Arm& arm);
  void computeGravity();
  void applyExternalWrenches();
  void readSensors(Arm& arm);
  void readContactForce(Arm& arm);
  void addSensorNoise(Arm& arm);
  JointVec armPositions(const Arm& arm) const;
  JointVec armVelocities(const Arm& arm) const;

  robot::MjModelPtr model_;
  robot::MjDataPtr data_;
  robot::MjDataPtr gravity_data_;  // scratch for g(q): same qpos, zero velocity
  ArmPlantConfig config_;
  robot::JointLimits limits_;
  std::vector<Arm> arms_;
  std::vector<Vec6> pushes_;     // per site, world [f; m]
  std::vector<int> push_sites_;  // sites with a push (capacity nsite, reserved)
  Environment* environment_ = nullptr;
};

}  // namespace fictel::sim
