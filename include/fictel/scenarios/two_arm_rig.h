// The replica side of a two-arm scenario, in one process: the two-arm MuJoCo world (section
// `plant`: the scene, `plant.arm_model` the one-arm model each controller uses, the sensing), each
// arm's controller model mounted where its arm is (robot/mujoco_arm_mount.h) and off by
// `plant.model_mismatch`, and the BimanualController (gains of `interaction` and
// `motion_adaptation`, section `bimanual` for the coordination, contact and relative term).
// The arms start with their hands facing each other across `grasp`, or with each tool where
// `start` puts it, pointing down (found by the MA's own inverse kinematics from the Panda's home
// pose). Each arm's h_e is estimated from its joint
// torques (replica/tool_wrench_estimator.h, section `wrench_observer`), tared at the start.
#pragma once

#include <array>
#include <memory>

#include <fictel/config/config.h>
#include <fictel/config/gains.h>
#include <fictel/replica/bimanual_controller.h>
#include <fictel/replica/tool_wrench_estimator.h>
#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/sim/arm_plant.h>

namespace fictel::scenarios {

/// Section `bimanual.grasp`: where the hands start.
struct GraspStart {
  Vec3 center = Vec3(0.5, 0.0, 0.4);  ///< [m] world, midway between the tool centre points
  double half_width = 0.05;           ///< [m] each TCP this far from it along y, facing it
};

template <class P, class V>
requires params::Describes<P, GraspStart>
void describeParams(P& p, V& v) {
  v(p.center, {"center", "m", params::kAnyFinite, "midway between the hands at the start (world)"});
  v(p.half_width, {"half_width", "m", params::kPositive, "each hand this far from it, facing it"});
}

/// Section `start`, instead of `grasp`: each tool where a task wants it, pointing down as at the
/// Panda's home pose, turned about the vertical (e.g. one hand holding a pad down, a scalpel
/// beside it).
struct ToolsDownStart {
  Vec3 left = Vec3(0.5, 0.15, 0.3);    ///< [m] world, the left arm's control site
  Vec3 right = Vec3(0.5, -0.15, 0.3);  ///< [m] the right arm's
  double left_yaw = 0.0;               ///< [rad] about the world's z, from the home orientation
  double right_yaw = 0.0;
};

template <class P, class V>
requires params::Describes<P, ToolsDownStart>
void describeParams(P& p, V& v) {
  using params::kAnyFinite;
  const params::Bounds turn{-M_PI, M_PI, false, false};
  v(p.left, {"left", "m", kAnyFinite, "the left tool at the start (world)"});
  v(p.right, {"right", "m", kAnyFinite, "the right tool at the start (world)"});
  v(p.left_yaw, {"left_yaw", "rad", turn, "the left tool turned about the vertical"});
  v(p.right_yaw, {"right_yaw", "rad", turn, "the right tool turned about the vertical"});
}

/// Sections `bimanual` (coordination weights, relative term, wrench ramp) and `grasp.contact`
/// over the defaults (each optional), with the arms' pipeline `arm` (config::readArmController).
replica::BimanualControllerParams readBimanualParams(const config::Config& c,
                                                     const config::ArmControllerConfig& arm);

class TwoArmRig {
 public:
  /// Throws config::ConfigError naming the bad field.
  explicit TwoArmRig(const config::Config& c);
  TwoArmRig(const TwoArmRig&) = delete;
  TwoArmRig& operator=(const TwoArmRig&) = delete;

  /// One 1 ms cycle of both arms; false once an arm is faulted. Times the controller.
  bool step(const replica::BimanualCommand& command);
  /// A command that holds both arms where they started, independent.
  replica::BimanualCommand holdCommand() const;

  sim::ArmPlant& plant() { return *plant_; }
  const sim::ArmPlant& plant() const { return *plant_; }
  const replica::BimanualController& controller() const { return *controller_; }
  const replica::BimanualControllerOutput& output() const { return out_; }
  const robot::MujocoArmModel& model(int h) const { return *model_[h]; }
  std::array<robot::ArmState, 2> states() const { return {plant_->state(0), plant_->state(1)}; }
  /// Measured pose of arm h's control site (from its controller model at the measured q).
  math::Pose tcp(int h) const { return controller_->arm(h).icData().sitePose(site_[h]); }
  double dt() const { return plant_->timestep(); }
  double lastCycleUs() const { return last_cycle_us_; }
  /// Arm h's h_e from its joint torques [N, Nm] (the environment on its tool, world), as of the
  /// last step's measured state.
  const Vec6& wrenchEstimate(int h) const { return estimator_[h].wrench(); }
  const GraspStart& graspStart() const { return grasp_; }

 private:
  GraspStart grasp_;
  std::unique_ptr<sim::ArmPlant> plant_;
  std::array<std::unique_ptr<robot::MujocoArmModel>, 2> model_;
  std::unique_ptr<replica::BimanualController> controller_;
  std::array<replica::ToolWrenchEstimator, 2> estimator_;
  replica::InteractionSwitches switches_;
  replica::BimanualControllerOutput out_;
  std::array<int, 2> site_{-1, -1};
  double last_cycle_us_ = 0.0;
};

}  // namespace fictel::scenarios
