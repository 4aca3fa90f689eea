#include <filesystem>

#include <fictel/scenarios/replica_rig.h>

namespace fictel::scenarios {

namespace {
std::string resolvePath(const std::string& p) {
  const std::filesystem::path path(p);
  return path.is_absolute() ? p : (std::filesystem::path(FICTEL_SOURCE_DIR) / path).string();
}
}  // namespace

sim::ArmPlantConfig readPlantConfig(const config::Config& c) {
  sim::ArmPlantConfig pc;
  pc.model_path = resolvePath(c.text("plant.model"));
  pc.arms.at(0).initial_q = c.joints("plant.initial_q");
  pc.gravity_compensation = c.flag("plant.gravity_compensation");
  pc.friction = c.flag("plant.friction");
  return pc;
}

ReplicaRig::ReplicaRig(const config::Config& c) {
  const sim::ArmPlantConfig pc = readPlantConfig(c);
  try {
    plant_ = std::make_unique<sim::ArmPlant>(pc);
    // The controller's models are copies of the plant's: a perfectly identified robot.
    ma_model_ = std::make_unique<robot::MujocoArmModel>(plant_->model());
    ic_model_ = std::make_unique<robot::MujocoArmModel>(plant_->model());
  } catch (const std::runtime_error& e) {
    throw config::ConfigError(std::string("plant: ") + e.what());
  }
  const config::ArmControllerConfig ac = config::readArmController(c, plant_->timestep());
  params_ = ac.params;
  initial_switches_ = ac.initial_switches;
  controller_ = std::make_unique<replica::ArmController>(*ma_model_, *ic_model_);
  try {
    controller_->configure(params_);
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(e.what());
  }
  if (!controller_->reset(plant_->state(), initial_switches_)) {
    throw config::ConfigError("plant.initial_q: the start state is not usable");
  }
  start_pose_ = controller_->startPose();
  start_q_ = plant_->state().q;
}

replica::ArmCommand ReplicaRig::holdCommand() const {
  replica::ArmCommand cmd;
  cmd.x_d = start_pose_;
  cmd.switches = initial_switches_;
  return cmd;
}

bool ReplicaRig::step(const replica::ArmCommand& command) {
  controller_->update(plant_->state(), command, out_);
  return plant_->step(out_.tau);
}

}  // namespace fictel::scenarios
