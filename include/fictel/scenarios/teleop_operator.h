// The operator of a teleoperation scenario, from its config: the scripted hand
// (`teleop.keyframes`), optionally an exercise the hand guides on top of it (`teleop.guidance`,
// device frame, exercise_motion.h: the therapist tracing the patient's exercise), and optionally
// a reactive operator (`teleop.operator`, `enabled: true`, sim/reactive_operator.h) that leans to
// the force goals of `teleop.force_goals`: rows [t s, on 0/1, n_x, n_y, n_z (device frame), F* N
// (felt)], each held until the next. Otherwise the hand is the passive keyframe spring.
#pragma once

#include <optional>
#include <vector>

#include <fictel/config/config.h>
#include <fictel/scenarios/teleop_rig.h>
#include <fictel/sim/exercise_motion.h>
#include <fictel/sim/operator_hand.h>
#include <fictel/sim/reactive_operator.h>

namespace fictel::scenarios {

struct ForceGoalEvent {
  double time_s = 0.0;
  sim::ForceGoal goal;
};

/// `teleop.force_goals` (none when absent); throws config::ConfigError naming the row and column.
std::vector<ForceGoalEvent> readForceGoals(const config::Config& c);
/// `teleop.operator` (reaction_time_s, bandwidth_hz, force_gain, max_offset_m,
/// max_lean_speed_m_s, release_s,
/// max_grip, grip_onset_speed, grip_rise_s, grip_relax_s).
sim::ReactiveOperatorParams readReactiveOperator(const config::Config& c);

class TeleopOperator {
 public:
  /// Throws config::ConfigError naming the bad field.
  TeleopOperator(const config::Config& c, double dt);

  /// The hand's intent this tick, from the script and what the hand feels on the rig now.
  sim::OperatorIntent intent(double t, const TeleopRig& rig);
  /// The same on a master node's own device and hand (`fictel master`).
  sim::OperatorIntent intent(double t, const sim::HapticDeviceSim& device,
                             const sim::OperatorHand& hand);

  const sim::KeyframeScript& script() const { return script_; }
  bool reactive() const { return reactive_.has_value(); }
  /// The reactive operator (valid when reactive()).
  const sim::ReactiveOperator& reactiveOperator() const { return *reactive_; }
  const sim::ForceGoal& goal() const { return goal_; }

 private:
  sim::KeyframeScript script_;
  std::optional<sim::ExerciseMotion> guidance_;
  std::optional<sim::ReactiveOperator> reactive_;
  std::vector<ForceGoalEvent> goals_;
  std::size_t next_goal_ = 0;
  sim::ForceGoal goal_{};
};

}  // namespace fictel::scenarios
