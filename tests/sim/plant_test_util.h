// Shared helpers for the plant tests: a rate-limited joint PD that holds a pose, a bimanual scene
// generated from panda.xml, and energy bookkeeping.
#pragma once

#include <algorithm>
#include <array>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/robot/panda_limits.h>
#include <fictel/sim/arm_plant.h>

namespace fictel::testing {

inline const char* pandaModelPath() {
  return FICTEL_SOURCE_DIR "/models/panda.xml";
}

/// The plant of a shipped scene (models/scenes/<name>.xml), its defaults otherwise.
inline sim::ArmPlantConfig sceneConfig(const std::string& name) {
  sim::ArmPlantConfig c;
  c.model_path = std::string(FICTEL_SOURCE_DIR "/models/scenes/") + name + ".xml";
  return c;
}

/// A two-arm scene (models/scenes/<name>.xml) with both arms, "left_" and "right_".
inline sim::ArmPlantConfig twoArmSceneConfig(const std::string& name) {
  sim::ArmPlantConfig c = sceneConfig(name);
  c.arms = {sim::ArmSetup{"left_"}, sim::ArmSetup{"right_"}};
  return c;
}

/// Both arms of a two-arm plant on their brakes (a NaN command): rigid mounts for their tools.
inline void brakeBothArms(sim::ArmPlant& plant) {
  JointVec nan = JointVec::Zero();
  nan[0] = std::numeric_limits<double>::quiet_NaN();
  const std::array<JointVec, 2> tau{nan, nan};
  ASSERT_FALSE(plant.step(tau));
}

/// `steps` steps of a two-arm plant with zero torque commands.
inline void stepBothIdle(sim::ArmPlant& plant, int steps) {
  const std::array<JointVec, 2> tau{JointVec::Zero(), JointVec::Zero()};
  for (int k = 0; k < steps; ++k) plant.step(tau);
}

/// Joint PD towards q_ref, its output moved at most `max_step` [Nm] per call (stays under the
/// 1000 Nm/s rate limit) and clipped to the torque limits.
class HoldController {
 public:
  explicit HoldController(const JointVec& q_ref, double max_step = 0.9)
      : q_ref_(q_ref), max_step_(max_step) {
    kp_ << 600, 600, 600, 600, 250, 150, 50;
    kd_ << 50, 50, 50, 50, 10, 10, 5;
  }
  JointVec operator()(const robot::ArmState& s) {
    const JointVec target = kp_.cwiseProduct(q_ref_ - s.q) - kd_.cwiseProduct(s.qd);
    JointVec next = last_ + (target - last_).cwiseMax(-max_step_).cwiseMin(max_step_);
    next = next.cwiseMax(-0.99 * robot::panda::kTauMax).cwiseMin(0.99 * robot::panda::kTauMax);
    last_ = next;
    return next;
  }

 private:
  JointVec q_ref_, kp_, kd_, last_ = JointVec::Zero();
  double max_step_;
};

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Two Pandas ("left_" at y = +0.35 m, "right_" at y = −0.35 m) in one world: the committed
/// models/two_pandas.xml, generated from panda.xml (cmake/TwoArmModel.cmake).
inline std::string bimanualModelPath() {
  return FICTEL_SOURCE_DIR "/models/two_pandas.xml";
}

/// ½ q̇ᵀ M(q) q̇ of one arm [J].
inline double kineticEnergy(const robot::MujocoArmModel& model, robot::ArmData& data,
                            const robot::ArmState& s) {
  model.compute(s.q, s.qd, data);
  return 0.5 * s.qd.dot(data.massMatrix() * s.qd);
}

}  // namespace fictel::testing
