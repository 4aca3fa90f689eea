// The embedded simulated setup for one arm: the MuJoCo plant standing in for the Panda, the
// controller's own arm model, and the replica's interaction controller, stepped together at 1 kHz.
// Scenarios and closed-loop tests drive it with one InteractionInput per cycle.
#pragma once

#include <memory>

#include <fictel/config/config.h>
#include <fictel/config/gains.h>
#include <fictel/replica/interaction_controller.h>
#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/sim/arm_plant.h>

namespace fictel::scenarios {

/// Reads section `plant` (model, initial_q, gravity_compensation, friction).
sim::ArmPlantConfig readPlantConfig(const config::Config& c);

class ReplicaRig {
 public:
  /// Builds plant, model and controller from sections `plant` and `interaction`; throws
  /// config::ConfigError naming the bad field.
  explicit ReplicaRig(const config::Config& c);

  /// One control cycle: model at the measured state → IC → plant step. Returns false once the
  /// plant has faulted (it then holds the arm on its brakes). Measures the controller's cost.
  bool step(const replica::InteractionInput& input);

  const robot::ArmState& state() const { return plant_->state(); }
  const replica::InteractionOutput& output() const { return out_; }
  const math::Pose& startPose() const { return start_pose_; }
  const JointVec& startQ() const { return start_q_; }
  double dt() const { return plant_->timestep(); }
  /// Wall time of the last controller update (model + IC) [µs]; not part of any log.
  double lastCycleUs() const { return last_cycle_us_; }

  sim::ArmPlant& plant() { return *plant_; }
  robot::MujocoArmModel& model() { return *model_; }
  replica::InteractionController& controller() { return ic_; }
  const replica::InteractionSwitches& initialSwitches() const { return initial_switches_; }

 private:
  std::unique_ptr<sim::ArmPlant> plant_;
  std::unique_ptr<robot::MujocoArmModel> model_;
  replica::InteractionController ic_;
  replica::InteractionSwitches initial_switches_;
  replica::InteractionOutput out_;
  math::Pose start_pose_;
  JointVec start_q_ = JointVec::Zero();
  double last_cycle_us_ = 0.0;
};

}  // namespace fictel::scenarios
