// One arm's replica pipeline, MA → IC: the motion adaptation turns the commanded pose into the
// closest feasible next state (joint limits, joint speed, static torque), and the interaction
// controller tracks that state compliantly. With the MA off the command goes straight to the IC.
//
//   MA on:  IC.x_d = x_adapted, IC.twist_d = J(q_a)·q̇_adapted (or 0), IC.q_ref = q_adapted
//   MA off: IC.x_d = command.x_d, IC.twist_d = command.twist_d, IC.q_ref = q at reset()
//
// When the MA's QP fails, x_adapted/q_adapted stay at the last feasible state (twist 0), so the
// IC holds it. The controller is given the robot's model (constants) and owns two evaluations of
// it (robot::ArmData), one at the MA's adapted state and one at the measured state, which it
// computes itself every cycle.
#pragma once

#include <string>

#include <fictel/replica/interaction_controller.h>
#include <fictel/replica/motion_adaptation.h>

namespace fictel::replica {

struct ArmControllerParams {
  InteractionParams ic;
  MotionAdaptationParams ma;
  bool ma_enabled = true;
  /// Feed J(q_a)·q̇_a forward to the IC as twist_d (else 0). Helps the arm follow moving targets;
  /// on a 10 cm step it raises the overshoot from 3 % to 6 % (tests/integration).
  bool feed_forward_twist = true;
  /// Empty when valid; otherwise a message naming the first bad field ("interaction.…",
  /// "motion_adaptation.…"). The MA must act on the IC's control and flange sites at the IC's
  /// period.
  std::string validate() const;
};

/// One arm's pipeline: sections `interaction` and `motion_adaptation` (math/param_table.h).
template <class P, class V>
requires params::Describes<P, ArmControllerParams>
void describeParams(P& p, V& v) {
  params::describeSection(v, "interaction", p.ic);
  params::Section s(v, "motion_adaptation");
  v(p.ma_enabled, {"enabled", "", {}, "the MA on (off: the IC tracks the target as sent)"});
  describeParams(p.ma, v);
}

/// What the operator side asks of one arm each cycle.
struct ArmCommand {
  math::Pose x_d;                    ///< desired pose of the control site, world
  Vec6 twist_d = Vec6::Zero();       ///< desired twist [m/s, rad/s]; used with the MA off only
  Vec6 wrench_extra = Vec6::Zero();  ///< further task wrench at the control site [N, Nm]
  InteractionSwitches switches;
};

struct ArmControllerOutput {
  JointVec tau = JointVec::Zero();  ///< the command to send [Nm] (excluding arm gravity)
  InteractionInput ic_input;        ///< what the IC was asked to track this cycle
  InteractionOutput ic;
  MotionAdaptationOutput ma;  ///< meaningful when the MA is enabled
};

class ArmController {
 public:
  /// `model` outlives the controller. Allocates its two ArmData here (the only allocation).
  explicit ArmController(const robot::ArmModel& model);

  /// Validates and configures MA (with the model's joint limits) and IC (docs/contract.md); the
  /// message names the bad field.
  Status configure(const ArmControllerParams& params);
  /// Starts from the measured state (IC target = current pose, τ = 0, MA at the measured q).
  /// Refuses, and leaves the controller inactive, a non-finite state.
  Status reset(const robot::ArmState& state, const InteractionSwitches& switches);
  /// One 1 kHz cycle; returns out.tau. Before a successful reset() it returns zero torque.
  /// No allocation, no throw, no clock: the caller measures its cost.
  const JointVec& update(const robot::ArmState& state, const ArmCommand& command,
                         ArmControllerOutput& out);

  /// The state adapted elsewhere (the two-arm MA, replica/bimanual_motion_adaptation.h).
  struct Adapted {
    math::Pose x;                   ///< control site, world
    Vec6 twist = Vec6::Zero();      ///< [m/s, rad/s] feed forward (if enabled)
    JointVec q = JointVec::Zero();  ///< [rad] postural reference
    Vec6 wrench = Vec6::Zero();     ///< [N, Nm] the task wrench the hand should apply
  };
  /// One cycle tracking `adapted` instead of this arm's own MA (which is not stepped: see
  /// resumeAdaptation()). `command` gives the switches and any further task wrench. No
  /// allocation, no throw.
  const JointVec& updateAdapted(const robot::ArmState& state, const Adapted& adapted,
                                const ArmCommand& command, ArmControllerOutput& out);
  /// Restarts this arm's own MA at `q_adapted` (where the two-arm MA left it), keeping its
  /// posture reference, so that the next update() continues from there without a jump.
  Status resumeAdaptation(const JointVec& q_adapted);
  /// Evaluates the model at the measured state (icData()); update() then reuses it when the
  /// state is the same. For whoever needs the measured frames before the cycle (the relative
  /// Cartesian controller).
  void measure(const robot::ArmState& state);

  const ArmControllerParams& params() const { return params_; }
  const MotionAdaptation& ma() const { return ma_; }
  const InteractionController& ic() const { return ic_; }
  const JointVec& startQ() const { return start_q_; }
  const math::Pose& startPose() const { return start_pose_; }
  const robot::ArmModel& model() const { return model_; }
  /// The model at the MA's adapted state (q_a, q̇_a) of the last cycle.
  const robot::ArmData& maData() const { return ma_data_; }
  /// The model at the measured state of the last reset() or update().
  const robot::ArmData& icData() const { return ic_data_; }

 private:
  const robot::ArmModel& model_;
  robot::ArmData ma_data_, ic_data_;
  ArmControllerParams params_;
  MotionAdaptation ma_;
  InteractionController ic_;
  const JointVec& track(const robot::ArmState& state, ArmControllerOutput& out);

  bool configured_ = false, reset_ = false;
  JointVec start_q_ = JointVec::Zero();
  math::Pose start_pose_;
};

}  // namespace fictel::replica
