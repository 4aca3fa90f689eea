#include <fictel/scenarios/replica_rig.h>

#include <chrono>
#include <filesystem>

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
    model_ = std::make_unique<robot::MujocoArmModel>(plant_->model());
  } catch (const std::runtime_error& e) {
    throw config::ConfigError(std::string("plant: ") + e.what());
  }
  const config::InteractionConfig ic = config::readInteraction(c, plant_->timestep());
  initial_switches_ = ic.initial_switches;
  try {
    ic_.configure(ic.params, *model_);
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(e.what());
  }
  const robot::ArmState& s = plant_->state();
  model_->update(s.q, s.qd);
  ic_.reset(s, *model_, initial_switches_);
  start_pose_ = model_->sitePose(ic_.controlSite());
  start_q_ = s.q;
}

bool ReplicaRig::step(const replica::InteractionInput& input) {
  const robot::ArmState& s = plant_->state();
  const auto t0 = std::chrono::steady_clock::now();
  model_->update(s.q, s.qd);
  ic_.update(s, *model_, input, out_);
  const auto t1 = std::chrono::steady_clock::now();
  last_cycle_us_ = std::chrono::duration<double, std::micro>(t1 - t0).count();
  return plant_->step(out_.tau);
}

}  // namespace fictel::scenarios
