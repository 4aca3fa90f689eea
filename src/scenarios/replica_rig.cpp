#include <chrono>
#include <limits>

#include <fictel/config/param_loader.h>
#include <fictel/robot/model_error.h>
#include <fictel/robot/mujoco_model_mismatch.h>
#include <fictel/scenarios/environment_config.h>
#include <fictel/scenarios/replica_rig.h>
#include <fictel/sim/sim_error.h>

namespace fictel::scenarios {

sim::ArmPlantConfig readPlantConfig(const config::Config& c) {
  sim::ArmPlantConfig pc;
  pc.model_path = c.path("plant.model");  // relative to the file that named it
  pc.arms.at(0).initial_q = c.joints("plant.initial_q");
  pc.gravity_compensation = c.flag("plant.gravity_compensation");
  pc.friction = c.flag("plant.friction");
  // Realistic sensing (optional sections: absent means ideal sensors, no reflex).
  if (c.has("plant.sensors")) config::loadDeclared(c, "plant.sensors", pc.sensor_noise);
  if (c.has("plant.collision")) config::loadDeclared(c, "plant.collision", pc.collision);
  return pc;
}

WrenchSource readWrenchSource(const config::Config& c) {
  if (!c.has("plant.sensors.wrench_source")) return WrenchSource::kObserver;
  const std::string s = c.text("plant.sensors.wrench_source");
  if (s == "observer") return WrenchSource::kObserver;
  if (s == "ft") return WrenchSource::kFlangeFt;
  throw config::ConfigError(
      "config field 'plant.sensors.wrench_source' must be observer or ft, got '" + s + "'");
}

double forceControlCeiling(const config::Config& c) {
  const double limit =
      c.has("safety.max_contact_force_n") ? c.nonNegative("safety.max_contact_force_n") : 0.0;
  return limit > 0.0 ? limit : std::numeric_limits<double>::infinity();
}

replica::ToolWrenchParams readWrenchObserver(const config::Config& c) {
  replica::ToolWrenchParams p;
  p.site = c.text("interaction.control_site");
  if (!c.has("wrench_observer")) return p;
  config::loadDeclared(c, "wrench_observer", p);
  return p;
}

robot::InertiaMismatch readModelMismatch(const config::Config& c) {
  robot::InertiaMismatch m;
  if (!c.has("plant.model_mismatch")) return m;
  config::loadDeclared(c, "plant.model_mismatch", m);
  if (const std::string e = m.validate("plant.model_mismatch"); !e.empty()) {
    throw config::ConfigError(e);
  }
  return m;
}

ReplicaRig::ReplicaRig(const config::Config& c) {
  const sim::ArmPlantConfig pc = readPlantConfig(c);
  const robot::InertiaMismatch mismatch = readModelMismatch(c);
  try {
    plant_ = std::make_unique<sim::ArmPlant>(pc);
    // The controller's model: the plant's kinematics with the masses and CoMs an imperfect
    // identification would give (plant.model_mismatch; none: a perfectly identified robot).
    // Neither models friction.
    robot::MjModelPtr identified = robot::copyMjModel(plant_->model());
    const mjModel& m = plant_->model();
    const int root = m.body_rootid[m.jnt_bodyid[plant_->joints().joint_id[0]]];
    robot::perturbArmInertia(*identified, root, mismatch);
    model_ = std::make_unique<robot::MujocoArmModel>(*identified);
  } catch (const sim::SimError& e) {
    throw config::ConfigError(std::string("plant: ") + e.what());
  } catch (const robot::ModelError& e) {
    throw config::ConfigError(std::string("plant: ") + e.what());
  }
  // A patient strapped on (it moves its body onto the tool before the controller starts).
  environment_ = readEnvironment(c, *plant_);
  plant_->setEnvironment(environment_.get());
  const config::ArmControllerConfig ac = config::readArmController(c, plant_->timestep());
  params_ = ac.params;
  initial_switches_ = ac.initial_switches;
  controller_ = std::make_unique<replica::ArmController>(*model_);
  if (Status s = controller_->configure(params_); !s.ok()) throw config::ConfigError(s.message());
  if (Status s = controller_->reset(plant_->state(), initial_switches_); !s.ok()) {
    throw config::ConfigError("plant.initial_q: the start state is not usable (" + s.message() +
                              ")");
  }
  start_pose_ = controller_->startPose();
  start_q_ = plant_->state().q;

  // h_e: the observer runs on the IC's model (evaluated at the measured state by the controller)
  // and is tared at the start, the arm at rest and free, as a user zeroes it before contact.
  source_ = readWrenchSource(c);
  if (Status s = estimator_.configure(readWrenchObserver(c), *model_, plant_->timestep());
      !s.ok()) {
    throw config::ConfigError(s.message());
  }
  if (Status s = estimator_.reset(controller_->icData(), plant_->state()); !s.ok()) {
    throw config::ConfigError("plant.initial_q: " + s.message());
  }
  estimator_.startTare();
}

replica::ArmCommand ReplicaRig::holdCommand() const {
  replica::ArmCommand cmd;
  cmd.x_d = start_pose_;
  cmd.switches = initial_switches_;
  return cmd;
}

bool ReplicaRig::step(const replica::ArmCommand& command) {
  const auto t0 = std::chrono::steady_clock::now();
  controller_->update(plant_->state(), command, out_);
  estimator_.update(controller_->icData(), plant_->state());  // computed at this state
  last_cycle_us_ =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  return plant_->step(out_.tau);
}

}  // namespace fictel::scenarios
