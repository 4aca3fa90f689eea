#include <chrono>
#include <cmath>

#include <fictel/config/gains.h>
#include <fictel/config/param_loader.h>
#include <fictel/replica/motion_adaptation_ik.h>
#include <fictel/robot/model_error.h>
#include <fictel/robot/mujoco_arm_mount.h>
#include <fictel/robot/mujoco_model_mismatch.h>
#include <fictel/robot/panda_limits.h>
#include <fictel/scenarios/replica_rig.h>
#include <fictel/scenarios/two_arm_rig.h>
#include <fictel/sim/sim_error.h>

namespace fictel::scenarios {
namespace {

constexpr const char* kPrefix[2] = {"left_", "right_"};
constexpr double kControlPeriod = 1e-3;  // [s] the Panda's 1 kHz

}  // namespace

replica::BimanualControllerParams readBimanualParams(const config::Config& c,
                                                     const config::ArmControllerConfig& ac) {
  replica::BimanualControllerParams p;
  p.arm = ac.params;
  if (c.has("bimanual")) config::loadDeclared(c, "bimanual", p);
  if (c.has("grasp.contact")) config::loadDeclared(c, "grasp.contact", p.coordination.contact);
  p.coordination.arm = p.arm.ma;
  if (const std::string e = p.validate(); !e.empty()) throw config::ConfigError(e);
  return p;
}

TwoArmRig::TwoArmRig(const config::Config& c) {
  if (c.has("grasp")) {
    config::ParamLoader loader(c, "grasp");
    describeParams(grasp_, loader);
  }
  const config::ArmControllerConfig arm = config::readArmController(c, kControlPeriod);
  const replica::BimanualControllerParams params = readBimanualParams(c, arm);
  switches_ = arm.initial_switches;
  robot::InertiaMismatch mismatch;
  if (c.has("plant.model_mismatch")) config::loadDeclared(c, "plant.model_mismatch", mismatch);
  try {
    const std::string scene_path = c.path("plant.model");
    const robot::MjModelPtr scene = robot::loadMjModel(scene_path);
    // Each arm's controller model: the one-arm model on its base, then misidentified.
    for (int h = 0; h < 2; ++h) {
      robot::MjModelPtr m = robot::armModelAsMounted(c.path("plant.arm_model"), *scene, kPrefix[h]);
      const int root =
          m->body_rootid[m->jnt_bodyid[robot::MujocoArmJoints::resolve(*m, "").joint_id[0]]];
      robot::InertiaMismatch arm_mismatch = mismatch;
      arm_mismatch.seed = mismatch.seed + static_cast<std::uint64_t>(h);  // two arms, two errors
      robot::perturbArmInertia(*m, root, arm_mismatch);
      model_[h] = std::make_unique<robot::MujocoArmModel>(*m);
    }
    // The hands face each other across the grasp centre, or the tools point down where `start`
    // puts them: found by the MA from the home pose.
    std::array<JointVec, 2> q;
    const std::array<const robot::ArmModel*, 2> models{model_[0].get(), model_[1].get()};
    if (c.has("start")) {
      ToolsDownStart start;
      config::loadDeclared(c, "start", start);
      const std::array<math::Pose, 2> targets{
          math::Pose{start.left,
                     replica::siteOrientationTurned(params.arm.ma, *model_[0], robot::panda::kHome,
                                                    start.left_yaw)},
          math::Pose{start.right,
                     replica::siteOrientationTurned(params.arm.ma, *model_[1], robot::panda::kHome,
                                                    start.right_yaw)}};
      if (Status s = replica::solveArmPoses(params.arm.ma, models, robot::panda::kHome, targets, q);
          !s.ok()) {
        throw config::ConfigError("config field 'start': " + s.message());
      }
      grasp_.center = 0.5 * (start.left + start.right);
    } else if (Status s = replica::solveFacingHands(params.arm.ma, models, robot::panda::kHome,
                                                    grasp_.center, grasp_.half_width, q);
               !s.ok()) {
      throw config::ConfigError("config field 'grasp.center': " + s.message());
    }
    sim::ArmPlantConfig pc;
    pc.model_path = scene_path;
    pc.arms = {sim::ArmSetup{kPrefix[0], q[0], JointVec::Zero()},
               sim::ArmSetup{kPrefix[1], q[1], JointVec::Zero()}};
    pc.gravity_compensation = c.flag("plant.gravity_compensation");
    pc.friction = c.flag("plant.friction");
    if (c.has("plant.sensors")) config::loadDeclared(c, "plant.sensors", pc.sensor_noise);
    if (c.has("plant.collision")) config::loadDeclared(c, "plant.collision", pc.collision);
    plant_ = std::make_unique<sim::ArmPlant>(pc);
    // The controllers were configured for 1 ms before the plant existed (the start poses need
    // them): a scene stepping at another rate would run them at the wrong period.
    if (plant_->timestep() != kControlPeriod) {
      throw config::ConfigError("config field 'plant.model': the scene steps at " +
                                std::to_string(plant_->timestep()) +
                                " s; the two-arm controllers run at 0.001 s");
    }
  } catch (const sim::SimError& e) {
    throw config::ConfigError(std::string("plant: ") + e.what());
  } catch (const robot::ModelError& e) {
    throw config::ConfigError(std::string("plant: ") + e.what());
  }
  controller_ = std::make_unique<replica::BimanualController>(*model_[0], *model_[1]);
  if (Status s = controller_->configure(params); !s.ok()) throw config::ConfigError(s.message());
  if (Status s = controller_->reset(states(), switches_); !s.ok()) {
    throw config::ConfigError("grasp: the start state is not usable (" + s.message() + ")");
  }
  for (int h = 0; h < 2; ++h) site_[h] = model_[h]->siteId(params.arm.ic.control_site);
  // Each arm's observer on its controller's model, tared at rest before anything touches.
  const replica::ToolWrenchParams observer = readWrenchObserver(c);
  for (int h = 0; h < 2; ++h) {
    if (Status s = estimator_[h].configure(observer, *model_[h], kControlPeriod); !s.ok()) {
      throw config::ConfigError(s.message());
    }
    if (Status s = estimator_[h].reset(controller_->arm(h).icData(), plant_->state(h)); !s.ok()) {
      throw config::ConfigError("grasp: " + s.message());
    }
    estimator_[h].startTare();
  }
}

replica::BimanualCommand TwoArmRig::holdCommand() const {
  replica::BimanualCommand cmd;
  for (int h = 0; h < 2; ++h) {
    cmd.arm[h].x_d = controller_->arm(h).startPose();
    cmd.arm[h].switches = switches_;
  }
  cmd.object_d = {grasp_.center, Quat::Identity()};
  return cmd;
}

bool TwoArmRig::step(const replica::BimanualCommand& command) {
  const auto t0 = std::chrono::steady_clock::now();
  controller_->update(states(), command, out_);
  last_cycle_us_ =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  // h_e at the state the controllers just measured (their model is computed there).
  for (int h = 0; h < 2; ++h) estimator_[h].update(controller_->arm(h).icData(), plant_->state(h));
  const std::array<JointVec, 2> tau{out_.arm[0].tau, out_.arm[1].tau};
  return plant_->step(tau);
}

}  // namespace fictel::scenarios
