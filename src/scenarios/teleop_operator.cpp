#include <cmath>
#include <string>

#include <fictel/scenarios/environment_config.h>
#include <fictel/scenarios/teleop_operator.h>
#include <fictel/scenarios/teleop_script.h>

namespace fictel::scenarios {

std::vector<ForceGoalEvent> readForceGoals(const config::Config& c) {
  std::vector<ForceGoalEvent> events;
  const auto rows = readSwitchRows(c, "teleop.force_goals", 6);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const std::string field = "config field 'teleop.force_goals[" + std::to_string(i) + "]";
    ForceGoalEvent e;
    e.time_s = r[0];
    e.goal.active = r[1] == 1.0;
    const Vec3 n(r[2], r[3], r[4]);
    if (e.goal.active && !(n.norm() > 1e-6)) {
      throw config::ConfigError(field + "[2..4]' (direction) must not be zero");
    }
    e.goal.direction_D = e.goal.active ? n.normalized() : Vec3::UnitZ();
    if (!(r[5] >= 0.0)) throw config::ConfigError(field + "[5]' (felt force) must be >= 0");
    e.goal.felt_force_N = r[5];
    events.push_back(e);
  }
  return events;
}

sim::ReactiveOperatorParams readReactiveOperator(const config::Config& c) {
  sim::ReactiveOperatorParams p;
  p.reaction_time_s = c.nonNegative("teleop.operator.reaction_time_s");
  p.bandwidth_hz = c.positive("teleop.operator.bandwidth_hz");
  p.force_gain = c.positive("teleop.operator.force_gain");
  p.max_offset_m = c.positive("teleop.operator.max_offset_m");
  p.max_lean_speed_m_s = c.positive("teleop.operator.max_lean_speed_m_s");
  p.release_s = c.positive("teleop.operator.release_s");
  p.max_grip = c.positive("teleop.operator.max_grip");
  p.grip_onset_speed = c.positive("teleop.operator.grip_onset_speed");
  p.grip_rise_s = c.positive("teleop.operator.grip_rise_s");
  p.grip_relax_s = c.positive("teleop.operator.grip_relax_s");
  if (std::string err = p.validate("teleop.operator"); !err.empty()) {
    throw config::ConfigError(err);
  }
  return p;
}

TeleopOperator::TeleopOperator(const config::Config& c, double dt)
    : script_(readKeyframeScript(c)), goals_(readForceGoals(c)) {
  if (c.has("teleop.guidance")) guidance_ = readExercise(c, "teleop.guidance");
  if (c.has("teleop.operator") && c.flag("teleop.operator.enabled")) {
    reactive_.emplace();
    if (Status s = reactive_->configure(readReactiveOperator(c), dt); !s.ok()) {
      throw config::ConfigError(s.message());
    }
  } else if (!goals_.empty()) {
    throw config::ConfigError(
        "config field 'teleop.force_goals' needs a reactive operator: 'teleop.operator.enabled'");
  }
}

sim::OperatorIntent TeleopOperator::intent(double t, const TeleopRig& rig) {
  return intent(t, rig.device(), rig.hand());
}

sim::OperatorIntent TeleopOperator::intent(double t, const sim::HapticDeviceSim& handle,
                                           const sim::OperatorHand& hand) {
  sim::OperatorIntent in = script_.at(t);
  if (guidance_) {
    const sim::ExerciseSample e = guidance_->at(t);
    in.pose_D.p += e.position;
    in.twist_D.head<3>() += e.velocity;
  }
  if (!reactive_) return in;
  for (; next_goal_ < goals_.size() && goals_[next_goal_].time_s <= t; ++next_goal_) {
    goal_ = goals_[next_goal_].goal;
  }
  master::HapticDeviceState device;
  device.pose_D_handle = handle.pose();
  device.twist_D_handle = handle.twist();
  device.grasp = handle.grasp();
  return reactive_->update(in, goal_, hand.feltWrench().head<3>(), device);
}

}  // namespace fictel::scenarios
