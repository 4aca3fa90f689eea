// The embedded simulated setup for one arm: the MuJoCo plant standing in for the Panda, and the
// replica pipeline (MA → IC) with its two arm models (one at the MA's adapted state, one at the
// measured state), stepped together at 1 kHz. Scenarios and closed-loop tests drive it with one
// ArmCommand per cycle. The rig also estimates the tool wrench h_e from the joint torques
// (replica/tool_wrench_estimator.h, on the IC's model evaluation), tared at the start, and
// reports h_e from the configured source: that estimate (default, as the paper's Panda had no
// F/T sensor) or the flange F/T sensor.
#pragma once

#include <memory>

#include <fictel/config/config.h>
#include <fictel/config/gains.h>
#include <fictel/replica/arm_controller.h>
#include <fictel/replica/tool_wrench_estimator.h>
#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/robot/mujoco_model_mismatch.h>
#include <fictel/sim/arm_plant.h>
#include <fictel/sim/environment.h>

namespace fictel::scenarios {

/// Reads section `plant` (model, initial_q, gravity_compensation, friction, and the optional
/// `sensors` noise and `collision` reflex).
sim::ArmPlantConfig readPlantConfig(const config::Config& c);

/// Where h_e comes from (`plant.sensors.wrench_source`).
enum class WrenchSource {
  kObserver,  ///< "observer": momentum observer on τ_J (the default: the paper's Panda)
  kFlangeFt,  ///< "ft": the flange F/T sensor (plant.sensors.ft_*)
};
/// `plant.sensors.wrench_source` (observer when absent); throws config::ConfigError otherwise.
WrenchSource readWrenchSource(const config::Config& c);
/// The optional section `wrench_observer` (gain, filter_gain, tare_window_s, jacobian_damping;
/// defaults when absent), at the IC's control site `interaction.control_site`.
replica::ToolWrenchParams readWrenchObserver(const config::Config& c);
/// The FC's force ceiling: `safety.max_contact_force_n` when set and > 0, else no ceiling (∞).
double forceControlCeiling(const config::Config& c);
/// Reads the optional `plant.model_mismatch` (mass, com, seed): how far the controller's model is
/// from the plant's. Absent: an exact copy.
robot::InertiaMismatch readModelMismatch(const config::Config& c);

class ReplicaRig {
 public:
  /// Builds plant, models and controller from sections `plant`, `interaction` and
  /// `motion_adaptation`; throws config::ConfigError naming the bad field.
  explicit ReplicaRig(const config::Config& c);

  /// One control cycle: controller at the measured state → plant step. Returns false once the
  /// plant has faulted (it then holds the arm on its brakes).
  bool step(const replica::ArmCommand& command);

  /// A command that holds the start pose with the configured switches.
  replica::ArmCommand holdCommand() const;

  const robot::ArmState& state() const { return plant_->state(); }
  /// h_e [N, Nm], world, from the configured source: the observer's estimate at the state the
  /// controller last saw, or the F/T reading after the last step.
  const Vec6& wrench() const {
    return source_ == WrenchSource::kObserver ? estimator_.wrench() : plant_->state().wrench_flange;
  }
  WrenchSource wrenchSource() const { return source_; }
  /// The momentum-observer estimate (updated every step, whatever the source).
  const replica::ToolWrenchEstimator& wrenchEstimator() const { return estimator_; }
  /// Zeroes the observer's estimate (a tare: arm at rest and free; see momentum_observer.h).
  /// The constructor does it once at the start.
  void tareWrench() { estimator_.startTare(); }
  const replica::ArmControllerOutput& output() const { return out_; }
  const math::Pose& startPose() const { return start_pose_; }
  const JointVec& startQ() const { return start_q_; }
  double dt() const { return plant_->timestep(); }
  /// Wall time of the last controller update (MA + IC, models included, and the wrench
  /// observer) [µs], measured here around the calls (the controller reads no clock); never logged.
  double lastCycleUs() const { return last_cycle_us_; }
  bool maEnabled() const { return params_.ma_enabled; }

  sim::ArmPlant& plant() { return *plant_; }
  const sim::ArmPlant& plant() const { return *plant_; }
  replica::ArmController& controller() { return *controller_; }
  const replica::ArmController& controller() const { return *controller_; }
  /// The controller's model (constants).
  const robot::ArmModel& model() const { return *model_; }
  /// The IC's evaluation of the model at the measured state of the last step (mass matrix, FK).
  const robot::ArmData& icData() const { return controller_->icData(); }
  const replica::InteractionSwitches& initialSwitches() const { return initial_switches_; }
  /// The environment of section `patient` (environment_config.h), or nullptr.
  const sim::Environment* environment() const { return environment_.get(); }

 private:
  std::unique_ptr<sim::ArmPlant> plant_;
  std::unique_ptr<sim::Environment> environment_;  // acts on plant_ (which does not own it)
  std::unique_ptr<robot::MujocoArmModel> model_;
  std::unique_ptr<replica::ArmController> controller_;
  replica::ArmControllerParams params_;
  replica::InteractionSwitches initial_switches_;
  replica::ArmControllerOutput out_;
  replica::ToolWrenchEstimator estimator_;
  WrenchSource source_ = WrenchSource::kObserver;
  double last_cycle_us_ = 0.0;
  math::Pose start_pose_;
  JointVec start_q_ = JointVec::Zero();
};

}  // namespace fictel::scenarios
